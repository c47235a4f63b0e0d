#pragma once
// The mission executor's state and parts (internal to sim/): the loop, planning episodes and
// the dispatch of plan steps are in three files that share this class.
#include <Eigen/Core>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "goal_triage.hpp"
#include "kb_access.hpp"
#include "mission_log.hpp"
#include "ontoplan/base/log.hpp"
#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/planner/planner.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/sim/mission.hpp"
#include "ontoplan/sim/perception.hpp"
#include "ontoplan/sim/true_scene.hpp"
#include "vehicle_model.hpp"

namespace ontoplan::sim::detail {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The executor's log channel ("sim"): debug shows each plan's steps with what they wait for,
/// trace each problem it plans for.
inline const base::LogChannel& simLog() {
  static const base::LogChannel& channel = base::logChannel("sim");
  return channel;
}
/// Seconds an action may run past one and a half times its planned duration before the
/// executor cancels it.
constexpr double kTimeoutSlack = 10;
/// Metres of free water around the waypoint a stopped vehicle is given: its radius and a
/// margin, so that the rest of the obstacle that stopped it does not cut it off at once.
constexpr double kStopClearance = 1.5;
/// Seconds between pings of a moving vehicle (and after each action it ends).
constexpr double kPingInterval = 10;
/// Failures of one ground action on one roadmap after which the goals on its target are left
/// out (until the roadmap changes): a plan that fails the same way again would loop forever.
constexpr std::size_t kRepeatedFailures = 3;

/// A reason to replan: its kind and what happened ("(move ...) by auv0"; may be empty).
struct Replan {
  ReplanReason kind;
  std::string detail;
  /// The sentence the log and the report show: the kind's name, then the detail.
  std::string text() const {
    return detail.empty() ? toString(kind) : std::string(toString(kind)) + ": " + detail;
  }
};

/// A simulated vehicle: where it really is, and which waypoint the knowledge base says.
struct Vehicle {
  std::string name;
  kb::TermId node = 0;
  Eigen::Vector3d position;
  double speed = 0.5, drift = 0.3;
};

/// One step of the plan being executed, with its predecessors.
struct Step {
  pddl::PlanStep planned;
  /// What the action is to the executor (from the mapping file; never null once planned).
  const pddl::ActionRole* role = nullptr;
  std::size_t vehicle = 0;
  enum class State { Pending, Running, Done, Failed } state = State::Pending;
  double start = 0, end = kInfinity;
  std::vector<std::size_t> afterEnd;    // steps that must have ended before this starts
  std::vector<std::size_t> afterStart;  // steps that must be running (a light) before it starts
  std::vector<std::size_t> holdsFor;    // a flexible step lasts until these have ended
  bool flexible = false;                // the executor ends it (ActionRole::executorEndsIt)
  bool success = true;
  /// What the simulated vehicle really does, and where and when that motion started.
  detail::ActionOutcome outcome;
  Eigen::Vector3d startPosition;
  double motionStart = 0;
  /// A stopped move whose vehicle is backing off to free water (it ends there, failed).
  bool retreating = false;
  /// The argument playing `part` of the role ("" when the role has none).
  std::string argument(std::optional<std::size_t> part) const {
    return pddl::ActionRole::argument(planned.args, part);
  }
  std::string vehicleName() const { return argument(role->vehicle); }
  bool moves() const { return role->moves(); }
  Eigen::Vector3d where(double now) const {
    return detail::positionDuring(outcome, startPosition, now - motionStart);
  }
  /// When the executor cancels it if it has not ended (a timeout); lights have none.
  double deadline = kInfinity;
  double eventTime() const { return std::min(end, deadline); }
};

inline std::string describe(const pddl::PlanStep& s) {
  std::string text = "(" + s.action;
  for (const auto& a : s.args) text += " " + a;
  return text + ")";
}

inline std::string fmt(double v, int decimals = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << v;
  return out.str();
}

/// The executor of one mission: owns the simulated world, the knowledge base, perception and
/// the plan being carried out. Its parts are in mission.cpp (set-up, sensing, the main loop),
/// mission_planning.cpp (planning episodes) and mission_dispatch.cpp (steps of the plan).
class Mission {
 public:
  Mission(const Scenario& scenario, const MissionOptions& options)
      : scenario_(scenario),
        options_(options),
        scene_(scenario),
        rng_(options.seed.value_or(scenario.seed)),
        perception_(scenario, store_, static_cast<unsigned>(options.seed.value_or(scenario.seed))),
        log_(options.logPath),
        kb_(store_) {}

  MissionResult run();

 private:
  void setUp();
  /// Reads the mapping's action roles; the domain keeps only the actions that have one.
  void useActionRoles();
  void say(const std::string& line) {
    if (options_.progress) options_.progress(line);
  }
  void pingFrom(std::size_t vehicle);
  /// The problem of the knowledge base now, without the goals found unreachable.
  pddl::CompiledProblem compile() {
    auto compiled = pddl::compileProblem(store_, domain_, mapping_, "mission");
    compiled.problem = detail::withoutGoals(std::move(compiled.problem), unreachable_.goals());
    return compiled;
  }
  /// Plans anew from what the knowledge base says; `why` is empty for the first plan.
  bool replan(const std::optional<Replan>& why);
  /// A vehicle holding at a waypoint that a change of the map left with no edge (a wall
  /// appeared across all of them) is given a waypoint where it is, joined to the roadmap
  /// anew: otherwise no plan could move it again.
  void reanchorCutOffVehicles();
  planner::PlanResult planWithRetries(const pddl::Problem& problem);
  /// The limits of one planning call: the options' budget and their stop conditions.
  planner::StopConditions planLimits() const;
  /// Whether a stop condition of the options holds; the first time one does, the mission
  /// records why (result_.stopped) and says so.
  bool stopRequested();
  /// Nothing found to inspect yet: a goal that sends each vehicle to the waypoint furthest
  /// from every place a ping was taken, while one is more than 70% of the sonar range away.
  std::optional<pddl::Condition> surveyGoal();
  /// No plan reaches every goal: leave out the goals proved unreachable (reported), and plan
  /// for fewer goals at a time.
  planner::PlanResult planForFewerGoals(const pddl::Problem& problem, planner::PlanResult failed);
  void dependencies();
  bool startable(const Step& s) const;
  void start(Step& s);
  void complete(Step& s);
  /// The executor's timeout: stops a step that has run past its deadline.
  void cancel(Step& s);
  /// Vehicles sense while they move: pings the moving vehicle due for one before `nextEvent`
  /// (every kPingInterval s of a move) and checks the plan; false when none is due.
  bool senseOnTheWay(double nextEvent);
  /// Stops a running step where the vehicle now is (a failure), without replanning yet. A move
  /// stopped close to what stopped it goes on as a retreat to free water (still running).
  void stop(Step& s);
  /// A stopped move's vehicle is given a waypoint where it is (false when the place is not
  /// free); or, with `nearEnd`, placed near the closer end of the move.
  bool settleStopped(Step& s, bool nearEnd);
  /// Where, back along the way it came, a stopped move's vehicle has kStopClearance of free
  /// water round it (none within the way back).
  std::optional<Eigen::Vector3d> retreatPoint(const Step& s) const;
  /// A move whose roadmap edge has just been found blocked stops at once, not at the wall.
  void stopBlockedMoves();
  /// After a step ended (done, failed or cancelled): ping, progress, and whether to replan.
  void afterAction(const Step& s, const std::optional<Replan>& failure);
  /// Unless a replan is due already: one is, for `failure` or when the rest of the plan no
  /// longer holds (then moves on blocked edges stop).
  void checkPlan(const std::optional<Replan>& failure);
  std::optional<Replan> planStillGood();
  /// The goals the knowledge base holds now.
  struct GoalCount {
    std::size_t total = 0, achieved = 0;
    std::vector<std::string> open;         // unachieved and not known unreachable, described
    std::vector<std::string> unreachable;  // described, with the reason
  };
  GoalCount goals();
  /// Why the goal on this object was left out, if it was.
  std::optional<std::string> unreachableReason(const std::string& object) const;
  void placeVehicle(Vehicle& v, const std::string& relation, const std::string& waypoint);
  /// Counts a failure of a step that has a target; the kRepeatedFailures-th on one roadmap
  /// leaves the goals on that target out, with the reason.
  void countFailure(const Step& s);
  /// Goals left out as unreachable are tried again once the roadmap they were proved on has
  /// changed; true when some were (each is logged).
  bool readmitGoals();

  const Scenario& scenario_;
  const MissionOptions& options_;
  TrueScene scene_;
  std::mt19937_64 rng_;
  kb::Store store_;
  std::unique_ptr<kb::SqliteStore> kbFile_;  // persists store_ when options_.kbPath is set
  Perception perception_;
  detail::MissionLog log_;
  detail::KbAccess kb_;
  std::unique_ptr<reasoner::Reasoner> reasoner_;
  pddl::Domain domain_;
  pddl::KbMapping mapping_;
  /// The role of each action the executor can carry out (pointing into mapping_.actions).
  std::map<std::string, const pddl::ActionRole*> roles_;
  std::vector<Vehicle> vehicles_;
  std::vector<Step> steps_;
  double now_ = 0;
  std::optional<Replan> replanReason_;
  std::size_t stalled_ = 0, executedAtLastPlan_ = 0;
  std::vector<Eigen::Vector3d> pingOrigins_;
  std::vector<double> lastPing_;  // per vehicle, when it last pinged
  /// Goals no plan reaches even alone, with the reason; left out of every problem until the
  /// roadmap changes (its version: perception_.roadmapChanges()).
  detail::LeftOutGoals unreachable_;
  struct Failures {
    std::size_t count = 0, roadmap = 0;
  };
  std::map<std::string, Failures> failures_;  // by ground action (described)
  std::size_t stops_ = 0;  // moves stopped between waypoints (names their waypoints)
  /// Goals (PDDL text) the current plan leaves for a later one.
  std::vector<std::string> deferred_;
  MissionResult result_;
};

}  // namespace ontoplan::sim::detail
