// Scenario files: the default one, and errors with their positions.
#include "ontoplan/sim/scenario.hpp"

#include <gtest/gtest.h>

#include "ontoplan/base/diagnostic.hpp"

namespace ontoplan::sim {
namespace {

std::vector<base::Diagnostic> errorsOf(std::string_view text) {
  try {
    parseScenario(text, "s.toml");
  } catch (const base::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

TEST(Scenario, TheDefaultOneParses) {
  const Scenario s = parseScenario(defaultScenarioText());
  EXPECT_EQ(s.name, "two pillars");
  ASSERT_EQ(s.pillars.size(), 2u);
  EXPECT_EQ(s.pillars[1].centre, Eigen::Vector2d(6, -3));
  EXPECT_EQ(s.pillars[1].radius, 0.8);
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].name, "auv0");
  EXPECT_EQ(s.sonarRays, 3600u);
  EXPECT_EQ(s.sliceOffsets.size(), 3u);
}

TEST(Scenario, EveryKeyIsRead) {
  const Scenario s = parseScenario(R"(
name = "x"
seed = 7
[site]
min = [-5.0, -5.0, -9.0]
max = [5.0, 5.0, 0.0]
travel_depth = -4.0
roadmap_vertices = 12
[sonar]
range = 9.0
noise = 0.0
rays = 720
slices = [0.0]
[current]
velocity = [0.1, -0.2]
[faults]
action_failure_rate = 0.25
action_stall_rate = 0.05
[[wall]]
from = [0.0, 0.0]
to = [1.0, 0.0]
thickness = 0.2
top = -1.0
appears_at = 30.0
[[vehicle]]
name = "a"
start = [1.0, 2.0]
speed = 0.7
drift = 0.1
[[vehicle]]
start = [0.0, 0.0]
)");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.travelDepth, -4);
  EXPECT_EQ(s.roadmapVertices, 12u);
  EXPECT_EQ(s.sonarRange, 9);
  EXPECT_EQ(s.current, Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(s.actionFailureRate, 0.25);
  EXPECT_EQ(s.actionStallRate, 0.05);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].appearsAt, 30);
  EXPECT_EQ(s.vehicles[0].speed, 0.7);
  EXPECT_EQ(s.vehicles[1].name, "auv1");
}

TEST(Scenario, ErrorsCarryTheirPositionsAllAtOnce) {
  const auto errors = errorsOf(R"(name = "x"
colour = "blue"
[sonar]
range = "far"
[[vehicle]]
start = [1.0]
[[vehicle]]
start = [0.0, 0.0]
speed = -1.0
)");
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].format(), "s.toml:2:1: unknown key 'colour' in the scenario");
  EXPECT_EQ(errors[1].format(), "s.toml:4:9: range must be a number");
  EXPECT_EQ(errors[2].format(), "s.toml:6:9: start must be an array of 2 numbers");
  EXPECT_EQ(errors[3].format(), "s.toml:9:9: speed must be between 0.01 and 20");
}

TEST(Scenario, MalformedTomlAndMissingVehicles) {
  const auto syntax = errorsOf("name = \n");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_EQ(syntax[0].file, "s.toml");
  EXPECT_EQ(syntax[0].line, 1u);
  const auto lonely = errorsOf("[[vehicle]]\nstart = [0.0, 0.0]\n");
  ASSERT_EQ(lonely.size(), 1u);
  EXPECT_NE(lonely[0].message.find("exactly two"), std::string::npos);
  EXPECT_FALSE(errorsOf("[site]\nmin = [0.0, 0.0, 0.0]\nmax = [-1.0, 1.0, 1.0]\n").empty());
}

}  // namespace
}  // namespace ontoplan::sim
