#include "ontoplan/kb/sqlite_store.hpp"

#include <sqlite3.h>

#include <stdexcept>

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

namespace {

constexpr int kSchemaVersion = 3;  // 3: rule files; 2 opens and is upgraded

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS terms(
  id INTEGER PRIMARY KEY,
  kind INTEGER NOT NULL,          -- 0 IRI, 1 blank node, 2 literal
  value TEXT NOT NULL,            -- IRI, blank label or lexical form
  datatype TEXT,                  -- literals
  lang TEXT                       -- language-tagged literals
);
CREATE TABLE IF NOT EXISTS triples(
  s INTEGER NOT NULL, p INTEGER NOT NULL, o INTEGER NOT NULL,
  derived INTEGER NOT NULL DEFAULT 0,  -- 1: concluded by the rules, 0: asserted
  PRIMARY KEY(s, p, o)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS prefixes(prefix TEXT PRIMARY KEY, iri TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS rule_files(
  position INTEGER PRIMARY KEY,   -- the order they were loaded in
  name TEXT NOT NULL,             -- as given when loaded
  text TEXT NOT NULL,             -- the whole file: the derived triples are its closure
  included INTEGER NOT NULL DEFAULT 0  -- 1: read for an @include of another file
);
CREATE VIEW IF NOT EXISTS terms_text(id, text) AS
  SELECT id, CASE kind
    WHEN 0 THEN '<' || value || '>'
    WHEN 1 THEN '_:' || value
    ELSE '"' || value || '"' || CASE
      WHEN lang IS NOT NULL AND lang <> '' THEN '@' || lang
      WHEN datatype = 'http://www.w3.org/2001/XMLSchema#string' THEN ''
      ELSE '^^<' || datatype || '>' END
  END FROM terms;
CREATE VIEW IF NOT EXISTS triples_text(subject, predicate, object, derived) AS
  SELECT ts.text, tp.text, tobj.text, triples.derived FROM triples
  JOIN terms_text ts ON ts.id = triples.s
  JOIN terms_text tp ON tp.id = triples.p
  JOIN terms_text tobj ON tobj.id = triples.o;
)sql";

/// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  void bind(int i, std::string_view v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void bindNull(int i) { sqlite3_bind_null(stmt_, i); }
  bool step() {
    int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db_));
  }
  void run() {
    step();
    sqlite3_reset(stmt_);
  }
  std::int64_t integer(int col) { return sqlite3_column_int64(stmt_, col); }
  std::string text(int col) {
    auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
             : std::string();
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

SqliteStore::SqliteStore(const std::string& path, Store& store, Durability durability)
    : path_(path), store_(&store) {
  if (store.size() != 0 || store.revision() != 0)
    throw std::logic_error("SqliteStore must be opened on an empty store");
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error(path + ": cannot open database: " + msg);
  }
  // A writer waits for the others (each holds the lock for one change); a reader never waits
  // in WAL mode.
  sqlite3_busy_timeout(db_, 60000);
  try {
    // Switching a new file to WAL needs it unlocked, and SQLite's busy handler does not wait
    // for that: while another process creates the same database, try again.
    for (int attempt = 0;; ++attempt) {
      char* err = nullptr;
      const int rc = sqlite3_exec(db_, "PRAGMA journal_mode=WAL", nullptr, nullptr, &err);
      sqlite3_free(err);
      if (rc == SQLITE_OK) break;
      if ((rc != SQLITE_BUSY && rc != SQLITE_LOCKED) || attempt >= 6000)
        throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db_));
      sqlite3_sleep(10);
    }
    exec(durability == Durability::Full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
    // The schema is written only when it is missing or old: opening to read takes no lock.
    int version = 0;
    if (sqlite3_table_column_metadata(db_, nullptr, "meta", "value", nullptr, nullptr, nullptr,
                                      nullptr, nullptr) == SQLITE_OK) {
      Statement v(db_, "SELECT value FROM meta WHERE key = 'schema_version'");
      if (v.step()) version = std::stoi(v.text(0));
    }
    if (version != 0 && version != kSchemaVersion && version != 2)
      throw std::runtime_error(path + ": unsupported schema version " + std::to_string(version));
    if (version != kSchemaVersion) {
      exec("BEGIN IMMEDIATE");
      exec(kSchema);
      exec("INSERT OR IGNORE INTO meta(key, value) VALUES ('revision', '0')");
      // Version 2 had no rule files: the table exists now, and the epoch that a change of
      // rules moves starts at 0.
      exec("INSERT OR IGNORE INTO meta(key, value) VALUES ('rules_epoch', '0')");
      exec("INSERT OR REPLACE INTO meta(key, value) VALUES ('schema_version', '3')");
      exec("COMMIT");
    }
    load();
  } catch (const std::exception& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    std::string what = e.what();
    if (what.rfind(path, 0) != 0) what = path + ": " + what;
    throw std::runtime_error(what);
  }
  store_->setJournal(this);
}

void SqliteStore::rebind(Store& fresh) {
  if (fresh.size() != 0 || fresh.revision() != 0)
    throw std::logic_error("SqliteStore::rebind needs an empty store");
  store_->setJournal(nullptr);
  inGroup_ = false;
  store_ = &fresh;
  load();
  store_->setJournal(this);
}

SqliteStore::~SqliteStore() {
  try {
    store_->setJournal(nullptr);  // writes an open group: the store in memory has its commits
  } catch (...) {
  }
  if (db_) sqlite3_close(db_);
}

std::pair<Revision, std::int64_t> SqliteStore::databaseState() {
  Statement rev(db_, "SELECT key, value FROM meta WHERE key IN ('revision', 'rules_epoch')");
  Revision revision = 0;
  std::int64_t epoch = 0;
  while (rev.step()) {
    if (rev.text(0) == "revision")
      revision = std::stoull(rev.text(1));
    else
      epoch = std::stoll(rev.text(1));
  }
  return {revision, epoch};
}

bool SqliteStore::databaseMoved() {
  return databaseState() != std::pair{knownRevision_, knownRulesEpoch_};
}

void SqliteStore::checkNotStale() {
  const auto [revision, epoch] = databaseState();
  if (revision == knownRevision_ && epoch == knownRulesEpoch_) return;
  sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  throw StaleView(path_ + ": another process changed the database (revision " +
                  std::to_string(revision) + ", this view has " + std::to_string(knownRevision_) +
                  "): reload it and try again");
}

void SqliteStore::beginGroup() {
  exec("BEGIN IMMEDIATE");
  checkNotStale();
  inGroup_ = true;
}

void SqliteStore::abortGroup() {
  if (!inGroup_) return;
  inGroup_ = false;
  sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void SqliteStore::setRuleFiles(std::vector<StoredRuleFile> files) {
  if (!inGroup_) throw std::logic_error("SqliteStore::setRuleFiles needs an open commit group");
  exec("DELETE FROM rule_files");
  Statement put(db_,
                "INSERT INTO rule_files(position, name, text, included) VALUES (?1, ?2, ?3, ?4)");
  for (std::size_t i = 0; i < files.size(); ++i) {
    put.bind(1, static_cast<std::int64_t>(i));
    put.bind(2, files[i].name);
    put.bind(3, files[i].text);
    put.bind(4, std::int64_t{files[i].included});
    put.run();
  }
  exec("UPDATE meta SET value = CAST(value AS INTEGER) + 1 WHERE key = 'rules_epoch'");
  ++knownRulesEpoch_;
  ruleFiles_ = std::move(files);
}

void SqliteStore::endGroup() {
  if (!inGroup_) return;
  inGroup_ = false;
  if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) {
    std::string msg = sqlite3_errmsg(db_);
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw std::runtime_error(path_ + ": cannot write the group of commits: " + msg);
  }
}

void SqliteStore::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "error";
    sqlite3_free(err);
    throw std::runtime_error("sqlite: " + msg);
  }
}

void SqliteStore::load() {
  // One read transaction: the terms, triples and revision of one commit (in WAL mode a reader
  // sees the database as of its first read, whatever writers do meanwhile).
  exec("BEGIN");
  try {
    loadSnapshot();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void SqliteStore::loadSnapshot() {
  Dictionary& dict = store_->dictionary();
  Statement terms(db_, "SELECT id, kind, value, datatype, lang FROM terms ORDER BY id");
  while (terms.step()) {
    auto id = terms.integer(0);
    auto kind = terms.integer(1);
    std::string value = terms.text(2);
    TermId got = kNoTerm;
    if (kind == 0) {
      got = dict.internIri(value);
    } else if (kind == 1) {
      got = dict.internBlank(value);
    } else {
      got = dict.internLiteral(value, terms.text(3), terms.text(4));
    }
    if (static_cast<std::int64_t>(got) != id)
      throw std::runtime_error("corrupt terms table (id " + std::to_string(id) + ")");
  }
  std::vector<Triple> triples, derived;
  {
    Statement count(db_, "SELECT count(*) FROM triples WHERE derived = 0");
    count.step();
    triples.reserve(static_cast<std::size_t>(count.integer(0)));
  }
  Statement rows(db_, "SELECT s, p, o, derived FROM triples");
  auto limit = static_cast<std::int64_t>(dict.size());
  while (rows.step()) {
    auto s = rows.integer(0), p = rows.integer(1), o = rows.integer(2);
    if (s < 0 || p < 0 || o < 0 || s >= limit || p >= limit || o >= limit)
      throw std::runtime_error("corrupt triples table (unknown term id)");
    Triple t{static_cast<TermId>(s), static_cast<TermId>(p), static_cast<TermId>(o)};
    (rows.integer(3) ? derived : triples).push_back(t);
  }
  PrefixMap prefixMap = PrefixMap::withStandardPrefixes();
  Statement prefixes(db_, "SELECT prefix, iri FROM prefixes");
  while (prefixes.step()) prefixMap.set(prefixes.text(0), prefixes.text(1));
  Statement rev(db_, "SELECT value FROM meta WHERE key = 'revision'");
  Revision revision = rev.step() ? std::stoull(rev.text(0)) : 0;
  Statement epoch(db_, "SELECT value FROM meta WHERE key = 'rules_epoch'");
  knownRulesEpoch_ = epoch.step() ? std::stoll(epoch.text(0)) : 0;
  ruleFiles_.clear();
  Statement rules(db_, "SELECT name, text, included FROM rule_files ORDER BY position");
  while (rules.step()) ruleFiles_.push_back({rules.text(0), rules.text(1), rules.integer(2) != 0});
  knownRevision_ = revision;
  store_->restore(std::move(triples), std::move(derived), revision, std::move(prefixMap));
}

void SqliteStore::persist(const Store& store, const ChangeEvent& change) {
  if (inGroup_) {
    exec("SAVEPOINT one_commit");
  } else {
    exec("BEGIN IMMEDIATE");
    checkNotStale();
  }
  try {
    const Dictionary& dict = store.dictionary();
    if (change.firstNewTerm < dict.size()) {
      // Plain INSERT: an id already taken means two views numbered terms apart (never silently
      // replaced: a stale view is caught above).
      Statement put(db_,
                    "INSERT INTO terms(id, kind, value, datatype, lang) VALUES (?1, ?2, ?3, ?4, "
                    "?5)");
      std::string value;
      for (std::size_t id = change.firstNewTerm; id < dict.size(); ++id) {
        auto tid = static_cast<TermId>(id);
        auto kind = dict.kind(tid);
        value.clear();
        dict.appendValue(tid, value);
        put.bind(1, static_cast<std::int64_t>(id));
        put.bind(2, static_cast<std::int64_t>(kind));
        put.bind(3, value);
        if (kind == TermKind::Literal) {
          put.bind(4, dict.datatype(tid));
          if (dict.lang(tid).empty())
            put.bindNull(5);
          else
            put.bind(5, dict.lang(tid));
        } else {
          put.bindNull(4);
          put.bindNull(5);
        }
        put.run();
      }
    }
    auto write = [&](const char* sql, const std::vector<Triple>& triples) {
      if (triples.empty()) return;
      Statement st(db_, sql);
      for (const auto& t : triples) {
        st.bind(1, t.s);
        st.bind(2, t.p);
        st.bind(3, t.o);
        st.run();
      }
    };
    write("DELETE FROM triples WHERE s = ?1 AND p = ?2 AND o = ?3 AND derived = 1",
          change.derivedRemoved);
    write("DELETE FROM triples WHERE s = ?1 AND p = ?2 AND o = ?3 AND derived = 0",
          change.assertedRemoved);
    write("INSERT OR REPLACE INTO triples(s, p, o, derived) VALUES (?1, ?2, ?3, 0)",
          change.assertedAdded);
    write("INSERT OR IGNORE INTO triples(s, p, o, derived) VALUES (?1, ?2, ?3, 1)",
          change.derivedAdded);
    if (change.prefixes) {
      exec("DELETE FROM prefixes");
      Statement put(db_, "INSERT INTO prefixes(prefix, iri) VALUES (?1, ?2)");
      for (const auto& [p, iri] : change.prefixes->entries()) {
        put.bind(1, p);
        put.bind(2, iri);
        put.run();
      }
    }
    Statement rev(db_, "UPDATE meta SET value = ?1 WHERE key = 'revision'");
    rev.bind(1, std::to_string(change.revision));
    rev.run();
    exec(inGroup_ ? "RELEASE one_commit" : "COMMIT");
    knownRevision_ = change.revision;
  } catch (...) {
    if (inGroup_)
      sqlite3_exec(db_, "ROLLBACK TO one_commit; RELEASE one_commit", nullptr, nullptr, nullptr);
    else
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace ontoplan::kb
