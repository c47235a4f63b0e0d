# sparql: SPARQL 1.1 queries over a store: parser, algebra evaluator, result formats.
find_package(PkgConfig REQUIRED)
# PCRE2 (as in rules/): REGEX and REPLACE read XPath's regular expressions, which PCRE2 covers.
pkg_check_modules(PCRE2 REQUIRED IMPORTED_TARGET libpcre2-8)
# libcrypto (OpenSSL) for MD5 and the SHA functions: Debian's libssl-dev, already needed by
# cpp-httplib's Debian build.
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)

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
  src/hash_functions.cpp
  src/results.cpp
  src/parse_update.cpp
  src/update.cpp
)
ontoplan_library(ontoplan_sparql sparql PC_REQUIRES ontoplan-kb ontoplan-base libpcre2-8 libcrypto)
target_link_libraries(ontoplan_sparql PUBLIC ontoplan::kb ontoplan::base PRIVATE PkgConfig::PCRE2 PkgConfig::LIBCRYPTO)
