# planner: grounding, forward search over snap actions with a partial-order schedule (STN),
# temporal relaxed planning graph heuristic, anytime improvement. Works on the pddl/ AST alone.
add_library(ontoplan_planner
  src/task.cpp
  src/stop_check.cpp
  src/normal_form.cpp
  src/grounder.cpp
  src/snap_transition.cpp
  src/schedule.cpp
  src/mutex_groups.cpp
  src/fact_mutexes.cpp
  src/goal_order.cpp
  src/temporal_rpg.cpp
  src/relaxed_numeric.cpp
  src/compression.cpp
  src/search_space.cpp
  src/incumbent.cpp
  src/redundant_steps.cpp
  src/hill_climbing.cpp
  src/lazy_best_first.cpp
  src/search_pipeline.cpp
  src/planner.cpp
)
ontoplan_library(ontoplan_planner planner PC_REQUIRES ontoplan-pddl ontoplan-base)
target_link_libraries(ontoplan_planner PUBLIC ontoplan::pddl ontoplan::base)
