# kb: terms, dictionary, triple store and indexes, queries, RDF I/O, SQLite persistence.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERD REQUIRED IMPORTED_TARGET serd-0)
# raptor2 reads RDF/XML (what Protégé saves), which serd does not; Debian keeps it (Redland).
pkg_check_modules(RAPTOR2 REQUIRED IMPORTED_TARGET raptor2)
find_package(SQLite3 REQUIRED)

add_library(ontoplan_kb
  src/term.cpp
  src/literal_text.cpp
  src/iri.cpp
  src/prefix_map.cpp
  src/dictionary.cpp
  src/triple_index.cpp
  src/store.cpp
  src/ntriples_parse.cpp
  src/turtle_parse.cpp
  src/rdfxml_parse.cpp
  src/rdf_loader.cpp
  src/rdf_write.cpp
  src/rdfxml_write.cpp
  src/query.cpp
  src/query_text_reader.cpp
  src/pattern_parser.cpp
  src/sqlite_store.cpp
)
ontoplan_library(ontoplan_kb kb PC_REQUIRES ontoplan-base serd-0 raptor2 sqlite3)
target_link_libraries(ontoplan_kb PUBLIC ontoplan::base PRIVATE PkgConfig::SERD PkgConfig::RAPTOR2 SQLite::SQLite3)
