// PDDL tool-chain benchmark: parse rate of a large generated problem (MB/s, with and without
// the checks) and validation time of a 1,000-step plan.
// Usage: pddl_bench [--waypoints N]
#include <chrono>
#include <cstdio>
#include <string>

#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/validator.hpp"

using namespace ontoplan;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

const char* kDomain = R"((define (domain chain)
  (:requirements :typing :durative-actions :fluents)
  (:types vehicle waypoint)
  (:predicates (at ?v - vehicle ?w - waypoint) (connected ?a ?b - waypoint) (visited ?w - waypoint))
  (:functions (distance ?a ?b - waypoint) (travelled ?v - vehicle))
  (:durative-action move
    :parameters (?v - vehicle ?a ?b - waypoint)
    :duration (= ?duration (distance ?a ?b))
    :condition (and (at start (at ?v ?a)) (at start (connected ?a ?b)))
    :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b)) (at end (visited ?b))
                 (at end (increase (travelled ?v) (distance ?a ?b))))))
)";

// A roadmap-like problem: n waypoints, each connected to the next 8, with distances.
std::string problem(std::size_t n) {
  std::string s = "(define (problem big) (:domain chain)\n  (:objects auv0 - vehicle\n";
  for (std::size_t i = 0; i < n; ++i) s += "    wp" + std::to_string(i) + "\n";
  s += "    - waypoint)\n  (:init (at auv0 wp0) (= (travelled auv0) 0)\n";
  char buf[160];
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 1; k <= 8 && i + k < n; ++k) {
      std::snprintf(buf, sizeof buf,
                    "    (connected wp%zu wp%zu) (= (distance wp%zu wp%zu) %.4f) ; edge\n", i,
                    i + k, i, i + k, 1.0 + 0.37 * static_cast<double>(k));
      s += buf;
    }
  s += "  )\n  (:goal (and (visited wp" + std::to_string(n - 1) +
       ")))\n  (:metric minimize (total-time)))\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 60000;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--waypoints") n = std::stoull(argv[i + 1]);
  auto domain = pddl::parseDomain(kDomain, "chain.pddl");
  std::string text = problem(n);
  double mb = static_cast<double>(text.size()) / 1e6;
  // The first parse of a process touches fresh memory (page faults: some 8 us per 4 KiB page on
  // this VM class); the later ones reuse the heap the first one freed. Both are printed.
  double first = 0, best = 1e9;
  for (int rep = 0; rep < 4; ++rep) {
    auto t0 = Clock::now();
    auto p = pddl::parseProblem(text, domain, "big.pddl");
    double t = since(t0);
    if (rep == 0)
      first = t;
    else
      best = std::min(best, t);
    if (p.init.empty()) return 1;
  }
  std::printf(
      "parse + check of a %.1f MB problem (%zu waypoints): %.3f s = %.1f MB/s (best of 3 "
      "after the first); first parse of the process %.3f s = %.1f MB/s\n",
      mb, n, best, mb / best, first, mb / first);

  // A 1,000-step plan along the chain.
  std::string small = problem(1001);
  auto p = pddl::parseProblem(small, domain, "chain1000.pddl");
  pddl::Plan plan;
  double t = 0;
  for (std::size_t i = 0; i < 1000; ++i) {
    double d = 1.37;
    plan.steps.push_back({t,
                          "move",
                          {"auv0", "wp" + std::to_string(i), "wp" + std::to_string(i + 1)},
                          d,
                          static_cast<unsigned>(i + 1)});
    t += d + 0.001;
  }
  best = 1e9;
  pddl::ValidationResult r;
  for (int rep = 0; rep < 3; ++rep) {
    auto t0 = Clock::now();
    r = pddl::validate(domain, p, plan);
    best = std::min(best, since(t0));
  }
  std::printf("validation of a 1,000-step plan: %.3f s (%s, %zu happenings, makespan %.3f)\n", best,
              r.valid ? "valid" : r.error.c_str(), r.happenings, r.makespan);
  if (!r.valid) return 1;

  // Compiling a knowledge base of roadmap edges (4 triples each) into a problem.
  const char* mappingText = R"(@prefix ex: <http://bench.ontoplan.org/>.
object vehicle (?x ex:kind ex:Vehicle)
object waypoint (?x ex:kind ex:Waypoint)
fact (at ?v ?w) (?v ex:at ?w)
fact (connected ?a ?b) (?e ex:kind ex:Edge) (?e ex:from ?a) (?e ex:to ?b)
value (distance ?a ?b) (?e ex:kind ex:Edge) (?e ex:from ?a) (?e ex:to ?b) (?e ex:length ?value)
value (travelled ?v) (?v ex:travelled ?value)
goal (visited ?w) (?w ex:goal ex:yes)
metric minimize (total-time)
)";
  auto mapping = pddl::parseMapping(mappingText, domain, "bench.map");
  for (std::size_t facts : {10000u, 100000u}) {
    kb::Store store;
    auto tx = store.begin();
    const std::string ns = "http://bench.ontoplan.org/";
    auto I = [&](const std::string& l) { return kb::Term::iri(ns + l); };
    tx.add(I("auv0"), I("kind"), I("Vehicle"));
    tx.add(I("auv0"), I("at"), I("wp0"));
    tx.add(I("auv0"), I("travelled"), kb::Term::integer(0));
    std::size_t edges = facts / 4, waypoints = edges / 4 + 2;
    for (std::size_t w = 0; w < waypoints; ++w) {
      tx.add(I("wp" + std::to_string(w)), I("kind"), I("Waypoint"));
      if (w % 100 == 0) tx.add(I("wp" + std::to_string(w)), I("goal"), I("yes"));
    }
    for (std::size_t e = 0; e < edges; ++e) {
      auto id = I("e" + std::to_string(e));
      tx.add(id, I("kind"), I("Edge"));
      tx.add(id, I("from"), I("wp" + std::to_string(e / 4)));
      tx.add(id, I("to"), I("wp" + std::to_string((e / 4 + 1 + e % 4) % waypoints)));
      tx.add(id, I("length"), kb::Term::real(1.0 + static_cast<double>(e % 7)));
    }
    tx.commit();
    best = 1e9;
    pddl::CompiledProblem c;
    for (int rep = 0; rep < 3; ++rep) {
      auto t0 = Clock::now();
      c = pddl::compileProblem(store, domain, mapping, "bench");
      best = std::min(best, since(t0));
    }
    std::printf(
        "compile a %zu-triple knowledge base: %.3f s (%zu objects, %zu init elements, "
        "%.1f MB of PDDL)\n",
        store.size(), best, c.problem.objects.size(), c.problem.init.size(),
        static_cast<double>(c.text.size()) / 1e6);
  }
  return 0;
}
