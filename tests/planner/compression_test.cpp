// Which actions the search may end at once after their start (planner/src/compression.hpp),
// on small domains whose answer follows from the definition by hand.
#include "../../planner/src/compression.hpp"

#include <gtest/gtest.h>

#include <map>

#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/validator.hpp"
#include "ontoplan/planner/grounder.hpp"
#include "ontoplan/planner/planner.hpp"

using namespace ontoplan;

namespace {

/// Per ground action's text, whether it is compression-safe.
std::map<std::string, bool> safety(
    const char* domain, const char* problem,
    planner::detail::CompressionRule rule = planner::detail::CompressionRule::LosesNoPlan) {
  auto d = pddl::parseDomain(domain);
  auto p = pddl::parseProblem(problem, d);
  const auto grounded = planner::ground(d, p);
  const auto safe = planner::detail::compressionSafeActions(grounded.task, rule);
  std::map<std::string, bool> out;
  for (std::size_t i = 0; i < safe.size(); ++i) out[grounded.task.actions[i].text()] = safe[i] != 0;
  return out;
}

// A hoist takes a crate (the crate's place and the hoist's freedom taken at the start) and
// puts it down (its hold on the crate held over all and released at the end): every use of
// `holding` and `free` holds it as a lock, so both may end at once. A lamp lights the room
// while a camera, which does not release the light, films: the light's end is not safe (the
// paper's AUV, lighting a pillar while the other observes it, is this case).
constexpr const char* kDomain = R"(
(define (domain locks)
  (:requirements :durative-actions :negative-preconditions)
  (:predicates (free) (holding) (placed) (lit) (filmed) (dark-needed) (quiet) (rested))
  (:durative-action take :parameters () :duration (= ?duration 1)
    :condition (at start (free))
    :effect (and (at start (not (free))) (at start (holding))))
  (:durative-action put :parameters () :duration (= ?duration 1)
    :condition (over all (holding))
    :effect (and (at end (not (holding))) (at end (free)) (at end (placed))))
  (:durative-action light :parameters () :duration (= ?duration 5)
    :condition ()
    :effect (and (at start (lit)) (at end (not (lit)))))
  (:durative-action film :parameters () :duration (= ?duration 2)
    :condition (over all (lit))
    :effect (at end (filmed)))
  (:durative-action wait-end :parameters () :duration (= ?duration 2)
    :condition (at end (placed))
    :effect (at end (rested)))
  (:durative-action hush :parameters () :duration (= ?duration 1)
    :condition ()
    :effect (at end (quiet)))
  (:durative-action noisy :parameters () :duration (= ?duration 2)
    :condition (at start (not (quiet)))
    :effect (at end (dark-needed))))
)";
constexpr const char* kProblem =
    "(define (problem p) (:domain locks) (:init (free)) (:goal (and (filmed) (placed))))";

TEST(Compression, ActionsThatReleaseOnlyLocksEndAtOnceAndAnEnvelopeDoesNot) {
  const auto safe = safety(kDomain, kProblem);
  EXPECT_TRUE(safe.at("(take)"));  // no end effects at all
  EXPECT_TRUE(safe.at("(put)"));   // releases `holding`, a lock
  EXPECT_TRUE(safe.at("(film)"));  // adds only what nobody needs false
  // `lit` is needed over all by film, which does not release it at its end: another action
  // can use the time between light's start and end.
  EXPECT_FALSE(safe.at("(light)"));
  // An end condition that is not an invariant: it may wait for what others do meanwhile.
  EXPECT_FALSE(safe.at("(wait-end)"));
  // Adds `quiet`, which noisy needs false at its start.
  EXPECT_FALSE(safe.at("(hush)"));
  EXPECT_TRUE(safe.at("(noisy)"));
}

}  // namespace

// Arming an item takes 5 and gives `first` at its end, where it also takes `second` away
// without needing it; following the armed item takes 4 and gives `second` at its end. The
// follow must end after the arming does (start it at 1.001, both done at 5.001): ended at
// once after its start, its `second` would come before the arming's delete.
constexpr const char* kRelayDomain = R"(
(define (domain relay)
  (:requirements :typing :durative-actions)
  (:types item)
  (:predicates (fresh ?i - item) (armed ?i - item) (first ?i - item) (second ?i - item)
               (token ?i - item) (spent ?i - item))
  (:durative-action arm :parameters (?i - item) :duration (= ?duration 5)
    :condition (at start (fresh ?i))
    :effect (and (at start (armed ?i)) (at start (not (fresh ?i)))
                 (at end (not (armed ?i))) (at end (first ?i)) (at end (not (second ?i)))))
  (:durative-action follow :parameters (?i - item) :duration (= ?duration 4)
    :condition (at start (armed ?i))
    :effect (at end (second ?i)))
  (:durative-action mint :parameters (?i - item) :duration (= ?duration 1)
    :condition ()
    :effect (and (at start (not (token ?i))) (at end (token ?i))))
  (:durative-action spend :parameters (?i - item) :duration (= ?duration 1)
    :condition (at start (token ?i))
    :effect (and (at start (not (token ?i))) (at end (spent ?i)))))
)";
constexpr const char* kRelayProblem = R"(
(define (problem three) (:domain relay)
  (:objects a b c - item)
  (:init (fresh a) (fresh b) (fresh c))
  (:goal (and (first a) (second a) (first b) (second b) (first c) (second c)
              (spent a))))
)";

TEST(Compression, AnEndGivingWhatAnotherSnapTakesBlindlyIsNotSafe) {
  const auto safe = safety(kRelayDomain, kRelayProblem);
  // arm's end deletes `second`, which it does not need: follow's end must be free to come
  // after it.
  EXPECT_FALSE(safe.at("(follow a)"));
  // `token` is deleted only by mint's own start and by spend, which needs it: mint's end
  // giving it at once loses nothing.
  EXPECT_TRUE(safe.at("(mint a)"));
  EXPECT_TRUE(safe.at("(spend a)"));
  // POPF's analysis has no such test: the climbs end follow at once, the proof does not.
  const auto asPopf = safety(kRelayDomain, kRelayProblem, planner::detail::CompressionRule::AsPopf);
  EXPECT_TRUE(asPopf.at("(follow a)"));
  EXPECT_TRUE(asPopf.at("(mint a)"));
  EXPECT_FALSE(asPopf.at("(arm a)"));  // its end deletes `armed`, which follow needs
}

TEST(Compression, TheRelayKeepsItsShortestPlanWithCompressionOn) {
  auto d = pddl::parseDomain(kRelayDomain, "relay.pddl");
  auto p = pddl::parseProblem(kRelayProblem, d, "three.pddl");
  planner::PlannerOptions o;
  o.stop.nodeBudget = 100000;
  o.stop.timeLimitSeconds = 30;
  const auto r = planner::plan(d, p, o);
  ASSERT_TRUE(r.plan) << r.reason;
  EXPECT_TRUE(pddl::validate(d, p, *r.plan).valid);
  // Every arming at 0, every follow from 1.001 to 5.001, after its arming's end. With follow
  // ended at once, its `second` came before the arming took it away, and the best plan was
  // 8.002 (a second follow, started before the end of another arming), the space reported
  // exhausted; the climbs still find 8.002 so, the search that proves finds 5.001.
  EXPECT_NEAR(r.makespan, 5.001, 1e-6);
  EXPECT_TRUE(r.exhausted);
}
