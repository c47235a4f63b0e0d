# pddl: PDDL2.1 AST, parser (Spirit X3 lexer in one translation unit), checks, writer.
find_package(Boost 1.74 REQUIRED)

add_library(ontoplan_pddl
  src/sexpr_grammar.cpp
  src/reader.cpp
  src/check.cpp
  src/parser.cpp
  src/writer.cpp
  src/plan.cpp
  src/world_state.cpp
  src/validator.cpp
  src/kb_mapping.cpp
  src/kb_compiler.cpp
)
ontoplan_library(ontoplan_pddl pddl PC_REQUIRES ontoplan-kb)
target_link_libraries(ontoplan_pddl PUBLIC ontoplan::kb PRIVATE Boost::boost)
