// The mission ontology (rules/auv/) on small hand-made scenes whose answers are computed here
// independently from the geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/query.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"
#include "store_helpers.hpp"

using namespace ontoplan;
using kb::Term;

namespace {

const std::string kAuvDir = std::string(ONTOPLAN_SOURCE) + "/rules/auv";
const std::string kAuv = "http://ontoplan.org/auv#";
const std::string kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
const std::string kLabel = "http://www.w3.org/2000/01/rdf-schema#label";

Term auv(const std::string& local) {
  return Term::iri(kAuv + local);
}
Term exOrg(const std::string& local) {
  return Term::iri("http://ex.org/" + local);
}

struct CircleFacts {
  std::string name;
  double x, y, z, r;
  double arc;
  int slices;
};

void addCircle(kb::Transaction& tx, const CircleFacts& c) {
  auto n = exOrg(c.name);
  tx.add(n, Term::iri(kRdfType), auv("Circle"));
  tx.add(n, Term::iri(kLabel), Term::literal(c.name));
  tx.add(n, auv("x"), Term::real(c.x));
  tx.add(n, auv("y"), Term::real(c.y));
  tx.add(n, auv("z"), Term::real(c.z));
  tx.add(n, auv("radius"), Term::real(c.r));
  tx.add(n, auv("arcSeen"), Term::real(c.arc));
  tx.add(n, auv("slicesSeen"), Term::integer(c.slices));
}

void addWaypoint(kb::Transaction& tx, const std::string& name, double x, double y, double z) {
  tx.add(exOrg(name), Term::iri(kRdfType), auv("Waypoint"));
  tx.add(exOrg(name), auv("x"), Term::real(x));
  tx.add(exOrg(name), auv("y"), Term::real(y));
  tx.add(exOrg(name), auv("z"), Term::real(z));
}

// Rows of a pattern query, each cell as the term's value (numbers as text).
std::vector<std::vector<std::string>> rows(const kb::Store& store, const std::string& pattern) {
  kb::PrefixMap p = kb::PrefixMap::withStandardPrefixes();
  p.set("auv", kAuv);
  p.set("ex", "http://ex.org/");
  auto q = kb::parsePattern(pattern, p, store.dictionary());
  std::vector<std::vector<std::string>> out;
  for (const auto& row : kb::solve(store, q)) {
    std::vector<std::string> cells;
    for (auto id : row) cells.push_back(store.dictionary().value(id));
    out.push_back(cells);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Point {
  std::string label;
  double x, y, z;
};

// Where the ontology's parameters put the points around a circle (parameters.rules).
std::vector<Point> ring(const CircleFacts& c, const std::vector<std::pair<std::string, int>>& at,
                        double standOff, const std::string& infix) {
  std::vector<Point> out;
  for (const auto& [label, deg] : at) {
    double th = deg * M_PI / 180;
    out.push_back({c.name + infix + label, c.x + (c.r + standOff) * std::cos(th),
                   c.y + (c.r + standOff) * std::sin(th), c.z});
  }
  return out;
}
const std::vector<std::pair<std::string, int>> kSides = {
    {"e", 0}, {"n", 90}, {"w", 180}, {"s", 270}};
const std::vector<std::pair<std::string, int>> kRing = {
    {"ne", 45}, {"nw", 135}, {"sw", 225}, {"se", 315}};

class AuvRules : public ::testing::Test {
 protected:
  void SetUp() override { rules_ = rules::parseRuleFile(kAuvDir + "/mission.rules"); }
  rules::RuleSet rules_;
};

}  // namespace

TEST_F(AuvRules, CircleYieldsInspectionPointsAndStrategicWaypoints) {
  kb::Store store;
  CircleFacts c{"c1", 10, 0, -5, 1, 120, 1};
  auto tx = store.begin();
  addCircle(tx, c);
  tx.commit();
  reasoner::Reasoner r(store, rules_);
  r.materialize();

  auto ips = rows(store,
                  "(?ip rdf:type auv:InspectionPoint) (?ip rdfs:label ?l) (?ip auv:x ?x) "
                  "(?ip auv:y ?y) (?ip auv:z ?z) (?ip auv:onCircle ex:c1)");
  auto want = ring(c, kSides, 1.0, "_ip_");
  ASSERT_EQ(ips.size(), want.size());
  std::map<std::string, std::vector<std::string>> byLabel;
  for (const auto& row : ips) byLabel[row[1]] = row;
  for (const auto& p : want) {
    ASSERT_TRUE(byLabel.count(p.label)) << p.label;
    EXPECT_NEAR(std::stod(byLabel[p.label][2]), p.x, 1e-9);
    EXPECT_NEAR(std::stod(byLabel[p.label][3]), p.y, 1e-9);
    EXPECT_NEAR(std::stod(byLabel[p.label][4]), p.z, 1e-9);
  }
  auto swps = rows(store,
                   "(?w rdf:type auv:StrategicWaypoint) (?w rdf:type auv:Waypoint) "
                   "(?w rdfs:label ?l) (?w auv:x ?x) (?w auv:y ?y) (?w auv:around ex:c1)");
  auto ringWant = ring(c, kRing, 4.0, "_wp_");
  ASSERT_EQ(swps.size(), 4u);
  for (std::size_t i = 0; i < swps.size(); ++i) {
    auto it = std::find_if(ringWant.begin(), ringWant.end(),
                           [&](const Point& p) { return p.label == swps[i][1]; });
    ASSERT_NE(it, ringWant.end());
    EXPECT_NEAR(std::stod(swps[i][2]), it->x, 1e-9);
    EXPECT_NEAR(std::stod(swps[i][3]), it->y, 1e-9);
  }
  // Not yet a pillar: every inspection point is a goal of its own.
  EXPECT_TRUE(rows(store, "(?p rdf:type auv:Pillar)").empty());
  EXPECT_EQ(rows(store, "(?g rdf:type auv:InspectionGoal) (?g rdf:type auv:Goal)").size(), 4u);
}

TEST_F(AuvRules, ViewsAndQualitiesFollowTheDistances) {
  kb::Store store;
  CircleFacts c{"c1", 0, 0, -5, 1, 90, 1};
  auto tx = store.begin();
  addCircle(tx, c);
  std::vector<Point> wps = {
      {"w1", 2.5, 0, -5}, {"w2", 0, 3.4, -6}, {"w3", -6, 0, -5}, {"w4", 3, 3, -5}};
  for (const auto& w : wps) addWaypoint(tx, w.label, w.x, w.y, w.z);
  tx.commit();
  reasoner::Reasoner r(store, rules_);
  r.materialize();
  // Every waypoint (asserted and strategic) against every inspection point.
  auto all = wps;
  for (const auto& s : ring(c, kRing, 4.0, "_wp_")) all.push_back(s);
  std::set<std::pair<std::string, std::string>> want;
  std::map<std::pair<std::string, std::string>, double> quality;
  for (const auto& w : all)
    for (const auto& ip : ring(c, kSides, 1.0, "_ip_")) {
      double d = std::hypot(w.x - ip.x, w.y - ip.y, w.z - ip.z);
      if (d >= 4.0) continue;
      want.insert({w.label, ip.label});
      quality[{w.label, ip.label}] = std::min(1.0, (4.0 - d) / (4.0 - 1.5));
    }
  auto got = rows(store,
                  "(?v rdf:type auv:InspectionView) (?v auv:from ?w) (?v auv:target ?ip) "
                  "(?v auv:quality ?q) (?w auv:canInspect ?ip) (?ip rdfs:label ?il)");
  std::set<std::pair<std::string, std::string>> gotPairs;
  for (const auto& row : got) {
    // Asserted waypoints are named by IRI, strategic ones by label.
    std::string w = row[1].rfind("http://ex.org/", 0) == 0 ? row[1].substr(14) : row[1];
    if (w.rfind("sk", 0) == 0) {
      auto l = rows(store, "(?w rdfs:label ?l) (?w auv:around ex:c1)");
      for (const auto& lr : l)
        if (lr[0] == row[1]) w = lr[1];
    }
    std::pair<std::string, std::string> key{w, row[4]};
    gotPairs.insert(key);
    EXPECT_NEAR(std::stod(row[3]), quality[key], 1e-9);
  }
  EXPECT_EQ(gotPairs, want);
  EXPECT_FALSE(want.empty());
}

TEST_F(AuvRules, EnoughOfTheOutlineMakesAPillarWhoseGoalSubsumesItsPoints) {
  kb::Store store;
  CircleFacts c{"c1", 0, 0, -5, 1, 120, 1};
  CircleFacts far{"c2", 30, 0, -5, 1, 300, 3};  // a pillar from the start, far away
  auto tx = store.begin();
  addCircle(tx, c);
  addCircle(tx, far);
  addWaypoint(tx, "near", 2.5, 0, -5);    // 1.5 m from the surface: too close to view
  addWaypoint(tx, "good", 0, 6, -5);      // 5 m: in range
  addWaypoint(tx, "deep", 0, -6, -9);     // in range, 4 m deeper: out of depth tolerance
  addWaypoint(tx, "blocked", -6, 0, -5);  // in range, but occluded
  tx.add(exOrg("blocked"), auv("blockedView"), exOrg("c1"));
  tx.commit();
  reasoner::Reasoner r(store, rules_);
  r.materialize();
  r.attach();
  EXPECT_EQ(rows(store, "(?p rdf:type auv:Pillar)"),
            (std::vector<std::vector<std::string>>{{"http://ex.org/c2"}}));
  EXPECT_EQ(rows(store, "(?g rdf:type auv:InspectionGoal) (?g auv:onCircle ex:c1)").size(), 4u);
  EXPECT_TRUE(rows(store, "(?g rdf:type auv:InspectionGoal) (?g auv:onCircle ex:c2)").empty());

  // More pings: the arc grows past 200 degrees in two slices; c1 becomes a Pillar.
  auto up = store.begin();
  up.remove(exOrg("c1"), auv("arcSeen"), Term::real(120));
  up.remove(exOrg("c1"), auv("slicesSeen"), Term::integer(1));
  up.add(exOrg("c1"), auv("arcSeen"), Term::real(230));
  up.add(exOrg("c1"), auv("slicesSeen"), Term::integer(2));
  up.commit();
  EXPECT_EQ(rows(store, "(?p rdf:type auv:PillarGoal) (?p rdf:type auv:Goal)").size(), 2u);
  EXPECT_TRUE(rows(store, "(?g rdf:type auv:InspectionGoal)").empty());
  EXPECT_EQ(rows(store, "(?ip auv:coveredBy ex:c1)").size(), 4u);
  EXPECT_EQ(rows(store,
                 "(?w auv:canObservePillar ex:c1) (?w auv:canIlluminatePillar ex:c1) "
                 "(?w auv:x ?x)")
                .size(),
            1u + 4u);  // "good" and the four strategic waypoints at 4 m
  EXPECT_EQ(rows(store, "(ex:good auv:canObservePillar ex:c1)").size(), 1u);
  EXPECT_TRUE(rows(store, "(ex:near auv:canObservePillar ?p)").empty());
  EXPECT_TRUE(rows(store, "(ex:deep auv:canObservePillar ?p)").empty());
  EXPECT_TRUE(rows(store, "(ex:blocked auv:canObservePillar ?p)").empty());

  // The occlusion clears: the view appears.
  auto clear = store.begin();
  clear.remove(exOrg("blocked"), auv("blockedView"), exOrg("c1"));
  clear.commit();
  EXPECT_EQ(rows(store, "(ex:blocked auv:canObservePillar ex:c1)").size(), 1u);

  // The same store recomputed from scratch agrees with the incremental result.
  kb::Store fresh;
  test_support::copyAsserted(store, fresh);
  reasoner::Reasoner again(fresh, rules_);
  again.materialize();
  EXPECT_EQ(test_support::derivedText(fresh), test_support::derivedText(store));
}

// The thresholds live in parameters.rules: a mission that edits the file changes the result.
TEST_F(AuvRules, ParametersComeFromTheRuleFiles) {
  auto dir = std::filesystem::temp_directory_path() / "ontoplan_auv_params";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "auv");
  std::filesystem::create_directories(dir / "std");
  for (const auto& e : std::filesystem::directory_iterator(kAuvDir))
    std::filesystem::copy_file(e.path(), dir / "auv" / e.path().filename());
  std::ifstream in(kAuvDir + "/parameters.rules");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto at = text.find("auv:pillarMinArc 200");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 20, "auv:pillarMinArc 100");
  std::ofstream(dir / "auv" / "parameters.rules") << text;

  kb::Store store;
  auto tx = store.begin();
  addCircle(tx, {"c1", 0, 0, -5, 1, 120, 2});
  tx.commit();
  reasoner::Reasoner shipped(store, rules_);
  shipped.materialize();
  EXPECT_TRUE(rows(store, "(?p rdf:type auv:Pillar)").empty());
  shipped.detach();
  reasoner::Reasoner edited(store, rules::parseRuleFile((dir / "auv" / "mission.rules").string()));
  edited.materialize();
  EXPECT_EQ(rows(store, "(?p rdf:type auv:Pillar)").size(), 1u);
  std::filesystem::remove_all(dir);
}

// Perception keeps revising estimates; the incremental result must equal a recomputation.
TEST_F(AuvRules, IncrementalUpdatesMatchRecomputationOnRandomPings) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-10, 10), rad(0.5, 2), arc(30, 360);
  kb::Store store;
  reasoner::Reasoner r(store, rules_);
  r.materialize();
  r.attach();
  std::map<std::string, CircleFacts> circles;
  for (int step = 0; step < 40; ++step) {
    auto tx = store.begin();
    std::string name = "c" + std::to_string(rng() % 3);
    if (circles.count(name)) {  // retract the old estimate
      const auto& c = circles[name];
      auto n = exOrg(name);
      tx.remove(n, auv("x"), Term::real(c.x));
      tx.remove(n, auv("y"), Term::real(c.y));
      tx.remove(n, auv("radius"), Term::real(c.r));
      tx.remove(n, auv("arcSeen"), Term::real(c.arc));
      tx.remove(n, auv("slicesSeen"), Term::integer(c.slices));
    }
    CircleFacts c{name, pos(rng), pos(rng), -5, rad(rng), arc(rng), static_cast<int>(rng() % 4)};
    circles[name] = c;
    addCircle(tx, c);
    if (step % 3 == 0) addWaypoint(tx, "w" + std::to_string(step), pos(rng), pos(rng), -5);
    if (step % 5 == 0) tx.add(exOrg("w0"), auv("blockedView"), exOrg(name));
    if (step % 7 == 0) tx.remove(exOrg("w0"), auv("blockedView"), exOrg("c1"));
    tx.commit();

    kb::Store fresh;
    test_support::copyAsserted(store, fresh);
    reasoner::Reasoner again(fresh, rules_);
    again.materialize();
    ASSERT_EQ(test_support::derivedText(store), test_support::derivedText(fresh))
        << "after step " << step;
  }
}
