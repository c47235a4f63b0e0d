# rules: the rule language (Jena rule syntax): grammar, AST, checks, builtin catalog, strata.
find_package(Boost 1.74 REQUIRED)

add_library(ontoplan_rules
  src/grammar.cpp
  src/resolve.cpp
  src/checker.cpp
  src/strata.cpp
  src/builtin_catalog.cpp
)
ontoplan_library(ontoplan_rules rules PC_REQUIRES ontoplan-kb)
target_link_libraries(ontoplan_rules PUBLIC ontoplan::kb PRIVATE Boost::boost)
