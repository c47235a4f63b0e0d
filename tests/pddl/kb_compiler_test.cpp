#include <gtest/gtest.h>

#include <algorithm>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/parser.hpp"
#include "pddl_test_data.hpp"

using namespace ontoplan;
using namespace ontoplan::pddl;

using ontoplan::testing::kPddlData;

namespace {

const std::string kSource = ONTOPLAN_SOURCE;

Domain auvDomain() {
  return parseDomainFile(kSource + "/pddl/domains/auv_inspection.pddl");
}

std::vector<std::string> mappingErrors(const std::string& text) {
  Domain d = auvDomain();
  try {
    parseMapping(text, d, "m.map");
  } catch (const base::InputError& e) {
    std::vector<std::string> out;
    for (const auto& x : e.diagnostics()) out.push_back(x.format());
    return out;
  }
  return {};
}

}  // namespace

// The shipped mapping on a small scene, through the shipped ontology: the golden problem.
TEST(KbCompiler, GoldenProblemFromTheAuvOntology) {
  Domain d = auvDomain();
  KbMapping m = parseMappingFile(kSource + "/pddl/domains/auv_inspection.map", d);
  kb::Store store;
  kb::loadFile(store, kPddlData + "auv_scene.ttl");
  reasoner::Reasoner r(store, rules::parseRuleFile(kSource + "/rules/auv/mission.rules"));
  r.materialize();
  auto compiled = compileProblem(store, d, m, "mission");
  EXPECT_EQ(compiled.text, base::readFile(kPddlData + "auv_scene.problem.golden"));
  // The pillar replaced its inspection points as a goal; the other circle's points remain.
  ASSERT_TRUE(compiled.problem.goal);
  EXPECT_EQ(compiled.problem.goal->children.size(), 5u);
  // The edge to an untyped node is reported, not silently dropped.
  ASSERT_EQ(compiled.warnings.size(), 4u);
  const auto& ghost = compiled.warnings[0];
  EXPECT_EQ(ghost.severity, base::Severity::Warning);
  EXPECT_EQ(ghost.file, kSource + "/pddl/domains/auv_inspection.map");
  EXPECT_EQ(ghost.line, 20u);  // fact (connected ?a ?b) ...
  EXPECT_NE(ghost.message.find("<http://ex.org/ghost> has no PDDL type"), std::string::npos);
  EXPECT_EQ(ghost.format().find(ghost.file + ":20: warning: <http://ex.org/ghost>"), 0u)
      << ghost.format();
  // Deterministic: compiling again gives the same bytes.
  EXPECT_EQ(compileProblem(store, d, m, "mission").text, compiled.text);
}

TEST(KbCompiler, NamesTypesAndDefaults) {
  Domain d = auvDomain();
  KbMapping m = parseMapping(R"(@prefix ex: <http://ex.org/>.
name ex:name
object vehicle (?x ex:kind ex:Vehicle)
object waypoint (?x ex:kind ex:Place)
fact (at ?v ?w) (?v ex:at ?w)
value (invtime ?v) (?v ex:slowness ?value)
default (invtime ?v) 2
goal (at ?v ?w) (?v ex:goal ?w)
)",
                             d, "m.map");
  kb::Store store;
  kb::RdfLoader loader(store);
  loader.addText(R"(@prefix ex: <http://ex.org/>.
ex:a ex:kind ex:Vehicle ; ex:name "Auv 1" ; ex:at ex:p ; ex:slowness 1.5 ; ex:goal ex:q .
ex:b ex:kind ex:Vehicle ; ex:name "auv-1" .
ex:p ex:kind ex:Place .
ex:q ex:kind ex:Place .
)",
                 kb::RdfSyntax::Turtle, "t.ttl");
  loader.commit();
  auto c = compileProblem(store, d, m, "Test 1");
  EXPECT_EQ(c.problem.name, "test_1");
  // "Auv 1" -> auv_1, "auv-1" stays; p and q from their IRIs.
  std::vector<std::string> names;
  for (const auto& o : c.problem.objects) names.push_back(o.name + ":" + o.types[0]);
  EXPECT_EQ(names, (std::vector<std::string>{"auv-1:vehicle", "auv_1:vehicle", "p:waypoint",
                                             "q:waypoint"}));
  EXPECT_NE(c.text.find("(= (invtime auv_1) 1.5)"), std::string::npos);
  EXPECT_NE(c.text.find("(= (invtime auv-1) 2)"), std::string::npos);  // the default
  EXPECT_NE(c.text.find("(at auv_1 q)"), std::string::npos);           // the goal
  // Unmapped static symbols of the domain are reported.
  // Unmapped static symbols of the domain are reported at their declaration.
  bool connected = false;
  for (const auto& w : c.warnings)
    if (w.message.find("'connected'") != std::string::npos) {
      connected = true;
      EXPECT_EQ(w.file, d.file);
      EXPECT_GT(w.line, 0u);
    }
  EXPECT_TRUE(connected);
}

TEST(KbCompiler, MappingErrorsWithPositions) {
  EXPECT_EQ(mappingErrors("fact (teleport ?v) (?v <http://e/p> ?x)\n"
                          "fact (at ?v) (?v <http://e/p> ?w)\n"
                          "fact (at ?v ?w) (?v <http://e/p> ?x)\n"
                          "objekt vehicle (?x a <http://e/V>)\n"
                          "object submarine (?x a <http://e/V>)\n"
                          "goal (observed_pillar ?p) (?p zz:goal ?q)\n"
                          "default (observed ?ip) lots\n"
                          "metric\n"),
            (std::vector<std::string>{
                "m.map:1:6: the domain has no predicate 'teleport'",
                "m.map:2:6: 'at' takes 2 arguments, the template has 1",
                "m.map:3:17: the pattern does not bind ?w",
                "m.map:4:1: unknown mapping keyword 'objekt' (object, fact, value, default, goal, "
                "metric, name, action, @prefix)",
                "m.map:5:8: the domain has no type 'submarine'", "m.map:6:31: unknown prefix 'zz:'",
                "m.map:7:24: expected a number",
                "m.map:8:7: expected: metric minimize|maximize EXPRESSION"}));
  // A continuation on the last line is still read (and here incomplete), never dropped.
  EXPECT_EQ(mappingErrors("fact (at ?v ?w) \\"),
            std::vector<std::string>{"m.map:1:16: expected a pattern after the template"});
}

// The shipped mapping's roles: every action of the AUV domain, its parts at the positions of
// its parameters as the domain declares them.
TEST(KbCompiler, ActionRolesNameTheParametersByPosition) {
  const Domain d = auvDomain();
  const KbMapping m = parseMappingFile(kSource + "/pddl/domains/auv_inspection.map", d);
  ASSERT_EQ(m.actions.size(), d.actions.size());
  for (const auto& role : m.actions) {
    const auto action = std::find_if(d.actions.begin(), d.actions.end(),
                                     [&](const Action& a) { return a.name == role.action; });
    ASSERT_NE(action, d.actions.end()) << role.action;
    const auto type = [&](std::size_t i) { return action->parameters.at(i).types.at(0); };
    EXPECT_EQ(type(role.vehicle), "vehicle") << role.action;
    for (const auto& part : {role.from, role.to, role.at}) {
      if (part) {
        EXPECT_EQ(type(*part), "waypoint") << role.action;
      }
    }
  }
  const auto& observe = m.actions.back();
  EXPECT_EQ(observe.action, "observe_pillar");
  EXPECT_EQ(observe.kind, ActionRole::Kind::Observe);
  EXPECT_EQ(observe.at, std::optional<std::size_t>(1));
  EXPECT_EQ(observe.target, std::optional<std::size_t>(2));
  EXPECT_EQ(observe.ends, ActionRole::Ends::Near);
  EXPECT_FALSE(observe.executorEndsIt);
  EXPECT_TRUE(m.actions[4].executorEndsIt);  // illuminate_pillar
  EXPECT_EQ(ActionRole::argument({"auv0", "wp1", "p0", "wp2"}, observe.target), "p0");
  EXPECT_EQ(ActionRole::argument({"auv0"}, observe.target), "");
}

// A role whose parameters are in another order than the AUV domain's is read at their
// positions: nothing assumes the vehicle comes first.
TEST(KbCompiler, ActionRolesFollowTheDomainsParameterOrder) {
  const Domain d = parseDomain(
      "(define (domain d) (:requirements :typing :durative-actions) (:types vehicle waypoint)"
      " (:predicates (at ?v - vehicle ?w - waypoint))"
      " (:durative-action glide :parameters (?to ?from - waypoint ?who - vehicle)"
      "  :duration (= ?duration 1) :condition (at start (at ?who ?from))"
      "  :effect (at end (at ?who ?to))))");
  const KbMapping m = parseMapping("action GLIDE move from=?from to=?to vehicle=?WHO ends=at\n", d);
  ASSERT_EQ(m.actions.size(), 1u);
  EXPECT_EQ(m.actions[0].action, "glide");
  EXPECT_EQ(m.actions[0].vehicle, 2u);
  EXPECT_EQ(m.actions[0].from, std::optional<std::size_t>(1));
  EXPECT_EQ(m.actions[0].to, std::optional<std::size_t>(0));
  EXPECT_EQ(m.actions[0].ends, ActionRole::Ends::At);
}

TEST(KbCompiler, ActionRoleErrorsWithPositions) {
  EXPECT_EQ(
      mappingErrors("action teleport move vehicle=?v\n"
                    "action do_hover_fast fly vehicle=?v\n"
                    "action do_hover_fast move vehicle=?v from=?from\n"
                    "action correct_position correct vehicle=?x at=?wp\n"
                    "action correct_position correct vehicle=?v at=wp ends=far\n"
                    "action observe_pillar observe vehicle=?v at=?wp target=?p colour=?p speed\n"
                    "action illuminate_pillar light vehicle=?v at=?wp target=?p vehicle=?v\n"
                    "action observe_inspection_point inspect vehicle=?v at=?wp target=?ip\n"
                    "action observe_inspection_point inspect vehicle=?v at=?wp target=?ip\n"
                    "action\n"),
      (std::vector<std::string>{
          "m.map:1:8: the domain has no action 'teleport'",
          "m.map:2:22: unknown role 'fly' (move, correct, inspect, light, observe)",
          "m.map:3:22: a move names its from and to waypoints",
          "m.map:4:41: correct_position has no parameter ?x",
          "m.map:5:47: expected a parameter of correct_position (?name) for at",
          "m.map:5:55: expected ends=at or ends=near",
          "m.map:6:59: unknown part 'colour' (vehicle, from, to, at, target; settings: ends, "
          "duration)",
          "m.map:6:69: expected part=?parameter or setting=value, not 'speed'",
          "m.map:7:60: 'vehicle' is given twice",
          "m.map:9:8: the role of observe_inspection_point is declared already, at line 8",
          "m.map:10:7: expected: action NAME ROLE part=?parameter ... (roles: move, correct, "
          "inspect, light, observe)"}));
}
