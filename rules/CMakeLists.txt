# rules: the rule language (Jena rule syntax): grammar, AST, checks, builtin catalog, strata.
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
# PCRE2: the regex builtin reads Java's syntax (Jena's), which std::regex does not: no inline
# flags such as (?i), no look-behind, no possessive quantifiers.
pkg_check_modules(PCRE2 REQUIRED IMPORTED_TARGET libpcre2-8)

# The rule sets `@include <RDFS>.` and `<OWL>.` read, compiled in.
set(rule_texts ${CMAKE_CURRENT_BINARY_DIR}/generated/standard_rule_texts.hpp)
add_custom_command(OUTPUT ${rule_texts}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/std -DOUT=${rule_texts}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_rule_texts.cmake
  DEPENDS std/jena_rdfs.rules std/jena_owl.rules embed_rule_texts.cmake
  COMMENT "Embedding rules/std rule sets")

add_library(ontoplan_rules
  ${rule_texts}
  src/standard_rule_sets.cpp
  src/grammar.cpp
  src/resolve.cpp
  src/checker.cpp
  src/strata.cpp
  src/builtin_catalog.cpp
  src/java_regex.cpp
)
ontoplan_library(ontoplan_rules rules PC_REQUIRES ontoplan-kb ontoplan-base libpcre2-8)
target_link_libraries(ontoplan_rules PUBLIC ontoplan::kb ontoplan::base PRIVATE Boost::boost PkgConfig::PCRE2)
target_include_directories(ontoplan_rules PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
