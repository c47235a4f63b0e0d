// The mission loop: discrete-event simulation of two vehicles executing a temporal plan.
#include "ontoplan/sim/mission.hpp"

#include <algorithm>
#include <cmath>

#include "mission_executor.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/rules/parser.hpp"

namespace ontoplan::sim {
namespace detail {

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
  {  // so that the knowledge base reads as the rules do in the REPL and `ontoplan query`
    auto tx = store_.begin();
    tx.declarePrefix("auv", kAuv);
    tx.declarePrefix("mission", kMission);
    tx.commit();
  }
  reasoner_ = std::make_unique<reasoner::Reasoner>(store_, std::move(rules));
  reasoner_->materialize();
  reasoner_->attach();
  const std::string domains = options_.dataDir + "/pddl/domains/";
  domain_ = pddl::parseDomainFile(options_.domainFile.empty() ? domains + "auv_inspection.pddl"
                                                              : options_.domainFile);
  mapping_ = pddl::parseMappingFile(
      options_.mappingFile.empty() ? domains + "auv_inspection.map" : options_.mappingFile,
      domain_);
  useActionRoles();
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

void Mission::useActionRoles() {
  for (const auto& role : mapping_.actions) roles_[role.action] = &role;
  result_.actionRoles = mapping_.actions;
  // The planner is given only what the executor can carry out.
  std::string left;
  std::erase_if(domain_.actions, [&](const pddl::Action& a) {
    if (roles_.count(a.name)) return false;
    left += (left.empty() ? "" : ", ") + a.name;
    return true;
  });
  if (domain_.actions.empty())
    throw std::runtime_error(mapping_.file +
                             ": gives no action of the domain a role for the executor "
                             "(action NAME ROLE vehicle=?v ...; see the README's mapping files)");
  if (!left.empty()) {
    log_.event(0, "note", "", "actions without a role in the map, not planned with: " + left);
    say("actions without a role in " + mapping_.file + " are not planned with: " + left);
  }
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
    if (s.state == Step::State::Running && s.moves() && lastPing_[s.vehicle] + kPingInterval < at) {
      at = lastPing_[s.vehicle] + kPingInterval;
      moving = &s;
    }
  if (!moving || at >= nextEvent) return false;
  now_ = std::max(now_, at);
  Vehicle& v = vehicles_[moving->vehicle];
  v.position = moving->where(now_);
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
  return unreachable_.reasonFor(object);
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

MissionResult Mission::run() {
  setUp();
  bool planned = replan(std::nullopt);
  while (planned && now_ < options_.maxMissionTime && !stopRequested()) {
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
      if (count.total > 0 && count.open.empty() && !readmitGoals()) break;
      if (!replan(count.open.empty() && count.total > 0
                      ? Replan{ReplanReason::GoalsReadmitted, "goals left out tried again"}
                  : pending         ? Replan{ReplanReason::Stuck, "no step can start"}
                  : count.total > 0 ? Replan{ReplanReason::PlanDone, ""}
                                    : Replan{ReplanReason::SurveyLegDone, ""}))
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
  stopRequested();  // a planning call a condition ended: say why
  if (!result_.stopped.empty())
    for (auto& g : count.open) result_.unachieved.push_back(g + ": mission stopped");
  else if (now_ >= options_.maxMissionTime)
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

}  // namespace detail

MissionResult runMission(const Scenario& scenario, const MissionOptions& options) {
  detail::Mission mission(scenario, options);
  return mission.run();
}

}  // namespace ontoplan::sim
