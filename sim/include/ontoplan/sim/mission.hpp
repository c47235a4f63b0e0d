#pragma once
// The closed-loop mission: perception updates the knowledge base, the executor compiles it to
// a problem, plans, dispatches both vehicles concurrently and replans on failure or on a
// knowledge change that breaks the plan or opens goals.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/compiler/action_role.hpp"
#include "ontoplan/planner/planner.hpp"
#include "ontoplan/sim/replan_reason.hpp"
#include "ontoplan/sim/scenario.hpp"

namespace ontoplan::sim {

struct MissionOptions {
  /// With pillar knowledge the ontology recognises pillars (observe_pillar, illuminate_pillar);
  /// without it every circle is inspected point by point.
  bool pillarKnowledge = true;
  /// Overrides the scenario's seed.
  std::optional<std::uint64_t> seed;
  /// Search nodes per planning episode (0: no budget). A budget, not a clock, bounds the
  /// search, so that a mission is the same for a seed on any machine.
  std::size_t planNodes = 200000;
  /// Seconds per planning episode: a safety cap (when it stops a search first, the mission
  /// depends on the machine's speed).
  double planTimeLimit = 60;
  double maxMissionTime = 3600;
  /// The folder holding rules/auv/ and pddl/domains/.
  std::string dataDir;
  /// The planning domain and the mapping file that says how the knowledge base becomes its
  /// problems and what each action is to the executor; empty: pddl/domains/auv_inspection.pddl
  /// and .map of dataDir. Actions the mapping gives no role are not planned with.
  std::string domainFile, mappingFile;
  /// SQLite mission log; empty: none.
  std::string logPath;
  /// SQLite file that keeps the mission's knowledge base (asserted and derived triples), each
  /// ping's changes written as one transaction; empty: the knowledge base lives in memory only.
  /// The file must be new or hold an empty store: a mission starts from no knowledge.
  std::string kbPath;
  /// Called with each line of progress.
  std::function<void(const std::string&)> progress;
  /// Conditions that end the mission early (an operator's Ctrl-C, a supervisor's cancel),
  /// asked between events and inside every planning call: the first that holds stops what is
  /// running, and the mission ends with its goals open and MissionResult::stopped set.
  std::vector<planner::StopCondition> stopWhen;
};

/// One action as it was executed.
struct ExecutedAction {
  std::string vehicle, action;
  std::vector<std::string> args;
  double start = 0, end = 0;
  bool success = true;
};

/// A decision to plan again: when, why, and the whole reason.
struct ReplanEvent {
  double time = 0;
  ReplanReason kind = ReplanReason::ActionFailed;
  std::string reason;  // the whole reason, its short name first ("failure: (move ...) by auv0")
};

struct MissionResult {
  double missionTime = 0;
  std::size_t actions = 0;
  std::size_t goalsTotal = 0, goalsAchieved = 0;
  /// Goals no plan reached even alone (each is in `unachieved` with the reason).
  std::size_t goalsUnreachable = 0;
  /// Replans by reason.
  std::map<ReplanReason, std::size_t> replans;
  /// Every replan in time order, with its full reason.
  std::vector<ReplanEvent> replanEvents;
  std::size_t plans = 0;
  double planningSeconds = 0;
  std::vector<ExecutedAction> executed;
  /// What each action of the domain is to the executor, in the mapping file's order (the
  /// report's legend lists them so).
  std::vector<pddl::ActionRole> actionRoles;
  /// Goals left unachieved, each with the reason.
  std::vector<std::string> unachieved;
  /// Each vehicle's positions over time (x, y, z, t).
  std::map<std::string, std::vector<Eigen::Vector4d>> tracks;
  /// Estimated circles at the end: centre x, y and radius; and whether each is a pillar.
  std::vector<Eigen::Vector3d> circles;
  std::vector<bool> circleIsPillar;
  /// The roadmap at the end: waypoint positions and valid edges.
  std::vector<Eigen::Vector3d> waypoints;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<Eigen::Vector3d> inspectionPoints;
  bool complete = false;
  /// Why the mission ended before its goals did (a stop condition held); empty otherwise.
  std::string stopped;
};

MissionResult runMission(const Scenario& scenario, const MissionOptions& options);

}  // namespace ontoplan::sim
