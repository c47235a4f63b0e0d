// The names of the replanning reasons.
#include "ontoplan/sim/replan_reason.hpp"

#include <array>

namespace ontoplan::sim {

namespace {

constexpr std::array kAllReasons = {ReplanReason::ActionFailed,    ReplanReason::ActionTimedOut,
                                    ReplanReason::PlanInvalidated, ReplanReason::NewGoals,
                                    ReplanReason::GoalsReadmitted, ReplanReason::Stuck,
                                    ReplanReason::PlanDone,        ReplanReason::SurveyLegDone};

}  // namespace

const char* toString(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::ActionFailed:
      return "failure";
    case ReplanReason::ActionTimedOut:
      return "timeout";
    case ReplanReason::PlanInvalidated:
      return "plan invalidated";
    case ReplanReason::NewGoals:
      return "new goals";
    case ReplanReason::GoalsReadmitted:
      return "roadmap changed";
    case ReplanReason::Stuck:
      return "stuck";
    case ReplanReason::PlanDone:
      return "plan done, goals remain";
    case ReplanReason::SurveyLegDone:
      return "survey leg done";
  }
  return "?";
}

std::optional<ReplanReason> replanReasonOf(std::string_view detail) {
  for (const auto reason : kAllReasons) {
    const std::string_view name = toString(reason);
    if (detail == name ||
        (detail.starts_with(name) && detail.substr(name.size()).starts_with(": ")))
      return reason;
  }
  return std::nullopt;
}

}  // namespace ontoplan::sim
