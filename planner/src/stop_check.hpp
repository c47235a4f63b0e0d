#pragma once
// The stop conditions of one planning call (time, node budget, memory, the caller's own
// conditions), cheap enough to ask often: grounding and search ask the same one (internal to
// planner/).
#include <chrono>
#include <cstddef>
#include <string>

#include "ontoplan/planner/planner.hpp"

namespace ontoplan::planner::detail {

class StopCheck {
 public:
  StopCheck(const StopConditions& stop, std::chrono::steady_clock::time_point started)
      : stop_(&stop), started_(started) {}

  /// Whether a condition holds now: `generated` counts toward the node budget, `heldBytes` is
  /// the caller's own count of what it holds (the process's resident memory is read too,
  /// every few milliseconds, on Linux). Then status() and reason() say which.
  bool reached(std::size_t generated, std::size_t heldBytes);
  PlanStatus status() const { return status_; }
  const std::string& reason() const { return reason_; }
  /// The larger of the caller's count and the resident memory last read.
  std::size_t bytes(std::size_t heldBytes) const { return std::max(heldBytes, resident_); }
  double elapsedSeconds() const;

 private:
  const StopConditions* stop_;
  std::chrono::steady_clock::time_point started_, lastRead_{}, lastAsked_{};
  std::size_t resident_ = 0;
  PlanStatus status_ = PlanStatus::TimeLimit;
  std::string reason_;
};

}  // namespace ontoplan::planner::detail
