# sim: the simulated mission (true scene, vehicles, sonar), the perception bridge from geometry
# to the knowledge base, and the executor that plans, dispatches and replans.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_library(ontoplan_sim
  src/scenario.cpp
  src/true_scene.cpp
  src/kb_access.cpp
  src/perception.cpp
  src/mission_log.cpp
  src/mission_log_reader.cpp
  src/goal_triage.cpp
  src/vehicle_model.cpp
  src/mission.cpp
  src/replan_reason.cpp
  src/mission_planning.cpp
  src/mission_dispatch.cpp
  src/svg_report.cpp
  src/svg_map.cpp
  src/svg_gantt.cpp
  src/svg_canvas.cpp
  src/svg_layout.cpp
)
ontoplan_library(ontoplan_sim sim PC_REQUIRES ontoplan-geometry ontoplan-planner ontoplan-compiler ontoplan-pddl ontoplan-reasoner ontoplan-rules ontoplan-kb ontoplan-base tomlplusplus sqlite3)
target_link_libraries(ontoplan_sim
  PUBLIC ontoplan::geometry ontoplan::planner ontoplan::compiler ontoplan::pddl ontoplan::reasoner ontoplan::rules
         ontoplan::kb ontoplan::base
  PRIVATE PkgConfig::TOMLPP SQLite::SQLite3)
