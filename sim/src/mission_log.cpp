// SQLite mission log.
#include "mission_log.hpp"

#include <stdexcept>

namespace ontoplan::sim::detail {

MissionLog::MissionLog(const std::string& path) {
  if (path.empty()) return;
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path + ": cannot open the mission log: " + message);
  }
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");
  exec(
      "CREATE TABLE IF NOT EXISTS events(seq INTEGER PRIMARY KEY, time REAL NOT NULL, "
      "kind TEXT NOT NULL, vehicle TEXT, detail TEXT)");
  exec("DELETE FROM events");  // the log of this mission alone, as --svg is its picture alone
  if (sqlite3_prepare_v2(db_, "INSERT INTO events(time, kind, vehicle, detail) VALUES(?,?,?,?)", -1,
                         &insert_, nullptr) != SQLITE_OK)
    throw std::runtime_error(path + ": " + sqlite3_errmsg(db_));
}

MissionLog::~MissionLog() {
  sqlite3_finalize(insert_);
  sqlite3_close(db_);
}

void MissionLog::exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error("mission log: " + message);
  }
}

void MissionLog::event(double time, const std::string& kind, const std::string& vehicle,
                       const std::string& detail) {
  if (!db_) return;
  sqlite3_reset(insert_);
  sqlite3_bind_double(insert_, 1, time);
  sqlite3_bind_text(insert_, 2, kind.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_, 3, vehicle.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_, 4, detail.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(insert_) != SQLITE_DONE)
    throw std::runtime_error(std::string("mission log: ") + sqlite3_errmsg(db_));
}

}  // namespace ontoplan::sim::detail
