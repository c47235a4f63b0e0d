// Short full missions on a tiny site: every goal achieved, each replanning trigger, and the case
// that must not replan.
#include "ontoplan/sim/mission.hpp"

#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/sim/mission_log.hpp"
#include "tiny_site.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <map>

#include <Eigen/Core>

#include <sqlite3.h>

namespace ontoplan::sim {
namespace {

Scenario tiny() {
  return testing::tinySite();
}

MissionOptions options(bool pillars) {
  MissionOptions o;
  o.pillarKnowledge = pillars;
  o.dataDir = ONTOPLAN_SOURCE;
  o.planNodes = 20000;  // a budget, not a clock: the same mission on any machine
  o.planTimeLimit = 30;
  o.maxMissionTime = 2000;
  return o;
}

/// The actions a mission executed, one a line (for failure messages).
std::string executedText(const MissionResult& r) {
  std::string out;
  for (const auto& e : r.executed) {
    out += std::to_string(e.start) + "-" + std::to_string(e.end) + " " + e.action;
    for (const auto& a : e.args) out += " " + a;
    out += e.success ? "\n" : " (failed)\n";
  }
  return out;
}

std::size_t count(const MissionResult& r, const std::string& action) {
  std::size_t n = 0;
  for (const auto& e : r.executed) n += e.action == action && e.success;
  return n;
}

TEST(Mission, PillarKnowledgeObservesThePillarUnderLight) {
  const Scenario s = tiny();
  const auto r = runMission(s, options(true));
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
  EXPECT_EQ(r.goalsTotal, 1u);  // the pillar goal subsumes its inspection points
  ASSERT_EQ(count(r, "observe_pillar"), 1u);
  // The observation happened while the other vehicle's light was on.
  const ExecutedAction* observe = nullptr;
  const ExecutedAction* light = nullptr;
  for (const auto& e : r.executed) {
    if (e.action == "observe_pillar" && e.success) observe = &e;
    if (e.action == "illuminate_pillar") light = &e;
  }
  ASSERT_TRUE(observe && light);
  EXPECT_NE(observe->vehicle, light->vehicle);
  EXPECT_LE(light->start, observe->start);
  EXPECT_GE(light->end, observe->end);
  // Nothing changed that the plan needed: no replan.
  EXPECT_TRUE(r.replans.empty());
  EXPECT_GT(r.missionTime, 0);
}

// A stop condition (an operator's Ctrl-C) ends the mission where it is: set once the first
// plan is made, it stops the mission before the pillar is observed, every goal open with the
// reason; set before anything, it stops the first planning call too.
TEST(Mission, AStopConditionEndsTheMissionWithItsGoalsOpen) {
  const auto full = runMission(tiny(), options(true));
  ASSERT_TRUE(full.complete);
  std::atomic<bool> stop{false};
  auto o = options(true);
  o.stopWhen.push_back(planner::whenSet(stop, "operator stop"));
  o.progress = [&](const std::string& line) {
    if (line.find("plan:") != std::string::npos || line.find("plan ") != std::string::npos)
      stop = true;
  };
  auto r = runMission(tiny(), o);
  EXPECT_EQ(r.stopped, "operator stop");
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(count(r, "observe_pillar"), 0u);
  EXPECT_LT(r.actions, full.actions);
  ASSERT_EQ(r.unachieved.size(), r.goalsTotal - r.goalsAchieved);
  for (const auto& u : r.unachieved) EXPECT_TRUE(u.ends_with(": mission stopped")) << u;

  stop = true;
  o.progress = nullptr;
  r = runMission(tiny(), o);
  EXPECT_EQ(r.stopped, "operator stop");
  EXPECT_EQ(r.actions, 0u);
}

// With a file for the knowledge base, the mission's store is on disk at the end, derived facts
// included (the observed pillar; that a ping's commits reach the disk as one is kb's
// SqliteStore.ACommitGroupReachesTheDiskAsOne). A file that holds knowledge is refused.
TEST(Mission, TheKnowledgeBasePersistsPingByPing) {
  MissionOptions o = options(true);
  o.kbPath = ::testing::TempDir() + "/mission_kb.db";
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove((o.kbPath + suffix).c_str());
  const auto r = runMission(tiny(), o);
  EXPECT_TRUE(r.complete);
  kb::Store store;
  { kb::SqliteStore file(o.kbPath, store); }
  const auto id = [&](const std::string& iri) { return store.lookup(kb::Term::iri(iri)); };
  const kb::TermId type = id("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  const kb::TermId observed = id("http://ontoplan.org/auv#ObservedPillar");
  ASSERT_NE(observed, kb::kNoTerm);
  std::size_t pillarsObserved = 0;
  auto cursor = store.match({kb::kAny, type, observed});
  for (kb::Triple t; cursor.next(t);) ++pillarsObserved;
  EXPECT_EQ(pillarsObserved, 1u);
  EXPECT_GT(store.graph(kb::Graph::Derived).size(), 0u);
  EXPECT_THROW(runMission(tiny(), o), std::runtime_error);  // holds a knowledge base now
}

TEST(Mission, WithoutPillarKnowledgeEveryInspectionPointIsObserved) {
  const Scenario s = tiny();
  const auto r = runMission(s, options(false));
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
  EXPECT_EQ(r.goalsTotal, 4u);  // four sides of the circle
  EXPECT_GE(count(r, "observe_inspection_point"), 4u);
  EXPECT_EQ(count(r, "observe_pillar"), 0u);
}

TEST(Mission, FailuresAreReplannedAndLogged) {
  Scenario s = tiny();
  s.actionFailureRate = 0.3;
  MissionOptions o = options(true);
  o.logPath = ::testing::TempDir() + "/mission_failures.db";
  // A plan here has four or five actions that can fail: over a few seeds some do.
  MissionResult r;
  std::size_t failed = 0;
  for (std::uint64_t seed = 1; seed <= 6 && failed == 0; ++seed) {
    std::remove(o.logPath.c_str());
    o.seed = seed;
    r = runMission(s, o);
    EXPECT_TRUE(r.complete) << "seed " << seed << ": "
                            << (r.unachieved.empty() ? "" : r.unachieved[0]);
    for (const auto& e : r.executed) failed += !e.success;
  }
  ASSERT_GT(failed, 0u);
  EXPECT_GE(r.replans.at(ReplanReason::ActionFailed), 1u);
  // The log holds each failure and each replan with its reason.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(o.logPath.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db,
                     "SELECT count(*) FROM events WHERE kind='replan' AND detail LIKE 'failure%'",
                     -1, &q, nullptr);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  EXPECT_EQ(static_cast<std::size_t>(sqlite3_column_int(q, 0)),
            r.replans.at(ReplanReason::ActionFailed));
  sqlite3_finalize(q);
  sqlite3_close(db);
  // Read back for a replay: in order, from the first ping to the end, one success or failure
  // per executed action, at the times the mission gave.
  const auto events = readMissionLog(o.logPath);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, "ping");
  EXPECT_EQ(events.back().kind, "end");
  std::vector<double> ends;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(events[i - 1].sequence, events[i].sequence);
      EXPECT_LE(events[i - 1].time, events[i].time);
    }
    if (events[i].kind == "success" || events[i].kind == "failure") ends.push_back(events[i].time);
  }
  ASSERT_EQ(ends.size(), r.executed.size());
  for (std::size_t i = 0; i < ends.size(); ++i) EXPECT_EQ(ends[i], r.executed[i].end);
  // Every replan read back has its reason, and they count as the mission did.
  std::map<ReplanReason, std::size_t> logged;
  for (const auto& e : events)
    if (e.kind == "replan") {
      ASSERT_TRUE(e.replanReason.has_value()) << e.detail;
      ++logged[*e.replanReason];
    } else {
      EXPECT_FALSE(e.replanReason.has_value());
    }
  EXPECT_EQ(logged, r.replans);
  EXPECT_THROW(readMissionLog(o.logPath + ".missing"), std::runtime_error);
}

TEST(Mission, AReplanReasonIsReadBackFromItsNameOnly) {
  for (auto reason :
       {ReplanReason::ActionFailed, ReplanReason::ActionTimedOut, ReplanReason::PlanInvalidated,
        ReplanReason::NewGoals, ReplanReason::GoalsReadmitted, ReplanReason::Stuck,
        ReplanReason::PlanDone, ReplanReason::SurveyLegDone}) {
    const std::string name = toString(reason);
    EXPECT_EQ(replanReasonOf(name), reason);
    EXPECT_EQ(replanReasonOf(name + ": (observe_pillar auv0 wp1 c0) by auv0"), reason);
    EXPECT_EQ(replanReasonOf(name + "x"), std::nullopt) << name;
  }
  EXPECT_EQ(replanReasonOf("plan invalidated:no space"), std::nullopt);
  EXPECT_EQ(replanReasonOf(""), std::nullopt);
  EXPECT_EQ(replanReasonOf("failures: 3"), std::nullopt);
}

TEST(Mission, StalledActionsTimeOutAndAreReplanned) {
  Scenario s = tiny();
  s.actionStallRate = 0.4;
  std::size_t timeouts = 0;
  // A plan here has four or five actions that can stall: over a few seeds some do.
  for (std::uint64_t seed = 1; seed <= 4 && timeouts == 0; ++seed) {
    MissionOptions o = options(true);
    o.seed = seed;
    o.logPath = ::testing::TempDir() + "/mission_stalls.db";
    std::remove(o.logPath.c_str());
    const auto r = runMission(s, o);
    EXPECT_TRUE(r.complete) << "seed " << seed << ": "
                            << (r.unachieved.empty() ? "" : r.unachieved[0]);
    if (!r.replans.count(ReplanReason::ActionTimedOut)) continue;
    timeouts = r.replans.at(ReplanReason::ActionTimedOut);
    // The log records each timeout.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(o.logPath.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* q = nullptr;
    sqlite3_prepare_v2(db, "SELECT count(*) FROM events WHERE kind='timeout'", -1, &q, nullptr);
    ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
    // Two timeouts at once make one replan.
    const auto logged = static_cast<std::size_t>(sqlite3_column_int(q, 0));
    EXPECT_GE(logged, timeouts);
    sqlite3_finalize(q);
    sqlite3_close(db);
    // A cancelled action ran to its deadline: 1.5x its planned duration + 10 s, more than any
    // action of this site takes by itself.
    std::size_t cancelled = 0;
    for (const auto& e : r.executed)
      if (!e.success && e.end - e.start > 10) ++cancelled;
    EXPECT_GE(cancelled, logged);
  }
  EXPECT_GE(timeouts, 1u);
}

TEST(Mission, AStrongCurrentSlowsTheMovesButEveryGoalIsAchieved) {
  Scenario s = tiny();
  const auto calm = runMission(s, options(true));
  s.current = {0.25, 0.1};  // half the vehicles' speed
  const auto r = runMission(s, options(true));
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
  EXPECT_NE(r.missionTime, calm.missionTime);
}

TEST(Mission, AWallOnTheRouteInvalidatesThePlan) {
  // Where the plan sends the vehicles when nothing is in the way: the longest move of all.
  Scenario s = tiny();
  const auto calm = runMission(s, options(true));
  const ExecutedAction* longest = nullptr;
  for (const auto& e : calm.executed)
    if (e.action.starts_with("do_hover") &&
        (!longest || e.end - e.start > longest->end - longest->start))
      longest = &e;
  ASSERT_TRUE(longest);
  const auto& track = calm.tracks.at(longest->vehicle);
  // Where the vehicle was when the move began and when it ended (the track also holds the
  // places it pinged from on the way).
  Eigen::Vector2d from = track.front().head<2>(), to = from;
  for (const auto& point : track) {
    if (point.w() <= longest->start) from = point.head<2>();
    if (point.w() == longest->end) to = point.head<2>();
  }
  ASSERT_GT((to - from).norm(), 3);
  // A wall appears across the middle of that move as soon as it has begun.
  const Eigen::Vector2d middle = 0.5 * (from + to);
  const Eigen::Vector2d across = Eigen::Vector2d(from.y() - to.y(), to.x() - from.x()).normalized();
  s.walls.push_back({middle - 1.5 * across, middle + 1.5 * across, 0.3, -1, longest->start + 0.5});
  MissionOptions o = options(true);
  o.logPath = ::testing::TempDir() + "/mission_wall.db";
  std::remove(o.logPath.c_str());
  const auto r = runMission(s, o);
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
  EXPECT_GE(r.replans.count(ReplanReason::PlanInvalidated), 1u);
  EXPECT_NE(r.missionTime, calm.missionTime);
  // The move the wall stopped left its vehicle between waypoints: it is given a waypoint where
  // it stopped, and the next plan starts it from there (moves it on, or lights the pillar
  // from where it is when the rules find that it can).
  bool plannedFromTheStop = false;
  for (const auto& e : r.executed)
    for (std::size_t k = 1; k < e.args.size(); ++k)
      plannedFromTheStop =
          plannedFromTheStop || (e.success && e.args[k].find("_stop") != std::string::npos);
  EXPECT_TRUE(plannedFromTheStop) << executedText(r);
}

TEST(Mission, AVehicleTheWallCutsOffBacksOffToANewWaypoint) {
  // The shipped wall scenario, seed 4: auv0 holds near wp17 when the wall comes up beside it
  // and takes every edge of wp17 away. It backs off to free water, is given a waypoint there,
  // joined to the roadmap anew, and both pillars are still observed (the pillar it would have
  // helped with was proved unreachable before).
  Scenario s = loadScenario(std::string(ONTOPLAN_SOURCE) + "/sim/scenarios/wall.toml");
  s.seed = 4;
  const auto r = runMission(s, options(true));
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]) << executedText(r);
  bool usedTheNewWaypoint = false;
  for (const auto& e : r.executed)
    for (std::size_t k = 1; k < e.args.size(); ++k)
      usedTheNewWaypoint =
          usedTheNewWaypoint || (e.success && e.vehicle == "auv0" && e.args[k] == "auv0_stop1");
  EXPECT_TRUE(usedTheNewWaypoint) << executedText(r);
}

TEST(Mission, TheSameSeedGivesTheSameMission) {
  Scenario s = tiny();
  s.actionFailureRate = 0.2;
  s.current = {0.05, 0.02};
  const auto a = runMission(s, options(true));
  const auto b = runMission(s, options(true));
  ASSERT_EQ(a.executed.size(), b.executed.size());
  for (std::size_t i = 0; i < a.executed.size(); ++i) {
    EXPECT_EQ(a.executed[i].action, b.executed[i].action) << i;
    EXPECT_EQ(a.executed[i].args, b.executed[i].args) << i;
    EXPECT_EQ(a.executed[i].start, b.executed[i].start) << i;
    EXPECT_EQ(a.executed[i].success, b.executed[i].success) << i;
  }
  EXPECT_EQ(a.missionTime, b.missionTime);
  // Another seed is another mission (the failures fall elsewhere).
  MissionOptions other = options(true);
  other.seed = 99;
  const auto c = runMission(s, other);
  bool differs = c.executed.size() != a.executed.size();
  for (std::size_t i = 0; !differs && i < a.executed.size(); ++i)
    differs = a.executed[i].start != c.executed[i].start ||
              a.executed[i].success != c.executed[i].success;
  EXPECT_TRUE(differs);
}

TEST(Mission, APillarFoundOnTheWayOpensNewGoals) {
  Scenario s = tiny();
  s.sonarRange = 10.5;  // the first pillar is in reach of both starts, the second is not
  s.pillars.push_back({{4, -4}, 0.5, -1});
  ASSERT_GT((Eigen::Vector2d(4, -4) - s.vehicles[0].start).norm(), 11);
  ASSERT_GT((Eigen::Vector2d(4, -4) - s.vehicles[1].start).norm(), 11);
  MissionOptions o = options(true);
  o.logPath = ::testing::TempDir() + "/mission_new_goals.db";
  std::remove(o.logPath.c_str());
  const auto r = runMission(s, o);
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
  EXPECT_EQ(r.goalsTotal, 2u);
  EXPECT_GE(r.replans.count(ReplanReason::NewGoals), 1u);
  EXPECT_EQ(count(r, "observe_pillar"), 2u);
}

TEST(Mission, NothingInRangeMeansSurveyingUntilSomethingIsFound) {
  Scenario s = tiny();
  s.sonarRange = 8;  // the pillar is 9.9 m from both starts
  auto o = options(true);
  const auto r = runMission(s, o);
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
  EXPECT_EQ(r.goalsTotal, 1u);
  EXPECT_GE(r.replans.count(ReplanReason::NewGoals) + r.replans.count(ReplanReason::SurveyLegDone),
            1u);
  // An empty site is surveyed once over and then the mission ends, with nothing to inspect.
  s.pillars.clear();
  const auto empty = runMission(s, o);
  EXPECT_EQ(empty.goalsTotal, 0u);
  EXPECT_GT(empty.actions, 0u);
  EXPECT_LT(empty.missionTime, 1000);
}

TEST(Mission, ASearchTheTimeCapEndsIsLoggedAsMachineDependent) {
  MissionOptions o = options(true);
  o.planTimeLimit = 1e-4;  // the cap, not the budget, ends every search
  o.logPath = ::testing::TempDir() + "/mission_time_cap.db";
  std::remove(o.logPath.c_str());
  runMission(tiny(), o);
  std::size_t notes = 0;
  for (const auto& e : readMissionLog(o.logPath))
    notes += e.kind == "note" && e.detail.find("time cap") != std::string::npos;
  EXPECT_GE(notes, 1u);
}

TEST(Mission, AnEmptySiteHasNothingToDo) {
  Scenario s = tiny();
  s.pillars.clear();
  const auto r = runMission(s, options(true));
  EXPECT_EQ(r.goalsTotal, 0u);
  EXPECT_EQ(r.actions, 0u);
}

}  // namespace
}  // namespace ontoplan::sim
