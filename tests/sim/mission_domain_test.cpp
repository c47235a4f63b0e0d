// The executor knows a domain only through its mapping file's action roles: a renamed domain
// with its parameters in another order runs the same mission; a domain whose observation can
// never succeed gives its goal up instead of looping; the PANDORA project's own domain runs
// through pddl/domains/pandora.map (when ../shared holds it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/sim/mission.hpp"
#include "shared_benchmarks.hpp"
#include "tiny_site.hpp"

namespace ontoplan::sim {
namespace {

namespace fs = std::filesystem;
const std::string kSource = ONTOPLAN_SOURCE;

Scenario tinySite(double failureRate) {
  Scenario s = testing::tinySite();
  s.actionFailureRate = failureRate;
  return s;
}

MissionOptions options(const std::string& domain = "", const std::string& map = "") {
  MissionOptions o;
  o.dataDir = kSource;
  o.domainFile = domain;
  o.mappingFile = map;
  o.planNodes = 20000;
  o.maxMissionTime = 2000;
  return o;
}

/// An executed action of auv_inspection.pddl as renamed_auv.pddl names it: the new name and
/// the arguments in that domain's parameter order.
ExecutedAction renamed(ExecutedAction e) {
  // For each action: its new name, and for each new parameter the old one's position.
  static const std::map<std::string, std::pair<std::string, std::vector<std::size_t>>> to = {
      {"do_hover_fast", {"glide", {1, 2, 0}}},
      {"do_hover_controlled", {"cruise", {2, 0, 1}}},
      {"correct_position", {"settle", {1, 0}}},
      {"observe_inspection_point", {"scan", {2, 1, 0}}},
      {"illuminate_pillar", {"shine", {2, 0, 1}}},
      {"observe_pillar", {"film", {3, 2, 0, 1}}},
  };
  const auto& [name, order] = to.at(e.action);
  std::vector<std::string> args;
  for (auto i : order) args.push_back(e.args.at(i));
  e.action = name;
  e.args = args;
  return e;
}

// Failures on (a fifth of the actions fail) exercise where a failed action leaves the vehicle.
TEST(MissionDomain, ARenamedDomainWithOtherParameterOrdersRunsTheSameMission) {
  const Scenario s = tinySite(0.2);
  const auto shipped = runMission(s, options());
  const auto other = runMission(s, options(kSource + "/tests/sim/data/renamed_auv.pddl",
                                           kSource + "/tests/sim/data/renamed_auv.map"));
  ASSERT_TRUE(shipped.complete);
  EXPECT_TRUE(other.complete);
  std::size_t failed = 0;
  ASSERT_EQ(shipped.executed.size(), other.executed.size());
  for (std::size_t i = 0; i < shipped.executed.size(); ++i) {
    const auto expected = renamed(shipped.executed[i]);
    const auto& got = other.executed[i];
    EXPECT_EQ(got.action, expected.action) << i;
    EXPECT_EQ(got.args, expected.args) << i;
    EXPECT_EQ(got.vehicle, expected.vehicle) << i;
    EXPECT_EQ(got.start, expected.start) << i;
    EXPECT_EQ(got.end, expected.end) << i;
    EXPECT_EQ(got.success, expected.success) << i;
    failed += !got.success;
  }
  EXPECT_GT(failed, 0u);  // the failure paths ran
  EXPECT_EQ(other.missionTime, shipped.missionTime);
  EXPECT_EQ(other.replans, shipped.replans);
  // The roles are the mapping's, in its order.
  ASSERT_EQ(other.actionRoles.size(), 6u);
  EXPECT_EQ(other.actionRoles.front().action, "film");
  EXPECT_EQ(shipped.actionRoles.front().action, "do_hover_fast");
}

// A camera that needs no light in the plan's model but does in the water: the observation
// fails every time. The third failure on one roadmap leaves the pillar's goal out, with why.
TEST(MissionDomain, AnActionThatFailsTheSameWayThriceGivesItsGoalUp) {
  std::ifstream in(kSource + "/tests/sim/data/renamed_auv.pddl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string lit = "(over all (shining_on ?light ?p))";
  ASSERT_NE(text.find(lit), std::string::npos);
  text.replace(text.find(lit), lit.size(), "");
  const fs::path dir = fs::temp_directory_path() / ("unlit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "unlit.pddl") << text;
  const auto r = runMission(tinySite(0), options((dir / "unlit.pddl").string(),
                                                 kSource + "/tests/sim/data/renamed_auv.map"));
  fs::remove_all(dir);
  EXPECT_FALSE(r.complete);
  std::size_t films = 0;
  for (const auto& e : r.executed) {
    EXPECT_FALSE(e.action == "film" && e.success);
    films += e.action == "film";
  }
  EXPECT_EQ(films, 3u);
  ASSERT_EQ(r.unachieved.size(), 1u);
  EXPECT_NE(r.unachieved[0].find("failed 3 times on this roadmap"), std::string::npos)
      << r.unachieved[0];
  EXPECT_LT(r.missionTime, 2000);
}

TEST(MissionDomain, AMapWithoutRolesIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("noroles_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.map") << "metric minimize (total-time)\n"
                                 << "action glide move vehicle=?v from=?from to=?nowhere\n";
  try {
    runMission(tinySite(0),
               options(kSource + "/tests/sim/data/renamed_auv.pddl", (dir / "bad.map").string()));
    ADD_FAILURE() << "a wrong role was accepted";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.map:2:44: glide has no parameter ?nowhere"),
              std::string::npos)
        << e.what();
  }
  // The vehicle is another parameter: refused at the first plan, at the role's line.
  {
    std::ifstream in(kSource + "/tests/sim/data/renamed_auv.map");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string role = "action settle correct vehicle=?v at=?wp ends=at";
    ASSERT_NE(text.find(role), std::string::npos);
    text.replace(text.find(role), role.size(), "action settle correct vehicle=?wp at=?wp ends=at");
    std::ofstream(dir / "bad.map") << text;
  }
  try {
    runMission(tinySite(0),
               options(kSource + "/tests/sim/data/renamed_auv.pddl", (dir / "bad.map").string()));
    ADD_FAILURE() << "a waypoint taken for the vehicle was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("which is no vehicle of the mission"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "bad.map") << "metric minimize (total-time)\n";
  try {
    runMission(tinySite(0),
               options(kSource + "/tests/sim/data/renamed_auv.pddl", (dir / "bad.map").string()));
    ADD_FAILURE() << "a map without roles was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gives no action of the domain a role"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// The PANDORA project's domain with a flexible light (the paper's Figure 2), unchanged, through
// its own mapping file: the pillar is observed under the other vehicle's light.
TEST(MissionDomain, ThePandoraDomainRunsThroughItsMapFile) {
  const fs::path domain = test_support::sharedBenchmarks() / "auv-pandora" / "domain_flex.pddl";
  if (!fs::exists(domain)) GTEST_SKIP() << "no " << domain.string();
  const Scenario s = loadScenario(kSource + "/sim/scenarios/pandora.toml");
  const auto r = runMission(s, options(domain.string(), kSource + "/pddl/domains/pandora.map"));
  EXPECT_TRUE(r.complete) << (r.unachieved.empty() ? "" : r.unachieved[0]);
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
}

}  // namespace
}  // namespace ontoplan::sim
