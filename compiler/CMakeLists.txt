# compiler: the one place where the knowledge base meets PDDL: a mapping file (what maps to
# what, in text) and the compiler that turns a store into a problem's objects, init facts,
# goals and metric. Its API is in namespace ontoplan::pddl, beside the AST it produces.
add_library(ontoplan_compiler
  src/action_role.cpp
  src/kb_mapping.cpp
  src/kb_compiler.cpp
)
ontoplan_library(ontoplan_compiler compiler PC_REQUIRES ontoplan-pddl ontoplan-kb ontoplan-base)
target_link_libraries(ontoplan_compiler PUBLIC ontoplan::pddl ontoplan::kb ontoplan::base)
