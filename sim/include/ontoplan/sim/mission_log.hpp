#pragma once
// Reading a mission log back (the SQLite file `ontoplan mission --log` writes): its events in
// the order they happened, to replay and inspect a mission afterwards.
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/sim/replan_reason.hpp"

namespace ontoplan::sim {

/// One row of the log: mission time (s), what happened (ping, plan, dispatch, success,
/// failure, timeout, cancelled, replan, goal unreachable, goals deferred, survey, end), the
/// vehicle it concerns (or empty) and the details.
struct LoggedEvent {
  long long sequence = 0;
  double time = 0;
  std::string kind, vehicle, detail;
  /// Of a `replan` event whose detail names a known reason.
  std::optional<ReplanReason> replanReason;
};

/// The kinds of event a mission logs (LoggedEvent::kind).
inline const std::vector<std::string>& missionEventKinds() {
  static const std::vector<std::string> kinds = {"ping",
                                                 "plan",
                                                 "dispatch",
                                                 "success",
                                                 "failure",
                                                 "timeout",
                                                 "cancelled",
                                                 "retreat",
                                                 "waypoint",
                                                 "replan",
                                                 "goal unreachable",
                                                 "goals deferred",
                                                 "goal readmitted",
                                                 "survey",
                                                 "note",
                                                 "end"};
  return kinds;
}

/// Every event of the log at `path`, in order. Throws std::runtime_error when the file cannot
/// be read as a mission log.
std::vector<LoggedEvent> readMissionLog(const std::string& path);

}  // namespace ontoplan::sim
