#pragma once
// Persistence of a store in a SQLite file.
#include <memory>
#include <string>

#include "ontoplan/kb/store.hpp"

struct sqlite3;

namespace ontoplan::kb {

enum class Durability {
  Full,    // fsync at every commit: survives power loss (the default on a vehicle)
  Normal,  // survives a killed process, may lose the last commits on power loss
};

/// Keeps a Store in a SQLite database: interned terms and integer triples in tables, with a
/// readable view `triples_text` for people who open the file with sqlite3. WAL mode; each store
/// commit is one SQLite transaction written before the store applies it, so a killed process
/// loses no committed transaction and leaves no partial one. Opening loads the database into
/// the store and attaches itself as the store's journal until destroyed.
/// Example: Store s; SqliteStore db("kb.db", s); loadFile(s, "site.ttl");  // persisted
class SqliteStore : public CommitJournal {
 public:
  /// `store` must be empty; it receives the database's content and revision.
  SqliteStore(const std::string& path, Store& store, Durability durability = Durability::Full);
  ~SqliteStore() override;
  SqliteStore(const SqliteStore&) = delete;
  SqliteStore& operator=(const SqliteStore&) = delete;

  void persist(const Store& store, const ChangeEvent& change) override;
  /// One SQLite transaction for the whole group; each commit in it is a savepoint, so a commit
  /// that fails to persist is undone alone (and the store stays as it was before it).
  void beginGroup() override;
  void endGroup() override;
  const std::string& path() const { return path_; }

 private:
  void exec(const char* sql);
  void load();

  std::string path_;
  Store& store_;
  sqlite3* db_ = nullptr;
  bool inGroup_ = false;
};

}  // namespace ontoplan::kb
