// libFuzzer target: a PDDL domain; when it parses, the same bytes as a problem for it, and
// both written back and parsed again (the round trip must hold for anything that parses).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ontoplan;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto d = pddl::parseDomain(text, "fuzz.pddl");
    std::string once = pddl::writeDomain(d);
    auto again = pddl::parseDomain(once, "written.pddl");
    if (pddl::writeDomain(again) != once) std::abort();  // the round trip is broken
  } catch (const base::InputError&) {
  }
  static const pddl::Domain domain = pddl::parseDomain(R"((define (domain d)
    (:requirements :typing :durative-actions :fluents :timed-initial-literals)
    (:types t) (:constants c - t) (:predicates (p ?x - t) (q))
    (:functions (f ?x - t))
    (:durative-action a :parameters (?x - t) :duration (= ?duration (f ?x))
      :condition (at start (p ?x)) :effect (at end (q)))))",
                                                       "d.pddl");
  try {
    auto p = pddl::parseProblem(text, domain, "fuzz-problem.pddl");
    std::string once = pddl::writeProblem(p);
    if (pddl::writeProblem(pddl::parseProblem(once, domain, "w")) != once) std::abort();
  } catch (const base::InputError&) {
  }
  return 0;
}
