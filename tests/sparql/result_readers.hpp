#pragma once
// Readers of the W3C SPARQL result formats for the conformance runner: XML (.srx), JSON (.srj),
// TSV (.tsv) and RDF result sets (.ttl with the rs: vocabulary). Each solution is a map from
// variable name to the N-Triples form of its term.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/kb/term.hpp"

namespace ontoplan::test {

using Solution = std::map<std::string, std::string>;

struct ExpectedResult {
  bool isBoolean = false;
  bool boolean = false;
  std::vector<std::string> variables;
  std::vector<Solution> solutions;
};

/// How the runner compares terms: blank nodes all alike, numbers of one datatype by value
/// ("1.0"^^xsd:decimal is "1"^^xsd:decimal), everything else by its N-Triples form.
std::string canonicalTerm(const kb::Term& t);

/// Empty when the text is not a result document this reader understands.
std::optional<ExpectedResult> readSrx(const std::string& text);
std::optional<ExpectedResult> readSrj(const std::string& text);
std::optional<ExpectedResult> readTsv(const std::string& text);

}  // namespace ontoplan::test
