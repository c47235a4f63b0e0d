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

TEST(Perception, EveryValidRoadmapEdgeIsOneEdgeInTheKnowledgeBase) {
  Scenario s;
  s.siteMin = {-10, -10, -10};
  s.siteMax = {10, 10, 0};
  s.travelDepth = -5;
  s.roadmapVertices = 20;
  s.sonarRange = 20;
  s.sonarRays = 1200;
  s.walls.push_back({{-4, -8}, {-4, 4}, 0.3, -1, 5});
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

}  // namespace
}  // namespace ontoplan::sim
