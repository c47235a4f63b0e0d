#pragma once
// The temporal relaxed planning graph heuristic: deletes ignored, each snap at the earliest
// time its conditions allow, ends a duration after their starts, numeric conditions met by
// the relaxed sum of updates (internal to planner/).
#include <cstdint>
#include <optional>
#include <vector>

#include "event_queue.hpp"
#include "ontoplan/planner/task.hpp"
#include "search_node.hpp"

namespace ontoplan::planner::detail {

/// A linear form c0 + sum(c_i * f_i), for relaxed numeric reasoning.
struct Linear {
  double constant = 0;
  std::vector<std::pair<FluentId, double>> terms;
};
std::optional<Linear> linearize(const NumExpr& e);

/// Appends to `out` the goal facts (isGoal[f]) true in the state that the end of an action
/// open in it deletes and does not add again, each once (`mark`, all 0 on entry, is set for
/// each and left so). That end must come before the plan ends, so such a goal is not reached
/// yet: it holds at the end only if a snap adds it again.
void goalsUndoneByOpenEnds(const Task& task, const State& state, const std::vector<char>& isGoal,
                           std::vector<char>& mark, std::vector<FactId>& out);

/// Which snap the relaxed plan takes as a fact's achiever.
enum class AchieverChoice : std::uint8_t {
  /// The first to reach it; among those reaching it as early, the one whose conditions were
  /// reached earliest in sum (difficulty).
  Earliest,
  /// The first to reach it, in the order the graph fires snaps (no tie-break).
  FirstFired,
  /// The one of lowest cost (the snaps it takes, counted as the additive heuristic counts
  /// them) among those that reach it while the graph runs (see factCost_).
  Cheapest,
};

struct RpgResult {
  double h = kInfinity;  // snaps in the relaxed plan (infinite: goals unreachable)
  double estimate = 0;   // earliest time the relaxed plan reaches the goals
  std::vector<HelpfulSnap> helpful;
  /// The relaxed plan's snaps in the order of their relaxed times.
  std::vector<HelpfulSnap> relaxedPlan;
  /// The part of the relaxed plan that reaches the goal the graph reaches first (with
  /// everything that part needs), in the order of relaxed times; only when asked for.
  std::vector<HelpfulSnap> firstGoalPlan;
};

class TemporalRpg {
 public:
  TemporalRpg(const Task& task, double separation);

  /// `factTimes[f]`: when true fact f became available (the time of the step that made it
  /// true, plus the separation; 0 for initial facts). `openStarts[i]`: the start time of
  /// state.open[i]. `firstGoalFirst`: extract the goal the graph reaches first (or, with
  /// `goalRank` k, the (k+1)-th it reaches) before the others, and return its part
  /// (RpgResult::firstGoalPlan).
  /// `achievers`: which snap the relaxed plan takes as each fact's achiever.
  /// `repairDeletedGoals`: a goal true in the state that a snap of the relaxed plan deletes
  /// (and does not add again) is given again by the first snap the graph saw re-adding it,
  /// with what that snap needs (repairDeletedGoals()).
  RpgResult evaluate(const State& state, const std::vector<double>& factTimes,
                     const std::vector<double>& openStarts, bool firstGoalFirst = false,
                     unsigned goalRank = 0, AchieverChoice achievers = AchieverChoice::Earliest,
                     bool repairDeletedGoals = false);

  /// The shortest duration the action may take in a state with these values.
  double minDuration(std::uint32_t action, const std::vector<double>& values) const;
  /// The longest duration the action may take when it does not depend on the state.
  static double maxDuration(const GroundAction& a);

 private:
  struct Snap {
    /// Conditions in the refined relaxation (a start also waits for the invariants it does
    /// not give itself) and in the plain one (invariants are the end's).
    std::vector<FactId> pre, plainPre;
    std::vector<std::uint32_t> numPre, plainNumPre;
    std::vector<FactId> add;
    const std::vector<NumEffect>* numeric = nullptr;
  };
  /// Who waits for what, laid out flat for the inner loop, in one relaxation: the snaps that
  /// fact f releases are factUserList[factUserBegin[f] .. factUserBegin[f + 1]).
  struct Wiring {
    std::vector<std::uint32_t> factUserBegin, factUserList, initialPending;
    std::vector<std::vector<std::uint32_t>> conditionUsers;
  };
  const std::vector<FactId>& pre(std::uint32_t s) const {
    return refined_ ? snaps_[s].pre : snaps_[s].plainPre;
  }
  const std::vector<std::uint32_t>& numPre(std::uint32_t s) const {
    return refined_ ? snaps_[s].numPre : snaps_[s].plainNumPre;
  }
  /// After a refined pass: a start had its at-start conditions and waited for an invariant.
  bool waitedForAnInvariant() const;
  /// One run of the graph: with the enclosures of incompatible_ refused (refined_) or not.
  RpgResult pass(const State& state, const std::vector<double>& factTimes,
                 const std::vector<double>& openStarts, bool firstGoalFirst, unsigned goalRank);
  bool satisfied(std::uint32_t condition) const;
  void fire(std::uint32_t snap, double t, const std::vector<double>& values);
  /// A start whose conditions are all reached: fires it, unless an invariant it needs has
  /// so far only achievers it cannot run inside (see incompatible_); then it waits.
  void ready(std::uint32_t snap, double t, const State& state);
  /// Whether fact p, true in the state, is held there by an open action that start snap s
  /// cannot run inside (the action's end deletes p): s cannot use it, and needs another
  /// achiever (a vehicle cannot observe by its own light when observing moves it).
  bool heldByIncompatible(FactId p, std::uint32_t s, const State& state) const;
  void push(double t, std::uint32_t code);
  /// Whether the end of action a, due at t and waiting for nothing else, would add no fact
  /// sooner (or, cheapest(), at a lower cost) than it is already reached, and do nothing else
  /// when it fires (no numeric effect, no watched fact): its event can be left out of the queue.
  bool reachesNothing(std::uint32_t a, double t) const;
  /// How hard snap s was to reach, as FF measures it: the sum of the times the graph reached
  /// its conditions, those true in the state counting 0 (an end's include its start's, unless
  /// the action is open in the state). A fact of the state has the time it became true, which
  /// would make a match lit a while ago harder than one not lit yet.
  /// Of two achievers that reach a fact at the same time, the relaxed plan takes the easier:
  /// a lift that boards a passenger keeps counting up from the count it has, rather than a
  /// count that only a passenger's leaving can give back.
  double difficulty(std::uint32_t s) const;
  /// The snaps that reaching snap s takes: 1 plus the costs of its conditions (an end's
  /// include its start's, unless the action is open in the state); a fact of the state or of
  /// a timed literal costs 0, any other fact its achiever's cost (so does a fact of the state
  /// that a snap re-adds before the time it became true: to be mended, it should stay 0).
  double snapCost(std::uint32_t s) const;
  /// Gives the ends skipped so far the time they would have fired at, those whose event
  /// would have been taken before `last` (the queue's order), as the relaxed plan's order
  /// reads it; forgets them.
  void settleSkipped(std::pair<double, std::uint32_t> last);
  void addToPlan(std::uint32_t snap, const State& state);
  void needFact(FactId f, const State& state);
  /// Goal fact f for the relaxed plan: its achiever, or, where the state's truth of it does
  /// not last (threatened_), the snap that gives it again.
  void needGoal(FactId f, const State& state);
  /// Marks the goals true in the state that the end of an action open in it deletes (and does
  /// not add again): that end must come before the plan ends, so they hold at the end only if
  /// a snap adds them again. The state's truth serves the conditions that need them, not the
  /// goal: a goal reached by ending an action before the one that undoes it ends (Cushing:
  /// target2 reached at 4.001, deleted at 5 by the end of the action it needed) would
  /// otherwise count as done, and the climbs took such states and repaired them later (8.002
  /// where 5.002 is the shortest).
  void markThreatenedGoals(const State& state);
  /// Where the relaxed plan deletes a goal that holds in the state (a driver at his goal
  /// boards the truck the plan drives away), the plan as extracted counts that goal as done,
  /// and every state on the way to undoing and redoing it looks no better than the one before:
  /// a plateau as long as the detour (IPC driver-log-2014 3: the climbs gave up at h 10).
  /// Adds, for each such goal, the first snap the graph saw adding it again (reAdder_) and
  /// what that snap needs, running the graph on (`run`, given a condition to go on while)
  /// until each has one or nothing is left to fire; a goal with none is left as it was.
  template <typename Run>
  void repairDeletedGoals(const State& state, Run& run) {
    std::vector<FactId> deleted;
    for (std::size_t k = 0; k < plan_.size();) {
      deleted.clear();
      for (; k < plan_.size(); ++k) {  // the snaps added so far, a repair's among them
        const std::uint32_t s = plan_[k];
        const auto& action = task_.actions[s / 2];
        const EffectSet& effects = s % 2 == 0 ? action.startEffects : action.endEffects;
        for (auto f : effects.del)
          if (heldGoal_[f] == 1 && !effects.adds(f)) {
            heldGoal_[f] = 2;  // once per goal
            deleted.push_back(f);
          }
      }
      run([&] {
        for (auto f : deleted)
          if (reAdder_[f] < 0) return true;
        return false;
      });
      for (auto f : deleted)
        if (reAdder_[f] >= 0) addToPlan(static_cast<std::uint32_t>(reAdder_[f]), state);
    }
  }
  /// Snap s (or, s = -2, a timed literal) at time t adds threatened goal f.
  void reachAgain(FactId f, std::int64_t s, double t, double cost);
  void needCondition(std::uint32_t c, const State& state);
  /// Adds to the relaxed plan the updates that give condition c `missing` more (the first
  /// reached that covers the rest, else the largest; and, `repeat`, the best repeatable one as
  /// often as still needed).
  void cover(std::uint32_t c, double missing, const State& state, bool repeat);
  /// A condition on one fluent read as a bound: direction * fluent >= threshold.
  struct Bound {
    FluentId fluent;
    int direction;
    double threshold;
  };
  /// Condition c as a bound, read from linear_[c] (kept in bound_).
  std::optional<Bound> boundOf(std::uint32_t c) const;
  /// Deletes are ignored, and so are the updates that take from a fluent: a rover's moves
  /// each find the energy the first move found. Where the relaxed plan's snaps take more from
  /// a fluent than the state has for the bounds they need (whichever of them comes last, the
  /// others' takings come first), adds the updates that make up the shortfall (a recharge,
  /// with what it needs), as for a condition that does not hold; not where an update that
  /// helps can begin in the state (canStartNow).
  void coverConsumption(const State& state);
  /// Whether an update that helps condition c is under way or has its at-start conditions
  /// in the state.
  bool canStartNow(std::uint32_t c, const State& state) const;
  /// Whether applying the updates seen so far again and again could meet condition c.
  bool satisfiableByRepeating(std::uint32_t c) const;
  /// How far condition c is from holding in the state (positive: missing), and the help
  /// one update of fluent f by `amount` gives.
  double deficit(std::uint32_t c, const std::vector<double>& values) const;
  double benefit(std::uint32_t c, FluentId f, double amount) const;

  const Task& task_;
  double eps_;
  std::vector<Snap> snaps_;  // 2a: start (or the instantaneous action), 2a+1: end
  // The adds of snap s, laid out flat: addList_[addBegin_[s] .. addBegin_[s + 1]).
  std::vector<std::uint32_t> addBegin_, addList_;
  std::vector<char> durative_, hasNumeric_;
  /// Per action: a durative action whose end has no numeric effect, adds no watched fact
  /// and has no incompatible enclosures (its firing only adds facts).
  std::vector<char> plainEnd_;
  Wiring refinedWiring_, plainWiring_;
  // Enclosures the relaxation must not use: start snap of B -> actions A whose start adds
  // an over-all condition of B but whose invariant B's own effects delete (the vehicle that
  // keeps a light on by staying at a waypoint cannot also observe from it, since observing
  // moves it). For B's watched invariants (watchedOf_), achievers are recorded per fact
  // and B takes the first one it can run inside.
  std::vector<std::vector<std::uint32_t>> incompatible_, watchedOf_;
  std::vector<char> watched_;
  std::vector<std::vector<std::uint32_t>> achievers_, waiting_;
  std::vector<std::vector<std::pair<FactId, std::uint32_t>>> support_;
  std::vector<std::uint32_t> unresolved_, touchedFacts_, touchedSnaps_;
  std::vector<std::vector<std::uint32_t>> fluentConditions_;
  std::vector<std::optional<Linear>> linear_;
  std::vector<std::optional<Bound>> bound_;  // per condition: boundOf, computed once
  std::vector<double> constantMinDuration_;
  std::vector<double> envelopeDelay_, delay_;
  std::vector<std::vector<FactId>> envelopeProducts_;  // what the enclosed actions achieve
  std::vector<char> isGoal_;
  /// Per action: it can start at most once in any plan (its start deletes one of its start
  /// conditions that nothing adds), so its updates cannot be repeated to meet a condition.
  std::vector<char> oneShot_;
  /// Large enough that real times (under ~115 days) are the remainder: real = fmod(t, delay).
  static constexpr double kEnvelopeDelay = 1e7;  // NaN when it depends on the state

  // Scratch of one evaluation.
  bool refined_ = true;   // this pass refuses the enclosures of incompatible_
  bool blocked_ = false;  // and a start waited for an achiever it could run inside
  std::vector<double> factTime_, conditionTime_, snapTime_, hi_, lo_;
  std::vector<std::int64_t> factAchiever_;
  /// This evaluation's choice. With Cheapest, a fact's achiever is replaced by any later one
  /// of lower cost. The first to reach a fact can be a long way round: on IPC elevators-2011
  /// 5, when a lift left a passenger's floor, the passenger's earliest way on ran through two
  /// other lifts and the count rose from 48 to 61; the climbs were lost on plateaus of such
  /// jumps (4 of 20 solved in 60 s). Counted so, the relaxed plan leads to the fewest steps and
  /// not to the earliest end: searching by it alone, the best plans in 10 s on the AUV set were
  /// 16% longer (geometric mean), so it serves to find a first plan where the climb by the
  /// earliest achievers gives up (SearchPipeline::climbBoth). Otherwise a fact reached as
  /// early by two snaps keeps the one of lower difficulty, unless this is FirstFired.
  AchieverChoice achieverChoice_ = AchieverChoice::Earliest;
  bool cheapest() const { return achieverChoice_ == AchieverChoice::Cheapest; }
  std::vector<double> factCost_, snapCost_;
  /// Per fluent, the snaps that changed it in the relaxed graph and by how much.
  std::vector<std::vector<std::pair<std::uint32_t, double>>> fluentContributors_;
  std::vector<std::vector<std::uint32_t>> conditionAchievers_;
  std::size_t repeats_ = 0;  // extra applications numeric conditions need
  std::vector<std::uint32_t> pending_;
  /// Per fact: 1 a goal of the state that an open end deletes, not yet added again in this
  /// pass; 2 added again (at againTime_, by againAchiever_: a snap, -2 a timed literal, -1
  /// none yet); 0 otherwise. threatened_ lists the facts marked.
  std::vector<char> threat_;
  std::vector<FactId> threatened_;
  std::vector<std::int64_t> againAchiever_;
  std::vector<double> againTime_, againCost_;
  /// With repairDeletedGoals: per fact, 1 a goal true in the state and not threatened
  /// (heldGoals_ lists them); reAdder_ the first snap of this pass that adds it again (-1).
  bool repairGoals_ = false;
  std::vector<char> heldGoal_;
  std::vector<FactId> heldGoals_;
  std::vector<std::int64_t> reAdder_;
  std::vector<char> factDone_, conditionDone_, inPlan_, isOpen_;
  EventQueue events_;
  /// Ends left out of the queue because firing them would change nothing but their own
  /// time (reachesNothing): their (time, code), settled by settleSkipped.
  std::vector<std::pair<double, std::uint32_t>> skipped_;
  std::vector<std::uint32_t> plan_;
  std::size_t openLeft_ = 0;
  double estimate_ = 0;
};

}  // namespace ontoplan::planner::detail
