// Planning episodes of the mission: retries with a larger budget, the survey when nothing is
// known, fewer goals when no plan reaches them all, and the replan that dispatches the result.
#include "mission_executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <set>

#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::sim::detail {

planner::StopConditions Mission::planLimits() const {
  planner::StopConditions limits;
  limits.timeLimitSeconds = options_.planTimeLimit;
  limits.nodeBudget = options_.planNodes;
  limits.conditions = options_.stopWhen;
  return limits;
}

bool Mission::stopRequested() {
  if (!result_.stopped.empty()) return true;
  for (const auto& condition : options_.stopWhen)
    if (auto why = condition()) {
      result_.stopped = why->message;
      log_.event(now_, "stopped", "", why->message);
      say("[" + fmt(now_) + " s] mission stopped: " + why->message);
      return true;
    }
  return false;
}

planner::PlanResult Mission::planWithRetries(const pddl::Problem& problem) {
  planner::PlannerOptions po;
  po.stop = planLimits();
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
  if (options_.planNodes > 0 && planned.stoppedBy == planner::PlanStatus::TimeLimit) {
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
  const auto verdicts = detail::triageGoals(domain_, problem, planLimits());
  // Goals proved unreachable are reported and left out for good; the rest are kept, those a
  // plan reached alone first.
  std::vector<std::string> dropped, kept;
  for (const auto& v : verdicts) {
    if (v.reachable || !v.proved) continue;
    dropped.push_back(v.goal);
    unreachable_.add(v.goal, v.reason, perception_.roadmapChanges());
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

bool Mission::readmitGoals() {
  const auto readmitted = unreachable_.readmit(perception_.roadmapChanges());
  for (const auto& e : readmitted) {
    log_.event(now_, "goal readmitted", "", e.goal + ": the roadmap changed since " + e.reason);
    say("[" + fmt(now_) + " s] goal " + e.goal + " tried again: the roadmap changed");
  }
  return !readmitted.empty();
}

void Mission::reanchorCutOffVehicles() {
  const auto free = [&](const Eigen::Vector3d& p) {
    return perception_.world().isSphereFree(p, kStopClearance);
  };
  for (auto& v : vehicles_) {
    std::optional<kb::TermId> waypoint;
    for (const char* r : {"at", "near"})
      for (const auto& t : kb_.asserted(v.node, kb_.auv(r))) waypoint = t.o;
    if (!waypoint || perception_.hasAnyEdge(*waypoint)) continue;
    // Where it is, or else the nearest free water around it (the wall came up beside it).
    std::optional<Eigen::Vector3d> to;
    if (free(v.position)) to = v.position;
    for (double r = 0.25; !to && r <= 5; r += 0.25)
      for (int k = 0; k < 16 && !to; ++k) {
        const double a = 2 * std::numbers::pi * k / 16;
        const Eigen::Vector3d p = v.position + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
        if (free(p)) to = p;
      }
    const std::string here = v.name + "_stop" + std::to_string(stops_ + 1);
    if (!to || !perception_.addWaypointAt(here, *to)) continue;
    ++stops_;
    if (const double d = (*to - v.position).norm(); d > 0) {  // backs off at its speed
      now_ += d / v.speed;
      v.position = *to;
      result_.tracks[v.name].emplace_back(to->x(), to->y(), to->z(), now_);
      log_.event(now_, "retreat", v.name, fmt(d) + " m, to free water");
    }
    placeVehicle(v, "at", here);
    log_.event(now_, "waypoint", v.name,
               here + ": where the vehicle holds, its waypoint cut off from the roadmap");
    say("[" + fmt(now_) + " s] " + v.name + " is cut off from the roadmap: new waypoint " + here);
  }
}

bool Mission::replan(const std::optional<Replan>& why) {
  const std::string reason = why ? why->text() : "";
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
  if (why) {
    ++result_.replans[why->kind];
    result_.replanEvents.push_back({now_, why->kind, reason});
    log_.event(now_, "replan", "", reason);
    say("[" + fmt(now_) + " s] replan: " + reason);
  }
  reanchorCutOffVehicles();
  readmitGoals();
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
  if (simLog().enabled(base::LogLevel::Trace))
    simLog().trace("the problem of plan " + std::to_string(result_.plans + 1) + ":\n" +
                   compiled.text);
  const auto begin = std::chrono::steady_clock::now();
  pddl::Problem problem = compiled.problem;
  if (survey) problem.goal = *survey;
  auto planned = planWithRetries(problem);
  // No plan for all goals: leave out those proved unreachable (reported), and plan for fewer
  // goals at a time.
  deferred_.clear();
  if (!planned.plan && !survey && !stopRequested())
    planned = planForFewerGoals(compiled.problem, std::move(planned));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  result_.planningSeconds += seconds;
  ++result_.plans;
  if (!planned.plan) {
    log_.event(now_, "plan", "", "no plan: " + planned.reason);
    say("[" + fmt(now_) + " s] no plan (" + planned.reason + ")");
    if (stopRequested()) return false;  // the goals are open because the mission stopped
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
    step.role = roles_.at(s.action);
    step.flexible = step.role->executorEndsIt;
    bool vehicle = false;
    for (std::size_t v = 0; v < vehicles_.size(); ++v)
      if (step.vehicleName() == vehicles_[v].name) step.vehicle = v, vehicle = true;
    if (!vehicle)  // the map names another parameter as the vehicle
      throw std::runtime_error(mapping_.file + ":" + std::to_string(step.role->line) +
                               ": the vehicle of " + describe(s) + " would be '" +
                               step.vehicleName() + "', which is no vehicle of the mission");
    steps_.push_back(step);
  }
  dependencies();
  if (simLog().enabled(base::LogLevel::Debug))
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      std::string line = "  step " + std::to_string(i) + " " + fmt(steps_[i].planned.time, 3) +
                         " " + describe(steps_[i].planned) + " after-end";
      for (auto j : steps_[i].afterEnd) line += " " + std::to_string(j);
      line += " after-start";
      for (auto j : steps_[i].afterStart) line += " " + std::to_string(j);
      line += " holds";
      for (auto j : steps_[i].holdsFor) line += " " + std::to_string(j);
      simLog().debug(line);
    }
  replanReason_.reset();
  return true;
}

}  // namespace ontoplan::sim::detail
