#include "stop_check.hpp"

#include "ontoplan/base/memory.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::planner::detail {

double StopCheck::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

bool StopCheck::reached(std::size_t generated, std::size_t heldBytes) {
  const auto now = std::chrono::steady_clock::now();
  // The caller's conditions, at most every millisecond (one may read a database), and on the
  // first call so that a condition already true stops before any work.
  if (!stop_->conditions.empty() && (lastAsked_ == std::chrono::steady_clock::time_point{} ||
                                     now - lastAsked_ > std::chrono::milliseconds(1))) {
    lastAsked_ = now;
    for (const auto& condition : stop_->conditions)
      if (auto why = condition()) {
        status_ = why->status;
        reason_ = std::move(why->message);
        return true;
      }
  }
  if (stop_->timeLimitSeconds > 0 &&
      std::chrono::duration<double>(now - started_).count() > stop_->timeLimitSeconds) {
    status_ = PlanStatus::TimeLimit;
    reason_ = "time limit of " + pddl::formatNumber(stop_->timeLimitSeconds) + " s reached";
    return true;
  }
  if (stop_->nodeBudget > 0 && generated >= stop_->nodeBudget) {
    status_ = PlanStatus::NodeBudget;
    reason_ = "node budget of " + std::to_string(stop_->nodeBudget) + " reached";
    return true;
  }
  if (stop_->memoryLimitMB == 0) return false;
  // What the process really holds (Linux), read now and then; else the caller's own count.
  if (now - lastRead_ > std::chrono::milliseconds(5)) {
    lastRead_ = now;
    resident_ = base::residentBytes();
  }
  if (bytes(heldBytes) / (1024 * 1024) >= stop_->memoryLimitMB) {
    status_ = PlanStatus::MemoryLimit;
    reason_ = "memory limit of " + std::to_string(stop_->memoryLimitMB) + " MB reached";
    return true;
  }
  return false;
}

}  // namespace ontoplan::planner::detail

namespace ontoplan::planner {

StopCondition whenSet(const std::atomic<bool>& flag, std::string message) {
  return [&flag, message = std::move(message)]() -> std::optional<StopReason> {
    if (!flag.load(std::memory_order_relaxed)) return std::nullopt;
    return StopReason{PlanStatus::Cancelled, message};
  };
}

StopCondition whenChanged(std::function<std::uint64_t()> revision, std::string what) {
  const std::uint64_t start = revision();
  return [revision = std::move(revision), start,
          what = std::move(what)]() -> std::optional<StopReason> {
    if (revision() == start) return std::nullopt;
    return StopReason{PlanStatus::Cancelled, what + " changed under the plan"};
  };
}

}  // namespace ontoplan::planner
