find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(kb_tests
  base/log_test.cpp
  kb/term_test.cpp
  kb/literal_text_test.cpp
  kb/dictionary_test.cpp
  kb/triple_index_test.cpp
  kb/store_test.cpp
  kb/query_test.cpp
  kb/rdf_io_test.cpp
  kb/sqlite_store_test.cpp
  kb/w3c_rdf_test.cpp
  kb/rdfxml_test.cpp
)
target_link_libraries(kb_tests PRIVATE ontoplan::kb GTest::gtest_main)
target_compile_definitions(kb_tests PRIVATE
  ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}"
  ONTOPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ONTOPLAN_EXAMPLES="${ONTOPLAN_SOURCE_DIR}/data/examples"
  ONTOPLAN_CRASH_WRITER="$<TARGET_FILE:kb_crash_writer>")
add_dependencies(kb_tests kb_crash_writer)
gtest_discover_tests(kb_tests DISCOVERY_TIMEOUT 30)

# A process that commits transactions until it is killed (for the crash test).
add_executable(kb_crash_writer kb/crash_writer.cpp)
target_link_libraries(kb_crash_writer PRIVATE ontoplan::kb)

add_executable(sparql_tests
  sparql/sparql_engine_test.cpp
  sparql/sparql_update_test.cpp
  sparql/w3c_sparql_test.cpp
  sparql/result_readers.cpp
)
target_link_libraries(sparql_tests PRIVATE ontoplan::sparql ontoplan::knowledge ontoplan::kb GTest::gtest_main)
target_compile_definitions(sparql_tests PRIVATE ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}")
gtest_discover_tests(sparql_tests DISCOVERY_TIMEOUT 30)

add_executable(reasoner_tests
  rules/parser_test.cpp
  rules/java_regex_test.cpp
  reasoner/reasoner_test.cpp
  reasoner/auv_rules_test.cpp
  reasoner/jena_golden_test.cpp
  reasoner/jena_features_test.cpp
)
target_link_libraries(reasoner_tests PRIVATE ontoplan::reasoner ontoplan::rules ontoplan::kb GTest::gtest_main)
target_compile_definitions(reasoner_tests PRIVATE
  ONTOPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}")
gtest_discover_tests(reasoner_tests DISCOVERY_TIMEOUT 30)

add_test(NAME cli_kb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/kb_cli_test.sh
         $<TARGET_FILE:ontoplan> ${CMAKE_CURRENT_SOURCE_DIR}/cli ${ONTOPLAN_SOURCE_DIR}/data/examples)

add_test(NAME format_check COMMAND bash ${ONTOPLAN_SOURCE_DIR}/scripts/check-format.sh)

add_test(NAME cli_serve COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_test.sh
         $<TARGET_FILE:ontoplan>)
set_tests_properties(cli_serve PROPERTIES TIMEOUT 120)
add_test(NAME cli_repl COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/repl_test.sh
         $<TARGET_FILE:ontoplan> ${CMAKE_CURRENT_SOURCE_DIR}/cli ${ONTOPLAN_SOURCE_DIR}/rules)

add_executable(pddl_tests
  pddl/parser_test.cpp
  pddl/validator_test.cpp
  pddl/kb_compiler_test.cpp
  pddl/val_conformance_test.cpp
)
target_link_libraries(pddl_tests PRIVATE ontoplan::compiler ontoplan::pddl ontoplan::reasoner ontoplan::rules ontoplan::kb GTest::gtest_main)
target_compile_definitions(pddl_tests PRIVATE
  ONTOPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}")
gtest_discover_tests(pddl_tests DISCOVERY_TIMEOUT 30)

add_test(NAME cli_pddl COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pddl_cli_test.sh
         $<TARGET_FILE:ontoplan> ${CMAKE_CURRENT_SOURCE_DIR}/data/pddl)

add_executable(planner_tests
  planner/planner_test.cpp
  planner/redundant_steps_test.cpp
  planner/temporal_rpg_test.cpp
  planner/event_queue_test.cpp
  planner/hill_climbing_test.cpp
  planner/completeness_test.cpp
  planner/compression_test.cpp
  planner/snap_transition_test.cpp
  planner/goal_order_test.cpp
  planner/fact_set_test.cpp
  planner/undone_goals_test.cpp
  planner/deleted_goals_test.cpp
)
target_link_libraries(planner_tests PRIVATE ontoplan::planner ontoplan::pddl ontoplan::kb ontoplan::oracle
  GTest::gtest_main)
target_compile_definitions(planner_tests PRIVATE
  ONTOPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}")
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 30)

add_test(NAME cli_plan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_cli_test.sh
         $<TARGET_FILE:ontoplan> ${CMAKE_CURRENT_SOURCE_DIR}/data/planner)

add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh
         $<TARGET_FILE:ontoplan> ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_executable(geometry_tests
  geometry/circle_fit_test.cpp
  geometry/segmentation_test.cpp
  geometry/merger_test.cpp
  geometry/world_model_test.cpp
  geometry/roadmap_test.cpp
  geometry/visibility_test.cpp
  geometry/outline_checks_test.cpp
)
target_link_libraries(geometry_tests PRIVATE ontoplan::geometry GTest::gtest_main)
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 30)

find_package(SQLite3 REQUIRED)
add_executable(sim_tests
  sim/scenario_test.cpp
  sim/true_scene_test.cpp
  sim/mission_test.cpp
  sim/mission_domain_test.cpp
  sim/wall_segmentation_test.cpp
  sim/goal_triage_test.cpp
  sim/vehicle_model_test.cpp
  sim/mission_log_crash_test.cpp
  sim/perception_test.cpp
  sim/svg_report_test.cpp
)
target_link_libraries(sim_tests PRIVATE ontoplan::sim ontoplan::kb SQLite::SQLite3 GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}"
  ONTOPLAN_LOG_CRASH_WRITER="$<TARGET_FILE:log_crash_writer>")
add_executable(log_crash_writer sim/log_crash_writer.cpp)
target_link_libraries(log_crash_writer PRIVATE ontoplan::sim SQLite::SQLite3)
add_dependencies(sim_tests log_crash_writer)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)

add_executable(knowledge_tests knowledge/knowledge_base_test.cpp)
target_link_libraries(knowledge_tests PRIVATE ontoplan::knowledge GTest::gtest_main)
target_compile_definitions(knowledge_tests PRIVATE
  ONTOPLAN_KB_WORKER="$<TARGET_FILE:kb_worker>"
  ONTOPLAN_KB_KILL_WRITER="$<TARGET_FILE:kb_kill_writer>")
add_dependencies(knowledge_tests kb_worker kb_kill_writer)
gtest_discover_tests(knowledge_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
# Processes for the multi-process tests: random changes, and changes killed with -9.
add_executable(kb_worker knowledge/kb_worker.cpp)
target_link_libraries(kb_worker PRIVATE ontoplan::knowledge)
add_executable(kb_kill_writer knowledge/kb_kill_writer.cpp)
target_link_libraries(kb_kill_writer PRIVATE ontoplan::knowledge)

add_test(NAME cli_concurrency COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/concurrency_test.sh
         $<TARGET_FILE:ontoplan>)

add_test(NAME cli_repl_interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/repl_interrupt_test.sh
         $<TARGET_FILE:ontoplan>)

add_test(NAME cli_exit_codes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/exit_codes_test.sh
         $<TARGET_FILE:ontoplan> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(cli_exit_codes PROPERTIES ENVIRONMENT "ONTOPLAN_SOURCE=${ONTOPLAN_SOURCE_DIR}")
add_test(NAME cli_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.sh
         $<TARGET_FILE:ontoplan> $<TARGET_FILE:sim_tests>)
# The benchmark drivers of bench/planner (ipc_suite, anchor_suite, compare_suites) on a suite of
# the tests' own domains and a stand-in anchor planner.
add_test(NAME bench_suite_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/suite_scripts_test.sh
         $<TARGET_FILE:ontoplan> ${ONTOPLAN_SOURCE_DIR})

# The installed package: examples/embed built against a temporary prefix (the sanitised build's
# libraries would need the sanitisers in the example too, so only the plain builds run it).
if(NOT ONTOPLAN_SANITIZE)
  add_test(NAME package_embed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/embed_test.sh
           ${PROJECT_BINARY_DIR} ${ONTOPLAN_SOURCE_DIR})
  set_tests_properties(package_embed PROPERTIES TIMEOUT 600)
endif()

# GoogleTest and the common standard headers, parsed once per test executable.
foreach(t kb_tests sparql_tests reasoner_tests pddl_tests planner_tests geometry_tests sim_tests knowledge_tests)
  target_precompile_headers(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test_pch.hpp)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # sample_count.hpp, shared_benchmarks.hpp
  # Under the sanitisers the test files themselves at -O0: they call into the libraries (still
  # at -O1), and a test file compiles in two thirds of the time (sim_tests' first batch 10.6 ->
  # 7.8 s). Not in the optimised build: header templates (the triple index) instantiated in the
  # tests would be tested unoptimised there, and the brute-force checks in the tests ran 2 to 5
  # times slower (TripleIndex.RandomUpdatesMatchBruteForce 1.2 -> 6.0 s).
  if(ONTOPLAN_SANITIZE)
    target_compile_options(${t} PRIVATE -O0)
  endif()
endforeach()

# Each library linked alone: every object of its archive (whole-archive) into a program with
# only the libraries it declares, so that a dependency it uses but does not declare is an
# undefined symbol and fails the build (the sanitised build skips it: the same objects).
if(NOT ONTOPLAN_SANITIZE)
  foreach(folder IN LISTS ONTOPLAN_LIBRARY_FOLDERS)
    if(folder STREQUAL "cli")
      continue()
    endif()
    add_executable(link_alone_${folder} link_alone_main.cpp)
    target_link_libraries(link_alone_${folder}
                          PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ontoplan::${folder}>")
  endforeach()
endif()

# Each library includes only the headers of what it links directly (cmake/CheckLayering.cmake).
add_test(NAME layering_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${ONTOPLAN_SOURCE_DIR}
                 -DDEPS=${PROJECT_BINARY_DIR}/layering
                 "-DFOLDERS=${ONTOPLAN_LIBRARY_FOLDERS}" -P ${ONTOPLAN_SOURCE_DIR}/cmake/CheckLayering.cmake)
