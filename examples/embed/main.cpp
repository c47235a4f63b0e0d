// A vehicle's software using ontoplan as a library: rules from a file, what the sonar saw as
// triples, a query, the planning problem compiled from the knowledge base, a plan, its check.
//   embed [DATA_DIR]   (default: the installed share/ontoplan)
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/planner.hpp"

using namespace ontoplan;

// Two vehicles, two waypoints of the roadmap, and a circle seen over 240 degrees of its outline
// in two slices: enough for the rules to call it a pillar.
const char* kSonarReport = R"(
@prefix auv: <http://ontoplan.org/auv#>.
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#>.
@prefix ex: <http://example.org/site#>.
ex:auv0 a auv:Vehicle ; auv:at ex:w1 ; auv:inverseSpeed 1.0 .
ex:auv1 a auv:Vehicle ; auv:at ex:w2 ; auv:inverseSpeed 1.25 .
ex:w1 a auv:Waypoint ; auv:x -6.0 ; auv:y 0.0 ; auv:z -5.0 .
ex:w2 a auv:Waypoint ; auv:x 6.0 ; auv:y 0.0 ; auv:z -5.0 .
ex:c1 a auv:Circle ; rdfs:label "c1" ; auv:x 0.0 ; auv:y 0.0 ; auv:z -5.0 ; auv:radius 1.0 ;
  auv:arcSeen 240 ; auv:slicesSeen 2 .
)";

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : ONTOPLAN_DATA;
  try {
    // 1. The knowledge base, in memory here (a path keeps it in SQLite), with the AUV rules.
    knowledge::KnowledgeBase knowledge(":memory:");
    knowledge.addRuleFile(data + "/rules/auv/mission.rules");

    // 2. What the sensors report: one change, its consequences derived with it.
    knowledge.change([](kb::Store& store) {
      kb::RdfLoader loader(store);
      loader.addText(kSonarReport, kb::RdfSyntax::Turtle, "sonar");
      loader.commit();
    });
    std::printf("knowledge base: %zu triples after the rules\n", knowledge.store().size());

    // 3. A query: the waypoints the rules derived around the pillar, and the given ones.
    auto prefixes = kb::PrefixMap::withStandardPrefixes();
    prefixes.set("auv", "http://ontoplan.org/auv#");
    const auto& dict = knowledge.store().dictionary();
    auto query =
        kb::parsePattern("(?w rdf:type auv:Waypoint) (?w auv:x ?x) (?w auv:y ?y)", prefixes, dict);
    struct Waypoint {
      kb::Term term;  // an IRI, or a blank node the rules made: terms, not ids, outlive a change
      double x, y;
    };
    std::vector<Waypoint> waypoints;
    for (const auto& row : kb::solve(knowledge.store(), query))
      waypoints.push_back(
          {dict.term(row[0]), dict.number(row[1])->asDouble(), dict.number(row[2])->asDouble()});
    std::printf("%zu waypoints\n", waypoints.size());

    // 4. The roadmap a path planner would give: here every pair, at its straight-line length.
    knowledge.change([&](kb::Store& store) {
      auto tx = store.begin();
      const auto iri = [](const std::string& s) { return kb::Term::iri(s); };
      const std::string auv = "http://ontoplan.org/auv#";
      int edge = 0;
      for (const auto& a : waypoints)
        for (const auto& b : waypoints) {
          if (!(a.term < b.term)) continue;
          const auto e = iri("http://example.org/site#edge" + std::to_string(++edge));
          tx.add(e, iri(*prefixes.expand("rdf:type")), iri(auv + "Edge"));
          tx.add(e, iri(auv + "edgeFrom"), a.term);
          tx.add(e, iri(auv + "edgeTo"), b.term);
          tx.add(e, iri(auv + "length"), kb::Term::real(std::hypot(a.x - b.x, a.y - b.y)));
        }
      tx.commit();
    });

    // 5. The planning problem from the knowledge base, through the domain's mapping file.
    const auto domain = pddl::parseDomainFile(data + "/pddl/domains/auv_inspection.pddl");
    const auto mapping = pddl::parseMappingFile(data + "/pddl/domains/auv_inspection.map", domain);
    const auto compiled = pddl::compileProblem(knowledge.store(), domain, mapping, "embedded");
    for (const auto& w : compiled.warnings) std::printf("%s\n", w.format().c_str());

    // 6. A plan within two seconds, and its check by the validator.
    planner::PlannerOptions options;
    options.stop.timeLimitSeconds = 2;
    const auto result = planner::plan(domain, compiled.problem, options);
    if (!result.plan) {
      std::printf("no plan: %s (%s)\n", planner::toString(result.status), result.reason.c_str());
      return 2;
    }
    std::printf("plan of %zu actions, makespan %.3f:\n%s", result.plan->steps.size(),
                result.makespan, pddl::writePlan(*result.plan).c_str());
    const auto verdict = pddl::validate(domain, compiled.problem, *result.plan);
    std::printf("validator: %s\n", verdict.valid ? "valid" : verdict.error.c_str());
    return verdict.valid ? 0 : 2;
  } catch (const base::InputError& e) {
    for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.format().c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
