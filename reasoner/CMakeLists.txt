# reasoner: rules compiled to join plans over kb indexes; semi-naive forward chaining,
# incremental maintenance (DRed), provenance. Includes no parser header.
add_library(ontoplan_reasoner
  src/builtins.cpp
  src/jena_builtins.cpp
  src/compiled_rule.cpp
  src/reasoner.cpp
)
ontoplan_library(ontoplan_reasoner reasoner PC_REQUIRES ontoplan-rules ontoplan-kb ontoplan-base)
target_link_libraries(ontoplan_reasoner PUBLIC ontoplan::rules ontoplan::kb ontoplan::base)
