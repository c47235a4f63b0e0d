# rules: the rule language (Jena rule syntax): grammar, AST, checks, builtin catalog, strata.
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
# PCRE2: the regex builtin reads Java's syntax (Jena's), which std::regex does not: no inline
# flags such as (?i), no look-behind, no possessive quantifiers.
pkg_check_modules(PCRE2 REQUIRED IMPORTED_TARGET libpcre2-8)

add_library(ontoplan_rules
  src/grammar.cpp
  src/resolve.cpp
  src/checker.cpp
  src/strata.cpp
  src/builtin_catalog.cpp
  src/java_regex.cpp
)
ontoplan_library(ontoplan_rules rules PC_REQUIRES ontoplan-kb libpcre2-8)
target_link_libraries(ontoplan_rules PUBLIC ontoplan::kb PRIVATE Boost::boost PkgConfig::PCRE2)
