#include <gtest/gtest.h>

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
  EXPECT_NE(compiled.warnings[0].find("<http://ex.org/ghost> has no PDDL type"), std::string::npos);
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
  bool connected = false;
  for (const auto& w : c.warnings)
    connected = connected || w.find("'connected'") != std::string::npos;
  EXPECT_TRUE(connected);
}

TEST(KbCompiler, MappingErrorsWithPositions) {
  EXPECT_EQ(mappingErrors("fact (teleport ?v) (?v <http://e/p> ?x)\n"
                          "fact (at ?v) (?v <http://e/p> ?w)\n"
                          "fact (at ?v ?w) (?v <http://e/p> ?x)\n"
                          "objekt vehicle (?x a <http://e/V>)\n"
                          "object submarine (?x a <http://e/V>)\n"
                          "goal (observed_pillar ?p) (?p zz:goal ?q)\n"
                          "default (observed ?ip) lots\n"),
            (std::vector<std::string>{
                "m.map:1:6: the domain has no predicate 'teleport'",
                "m.map:2:6: 'at' takes 2 arguments, the template has 1",
                "m.map:3:17: the pattern does not bind ?w",
                "m.map:4:1: unknown mapping keyword 'objekt' (object, fact, value, default, goal, "
                "metric, name, @prefix)",
                "m.map:5:8: the domain has no type 'submarine'", "m.map:6:31: unknown prefix 'zz:'",
                "m.map:7:24: expected a number"}));
  // A continuation on the last line is still read (and here incomplete), never dropped.
  EXPECT_EQ(mappingErrors("fact (at ?v ?w) \\"),
            std::vector<std::string>{"m.map:1:16: expected a pattern after the template"});
}
