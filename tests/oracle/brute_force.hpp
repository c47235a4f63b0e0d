#pragma once
// A brute-force temporal planner and plan checker for tiny tasks, written apart from the
// planner and the validator so that it can judge both: breadth-first over sequences of
// happenings (each one to a few snap actions that do not interfere), every happening at least
// the separation after the one before, durations and orderings kept in a Simple Temporal
// Network. Two search states are the same when their facts, open actions, instances used and
// the network's distances between the current time and the open actions' starts are: nothing
// else of the past can constrain the future. So, within its bounds, it finds a plan whenever
// one exists (PDDL2.1's semantics, without two overlapping instances of one action, as the
// planner); the shortest in happenings.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tiny_task.hpp"

namespace ontoplan::oracle {

struct OracleStep {
  int action = 0;
  double start = 0, duration = 0;
};

struct OracleLimits {
  int maxHappenings = 8;
  int maxSnapsPerHappening = 2;
  int maxInstancesPerAction = 2;
  double separation = 0.001;
  std::size_t maxStates = 2'000'000;
};

struct OracleResult {
  std::optional<std::vector<OracleStep>> plan;
  /// Every state within the limits was visited (no plan: none within maxHappenings).
  bool complete = false;
  std::size_t states = 0;
};

OracleResult bruteForce(const TinyTask& task, const OracleLimits& limits = {});

/// Whether a plan is valid, by the oracle's own reading of PDDL2.1 (happenings: events within
/// tolerance/10 of the first; snap conditions before, no interference within a happening,
/// invariants on the open interval, durations within the tolerance, the goal at the end).
/// `why` says what failed.
bool oracleAccepts(const TinyTask& task, const std::vector<OracleStep>& plan, double tolerance,
                   std::string* why = nullptr);

}  // namespace ontoplan::oracle
