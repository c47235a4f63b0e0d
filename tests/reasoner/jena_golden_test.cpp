// ontoplan's closures against closures Apache Jena computed once for the same rules and data
// (tests/data/jena/README.md), compared as graphs up to blank-node labels and the lexical form
// of numbers.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"

using namespace ontoplan;

namespace {

const std::string kData = std::string(ONTOPLAN_TEST_DATA) + "/jena/";

std::string canonical(const kb::Dictionary& dict, kb::TermId id) {
  switch (dict.kind(id)) {
    case kb::TermKind::Blank:
      return "_:";
    case kb::TermKind::Literal: {
      if (auto n = dict.number(id)) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "num:%.9g", n->asDouble());
        return buf;
      }
      return dict.toNTriples(id);
    }
    case kb::TermKind::Iri:
      break;
  }
  return dict.toNTriples(id);
}

std::map<std::string, int> graphOf(const kb::Store& store) {
  std::map<std::string, int> out;
  const auto& d = store.dictionary();
  for (const auto& t : store.triples())
    ++out[canonical(d, t.s) + " " + canonical(d, t.p) + " " + canonical(d, t.o)];
  return out;
}

struct GoldenCase {
  std::string rules, data, golden;
};

class JenaGolden : public ::testing::TestWithParam<GoldenCase> {};

}  // namespace

TEST_P(JenaGolden, ClosureEqualsJenas) {
  const auto& c = GetParam();
  kb::Store ours;
  kb::loadFile(ours, kData + c.data);
  reasoner::Reasoner r(ours, rules::parseRuleFile(c.rules));
  r.materialize();
  kb::Store jena;
  kb::loadFile(jena, kData + c.golden);
  auto a = graphOf(ours), b = graphOf(jena);
  for (const auto& [t, n] : b) EXPECT_EQ(a.count(t) ? a[t] : 0, n) << "Jena has: " << t;
  for (const auto& [t, n] : a) EXPECT_TRUE(b.count(t)) << "only ontoplan has: " << t;
  EXPECT_GT(ours.graph(kb::Graph::Derived).size(), 5u);
}

INSTANTIATE_TEST_SUITE_P(
    Files, JenaGolden,
    ::testing::Values(GoldenCase{std::string(ONTOPLAN_SOURCE) + "/rules/std/rdfs.rules",
                                 "hierarchy.ttl", "rdfs_hierarchy.jena.nt"},
                      GoldenCase{kData + "builtins.rules", "circles.ttl",
                                 "builtins_circles.jena.nt"},
                      GoldenCase{std::string(ONTOPLAN_SOURCE) + "/rules/auv/mission.rules",
                                 "auv_scene.ttl", "auv_scene.jena.nt"},
                      GoldenCase{std::string(ONTOPLAN_SOURCE) + "/rules/auv/mission.rules",
                                 "auv_pillar_scene.ttl", "auv_pillar_scene.jena.nt"}));
