#pragma once
// Loading RDF files into a store (all or nothing) and writing the store out, sorted.
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/kb/rdf_parse.hpp"
#include "ontoplan/kb/store.hpp"

namespace ontoplan::kb {

/// The syntax a file name implies: .nt -> N-Triples, .ttl/.turtle -> Turtle.
std::optional<RdfSyntax> syntaxForPath(std::string_view path);

/// Collects documents and commits them to a store as one transaction. If any document has an
/// error, commit() throws InputError with every diagnostic and nothing enters the store (terms
/// interned while parsing are rolled back too).
/// Example: RdfLoader l(store); l.addFile("a.ttl"); l.addFile("b.nt"); l.commit();
class RdfLoader {
 public:
  explicit RdfLoader(Store& store);
  ~RdfLoader();
  /// `base`: what relative IRIs resolve against (default: the file's own file:// IRI).
  void addFile(const std::string& path, std::optional<RdfSyntax> syntax = std::nullopt,
               std::string base = {});
  /// `base`: what relative IRIs resolve against (default: none, a relative IRI is an error).
  void addText(std::string_view text, RdfSyntax syntax, std::string_view name = "<input>",
               std::string base = {});
  /// Triples parsed so far (before de-duplication).
  std::size_t parsed() const { return triples_.size(); }
  const std::vector<base::Diagnostic>& diagnostics() const { return errors_; }
  /// What loads but is worth knowing: a literal whose lexical form is not one of its XSD
  /// datatype's ("abc"^^xsd:integer), kept exactly as written.
  const std::vector<base::Diagnostic>& warnings() const { return warnings_; }
  /// Commits; returns the change (triples really added).
  ChangeEvent commit();

 private:
  std::string nextBlankPrefix();
  void rollback();

  Store& store_;
  std::size_t mark_;
  std::vector<Triple> triples_;
  PrefixMap prefixes_;
  std::vector<base::Diagnostic> errors_, warnings_;
  std::size_t documents_ = 0;
  bool done_ = false;
};

/// Whether `lexical` is in the lexical space of XSD datatype `datatype` (integer, decimal,
/// double, float, boolean; any other datatype: true).
bool validLexicalForm(std::string_view lexical, std::string_view datatype);

/// The file:// IRI of a path (made absolute, each segment percent-encoded where it must be).
std::string fileIri(const std::string& path);
/// The path of a file: IRI (file:///a%20b is "/a b"); anything else is taken as a path.
std::string pathOfFileIri(std::string_view iri);

/// Convenience: loads one file as one transaction.
ChangeEvent loadFile(Store& store, const std::string& path,
                     std::optional<RdfSyntax> syntax = std::nullopt);

/// The triples of both graphs (or of one) in a deterministic order: by subject, predicate,
/// object, each term compared by its N-Triples text.
std::vector<Triple> sortedForExport(const Store& store, std::optional<Graph> graph = std::nullopt);

void writeNTriples(const Store& store, std::ostream& out,
                   std::optional<Graph> graph = std::nullopt);
/// Turtle with the store's prefixes, grouped with ';' and ',' (serd writer).
void writeTurtle(const Store& store, std::ostream& out);
/// RDF/XML with the store's prefixes as namespaces (raptor2's rdfxml-abbrev writer), for
/// Protégé and other RDF/XML tools.
void writeRdfXml(const Store& store, std::ostream& out);

}  // namespace ontoplan::kb
