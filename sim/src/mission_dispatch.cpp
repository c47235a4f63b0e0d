// Dispatch of the plan's steps: their dependencies, start, end, cancellation, and the check
// that the rest of the plan still holds after each change.
#include "mission_executor.hpp"

#include <algorithm>
#include <cmath>

#include "ontoplan/pddl/validator.hpp"

namespace ontoplan::sim::detail {

void Mission::dependencies() {
  // Two steps depend on each other when they have the vehicle or any other argument in common.
  const auto shares = [](const Step& a, const Step& b) {
    if (a.vehicleName() == b.vehicleName()) return true;
    for (std::size_t i = 0; i < a.planned.args.size(); ++i)
      for (std::size_t j = 0; j < b.planned.args.size(); ++j)
        if (i != a.role->vehicle && j != b.role->vehicle && a.planned.args[i] == b.planned.args[j])
          return true;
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
      if (!shares(steps_[i], steps_[j]) || !before) continue;
      if (aEnd <= b.time + 1e-6) {
        steps_[j].afterEnd.push_back(i);
      } else if (b.time < aEnd && steps_[i].vehicleName() != steps_[j].vehicleName()) {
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
  // Where it goes: a move's destination; any other action's waypoint.
  const std::string target = s.role->kind == pddl::ActionRole::Kind::Move ? s.argument(s.role->to)
                                                                          : s.argument(s.role->at);
  const auto goal = perception_.waypointPosition(target).value_or(v.position);
  s.outcome = detail::simulateAction(*s.role, a.duration.value_or(0), v.position, goal, v.speed,
                                     v.drift, scenario_, rng_);
  s.success = s.outcome.success;
  s.startPosition = v.position;
  s.motionStart = now_;
  s.end = s.flexible || s.outcome.stalls ? kInfinity : now_ + s.outcome.duration;
  // Every action but a light (which the executor ends itself) has a deadline: half as long
  // again as planned, and 10 s more.
  if (!s.flexible) s.deadline = now_ + 1.5 * a.duration.value_or(0) + kTimeoutSlack;
  log_.event(now_, "dispatch", v.name, describe(a) + " planned at " + fmt(a.time, 3));
}

std::optional<Eigen::Vector3d> Mission::retreatPoint(const Step& s) const {
  const Eigen::Vector3d stopped = vehicles_[s.vehicle].position;
  const double back = (stopped - s.startPosition).norm();
  for (double d = 0; d < back; d += 0.1) {
    const Eigen::Vector3d p = stopped + d / back * (s.startPosition - stopped);
    if (perception_.world().isSphereFree(p, kStopClearance)) return p;
  }
  return std::nullopt;
}

bool Mission::settleStopped(Step& s, bool nearEnd) {
  Vehicle& v = vehicles_[s.vehicle];
  const auto& a = s.planned;
  s.state = Step::State::Failed;
  s.success = false;
  s.retreating = false;
  const std::string here = v.name + "_stop" + std::to_string(stops_ + 1);
  if (!nearEnd) {
    if (!perception_.addWaypointAt(here, v.position)) return false;
    ++stops_;
    placeVehicle(v, "at", here);
    log_.event(now_, "waypoint", v.name, here + ": where the vehicle stopped");
  } else {
    std::string nearest = s.role->kind == pddl::ActionRole::Kind::Move ? s.argument(s.role->from)
                                                                       : s.argument(s.role->at);
    if (s.role->kind == pddl::ActionRole::Kind::Move) {
      const auto from = perception_.waypointPosition(s.argument(s.role->from));
      const auto to = perception_.waypointPosition(s.argument(s.role->to));
      if (from && to && (*to - v.position).norm() < (*from - v.position).norm())
        nearest = s.argument(s.role->to);
    }
    if (!nearest.empty()) placeVehicle(v, "near", nearest);
  }
  result_.executed.push_back({v.name, a.action, a.args, s.start, s.end, false});
  return true;
}

void Mission::stop(Step& s) {
  Vehicle& v = vehicles_[s.vehicle];
  s.end = now_;
  s.success = false;
  s.state = Step::State::Failed;
  v.position = s.where(now_);
  result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), now_);
  // Stopped on the way: backs off along the way it came (which was free) until the map shows
  // kStopClearance of free water round it, and is given a waypoint there, joined to the
  // roadmap by the free edges; else it is near whichever end of the move is closer.
  if (s.moves() && (v.position - s.startPosition).norm() > 0.5) {
    if (const auto p = retreatPoint(s)) {
      const double distance = (*p - v.position).norm();
      if (distance < 0.05) {
        if (settleStopped(s, false)) return;
      } else {  // the retreat takes its time, at a fast hover's speed
        s.state = Step::State::Running;
        s.retreating = true;
        s.outcome = {distance / v.speed, *p, false, false};
        s.startPosition = v.position;
        s.motionStart = now_;
        s.end = now_ + s.outcome.duration;
        s.deadline = kInfinity;
        log_.event(now_, "retreat", v.name, fmt(distance) + " m back along its way, to free water");
        return;
      }
    }
  }
  settleStopped(s, true);
}

void Mission::cancel(Step& s) {
  stop(s);
  const auto& a = s.planned;
  const std::string what = describe(a) + " by " + vehicles_[s.vehicle].name + " cancelled after " +
                           fmt(now_ - s.start) + " s (planned " + fmt(a.duration.value_or(0)) +
                           " s)";
  log_.event(now_, "timeout", vehicles_[s.vehicle].name, what);
  afterAction(s, Replan{ReplanReason::ActionTimedOut, what});
}

void Mission::stopBlockedMoves() {
  for (auto& s : steps_) {
    const auto& a = s.planned;
    if (s.state != Step::State::Running || s.retreating ||
        s.role->kind != pddl::ActionRole::Kind::Move)
      continue;
    if (perception_.hasEdge(s.argument(s.role->from), s.argument(s.role->to))) continue;
    stop(s);
    log_.event(now_, "cancelled", vehicles_[s.vehicle].name, describe(a) + ": its edge is blocked");
    say("[" + fmt(now_) + " s] " + vehicles_[s.vehicle].name + " STOPPED " + describe(a) +
        ": its edge is blocked");
  }
}

void Mission::afterAction(const Step& s, const std::optional<Replan>& failure) {
  const Vehicle& v = vehicles_[s.vehicle];
  pingFrom(s.vehicle);
  const auto count = goals();
  say("[" + fmt(now_) + " s] " + v.name + " " +
      (s.success                                                  ? "done "
       : failure && failure->kind == ReplanReason::ActionTimedOut ? "TIMED OUT "
                                                                  : "FAILED ") +
      describe(s.planned) + " | goals " + std::to_string(count.achieved) + "/" +
      std::to_string(count.total));
  checkPlan(failure);
}

void Mission::checkPlan(const std::optional<Replan>& failure) {
  if (replanReason_) return;
  replanReason_ = failure ? failure : planStillGood();
  if (replanReason_ && replanReason_->kind == ReplanReason::PlanInvalidated) stopBlockedMoves();
}

std::optional<Replan> Mission::planStillGood() {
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
  if (verdict.failure == pddl::ValidationFailure::Goal)
    return Replan{ReplanReason::NewGoals, verdict.error};
  return Replan{ReplanReason::PlanInvalidated, verdict.error};
}

void Mission::complete(Step& s) {
  Vehicle& v = vehicles_[s.vehicle];
  const auto& a = s.planned;
  s.end = now_;
  if (s.retreating) {  // backed off after a stop: the failure was reported when it stopped
    v.position = s.outcome.endPosition;
    result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), now_);
    if (!settleStopped(s, false)) settleStopped(s, true);
    pingFrom(s.vehicle);
    say("[" + fmt(now_) + " s] " + v.name + " backed off to free water after " + describe(a));
    return;
  }
  v.position = s.outcome.endPosition;
  result_.tracks[v.name].emplace_back(v.position.x(), v.position.y(), v.position.z(), now_);
  using Kind = pddl::ActionRole::Kind;
  const std::string at = s.argument(s.role->at), target = s.argument(s.role->target);
  if (s.role->kind == Kind::Observe && s.success) {
    // Only under another vehicle's light on the target for the whole observation, shone from
    // an oblique angle where the vehicles really are.
    bool lit = false;
    const auto pillar = kb_.position(kb_.mission(target));
    for (const auto& other : steps_)
      if (other.role->kind == Kind::Light && other.vehicle != s.vehicle &&
          other.argument(other.role->target) == target && other.start <= s.start &&
          other.state == Step::State::Running)
        lit = lit || !pillar ||
              detail::obliqueLight(*pillar, v.position, vehicles_[other.vehicle].position);
    s.success = lit;
  }
  if (s.role->kind == Kind::Inspect && s.success) {
    const kb::TermId wp = perception_.waypointNode(at).value_or(kb_.mission(at));
    kb::TermId ip = 0;
    for (auto n : kb_.subjects(kb_.type(), kb_.auv("InspectionPoint")))
      if (kb_.labelOf(n) == target) ip = n;
    double quality = 0;
    for (auto view : kb_.subjects(kb_.auv("from"), wp))
      if (kb_.has(view, kb_.auv("target"), ip))
        quality = kb_.numberOf(view, kb_.auv("quality")).value_or(0);
    // The sonar must see the point: nothing solid between the vehicle and it.
    const auto seen = ip ? kb_.position(ip) : std::nullopt;
    if (!seen || !scene_.lineOfSight(v.position, *seen, now_)) {
      s.success = false;
    } else {
      const double before = kb_.numberOf(ip, kb_.auv("observedFraction")).value_or(0);
      auto tx = store_.begin();
      for (const auto& t : kb_.asserted(ip, kb_.auv("observedFraction"))) tx.remove(t);
      tx.add({ip, kb_.auv("observedFraction"), kb_.number(before + quality)});
      tx.commit();
    }
  }
  if (s.role->kind == Kind::Observe && s.success) {
    auto tx = store_.begin();
    for (auto n : kb_.subjects(kb_.type(), kb_.auv("Pillar")))
      if (kb_.labelOf(n) == target) tx.add({n, kb_.type(), kb_.auv("ObservedPillar")});
    tx.commit();
  }
  // Where the knowledge base now says the vehicle is: as the role says after a success; a
  // failed move near where it came from, any other failed action near its waypoint.
  const char* ends = s.role->ends == pddl::ActionRole::Ends::At ? "at" : "near";
  if (s.role->kind == Kind::Move)
    placeVehicle(v, s.success ? ends : "near",
                 s.success ? s.argument(s.role->to) : s.argument(s.role->from));
  else if (s.role->ends != pddl::ActionRole::Ends::Unchanged)
    placeVehicle(v, s.success ? ends : "near", at);
  s.state = s.success ? Step::State::Done : Step::State::Failed;
  result_.executed.push_back({v.name, a.action, a.args, s.start, s.end, s.success});
  log_.event(now_, s.success ? "success" : "failure", v.name, describe(a));
  if (!s.success && s.role->target) countFailure(s);
  afterAction(s, s.success ? std::nullopt
                           : std::optional<Replan>(Replan{ReplanReason::ActionFailed,
                                                          describe(a) + " by " + v.name}));
}

void Mission::countFailure(const Step& s) {
  auto& failed = failures_[describe(s.planned)];
  if (failed.roadmap != perception_.roadmapChanges()) failed = {0, perception_.roadmapChanges()};
  if (++failed.count < kRepeatedFailures) return;
  const std::string target = s.argument(s.role->target);
  const std::string reason =
      describe(s.planned) + " failed " + std::to_string(failed.count) + " times on this roadmap";
  for (const auto& goal : detail::goalConjuncts(compile().problem)) {
    const std::string text = pddl::toString(goal);
    if (text.find(" " + target + ")") == std::string::npos) continue;
    unreachable_.add(text, reason, perception_.roadmapChanges());
    log_.event(now_, "goal unreachable", "", text + ": " + reason);
    say("[" + fmt(now_) + " s] goal " + text + " left out: " + reason);
  }
}

}  // namespace ontoplan::sim::detail
