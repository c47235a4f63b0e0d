// Reading a mission log back.
#include <sqlite3.h>

#include <memory>
#include <stdexcept>

#include "ontoplan/sim/mission_log.hpp"

namespace ontoplan::sim {

std::vector<LoggedEvent> readMissionLog(const std::string& path) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string message = raw ? sqlite3_errmsg(raw) : "out of memory";
    sqlite3_close(raw);
    throw std::runtime_error(path + ": cannot open the mission log: " + message);
  }
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db(raw, sqlite3_close);
  sqlite3_stmt* rawQuery = nullptr;
  if (sqlite3_prepare_v2(db.get(),
                         "SELECT seq, time, kind, coalesce(vehicle, ''), coalesce(detail, '') "
                         "FROM events ORDER BY seq",
                         -1, &rawQuery, nullptr) != SQLITE_OK)
    throw std::runtime_error(path + ": not a mission log (" + sqlite3_errmsg(db.get()) + ")");
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> query(rawQuery, sqlite3_finalize);
  std::vector<LoggedEvent> events;
  const auto text = [&](int column) {
    const auto* p = sqlite3_column_text(query.get(), column);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  };
  int status;
  while ((status = sqlite3_step(query.get())) == SQLITE_ROW) {
    events.push_back({sqlite3_column_int64(query.get(), 0), sqlite3_column_double(query.get(), 1),
                      text(2), text(3), text(4), std::nullopt});
    if (events.back().kind == "replan") events.back().replanReason = replanReasonOf(text(4));
  }
  if (status != SQLITE_DONE)
    throw std::runtime_error(path + ": reading the mission log: " + sqlite3_errmsg(db.get()));
  return events;
}

}  // namespace ontoplan::sim
