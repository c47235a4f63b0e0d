#pragma once
// The interactive session behind `ontoplan repl`: commands over a store and its reasoner.
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ontoplan/kb/store.hpp"
#include "ontoplan/knowledge/knowledge_base.hpp"

namespace ontoplan::cli {

/// A knowledge base being explored by a person or a script: a KnowledgeBase (a SQLite file,
/// or memory) with the rule files loaded so far, whose reasoner keeps the derived graph up to
/// date after every change. Each command is one change, all or nothing: one that fails prints
/// why and changes nothing; a database another process wrote is read again first.
class ReplSession {
 public:
  ReplSession(std::ostream& out, std::ostream& err, knowledge::KnowledgeBaseOptions options);
  ~ReplSession();

  void openDatabase(const std::string& path);
  void loadRules(const std::string& path);

  /// Runs one command (possibly several lines). Returns false when the session should end.
  /// Never throws: errors are printed and counted.
  bool execute(std::string_view command);
  /// Whether `text` is an unfinished command: an open '{' or a trailing backslash.
  static bool needsMore(std::string_view text);
  /// Candidate completions of the word that starts at `wordStart` in `line`.
  std::vector<std::string> completions(std::string_view line, std::size_t wordStart) const;
  std::size_t errors() const { return errors_; }

 private:
  struct Command {
    std::string name, usage, help;
    std::function<void(std::string_view)> run;
  };
  void registerCommands();
  void loadData(const std::string& path);
  kb::Store& store() { return kb_->store(); }
  const kb::Store& store() const { return kb_->store(); }
  void printChange(std::size_t assertedBefore, std::size_t derivedBefore);
  void query(std::string_view text);
  void sparql(std::string_view text);
  void update(std::string_view text);
  void addOrRemove(std::string_view text, bool add);
  void why(std::string_view text);
  void stats();
  void exportTo(std::string_view args);
  void declarePrefix(std::string_view args);
  void listRules();
  void help(std::string_view topic);
  std::string show(const kb::Triple& t) const;

  std::ostream& out_;
  std::ostream& err_;
  knowledge::KnowledgeBaseOptions options_;
  std::unique_ptr<knowledge::KnowledgeBase> kb_;
  std::vector<Command> commands_;
  std::size_t errors_ = 0;
  bool quit_ = false;
};

}  // namespace ontoplan::cli
