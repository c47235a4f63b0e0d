// libFuzzer target: plan files and planner logs, validated against a small temporal domain.
#include <cstdint>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/plan.hpp"
#include "ontoplan/pddl/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ontoplan;
  static const pddl::Domain domain = pddl::parseDomain(R"((define (domain relay)
    (:requirements :typing :durative-actions :duration-inequalities :fluents)
    (:types vehicle waypoint pillar)
    (:predicates (at ?v - vehicle ?w - waypoint) (lit ?p - pillar) (observed ?p - pillar))
    (:functions (moves))
    (:durative-action light :parameters (?v - vehicle ?w - waypoint ?p - pillar)
      :duration (>= ?duration 0) :condition (over all (at ?v ?w))
      :effect (and (at start (lit ?p)) (at end (not (lit ?p))) (at end (increase (moves) 1))))
    (:durative-action observe :parameters (?v - vehicle ?w - waypoint ?p - pillar)
      :duration (= ?duration 10)
      :condition (and (at start (at ?v ?w)) (over all (lit ?p)))
      :effect (at end (observed ?p)))
    (:action jump :parameters (?v - vehicle ?a ?b - waypoint)
      :precondition (at ?v ?a) :effect (and (not (at ?v ?a)) (at ?v ?b)))))",
                                                       "relay.pddl");
  static const pddl::Problem problem = pddl::parseProblem(R"((define (problem p) (:domain relay)
    (:objects a b - vehicle w1 w2 - waypoint p1 - pillar)
    (:init (at a w1) (at b w2) (= (moves) 0)) (:goal (observed p1))))",
                                                          domain, "p.pddl");
  std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool log : {false, true}) {
    try {
      auto plan = log ? pddl::parseLastPlanInLog(text, "fuzz") : pddl::parsePlan(text, "fuzz");
      if (plan.steps.size() <= 200) pddl::validate(domain, problem, plan);
    } catch (const base::InputError&) {
    }
  }
  return 0;
}
