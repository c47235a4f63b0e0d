# Benchmarks: small drivers that print figures (run by scripts/bench-*.sh, not by CI).
add_executable(kb_bench kb_bench.cpp)
target_link_libraries(kb_bench PRIVATE ontoplan::kb)

add_executable(reasoner_bench reasoner_bench.cpp)
target_link_libraries(reasoner_bench PRIVATE ontoplan::sparql ontoplan::reasoner ontoplan::rules ontoplan::kb)
target_compile_definitions(reasoner_bench PRIVATE ONTOPLAN_SOURCE="${ONTOPLAN_SOURCE_DIR}")

add_executable(pddl_bench pddl_bench.cpp)
target_link_libraries(pddl_bench PRIVATE ontoplan::compiler ontoplan::pddl ontoplan::kb)

add_executable(circle_accuracy geometry/circle_accuracy.cpp)
target_link_libraries(circle_accuracy PRIVATE ontoplan::geometry)
target_include_directories(circle_accuracy PRIVATE ${ONTOPLAN_SOURCE_DIR}/tests/geometry)

add_executable(geometry_bench geometry/geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE ontoplan::geometry)
target_include_directories(geometry_bench PRIVATE ${ONTOPLAN_SOURCE_DIR}/tests/geometry)

add_executable(oracle_bench planner/oracle_bench.cpp)
target_link_libraries(oracle_bench PRIVATE ontoplan::planner ontoplan::pddl ontoplan::oracle)

add_executable(sparql_bench sparql_bench.cpp)
target_link_libraries(sparql_bench PRIVATE ontoplan::sparql ontoplan::kb)
