#pragma once
// A knowledge base with its rules, as one process sees it, changed only all or nothing (the
// layer above reasoner/ that reads rule files: the evaluator includes no parser).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ontoplan/kb/sqlite_store.hpp"
#include "ontoplan/kb/store.hpp"
#include "ontoplan/reasoner/reasoner.hpp"
#include "ontoplan/rules/ast.hpp"

namespace ontoplan::knowledge {

struct KnowledgeBaseOptions {
  /// The limits of every reasoning step (derived triples, memory, interruption).
  reasoner::ReasonerOptions reasoning;
  kb::Durability durability = kb::Durability::Full;
  /// How many times a change runs again when other processes keep writing the database first.
  int staleRetries = 50;
};

/// A knowledge base kept in a SQLite database (or in memory) together with the rule files
/// whose closure its derived graph is, and the reasoner that keeps it so. Every change runs
/// through change(): all or nothing. The asserted triples and what the rules derive from them
/// are written in one SQLite transaction; a change that fails (bad input, a derivation or
/// memory limit, an interruption, a full disk) leaves the database and this view as they were;
/// and when another process wrote the database after this view was loaded, the view is
/// reloaded and the change run again, so no process writes over another's commit. Any number of
/// processes may hold one database: SQLite serialises their changes, readers see the last
/// commit.
/// Example: KnowledgeBase kb("site.db"); kb.addRuleFile("rules/auv/all.rules");
///          kb.change([](kb::Store& s) { auto tx = s.begin(); tx.add(...); tx.commit(); });
class KnowledgeBase {
 public:
  /// Opens (or creates) the database at `path` with the rule files stored in it; ":memory:"
  /// (or "") keeps the knowledge base in this process's memory.
  explicit KnowledgeBase(const std::string& path, KnowledgeBaseOptions options = {});
  ~KnowledgeBase();
  KnowledgeBase(const KnowledgeBase&) = delete;
  KnowledgeBase& operator=(const KnowledgeBase&) = delete;

  kb::Store& store() { return *store_; }
  const kb::Store& store() const { return *store_; }
  const std::string& path() const { return path_; }
  bool inMemory() const { return path_ == ":memory:"; }

  /// The rule files in force, as stored (each loaded one and the files it includes), their
  /// rules, and the reasoner (null without rules).
  const std::vector<kb::StoredRuleFile>& ruleFiles() const { return db_->ruleFiles(); }
  const rules::RuleSet& rules() const { return rules_; }
  reasoner::Reasoner* reasoner() { return reasoner_.get(); }
  const reasoner::Reasoner* reasoner() const { return reasoner_.get(); }

  /// Runs `fn`, which commits transactions on the store it is given, as one change (see the
  /// class comment). `fn` may run more than once, on a reloaded store: it must find what it
  /// needs in the store it is given each time (not keep term ids from an earlier run).
  void change(const std::function<void(kb::Store&)>& fn);
  /// Adds a rule file (and the files it includes with `@include`) to the rules in force and derives
  /// what they conclude: one change. Throws base::InputError for a file that does not read, or that
  /// is already loaded.
  void addRuleFile(const std::string& path);
  /// Takes every rule away (and so every derived triple): one change.
  void clearRules();
  /// Brings this view up to date with the database (what other processes committed).
  void reload();
  /// Reloads when another process committed since this view was loaded; whether it did.
  bool refresh();

 private:
  /// Rules and reasoner from the stored rule files (the store holds their closure already).
  void attachStoredRules();
  void setRules(std::vector<kb::StoredRuleFile> files, rules::RuleSet rules);

  std::string path_;
  KnowledgeBaseOptions options_;
  std::unique_ptr<kb::Store> store_;
  std::unique_ptr<kb::SqliteStore> db_;
  rules::RuleSet rules_;
  std::unique_ptr<reasoner::Reasoner> reasoner_;
};

/// The rules of stored rule files: each file that was loaded by itself, read with the stored
/// text of what it includes.
rules::RuleSet parseStoredRules(const std::vector<kb::StoredRuleFile>& files);

}  // namespace ontoplan::knowledge
