#pragma once
// A tiny propositional temporal planning task (no objects, no fluents), the kind a brute-force
// planner can search exhaustively: a handful of propositions and durative actions with random
// at-start, over-all and at-end conditions and effects. Required concurrency arises by itself
// (an action whose end needs what another's start gives and its end takes away).
#include <cstdint>
#include <string>
#include <vector>

namespace ontoplan::oracle {

/// Propositions are bits 0..n-1 of a mask.
using Facts = std::uint32_t;

/// One durative action: conditions and effects as masks, its duration in [minDuration,
/// maxDuration] (equal: a fixed duration).
struct TinyAction {
  std::string name;
  Facts startPre = 0, startNegPre = 0, overAll = 0, overAllNeg = 0, endPre = 0, endNegPre = 0;
  Facts startAdd = 0, startDel = 0, endAdd = 0, endDel = 0;
  int minDuration = 1, maxDuration = 1;
};

struct TinyTask {
  int propositions = 0;
  std::vector<TinyAction> actions;
  Facts init = 0, goal = 0;
  bool negativeConditions() const;
  bool durationInequalities() const;
};

/// A task drawn from `seed` (the same seed gives the same task): 2 to 6 propositions, 2 to 4
/// actions, integer durations 1 to 10, one action in four with a duration range, negative
/// conditions now and then, a goal of one to three propositions not all true at first.
TinyTask randomTinyTask(std::uint64_t seed);

/// The task as PDDL2.1 text.
std::string domainText(const TinyTask& task);
std::string problemText(const TinyTask& task);

}  // namespace ontoplan::oracle
