#pragma once
// Persistence of a store in a SQLite file.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ontoplan/kb/store.hpp"

struct sqlite3;

namespace ontoplan::kb {

/// A rule file kept in the database with the closure it produced: its name (as given when it
/// was loaded) and its whole text.
struct StoredRuleFile {
  std::string name, text;
  /// Read for an `@include` of another file, not loaded by itself.
  bool included = false;
  bool operator==(const StoredRuleFile&) const = default;
};

/// Thrown by a write when another process committed to the database after this view of it was
/// loaded (its revision, or its rules, moved): nothing was written; reload and try again.
class StaleView : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Durability {
  Full,    // fsync at every commit: survives power loss (the default on a vehicle)
  Normal,  // survives a killed process, may lose the last commits on power loss
};

/// Keeps a Store in a SQLite database: interned terms and integer triples in tables, with a
/// readable view `triples_text` for people who open the file with sqlite3, and the rule files
/// whose closure the derived triples are. WAL mode; each store commit is one SQLite transaction
/// written before the store applies it, so a killed process loses no committed transaction and
/// leaves no partial one. Opening loads the database (one consistent snapshot) into the store
/// and attaches itself as the store's journal until destroyed.
/// Several processes may open one database: SQLite serialises the writes (a busy writer waits,
/// up to the busy timeout), and a write first checks that the database is still at the
/// revision this view holds; if another process committed since, it throws StaleView and
/// writes nothing (term ids are this view's, and would clash). Readers see the last commit.
/// Example: Store s; SqliteStore db("kb.db", s); loadFile(s, "site.ttl");  // persisted
class SqliteStore : public CommitJournal {
 public:
  /// `store` must be empty; it receives the database's content and revision. The path
  /// ":memory:" is a database in memory, private to this object (what the store commits can
  /// still be rolled back and read again, see rebind).
  SqliteStore(const std::string& path, Store& store, Durability durability = Durability::Full);
  ~SqliteStore() override;
  SqliteStore(const SqliteStore&) = delete;
  SqliteStore& operator=(const SqliteStore&) = delete;

  void persist(const Store& store, const ChangeEvent& change) override;
  /// One SQLite transaction for the whole group (it takes the write lock and checks that the
  /// view is not stale); each commit in it is a savepoint, so a commit that fails to persist is
  /// undone alone (and the store stays as it was before it).
  void beginGroup() override;
  void endGroup() override;
  /// Rolls the group's transaction back: the database is as before the group, the store in
  /// memory is not (the caller reloads it).
  void abortGroup() override;
  const std::string& path() const { return path_; }
  /// Detaches from the store it keeps and loads the database, as it is now, into `fresh`
  /// (empty), which it keeps from then on: how a view is brought up to date after another
  /// process wrote, or after a change was rolled back.
  void rebind(Store& fresh);

  /// Whether another process committed since this view was loaded or last wrote.
  bool databaseMoved();
  /// The rule files stored with the closure, in the order they were loaded (as this view read
  /// them, or last wrote them).
  const std::vector<StoredRuleFile>& ruleFiles() const { return ruleFiles_; }
  /// Replaces the stored rule files, inside an open group (the closure the rules produce is
  /// written by the same group).
  void setRuleFiles(std::vector<StoredRuleFile> files);

 private:
  void exec(const char* sql);
  void load();
  void loadSnapshot();
  /// After BEGIN IMMEDIATE: throws StaleView (and rolls back) when another process committed.
  void checkNotStale();
  /// The database's revision and rules epoch, as they are now.
  std::pair<Revision, std::int64_t> databaseState();

  std::string path_;
  Store* store_;
  sqlite3* db_ = nullptr;
  bool inGroup_ = false;
  Revision knownRevision_ = 0;        // the database's revision as this view holds it
  std::int64_t knownRulesEpoch_ = 0;  // likewise its rules' (meta 'rules_epoch')
  std::vector<StoredRuleFile> ruleFiles_;
};

}  // namespace ontoplan::kb
