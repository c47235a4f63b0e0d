#pragma once
// Why the mission executor planned again: the kinds, and their names in the log.
#include <optional>
#include <string_view>

namespace ontoplan::sim {

/// Why the executor replanned.
enum class ReplanReason {
  ActionFailed,     // an action failed ("failure")
  ActionTimedOut,   // an action ran past its deadline and was stopped ("timeout")
  PlanInvalidated,  // the rest of the plan no longer runs from what is known ("plan invalidated")
  NewGoals,         // the rest of the plan runs but misses goals now known ("new goals")
  GoalsReadmitted,  // goals left out as unreachable are tried again ("roadmap changed")
  Stuck,            // no step of the plan can start ("stuck")
  PlanDone,         // the plan ended with goals open ("plan done, goals remain")
  SurveyLegDone,    // a survey leg ended with nothing found to inspect ("survey leg done")
};

/// The short name of a reason, as the summary and the mission log write it (in quotes above).
const char* toString(ReplanReason reason);

/// The reason a mission log's `replan` event gives: its detail is the short name, alone or
/// followed by ": " and what happened. Nothing for any other text.
std::optional<ReplanReason> replanReasonOf(std::string_view detail);

}  // namespace ontoplan::sim
