# The brute-force oracle for tiny temporal tasks (tests and benchmarks only): a task
# generator, an exhaustive planner and a plan checker, independent of planner/ and pddl/.
add_library(ontoplan_oracle STATIC tiny_task.cpp brute_force.cpp)
target_include_directories(ontoplan_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ontoplan::oracle ALIAS ontoplan_oracle)
