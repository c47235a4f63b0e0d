# fuzz: libFuzzer targets for every parser (built by the `fuzz` preset with clang; run by
# scripts/fuzz.sh). Each target keeps a seed corpus in fuzz/corpus/<target>/.
foreach(target fuzz_rules fuzz_pddl fuzz_query fuzz_rdf fuzz_plan fuzz_planner fuzz_scenario)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_rules PRIVATE ontoplan::reasoner ontoplan::rules ontoplan::kb)
target_link_libraries(fuzz_pddl PRIVATE ontoplan::pddl ontoplan::kb)
target_link_libraries(fuzz_query PRIVATE ontoplan::sparql ontoplan::kb)
target_link_libraries(fuzz_rdf PRIVATE ontoplan::kb)
target_link_libraries(fuzz_plan PRIVATE ontoplan::pddl ontoplan::kb)
target_link_libraries(fuzz_planner PRIVATE ontoplan::planner ontoplan::pddl ontoplan::kb)
target_link_libraries(fuzz_scenario PRIVATE ontoplan::sim ontoplan::kb)
