// The mission loop: discrete-event simulation of two vehicles executing a temporal plan.
#include "ontoplan/sim/mission.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "goal_triage.hpp"
#include "kb_access.hpp"
#include "mission_log.hpp"
#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/pddl/kb_compiler.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/pddl/writer.hpp"
#include "ontoplan/planner/planner.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"
#include "ontoplan/sim/perception.hpp"
#include "ontoplan/sim/true_scene.hpp"
#include "vehicle_model.hpp"

namespace ontoplan::sim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Seconds an action may run past one and a half times its planned duration before the
/// executor cancels it.
constexpr double kTimeoutSlack = 10;
/// Seconds between pings of a moving vehicle (and after each action it ends).
constexpr double kPingInterval = 10;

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
  std::size_t vehicle = 0;
  enum class State { Pending, Running, Done, Failed } state = State::Pending;
  double start = 0, end = kInfinity;
  std::vector<std::size_t> afterEnd;    // steps that must have ended before this starts
  std::vector<std::size_t> afterStart;  // steps that must be running (a light) before it starts
  std::vector<std::size_t> holdsFor;    // a flexible step lasts until these have ended
  bool flexible = false;
  bool success = true;
  /// What the simulated vehicle really does, and where it started.
  detail::ActionOutcome outcome;
  Eigen::Vector3d startPosition;
  /// When the executor cancels it if it has not ended (a timeout); lights have none.
  double deadline = kInfinity;
  double eventTime() const { return std::min(end, deadline); }
};

std::string describe(const pddl::PlanStep& s) {
  std::string text = "(" + s.action;
  for (const auto& a : s.args) text += " " + a;
  return text + ")";
}

std::string fmt(double v, int decimals = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << v;
  return out.str();
}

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
  void say(const std::string& line) {
    if (options_.progress) options_.progress(line);
  }
  void pingFrom(std::size_t vehicle);
  /// The problem of the knowledge base now, without the goals found unreachable.
  pddl::CompiledProblem compile() {
    auto compiled = pddl::compileProblem(store_, domain_, mapping_, "mission");
    std::vector<std::string> excluded;
    for (const auto& [goal, reason] : unreachable_) excluded.push_back(goal);
    compiled.problem = detail::withoutGoals(std::move(compiled.problem), excluded);
    return compiled;
  }
  bool replan(const std::string& reason);
  planner::PlanResult planWithRetries(const pddl::Problem& problem);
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
  /// Stops a running step where the vehicle now is (a failure), without replanning yet.
  void stop(Step& s);
  /// A move whose roadmap edge has just been found blocked stops at once, not at the wall.
  void stopBlockedMoves();
  /// After a step ended (done, failed or cancelled): ping, progress, and whether to replan.
  void afterAction(const Step& s, const std::optional<std::string>& failure);
  /// Unless a replan is due already: one is, for `failure` or when the rest of the plan no
  /// longer holds (then moves on blocked edges stop).
  void checkPlan(const std::optional<std::string>& failure);
  std::optional<std::string> planStillGood();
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
  std::vector<Vehicle> vehicles_;
  std::vector<Step> steps_;
  double now_ = 0;
  std::optional<std::string> replanReason_;
  std::size_t stalled_ = 0, executedAtLastPlan_ = 0;
  std::vector<Eigen::Vector3d> pingOrigins_;
  std::vector<double> lastPing_;  // per vehicle, when it last pinged
  /// Goals (PDDL text) no plan reaches even alone, with the reason; left out of every problem.
  std::vector<std::pair<std::string, std::string>> unreachable_;
  /// Goals (PDDL text) the current plan leaves for a later one.
  std::vector<std::string> deferred_;
  MissionResult result_;
};

void Mission::setUp() {
  if (!options_.kbPath.empty()) {
    kbFile_ = std::make_unique<kb::SqliteStore>(options_.kbPath, store_);
    if (store_.size() != 0 || store_.revision() != 0)
      throw std::runtime_error(options_.kbPath + ": already holds a knowledge base (revision " +
                               std::to_string(store_.revision()) +
                               "); a mission starts from an empty one: remove it or name another");
  }
  auto rules = rules::parseRuleFile(options_.dataDir + "/rules/auv/mission.rules");
  if (!options_.pillarKnowledge)
    std::erase_if(rules.rules, [](const rules::Rule& r) { return r.name == "pillar"; });
  reasoner_ = std::make_unique<reasoner::Reasoner>(store_, std::move(rules));
  reasoner_->materialize();
  reasoner_->attach();
  domain_ = pddl::parseDomainFile(options_.dataDir + "/pddl/domains/auv_inspection.pddl");
  mapping_ = pddl::parseMappingFile(options_.dataDir + "/pddl/domains/auv_inspection.map", domain_);
  for (const auto& spec : scenario_.vehicles) {
    Vehicle v;
    v.name = spec.name;
    v.node = kb_.mission(spec.name);
    v.position = Eigen::Vector3d(spec.start.x(), spec.start.y(), scenario_.travelDepth);
    v.speed = spec.speed;
    v.drift = spec.drift;
    perception_.addStartWaypoint(spec.name + "_start", v.position);
    auto tx = store_.begin();
    tx.add({v.node, kb_.type(), kb_.auv("Vehicle")});
    tx.add({v.node, kb_.label(), kb_.text(spec.name)});
    tx.add({v.node, kb_.auv("inverseSpeed"), kb_.number(1.0 / spec.speed)});
    tx.commit();
    vehicles_.push_back(v);
    lastPing_.push_back(0);
    placeVehicle(vehicles_.back(), "at", spec.name + "_start");
    result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), 0);
  }
  perception_.buildRoadmap();
  for (std::size_t i = 0; i < vehicles_.size(); ++i) pingFrom(i);
}

void Mission::placeVehicle(Vehicle& v, const std::string& relation, const std::string& waypoint) {
  auto tx = store_.begin();
  for (const char* r : {"at", "near"})
    for (const auto& t : kb_.asserted(v.node, kb_.auv(r))) tx.remove(t);
  tx.add({v.node, kb_.auv(relation),
          perception_.waypointNode(waypoint).value_or(kb_.mission(waypoint))});
  tx.commit();
}

bool Mission::senseOnTheWay(double nextEvent) {
  Step* moving = nullptr;
  double at = kInfinity;
  for (auto& s : steps_)
    if (s.state == Step::State::Running && detail::isMove(s.planned.action) &&
        lastPing_[s.vehicle] + kPingInterval < at) {
      at = lastPing_[s.vehicle] + kPingInterval;
      moving = &s;
    }
  if (!moving || at >= nextEvent) return false;
  now_ = std::max(now_, at);
  Vehicle& v = vehicles_[moving->vehicle];
  v.position = detail::positionDuring(moving->outcome, moving->startPosition, now_ - moving->start);
  result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), now_);
  pingFrom(moving->vehicle);
  checkPlan(std::nullopt);
  return true;
}

void Mission::pingFrom(std::size_t i) {
  lastPing_[i] = now_;
  pingOrigins_.push_back(vehicles_[i].position);
  const auto slices = scene_.ping(vehicles_[i].position, now_, rng_);
  const auto summary = perception_.ingest(slices);
  log_.event(now_, "ping", vehicles_[i].name,
             std::to_string(summary.returns) + " returns, " + std::to_string(summary.circles) +
                 " circles, " + std::to_string(summary.waypoints) + " waypoints, " +
                 std::to_string(summary.edges) + " edges (" +
                 std::to_string(summary.edgesInvalidated) + " invalidated), " +
                 std::to_string(summary.blockedViews) + " blocked views, kb revision " +
                 std::to_string(summary.revision));
}

std::optional<std::string> Mission::unreachableReason(const std::string& object) const {
  for (const auto& [goal, reason] : unreachable_)
    if (goal.find(" " + object + ")") != std::string::npos) return reason;
  return std::nullopt;
}

Mission::GoalCount Mission::goals() {
  GoalCount count;
  const auto unachieved = [&](const std::string& object, const std::string& what) {
    if (auto reason = unreachableReason(object))
      count.unreachable.push_back(what + ": " + *reason);
    else
      count.open.push_back(what);
  };
  for (auto ip : kb_.subjects(kb_.type(), kb_.auv("InspectionGoal"))) {
    ++count.total;
    const double seen = kb_.numberOf(ip, kb_.auv("observedFraction")).value_or(0);
    if (seen >= 1 - 1e-9)
      ++count.achieved;
    else
      unachieved(kb_.labelOf(ip), kb_.labelOf(ip) + " observed " + fmt(seen, 2));
  }
  for (auto p : kb_.subjects(kb_.type(), kb_.auv("PillarGoal"))) {
    ++count.total;
    if (kb_.has(p, kb_.type(), kb_.auv("ObservedPillar")))
      ++count.achieved;
    else
      unachieved(kb_.labelOf(p), "pillar " + kb_.labelOf(p) + " not observed");
  }
  return count;
}

planner::PlanResult Mission::planWithRetries(const pddl::Problem& problem) {
  planner::PlannerOptions po;
  po.stop.timeLimitSeconds = options_.planTimeLimit;
  po.stop.nodeBudget = options_.planNodes;
  auto planned = planner::plan(domain_, problem, po);
  // No plan within the budget is not a proof that there is none: try twice more, each time
  // with twice as much.
  for (int attempt = 0; attempt < 2 && !planned.plan &&
                        (planned.status == planner::PlanStatus::TimeLimit ||
                         planned.status == planner::PlanStatus::NodeBudget);
       ++attempt) {
    say("[" + fmt(now_) + " s] no plan (" + planned.reason +
        "); planning again with twice as much");
    po.stop.timeLimitSeconds *= 2;
    po.stop.nodeBudget *= 2;
    planned = planner::plan(domain_, problem, po);
  }
  if (options_.planNodes > 0 && planned.reason.starts_with("time limit")) {
    const std::string note =
        "the time cap, not the node budget, ended this search: from here "
        "the mission depends on the machine's speed";
    log_.event(now_, "note", "", note);
    say("[" + fmt(now_) + " s] note: " + note);
  }
  return planned;
}

std::optional<pddl::Condition> Mission::surveyGoal() {
  pddl::Condition goal;  // a conjunction
  std::set<std::string> chosen;
  for (const auto& v : vehicles_) {
    std::string best;
    double furthest = 0.7 * scenario_.sonarRange;
    for (const auto& [name, vertex] : perception_.namedWaypoints()) {
      if (chosen.count(name)) continue;
      const auto& p = perception_.roadmap().waypoints()[vertex].position;
      double nearest = kInfinity;
      for (const auto& o : pingOrigins_) nearest = std::min(nearest, (p - o).norm());
      if (nearest > furthest) {
        furthest = nearest;
        best = name;
      }
    }
    if (best.empty()) continue;
    chosen.insert(best);
    pddl::Condition at;
    at.kind = pddl::Condition::Kind::Atom;
    at.atom.name = "at";
    at.atom.args = {pddl::Term{false, v.name, {}}, pddl::Term{false, best, {}}};
    goal.children.push_back(std::move(at));
  }
  if (goal.children.empty()) return std::nullopt;
  return goal;
}

planner::PlanResult Mission::planForFewerGoals(const pddl::Problem& problem,
                                               planner::PlanResult failed) {
  planner::StopConditions limits;
  limits.timeLimitSeconds = options_.planTimeLimit;
  limits.nodeBudget = options_.planNodes;
  const auto verdicts = detail::triageGoals(domain_, problem, limits);
  // Goals proved unreachable are reported and left out for good; the rest are kept, those a
  // plan reached alone first.
  std::vector<std::string> dropped, kept;
  for (const auto& v : verdicts) {
    if (v.reachable || !v.proved) continue;
    dropped.push_back(v.goal);
    unreachable_.emplace_back(v.goal, v.reason);
    log_.event(now_, "goal unreachable", "", v.goal + ": " + v.reason);
    say("[" + fmt(now_) + " s] goal " + v.goal + " left out: " + v.reason);
  }
  for (const auto& v : verdicts)
    if (v.reachable) kept.push_back(v.goal);
  for (const auto& v : verdicts)
    if (!v.reachable && !v.proved) kept.push_back(v.goal);
  if (kept.empty()) return failed;
  if (!dropped.empty()) {
    auto planned = planWithRetries(detail::withGoals(problem, kept));
    if (planned.plan) return planned;
  }
  // Still no plan: plan for the first half of the goals, then of that half, and so on; the
  // goals left out wait for the next plan.
  while (kept.size() > 1) {
    kept.resize((kept.size() + 1) / 2);
    auto planned = planWithRetries(detail::withGoals(problem, kept));
    if (!planned.plan) continue;
    for (const auto& c : detail::goalConjuncts(problem)) {
      const auto text = pddl::toString(c);
      if (std::find(kept.begin(), kept.end(), text) == kept.end() &&
          std::find(dropped.begin(), dropped.end(), text) == dropped.end())
        deferred_.push_back(text);
    }
    log_.event(now_, "goals deferred", "",
               std::to_string(deferred_.size()) + " goals wait for a later plan");
    say("[" + fmt(now_) + " s] planning for " + std::to_string(kept.size()) + " of the " +
        std::to_string(kept.size() + deferred_.size()) + " goals now, the rest later");
    return planned;
  }
  return failed;
}

bool Mission::replan(const std::string& reason) {
  // Replanning again and again without executing anything in between is a stall: stop and say.
  stalled_ = executedAtLastPlan_ == result_.executed.size() && result_.plans > 0 ? stalled_ + 1 : 0;
  executedAtLastPlan_ = result_.executed.size();
  if (stalled_ >= 3) {
    for (auto& g : goals().open)
      result_.unachieved.push_back(g + ": the executor stalled (" + reason + ")");
    log_.event(now_, "end", "", "stalled: " + reason);
    say("[" + fmt(now_) + " s] stalled: three plans in a row executed nothing (" + reason + ")");
    return false;
  }
  if (!reason.empty()) {
    ++result_.replans[reason.substr(0, reason.find(':'))];
    log_.event(now_, "replan", "", reason);
    say("[" + fmt(now_) + " s] replan: " + reason);
  }
  const auto before = goals();
  std::optional<pddl::Condition> survey;
  if (before.open.empty()) {  // every reachable goal achieved, or nothing found to inspect
    if (before.total > 0) return false;
    survey = surveyGoal();
    if (!survey) {
      say("[" + fmt(now_) + " s] nothing to inspect: the site is surveyed and no structure was " +
          "detected");
      return false;
    }
    log_.event(now_, "survey", "", "nothing found yet: " + pddl::toString(*survey));
    say("[" + fmt(now_) + " s] nothing found yet: surveying " + pddl::toString(*survey));
  }
  const auto compiled = compile();
  if (const char* dump = std::getenv("ONTOPLAN_MISSION_DUMP")) {
    std::ofstream out(std::string(dump) + "/problem" + std::to_string(result_.plans) + ".pddl");
    out << compiled.text;
  }
  const auto begin = std::chrono::steady_clock::now();
  pddl::Problem problem = compiled.problem;
  if (survey) problem.goal = *survey;
  auto planned = planWithRetries(problem);
  // No plan for all goals: leave out those proved unreachable (reported), and plan for fewer
  // goals at a time.
  deferred_.clear();
  if (!planned.plan && !survey) planned = planForFewerGoals(compiled.problem, std::move(planned));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  result_.planningSeconds += seconds;
  ++result_.plans;
  if (!planned.plan) {
    log_.event(now_, "plan", "", "no plan: " + planned.reason);
    say("[" + fmt(now_) + " s] no plan (" + planned.reason + ")");
    for (auto& g : goals().open)
      result_.unachieved.push_back(g + ": no plan reaches it (" + planned.reason + ")");
    if (survey)
      result_.unachieved.push_back("survey " + pddl::toString(*survey) + ": no plan reaches it (" +
                                   planned.reason + ")");
    return false;
  }
  std::ostringstream text;
  for (const auto& s : planned.plan->steps)
    text << fmt(s.time, 3) << ": " << describe(s) << " [" << fmt(s.duration.value_or(0), 3)
         << "]\n";
  log_.event(now_, "plan", "",
             std::to_string(planned.plan->steps.size()) + " actions, makespan " +
                 fmt(planned.makespan, 3) + ", planned in " + fmt(seconds, 2) + " s, " +
                 std::to_string(planned.stats.generated) + " nodes generated\n" + text.str());
  say("[" + fmt(now_) + " s] plan: " + std::to_string(planned.plan->steps.size()) +
      " actions, makespan " + fmt(planned.makespan) + " s, goals left " +
      std::to_string(goals().open.size()) + ", planned in " + fmt(seconds, 2) + " s (" +
      std::to_string(planned.stats.generated) + " nodes)");
  steps_.clear();
  for (const auto& s : planned.plan->steps) {
    Step step;
    step.planned = s;
    step.flexible = s.action == "illuminate_pillar";
    for (std::size_t v = 0; v < vehicles_.size(); ++v)
      if (!s.args.empty() && s.args[0] == vehicles_[v].name) step.vehicle = v;
    steps_.push_back(step);
  }
  dependencies();
  if (std::getenv("ONTOPLAN_MISSION_TRACE"))
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      std::string line = "  step " + std::to_string(i) + " " + fmt(steps_[i].planned.time, 3) +
                         " " + describe(steps_[i].planned) + " after-end";
      for (auto j : steps_[i].afterEnd) line += " " + std::to_string(j);
      line += " after-start";
      for (auto j : steps_[i].afterStart) line += " " + std::to_string(j);
      line += " holds";
      for (auto j : steps_[i].holdsFor) line += " " + std::to_string(j);
      say(line);
    }
  replanReason_.reset();
  return true;
}

void Mission::dependencies() {
  const auto shares = [](const pddl::PlanStep& a, const pddl::PlanStep& b) {
    if (!a.args.empty() && !b.args.empty() && a.args[0] == b.args[0]) return true;  // vehicle
    for (std::size_t i = 1; i < a.args.size(); ++i)
      for (std::size_t j = 1; j < b.args.size(); ++j)
        if (a.args[i] == b.args[j]) return true;
    return false;
  };
  for (std::size_t j = 0; j < steps_.size(); ++j)
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      if (i == j) continue;
      const auto& a = steps_[i].planned;
      const auto& b = steps_[j].planned;
      const double aEnd = a.time + a.duration.value_or(0);
      // Plan order with ties broken by position, so that no two steps wait for each other.
      const bool before = a.time < b.time || (a.time == b.time && i < j);
      if (!shares(a, b) || !before) continue;
      if (aEnd <= b.time + 1e-6) {
        steps_[j].afterEnd.push_back(i);
      } else if (b.time < aEnd && a.args[0] != b.args[0]) {
        // b runs inside a on another vehicle (observing under a's light).
        steps_[j].afterStart.push_back(i);
        if (steps_[i].flexible) steps_[i].holdsFor.push_back(j);
      }
    }
}

bool Mission::startable(const Step& s) const {
  // The plan's own order, not a vehicle's being busy: a vehicle may hold several lights at
  // once (steps the plan runs concurrently on one vehicle share no ordering).
  if (s.state != Step::State::Pending) return false;
  for (auto i : s.afterEnd)
    if (steps_[i].state != Step::State::Done) return false;
  for (auto i : s.afterStart)
    if (steps_[i].state != Step::State::Running && steps_[i].state != Step::State::Done)
      return false;
  return true;
}

void Mission::start(Step& s) {
  Vehicle& v = vehicles_[s.vehicle];
  s.state = Step::State::Running;
  s.start = now_;
  const auto& a = s.planned;
  const std::string& target = detail::isMove(a.action) ? a.args.back()
                              : a.args.size() > 1      ? a.args[1]
                                                       : "";
  const auto goal = perception_.waypointPosition(target).value_or(v.position);
  s.outcome = detail::simulateAction(a.action, v.position, goal, v.speed, v.drift, scenario_, rng_);
  s.success = s.outcome.success;
  s.startPosition = v.position;
  s.end = s.flexible || s.outcome.stalls ? kInfinity : now_ + s.outcome.duration;
  // Every action but a light (which the executor ends itself) has a deadline: half as long
  // again as planned, and 10 s more.
  if (!s.flexible) s.deadline = now_ + 1.5 * a.duration.value_or(0) + kTimeoutSlack;
  log_.event(now_, "dispatch", v.name, describe(a) + " planned at " + fmt(a.time, 3));
}

void Mission::stop(Step& s) {
  Vehicle& v = vehicles_[s.vehicle];
  const auto& a = s.planned;
  s.end = now_;
  s.success = false;
  s.state = Step::State::Failed;
  v.position = detail::positionDuring(s.outcome, s.startPosition, now_ - s.start);
  result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), now_);
  // Stopped on the way: near whichever end of the move is closer.
  std::string nearest = a.args.size() > 1 ? a.args[1] : "";
  if (detail::isMove(a.action) && a.args.size() > 2) {
    const auto from = perception_.waypointPosition(a.args[1]);
    const auto to = perception_.waypointPosition(a.args[2]);
    if (from && to && (*to - v.position).norm() < (*from - v.position).norm()) nearest = a.args[2];
  }
  if (!nearest.empty()) placeVehicle(v, "near", nearest);
  result_.executed.push_back({v.name, a.action, a.args, s.start, s.end, false});
}

void Mission::cancel(Step& s) {
  stop(s);
  const auto& a = s.planned;
  const std::string what = describe(a) + " by " + vehicles_[s.vehicle].name + " cancelled after " +
                           fmt(now_ - s.start) + " s (planned " + fmt(a.duration.value_or(0)) +
                           " s)";
  log_.event(now_, "timeout", vehicles_[s.vehicle].name, what);
  afterAction(s, "timeout: " + what);
}

void Mission::stopBlockedMoves() {
  for (auto& s : steps_) {
    const auto& a = s.planned;
    if (s.state != Step::State::Running || a.args.size() < 3 ||
        (a.action != "do_hover_fast" && a.action != "do_hover_controlled"))
      continue;
    if (perception_.hasEdge(a.args[1], a.args[2])) continue;
    stop(s);
    log_.event(now_, "cancelled", vehicles_[s.vehicle].name, describe(a) + ": its edge is blocked");
    say("[" + fmt(now_) + " s] " + vehicles_[s.vehicle].name + " STOPPED " + describe(a) +
        ": its edge is blocked");
  }
}

void Mission::afterAction(const Step& s, const std::optional<std::string>& failure) {
  const Vehicle& v = vehicles_[s.vehicle];
  pingFrom(s.vehicle);
  const auto count = goals();
  say("[" + fmt(now_) + " s] " + v.name + " " +
      (s.success                                    ? "done "
       : failure && failure->starts_with("timeout") ? "TIMED OUT "
                                                    : "FAILED ") +
      describe(s.planned) + " | goals " + std::to_string(count.achieved) + "/" +
      std::to_string(count.total));
  checkPlan(failure);
}

void Mission::checkPlan(const std::optional<std::string>& failure) {
  if (replanReason_) return;
  replanReason_ = failure ? failure : planStillGood();
  if (replanReason_ && replanReason_->starts_with("plan invalidated")) stopBlockedMoves();
}

std::optional<std::string> Mission::planStillGood() {
  // The rest of the plan (running and pending steps, at their planned times) must still be
  // valid from what the knowledge base now says, and reach its goals.
  pddl::Plan rest;
  double first = kInfinity;
  for (const auto& s : steps_)
    if (s.state == Step::State::Pending || s.state == Step::State::Running)
      first = std::min(first, s.planned.time);
  if (first == kInfinity) return std::nullopt;
  for (const auto& s : steps_)
    if (s.state == Step::State::Pending || s.state == Step::State::Running) {
      pddl::PlanStep step = s.planned;
      step.time -= first;
      rest.steps.push_back(step);
    }
  const auto compiled = compile();
  const auto verdict =
      pddl::validate(domain_, detail::withoutGoals(compiled.problem, deferred_), rest);
  if (verdict.valid) return std::nullopt;
  if (verdict.error.find("goal") != std::string::npos) return "new goals: " + verdict.error;
  return "plan invalidated: " + verdict.error;
}

void Mission::complete(Step& s) {
  Vehicle& v = vehicles_[s.vehicle];
  const auto& a = s.planned;
  s.end = now_;
  v.position = s.outcome.endPosition;
  result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), now_);
  if (a.action == "observe_pillar" && s.success) {
    // Only under another vehicle's light for the whole observation, shone from an oblique
    // angle where the vehicles really are.
    bool lit = false;
    const auto pillar = kb_.position(kb_.mission(a.args[2]));
    for (const auto& other : steps_)
      if (other.planned.action == "illuminate_pillar" && other.vehicle != s.vehicle &&
          other.planned.args.back() == a.args[2] && other.start <= s.start &&
          other.state == Step::State::Running)
        lit = lit || !pillar ||
              detail::obliqueLight(*pillar, v.position, vehicles_[other.vehicle].position);
    s.success = lit;
  }
  if (a.action == "observe_inspection_point" && s.success) {
    const kb::TermId wp = perception_.waypointNode(a.args[1]).value_or(kb_.mission(a.args[1]));
    kb::TermId ip = 0;
    for (auto n : kb_.subjects(kb_.type(), kb_.auv("InspectionPoint")))
      if (kb_.labelOf(n) == a.args[2]) ip = n;
    double quality = 0;
    for (auto view : kb_.subjects(kb_.auv("from"), wp))
      if (kb_.has(view, kb_.auv("target"), ip))
        quality = kb_.numberOf(view, kb_.auv("quality")).value_or(0);
    // The sonar must see the point: nothing solid between the vehicle and it.
    const auto target = ip ? kb_.position(ip) : std::nullopt;
    if (!target || !scene_.lineOfSight(v.position, *target, now_)) {
      s.success = false;
    } else {
      const double before = kb_.numberOf(ip, kb_.auv("observedFraction")).value_or(0);
      auto tx = store_.begin();
      for (const auto& t : kb_.asserted(ip, kb_.auv("observedFraction"))) tx.remove(t);
      tx.add({ip, kb_.auv("observedFraction"), kb_.number(before + quality)});
      tx.commit();
    }
  }
  if (a.action == "observe_pillar" && s.success) {
    auto tx = store_.begin();
    for (auto n : kb_.subjects(kb_.type(), kb_.auv("Pillar")))
      if (kb_.labelOf(n) == a.args[2]) tx.add({n, kb_.type(), kb_.auv("ObservedPillar")});
    tx.commit();
  }
  // Where the knowledge base now says the vehicle is.
  if (a.action == "do_hover_fast")
    placeVehicle(v, "near", s.success ? a.args[2] : a.args[1]);
  else if (a.action == "do_hover_controlled")
    placeVehicle(v, s.success ? "at" : "near", s.success ? a.args[2] : a.args[1]);
  else if (a.action == "correct_position")
    placeVehicle(v, s.success ? "at" : "near", a.args[1]);
  else if (a.action == "observe_inspection_point" || a.action == "observe_pillar")
    placeVehicle(v, "near", a.args[1]);
  s.state = s.success ? Step::State::Done : Step::State::Failed;
  result_.executed.push_back({v.name, a.action, a.args, s.start, s.end, s.success});
  log_.event(now_, s.success ? "success" : "failure", v.name, describe(a));
  afterAction(s, s.success
                     ? std::nullopt
                     : std::optional<std::string>("failure: " + describe(a) + " by " + v.name));
}

MissionResult Mission::run() {
  setUp();
  bool planned = replan("");
  while (planned && now_ < options_.maxMissionTime) {
    bool running = false;
    for (const auto& s : steps_) running = running || s.state == Step::State::Running;
    if (replanReason_ && !running) {
      if (!replan(*replanReason_)) break;
      continue;
    }
    if (!replanReason_)
      for (auto& s : steps_)
        if (startable(s)) start(s);
    // A light lasts until what it lights has ended (and at least its planned duration).
    for (auto& s : steps_) {
      if (!s.flexible || s.state != Step::State::Running) continue;
      bool held = false;
      for (auto j : s.holdsFor)
        held = held || steps_[j].state == Step::State::Pending ||
               steps_[j].state == Step::State::Running;
      // Once what it lights has ended the light goes off; a light nothing needs keeps its
      // planned duration.
      s.end = held                 ? kInfinity
              : s.holdsFor.empty() ? std::max(now_, s.start + s.planned.duration.value_or(0))
                                   : now_;
    }
    Step* next = nullptr;
    for (auto& s : steps_)
      if (s.state == Step::State::Running && (!next || s.eventTime() < next->eventTime()))
        next = &s;
    if (!next) {
      bool pending = false;
      for (const auto& s : steps_) pending = pending || s.state == Step::State::Pending;
      const auto count = goals();
      if (count.total > 0 && count.open.empty()) break;
      if (!replan(pending           ? "stuck: no step can start"
                  : count.total > 0 ? "plan done, goals remain"
                                    : "survey leg done"))
        break;
      continue;
    }
    if (next->eventTime() == kInfinity) {  // a light waiting for steps that can never start
      next->end = now_;
    }
    if (senseOnTheWay(next->eventTime())) continue;
    now_ = std::max(now_, next->eventTime());
    if (next->deadline < next->end)
      cancel(*next);
    else
      complete(*next);
  }
  const auto count = goals();
  result_.goalsTotal = count.total;
  result_.goalsAchieved = count.achieved;
  result_.goalsUnreachable = count.unreachable.size();
  if (now_ >= options_.maxMissionTime)
    for (auto& g : count.open) result_.unachieved.push_back(g + ": mission time limit reached");
  for (auto& g : count.unreachable) result_.unachieved.push_back(g);
  result_.complete = result_.goalsTotal > 0 && result_.goalsAchieved == result_.goalsTotal;
  for (const auto& e : result_.executed) result_.missionTime = std::max(result_.missionTime, e.end);
  result_.actions = result_.executed.size();
  // What the picture shows.
  for (const auto& track : perception_.circles().tracks()) {
    if (!track.alive) continue;
    result_.circles.emplace_back(track.estimate.centre.x(), track.estimate.centre.y(),
                                 track.estimate.radius);
    result_.circleIsPillar.push_back(
        kb_.has(kb_.mission("c" + std::to_string(track.id)), kb_.type(), kb_.auv("Pillar")));
  }
  const auto& roadmap = perception_.roadmap();
  for (const auto& w : roadmap.waypoints()) result_.waypoints.push_back(w.position);
  for (const auto& e : roadmap.edges())
    if (e.valid) result_.edges.emplace_back(e.a, e.b);
  for (auto ip : kb_.subjects(kb_.type(), kb_.auv("InspectionPoint"))) {
    auto x = kb_.numberOf(ip, kb_.auv("x")), y = kb_.numberOf(ip, kb_.auv("y"));
    if (x && y) result_.inspectionPoints.emplace_back(*x, *y, scenario_.travelDepth);
  }
  log_.event(now_, "end", "",
             "mission time " + fmt(result_.missionTime) + " s, " + std::to_string(result_.actions) +
                 " actions, goals " + std::to_string(result_.goalsAchieved) + "/" +
                 std::to_string(result_.goalsTotal));
  return result_;
}

}  // namespace

MissionResult runMission(const Scenario& scenario, const MissionOptions& options) {
  Mission mission(scenario, options);
  return mission.run();
}

}  // namespace ontoplan::sim
