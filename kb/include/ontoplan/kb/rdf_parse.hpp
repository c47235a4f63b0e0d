#pragma once
// Parsers from RDF text to id triples: N-Triples (own fast path) and Turtle (serd).
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/dictionary.hpp"
#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/triple.hpp"

namespace ontoplan::kb {

/// The syntaxes `load` reads. N-Quads and TriG load their default graph: a statement in a
/// named graph is an error (ontoplan has one default graph).
enum class RdfSyntax { NTriples, Turtle, NQuads, TriG, RdfXml };

/// Where parsed triples go and how blank nodes are scoped: each blank label of the document is
/// prefixed by `blankPrefix`, so that two documents' `_:b0` stay distinct nodes.
struct ParseTarget {
  Dictionary& dictionary;
  std::vector<Triple>& triples;
  PrefixMap* prefixes = nullptr;  // Turtle's @prefix declarations are recorded here
  std::string blankPrefix;
  /// The IRI relative IRIs resolve against (RFC 3986) until the document's `@base`; empty:
  /// a relative IRI is an error.
  std::string base;
};

/// Parses N-Triples `text`. Interns terms and appends triples to the target; returns the
/// diagnostics (empty on success). Reports up to `maxErrors` errors, one per bad line.
std::vector<base::Diagnostic> parseNTriples(std::string_view text, std::string_view fileName,
                                            ParseTarget target, std::size_t maxErrors = 20);

/// Parses Turtle 1.1 `text` with serd (prefixes, base, `a`, `;`, `,`, collections, blank nodes,
/// typed and language literals); with `syntax` NQuads or TriG, those (default graph only).
/// Same contract as parseNTriples.
std::vector<base::Diagnostic> parseTurtle(std::string_view text, std::string_view fileName,
                                          ParseTarget target, std::size_t maxErrors = 20,
                                          RdfSyntax syntax = RdfSyntax::Turtle);

/// Parses RDF/XML `text` with raptor2 (what Protégé saves: rdf:RDF, rdf:Description, typed
/// nodes, rdf:parseType, xml:base, xml:lang). External entities and network access are off.
/// Same contract as parseNTriples; errors carry raptor's line and column.
std::vector<base::Diagnostic> parseRdfXml(std::string_view text, std::string_view fileName,
                                          ParseTarget target, std::size_t maxErrors = 20);

}  // namespace ontoplan::kb
