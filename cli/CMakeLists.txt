# cli: the ontoplan executable; one source file per subcommand.
find_package(CLI11 REQUIRED)

add_executable(ontoplan
  src/main.cpp
  src/term_format.cpp
  src/table.cpp
  src/cmd_load.cpp
  src/cmd_export.cpp
  src/cmd_query.cpp
  src/cmd_reason.cpp
)
target_link_libraries(ontoplan PRIVATE ontoplan::reasoner ontoplan::rules ontoplan::kb CLI11::CLI11)
