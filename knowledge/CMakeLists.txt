# knowledge: a knowledge base with its rule files as one process sees it (store, SQLite file,
# rules, reasoner), changed all or nothing, several processes on one database.
add_library(ontoplan_knowledge
  src/knowledge_base.cpp
)
target_include_directories(ontoplan_knowledge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ontoplan_knowledge PUBLIC ontoplan::reasoner ontoplan::rules ontoplan::kb)
add_library(ontoplan::knowledge ALIAS ontoplan_knowledge)
