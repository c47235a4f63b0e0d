#pragma once
// Prefix declarations and CURIE expansion ("rdf:type" -> "http://...#type").
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace ontoplan::kb {

/// A set of prefix declarations, as in Turtle's `@prefix`. The empty prefix is allowed (":x").
/// Example: with ex: -> http://example.org/, expand("ex:a") is "http://example.org/a".
class PrefixMap {
 public:
  /// A map preloaded with rdf, rdfs, owl and xsd.
  static PrefixMap withStandardPrefixes();

  void set(std::string prefix, std::string iri);
  std::optional<std::string_view> get(std::string_view prefix) const;

  /// Expands "prefix:local"; nullopt when the prefix is not declared.
  std::optional<std::string> expand(std::string_view curie) const;

  /// The shortest CURIE for `iri` whose local part is a valid PN_LOCAL, or nullopt.
  std::optional<std::string> shorten(std::string_view iri) const;

  const std::map<std::string, std::string, std::less<>>& entries() const { return entries_; }
  bool operator==(const PrefixMap&) const = default;

 private:
  std::map<std::string, std::string, std::less<>> entries_;
};

}  // namespace ontoplan::kb
