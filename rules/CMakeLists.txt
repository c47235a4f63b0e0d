# rules: the rule language (Jena rule syntax): grammar, AST, checks, builtin catalog, strata.
find_package(Boost 1.74 REQUIRED)

add_library(ontoplan_rules
  src/grammar.cpp
  src/resolve.cpp
  src/checker.cpp
  src/strata.cpp
  src/builtin_catalog.cpp
)
target_include_directories(ontoplan_rules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ontoplan_rules PUBLIC ontoplan::kb PRIVATE Boost::boost)
add_library(ontoplan::rules ALIAS ontoplan_rules)
