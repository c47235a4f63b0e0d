#pragma once
// The mission log: every ping summary, plan, dispatch, feedback and replan with its reason, in
// a SQLite file (one committed transaction per record), for replay and inspection.
#include <sqlite3.h>

#include <string>

namespace ontoplan::sim::detail {

class MissionLog {
 public:
  /// An empty path keeps no log; a log already in the file is replaced (the file holds one
  /// mission). Throws std::runtime_error when the file cannot be opened.
  explicit MissionLog(const std::string& path);
  ~MissionLog();
  MissionLog(const MissionLog&) = delete;
  MissionLog& operator=(const MissionLog&) = delete;

  /// kind: ping, plan, dispatch, success, failure, timeout, cancelled, retreat, waypoint,
  /// replan, goal unreachable, goal readmitted, goals deferred, survey, note, end (one SQLite
  /// transaction, durable on return).
  void event(double time, const std::string& kind, const std::string& vehicle,
             const std::string& detail);

 private:
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
};

}  // namespace ontoplan::sim::detail
