# sparql: SPARQL 1.1 queries over a store: parser, algebra evaluator, result formats.
find_package(PkgConfig REQUIRED)
# PCRE2 (as in rules/): REGEX and REPLACE read XPath's regular expressions, which PCRE2 covers.
pkg_check_modules(PCRE2 REQUIRED IMPORTED_TARGET libpcre2-8)

add_library(ontoplan_sparql
  src/lexer.cpp
  src/parse_query.cpp
  src/parse_pattern.cpp
  src/parse_expression.cpp
  src/term_table.cpp
  src/evaluator.cpp
  src/expressions.cpp
  src/functions.cpp
  src/aggregates.cpp
  src/paths.cpp
  src/xpath_regex.cpp
  src/literals.cpp
  src/scope.cpp
  src/results.cpp
  src/parse_update.cpp
  src/update.cpp
)
ontoplan_library(ontoplan_sparql sparql PC_REQUIRES ontoplan-kb libpcre2-8)
target_link_libraries(ontoplan_sparql PUBLIC ontoplan::kb PRIVATE PkgConfig::PCRE2)
