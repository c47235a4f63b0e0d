# knowledge: a knowledge base with its rule files as one process sees it (store, SQLite file,
# rules, reasoner), changed all or nothing, several processes on one database.
add_library(ontoplan_knowledge
  src/knowledge_base.cpp
)
ontoplan_library(ontoplan_knowledge knowledge PC_REQUIRES ontoplan-reasoner ontoplan-rules ontoplan-kb ontoplan-base)
target_link_libraries(ontoplan_knowledge PUBLIC ontoplan::reasoner ontoplan::rules ontoplan::kb ontoplan::base)
