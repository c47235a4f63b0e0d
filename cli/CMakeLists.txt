# cli: the ontoplan executable; one source file per subcommand.
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
# cpp-httplib (Debian's libcpp-httplib: a kept, small HTTP/1.1 server) for `ontoplan serve`.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_executable(ontoplan
  src/main.cpp
  src/term_format.cpp
  src/table.cpp
  src/query_result_table.cpp
  src/cmd_load.cpp
  src/cmd_export.cpp
  src/cmd_query.cpp
  src/cmd_update.cpp
  src/cmd_serve.cpp
  src/sparql_endpoint.cpp
  src/cmd_reason.cpp
  src/cmd_repl.cpp
  src/cmd_validate.cpp
  src/cmd_pddl.cpp
  src/cmd_plan.cpp
  src/cmd_mission.cpp
  src/cmd_replay.cpp
  src/cmd_rules.cpp
  src/rule_files.cpp
  src/store_source.cpp
  src/usage_check.cpp
  src/interrupt.cpp
  src/data_dir.cpp
  src/reasoning_limits.cpp
  src/repl_session.cpp
  src/line_input.cpp
)
target_link_libraries(ontoplan PRIVATE ontoplan::sim ontoplan::planner ontoplan::compiler ontoplan::pddl ontoplan::knowledge ontoplan::sparql ontoplan::reasoner ontoplan::rules ontoplan::kb ontoplan::base CLI11::CLI11 PkgConfig::LIBEDIT PkgConfig::HTTPLIB)
# The data is found next to the installed binary (../share/ontoplan), or in the source tree.
target_compile_definitions(ontoplan PRIVATE ONTOPLAN_BUILD_DATA_DIR="${ONTOPLAN_SOURCE_DIR}"
                                            ONTOPLAN_INSTALL_DATADIR="${ONTOPLAN_INSTALL_DATADIR}"
                                            ONTOPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS ontoplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# cpp-httplib's header defines macros that break Eigen's when a batch of the unity build shares them.
set_source_files_properties(src/cmd_serve.cpp src/sparql_endpoint.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# CLI11 is header-only and every subcommand's file includes it: parse it once.
target_precompile_headers(ontoplan PRIVATE <CLI/CLI.hpp>)
