# pddl: PDDL2.1 AST, parser (Spirit X3 lexer in one translation unit), checks, writer, plans,
# validator. Knows nothing of the knowledge base: usable alone (compiler/ joins the two).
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
)
ontoplan_library(ontoplan_pddl pddl PC_REQUIRES ontoplan-base)
target_link_libraries(ontoplan_pddl PUBLIC ontoplan::base PRIVATE Boost::boost)
