// The perception bridge's roadmap in the knowledge base: one Edge node per valid roadmap edge,
// each with one end on either side, before and after the map changes.
#include "ontoplan/sim/perception.hpp"

#include <gtest/gtest.h>

#include <set>

#include "ontoplan/sim/true_scene.hpp"

namespace ontoplan::sim {
namespace {

const std::string kAuv = "http://ontoplan.org/auv#";

std::size_t countOf(const kb::Store& store, kb::TermId s, const std::string& property) {
  std::size_t n = 0;
  auto c = store.match({s, store.lookup(kb::Term::iri(kAuv + property)), kb::kAny});
  for (kb::Triple t; c.next(t);) ++n;
  return n;
}

void expectEdgesMatchTheRoadmap(const kb::Store& store, const Perception& p, const char* when) {
  const auto type = store.lookup(kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  const auto edge = store.lookup(kb::Term::iri(kAuv + "Edge"));
  std::size_t inKb = 0;
  auto c = store.match({kb::kAny, type, edge});
  for (kb::Triple t; c.next(t);) {
    ++inKb;
    EXPECT_EQ(countOf(store, t.s, "edgeFrom"), 1u) << when;
    EXPECT_EQ(countOf(store, t.s, "edgeTo"), 1u) << when;
    EXPECT_EQ(countOf(store, t.s, "length"), 1u) << when;
  }
  std::set<std::pair<std::size_t, std::size_t>> named;
  std::set<std::size_t> vertices;
  for (const auto& [name, vertex] : p.namedWaypoints()) vertices.insert(vertex);
  for (const auto& e : p.roadmap().edges())
    if (e.valid && vertices.count(e.a) && vertices.count(e.b)) named.insert({e.a, e.b});
  EXPECT_EQ(inKb, named.size()) << when;
}

/// A 20 x 20 m site with a wall along x = -4 that appears at `appearsAt`.
Scenario siteWithAWall(double thickness, double appearsAt) {
  Scenario s;
  s.siteMin = {-10, -10, -10};
  s.siteMax = {10, 10, 0};
  s.travelDepth = -5;
  s.roadmapVertices = 20;
  s.sonarRange = 20;
  s.sonarRays = 1200;
  s.walls.push_back({{-4, -8}, {-4, 4}, thickness, -1, appearsAt});
  return s;
}

TEST(Perception, EveryValidRoadmapEdgeIsOneEdgeInTheKnowledgeBase) {
  const Scenario s = siteWithAWall(0.3, 5);
  kb::Store store;
  Perception p(s, store, 1);
  p.addStartWaypoint("auv0_start", {-7, -7, -5});
  p.addStartWaypoint("auv1_start", {7, 7, -5});
  p.buildRoadmap();
  expectEdgesMatchTheRoadmap(store, p, "after the roadmap is built");
  TrueScene scene(s);
  std::mt19937_64 rng(3);
  p.ingest(scene.ping({-7, -7, -5}, 10, rng));  // the wall is there now
  expectEdgesMatchTheRoadmap(store, p, "after the wall is seen");
}

TEST(Perception, AWaypointWhereAVehicleStoppedJoinsTheRoadmapByFreeEdges) {
  const Scenario s = siteWithAWall(0.4, 0);
  kb::Store store;
  Perception p(s, store, 1);
  p.addStartWaypoint("auv0_start", {-7, -7, -5});
  p.buildRoadmap();
  TrueScene scene(s);
  std::mt19937_64 rng(3);
  p.ingest(scene.ping({-7, -7, -5}, 1, rng));
  // In the wall: refused, and nothing changes.
  const auto revision = store.revision();
  const auto changes = p.roadmapChanges();
  EXPECT_FALSE(p.addWaypointAt("auv0_stop1", {-4, -2, -5}));
  EXPECT_EQ(store.revision(), revision);
  EXPECT_EQ(p.roadmapChanges(), changes);
  EXPECT_FALSE(p.waypointNode("auv0_stop1"));
  // In free water beside it: a waypoint with edges, none of them through the wall.
  ASSERT_TRUE(p.addWaypointAt("auv0_stop1", {-5.5, -2, -5}));
  EXPECT_GT(p.roadmapChanges(), changes);
  const auto node = p.waypointNode("auv0_stop1");
  ASSERT_TRUE(node);
  const auto position = p.waypointPosition("auv0_stop1");
  ASSERT_TRUE(position);
  EXPECT_NEAR((*position - Eigen::Vector3d(-5.5, -2, -5)).norm(), 0, 1e-9);
  std::size_t edges = 0;
  for (const auto& [name, vertex] : p.namedWaypoints()) {
    if (!p.hasEdge("auv0_stop1", name)) continue;
    ++edges;
    EXPECT_LT(p.waypointPosition(name)->x(), -4) << name << " is beyond the wall";
  }
  EXPECT_GT(edges, 0u);
  expectEdgesMatchTheRoadmap(store, p, "after the stop waypoint is added");
}

TEST(Perception, APillarNearAWallIsACircleAndTheWallsEndIsNot) {
  // The check that keeps a wall's end from being a circle (structure just outside the
  // outline) must not reject a pillar 3 m from that end.
  Scenario s = loadScenario(std::string(ONTOPLAN_SOURCE) + "/sim/scenarios/wall.toml");
  s.walls[0].appearsAt = 0;
  kb::Store store;
  Perception p(s, store, 1);
  p.addStartWaypoint("auv0_start", {-1.02, 5.04, -6});
  p.buildRoadmap();
  TrueScene scene(s);
  std::mt19937_64 rng(5);
  for (const Eigen::Vector3d& origin :
       {Eigen::Vector3d(-1.02, 5.04, -6), Eigen::Vector3d(-1.76, 7.25, -6),
        Eigen::Vector3d(4.73, 2.84, -6)})
    p.ingest(scene.ping(origin, 1, rng));
  const auto x = store.lookup(kb::Term::iri(kAuv + "x"));
  const auto y = store.lookup(kb::Term::iri(kAuv + "y"));
  const auto type = store.lookup(kb::Term::iri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type"));
  const auto circle = store.lookup(kb::Term::iri(kAuv + "Circle"));
  std::size_t pillars = 0;
  auto c = store.match({kb::kAny, type, circle});
  for (kb::Triple t; c.next(t);) {
    kb::Triple tx, ty;
    auto cx = store.match({t.s, x, kb::kAny});
    auto cy = store.match({t.s, y, kb::kAny});
    ASSERT_TRUE(cx.next(tx) && cy.next(ty));
    const Eigen::Vector2d centre(store.dictionary().term(tx.o).number()->real,
                                 store.dictionary().term(ty.o).number()->real);
    EXPECT_GT((centre - Eigen::Vector2d(-2, -2)).norm(), 1) << "a circle at the wall's end";
    pillars += (centre - Eigen::Vector2d(-5, 4)).norm() < 0.3;
  }
  EXPECT_EQ(pillars, 1u);
}

}  // namespace
}  // namespace ontoplan::sim
