// The default pipeline of search strategies, and lazy best-first search alone.
#include "search_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "lazy_best_first.hpp"

namespace ontoplan::planner::detail {

PlanResult SearchPipeline::finish(PlanStatus noPlan, const std::string& reason) {
  PlanResult r;
  r.status = incumbent_.hasPlan() ? PlanStatus::Solved : noPlan;
  r.reason = reason;
  r.stoppedBy = space_.stoppedBy();
  r.plan = incumbent_.plan();
  r.makespan = incumbent_.makespan();
  r.metric = incumbent_.metric();
  r.invalidPlan = incumbent_.invalidPlan();
  r.stats = space_.stats();
  return r;
}

void SearchPipeline::phase(const char* what) {
  if (!plannerLog().enabled(base::LogLevel::Debug)) return;
  const auto& stats = space_.stats();
  plannerLog().debug(base::formatted(
      "%.3f s: %s (%zu expanded, %zu evaluated)",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - space_.started()).count(),
      what, stats.expanded, stats.evaluated));
}

Outcome SearchPipeline::climbBoth(HillClimbing::PlateauOrder order) {
  Outcome found = HillClimbing(space_, incumbent_, {order, true}).step();
  phase(found == Outcome::Found ? "hill-climbing toward the goals found a plan"
                                : "hill-climbing toward the goals ended");
  // Where it found the first plan, it is what improves it too: the climb on the heuristic
  // alone, slow on such problems, would spend the time the restarts need.
  const bool fallBack = !goalsFoundAPlan_;
  goalsFoundAPlan_ = goalsFoundAPlan_ || found == Outcome::Found;
  if (found != Outcome::Exhausted || !fallBack) return found;
  // After the first plan, the climb on the heuristic alone that found it improves it: by the
  // cheapest achievers, the climb by the earliest took the rest of the time on
  // elevators-2011 2 (27 s, nothing shorter than the first plan).
  if (incumbent_.hasPlan()) return climbAlone(order, aloneAchievers_);
  // Before any plan, where that climb gave up: the same climb with the relaxed plan taking
  // each fact's cheapest achiever rather than its first, which leads to fewer steps and not
  // to the earliest end (elevators-2011: the first achievers' detours made the plateaus); the
  // climbs after it improve the plan it finds as before.
  space_.keepOnlyTheRoot();
  found = HillClimbing(space_, incumbent_, {order, true, 0, 0, AchieverChoice::Cheapest}).step();
  phase(found == Outcome::Found ? "hill-climbing by the cheapest achievers found a plan"
                                : "hill-climbing by the cheapest achievers ended");
  goalsFoundAPlan_ = found == Outcome::Found;
  if (found != Outcome::Exhausted) return found;
  // Where that gives up too, the climbs on the heuristic alone, each until one finds a plan:
  // by the cheapest achievers (elevators-2011 5, 6 and 8: first plans at 10 to 19 s, where the
  // climbs before it found none in 30 s), giving up at a plateau of kCheapestPlateauLimit
  // evaluations so that the others still get their turn; by the earliest; by the first fired
  // (rovers-2002 20: the tie-break by difficulty, which gained elevators, left every climb
  // before it on a plateau).
  for (const auto achievers :
       {AchieverChoice::Cheapest, AchieverChoice::Earliest, AchieverChoice::FirstFired}) {
    found = climbAlone(order, achievers);
    if (found == Outcome::Found) {
      aloneFoundAPlan_ = true;
      aloneAchievers_ = achievers;
    }
    if (found != Outcome::Exhausted) return found;
  }
  return found;
}

Outcome SearchPipeline::climbAlone(HillClimbing::PlateauOrder order, AchieverChoice achievers) {
  // The climb by the earliest achievers goes on in the space the climbs before it left (as
  // it always has); the others start afresh from the root.
  if (achievers != AchieverChoice::Earliest) space_.keepOnlyTheRoot();
  const Outcome found =
      HillClimbing(space_, incumbent_, {order, false, 0, 0, achievers, plateauLimit(achievers)})
          .step();
  static constexpr const char* kFound[] = {
      "hill-climbing found a plan", "hill-climbing alone by the first fired found a plan",
      "hill-climbing alone by the cheapest achievers found a plan"};
  static constexpr const char* kEnded[] = {"hill-climbing ended",
                                           "hill-climbing alone by the first fired ended",
                                           "hill-climbing alone by the cheapest achievers ended"};
  const auto k = static_cast<std::size_t>(achievers);
  phase(found == Outcome::Found ? kFound[k] : kEnded[k]);
  return found;
}

PlanResult SearchPipeline::run() {
  using Order = HillClimbing::PlateauOrder;
  space_.begin();
  // A dead end by goal order with ends at once as POPF's analysis has it may be none with
  // the actions ended so that loses no plan: those decide before the root is called one.
  std::size_t rootByGoalOrder = space_.stats().goalOrderDeadEnds;
  if (std::isinf(space_.nodes()[0].h) && rootByGoalOrder > 0 && space_.compression() &&
      space_.tightenCompression())
    rootByGoalOrder = space_.stats().goalOrderDeadEnds - rootByGoalOrder;
  if (std::isinf(space_.nodes()[0].h)) {
    // Only the root has been evaluated (again, where the compression was tightened): a
    // dead end by goal order is the root's.
    if (rootByGoalOrder > 0)
      return finish(PlanStatus::Unsolvable,
                    "the goals that no action deletes cannot all be reached: in whichever "
                    "order they become true, one of them needs a condition that a goal "
                    "reached before it rules out for ever");
    return finish(PlanStatus::Unsolvable,
                  "the goals cannot be reached even in the relaxed planning graph (deletes "
                  "ignored, except that an action whose start consumes a condition nothing "
                  "restores runs once)");
  }
  const bool improve = !options_.firstPlanOnly;
  Outcome o = options_.hillClimbing ? climbBoth(Order::Newest) : Outcome::Exhausted;
  if (o == Outcome::Stopped) return stopped();
  // Where every climb gave up with compression-safe actions ended at once, the same climbs
  // choosing when each ends (rovers-2002 20: the climb by the first-fired achievers finds the
  // first plan so, and none does compressed); the search goes on as the one that found it.
  if (options_.hillClimbing && !incumbent_.hasPlan() && space_.compression()) {
    space_.keepOnlyTheRoot();
    space_.setCompression(false);
    o = climbBoth(Order::Newest);
    if (o == Outcome::Stopped) return stopped();
    space_.setCompression(!incumbent_.hasPlan());
  }
  // The newest-first plateau order finds plans fast, and wanders; climbing again with the
  // earliest relaxed end first, under the best makespan so far, usually finds a shorter one;
  // again while it does.
  for (o = Outcome::Found; incumbent_.hasPlan() && improve && o == Outcome::Found;) {
    o = climbBoth(Order::Estimate);
    if (o == Outcome::Stopped) return stopped();
  }
  // Then, where a climb found a plan, rounds while time remains: restarts (toward the goals
  // where that climb found one), the climb on the heuristic alone, and a slice of lazy best-first
  // search twice as long as the last (the restarts improve large problems, the systematic search
  // small ones, and neither knows beforehand which this is).
  std::size_t slice = 0;
  for (;;) {
    // Restarts toward the goals, each taking now and then another goal than the one the
    // relaxed graph reaches first, under the best makespan, until kRestartMisses in a row find
    // nothing better. Every other restart keeps a prefix of the best plan (of a length drawn
    // from the restart's number) and climbs from its end: on large problems, where a climb
    // from the start takes seconds, that gives more tries at the part of the plan that makes
    // it long. From the second round on they go on, past those misses, until they have
    // generated as many nodes as the last slice of best-first search did: the slices double,
    // and on large problems, where the restarts are what improves, they would otherwise take
    // nearly all the time. Where only the climb on the heuristic alone found a plan, the
    // restarts are of that climb instead, each ordering the states of equal heuristic on its
    // plateaus by its seed (rovers-2002 5: the climb toward the goals gives up at once, and
    // best-first slices under the first plan's makespan found nothing shorter in 20 s), by
    // the achievers that climb took (by the cheapest, elevators-2011 2: 706.016 -> 474.011
    // in 60 s, where before nothing shorter was found).
    const std::size_t generatedBefore = space_.stats().generated;
    auto restartsGoOn = [&](std::uint64_t misses) {
      return misses < kRestartMisses || space_.stats().generated - generatedBefore < slice;
    };
    const bool climbFoundAPlan = goalsFoundAPlan_ || aloneFoundAPlan_;
    for (std::uint64_t misses = 0; climbFoundAPlan && improve && restartsGoOn(misses);
         ++restartSeed_) {
      const std::uint64_t seed = restartSeed_;
      const auto depth = static_cast<std::uint32_t>(incumbent_.path().size() - 1);
      const std::uint32_t keep =
          seed % 2 == 1 ? 0
                        : static_cast<std::uint32_t>((seed * 0x9e3779b97f4a7c15ull >> 33) %
                                                     std::max<std::uint32_t>(depth, 1));
      const std::int64_t from = space_.restorePath(incumbent_.path(), keep);
      o = HillClimbing(space_, incumbent_,
                       {Order::Estimate, goalsFoundAPlan_, from, seed, aloneAchievers_,
                        plateauLimit(aloneAchievers_)})
              .step();
      if (o == Outcome::Stopped) return stopped();
      misses = o == Outcome::Found ? 0 : misses + 1;
    }
    phase("restarts toward the goals ended");
    // Then the climb on the heuristic alone, which the climbs after the first plan left out
    // there: on some problems it is what finds the shorter plan (DriverlogShift).
    for (o = Outcome::Found; goalsFoundAPlan_ && improve && o == Outcome::Found;) {
      space_.keepOnlyTheRoot();
      o = HillClimbing(space_, incumbent_, {Order::Estimate, false}).step();
      phase(o == Outcome::Found ? "hill-climbing found a plan" : "hill-climbing ended");
      if (o == Outcome::Stopped) return stopped();
    }
    if (incumbent_.hasPlan() && !improve) break;
    const bool rounds = climbFoundAPlan && incumbent_.hasPlan() && improve;
    if (rounds) slice = slice == 0 ? kFirstSlice : 2 * slice;
    LazyBestFirst lazy(space_, incumbent_, {improve, false, rounds ? slice : 0});
    o = lazy.step();
    phase(o == Outcome::Paused ? "greedy best-first paused" : "greedy best-first ended");
    if (o == Outcome::Paused) continue;
    if (o == Outcome::Stopped) return stopped();
    // Exhausted with the ends at once that POPF's analysis allows, which can lose plans (an
    // end giving what another snap deletes without needing it, ended before that delete):
    // the same search again from the root, ending at once only what loses no plan, under the
    // best plan so far. Its exhaustion is what the result claims.
    bool merged = lazy.mergedTimedStates();
    if (o == Outcome::Exhausted && space_.compression() && space_.tightenCompression()) {
      LazyBestFirst again(space_, incumbent_, {improve, false, 0});
      o = again.step();
      phase("greedy best-first, ending at once only what loses no plan, ended");
      if (o == Outcome::Stopped) return stopped();
      merged = again.mergedTimedStates();
    }
    if (!incumbent_.hasPlan() && merged) {
      // No plan, but states with actions in progress were merged by their facts alone: only
      // an exact search, which keeps them apart, can prove that none exists.
      o = LazyBestFirst(space_, incumbent_, {false, true}).step();
      phase("exact best-first ended");
      if (o == Outcome::Stopped)
        return finish(space_.stopStatus(),
                      space_.stopReason() +
                          " (no plan in the search merging states by their facts; the exact "
                          "search, which would prove that none exists, did not finish)");
    }
    if (!incumbent_.hasPlan())
      return finish(PlanStatus::Unsolvable, "search space exhausted: no plan exists");
    if (o == Outcome::Found) return finish(PlanStatus::Solved, "");
    break;
  }
  PlanResult r = finish(PlanStatus::Solved, "");
  r.exhausted = improve;
  return r;
}

}  // namespace ontoplan::planner::detail
