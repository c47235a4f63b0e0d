# reasoner: rules compiled to join plans over kb indexes; semi-naive forward chaining,
# incremental maintenance (DRed), provenance. Includes no parser header.
add_library(ontoplan_reasoner
  src/builtins.cpp
  src/compiled_rule.cpp
  src/reasoner.cpp
)
target_include_directories(ontoplan_reasoner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ontoplan_reasoner PUBLIC ontoplan::rules ontoplan::kb)
add_library(ontoplan::reasoner ALIAS ontoplan_reasoner)
