#include "repl_session.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>
#include <ostream>
#include <set>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/rules/parser.hpp"
#include "ontoplan/sparql/evaluate.hpp"
#include "ontoplan/sparql/parser.hpp"
#include "ontoplan/sparql/update.hpp"
#include "query_result_table.hpp"
#include "table.hpp"
#include "term_format.hpp"

namespace ontoplan::cli {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Splits "name rest" at the first white space.
std::pair<std::string_view, std::string_view> splitWord(std::string_view s) {
  s = trim(s);
  std::size_t end = 0;
  while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
  return {s.substr(0, end), trim(s.substr(end))};
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  while (true) {
    auto [w, rest] = splitWord(s);
    if (w.empty()) return out;
    out.emplace_back(w);
    s = rest;
  }
}

bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// A command-level problem with a message for the user (no position).
struct UsageError {
  std::string message;
};

// SPARQL text, as opposed to the REPL's own `prefix NAME: <IRI>` command.
bool isSparql(std::string_view text) {
  // A SPARQL query starts with a query form, or with PREFIX/BASE declarations followed by one;
  // `load` and `prefix ex: <iri>` alone are the REPL's own commands.
  if (!sparql::looksLikeSparql(text)) return false;
  std::string lower(text);
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<std::string> words;
  std::string w;
  for (char c : lower + " ") {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      w += c;
    } else if (!w.empty()) {
      words.push_back(w);
      w.clear();
    }
  }
  for (const auto& word : words)
    if (word == "select" || word == "ask" || word == "construct" || word == "describe") return true;
  return false;
}

// A SPARQL Update request; `load FILE` and `add TRIPLE` stay the REPL's own commands (SPARQL's
// LOAD takes an <IRI>, its ADD a graph: DEFAULT, GRAPH or SILENT).
bool isSparqlUpdate(std::string_view text) {
  if (!sparql::looksLikeUpdate(text)) return false;
  std::string lower(text.substr(0, 32));
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto rest = [&](std::size_t n) {
    std::size_t i = n;
    while (i < lower.size() && lower[i] == ' ') ++i;
    return lower.substr(i);
  };
  if (lower.starts_with("load ")) {
    auto r = rest(5);
    return r.starts_with("<") || r.starts_with("silent");
  }
  if (lower.starts_with("add ")) {
    auto r = rest(4);
    return r.starts_with("default") || r.starts_with("graph") || r.starts_with("silent");
  }
  return true;
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

ReplSession::ReplSession(std::ostream& out, std::ostream& err,
                         knowledge::KnowledgeBaseOptions options)
    : out_(out),
      err_(err),
      options_(options),
      kb_(std::make_unique<knowledge::KnowledgeBase>(":memory:", options)) {
  registerCommands();
}

ReplSession::~ReplSession() = default;

void ReplSession::registerCommands() {
  auto cmd = [this](std::string name, std::string usage, std::string help,
                    std::function<void(std::string_view)> run) {
    commands_.push_back({std::move(name), std::move(usage), std::move(help), std::move(run)});
  };
  cmd("load", "load FILE...",
      "Load Turtle (.ttl) or N-Triples (.nt) data, or a rule file (.rules); each file is "
      "all or nothing.",
      [this](std::string_view args) {
        auto files = words(args);
        if (files.empty()) throw UsageError{"load needs a file name"};
        for (const auto& f : files) {
          if (endsWith(f, ".rules"))
            loadRules(f);
          else
            loadData(f);
        }
      });
  cmd("add", "add TRIPLE...",
      "Assert triples, written (s p o) or s p o . (several at once); the reasoner follows.",
      [this](std::string_view args) { addOrRemove(args, true); });
  cmd("remove", "remove TRIPLE...",
      "Retract asserted triples; what they alone supported is retracted too.",
      [this](std::string_view args) { addOrRemove(args, false); });
  cmd("query", "query PATTERN | query SPARQL",
      "Match a pattern such as (?x a ex:Pillar) (?x ex:radius ?r) lessThan(?r, 2), or run a "
      "SPARQL 1.1 query; a line that starts with '(', SELECT, ASK, CONSTRUCT, DESCRIBE or PREFIX "
      "is a query too, one that starts with INSERT, DELETE, CLEAR or LOAD <iri> a SPARQL update.",
      [this](std::string_view args) {
        if (isSparql(args))
          sparql(args);
        else
          query(args);
      });
  cmd("why", "why TRIPLE", "Explain a derived triple down to asserted facts.",
      [this](std::string_view args) { why(args); });
  cmd("stats", "stats", "Sizes of the store, the rules and the last reasoning step.",
      [this](std::string_view) { stats(); });
  cmd("export", "export FILE [asserted|derived]",
      "Write the store (or one graph) as N-Triples, or as Turtle for a .ttl file.",
      [this](std::string_view args) { exportTo(args); });
  cmd("prefix", "prefix NAME: <IRI>", "Declare a prefix for CURIEs in commands and output.",
      [this](std::string_view args) { declarePrefix(args); });
  cmd("rules", "rules", "List the loaded rules.", [this](std::string_view) { listRules(); });
  cmd("help", "help [COMMAND]", "Show the commands, or one command in detail.",
      [this](std::string_view args) { help(args); });
  cmd("quit", "quit", "End the session (also: exit, Ctrl-D).",
      [this](std::string_view) { quit_ = true; });
  cmd("exit", "exit", "End the session.", [this](std::string_view) { quit_ = true; });
}

bool ReplSession::needsMore(std::string_view text) {
  std::string_view t = trim(text);
  if (t.empty()) return false;
  if (text.size() >= 2 && text.substr(text.size() - 2) == "\n\n") return false;  // blank line
  if (t.back() == '\\') return true;
  if (isSparql(t) && t.find('{') == std::string_view::npos) return true;
  // Upper-case PREFIX or BASE opens SPARQL text (the REPL's own command is `prefix`).
  if ((t.starts_with("PREFIX") || t.starts_with("BASE")) && !isSparql(t) && !isSparqlUpdate(t))
    return true;
  // INSERT, DELETE and WITH go on to a { block; LOAD, CLEAR, DROP... are one line.
  if (isSparqlUpdate(t) && t.find('{') == std::string_view::npos) {
    std::string lower(t);
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* w : {"insert", "delete", "with"})
      if (lower.find(w) != std::string::npos) return true;
  }
  int depth = 0;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quote) {
      if (c == '\\')
        ++i;
      else if (c == quote || c == '\n')
        quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(text[i - 1])))) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}') {
      --depth;
    }
  }
  return depth > 0;
}

bool ReplSession::execute(std::string_view command) {
  // Joins continuation lines ending in a backslash.
  std::string text;
  for (std::size_t i = 0; i < command.size(); ++i) {
    if (command[i] == '\\' && i + 1 < command.size() && command[i + 1] == '\n') {
      text += ' ';
      ++i;
    } else {
      text += command[i];
    }
  }
  std::string_view line = trim(text);
  if (!line.empty() && line.back() == '\\') line.remove_suffix(1);
  if (line.empty() || line.front() == '#') return true;
  try {
    kb_->refresh();  // what other processes committed to the database since
    if (isSparql(line)) {
      sparql(line);
    } else if (isSparqlUpdate(line)) {
      update(line);
    } else if (line.front() == '(') {
      query(line);
    } else {
      auto split = splitWord(line);
      std::string_view name = split.first, args = split.second;
      auto it = std::find_if(commands_.begin(), commands_.end(),
                             [&](const Command& c) { return c.name == name; });
      if (it == commands_.end())
        throw UsageError{"unknown command '" + std::string(name) + "' (type help)"};
      it->run(args);
    }
  } catch (const base::InputError& e) {
    ++errors_;
    for (const auto& d : e.diagnostics()) err_ << d.format() << '\n';
  } catch (const UsageError& e) {
    ++errors_;
    err_ << "error: " << e.message << '\n';
  } catch (const reasoner::DerivationLimitExceeded& e) {
    ++errors_;
    err_ << "error: " << e.what() << '\n';
  } catch (const std::exception& e) {
    ++errors_;
    err_ << "error: " << e.what() << '\n';
  }
  return !quit_;
}

void ReplSession::openDatabase(const std::string& path) {
  kb_ = std::make_unique<knowledge::KnowledgeBase>(path, options_);
}

void ReplSession::loadRules(const std::string& path) {
  for (const auto& f : kb_->ruleFiles())
    if (!f.included && f.name == path) throw UsageError{path + " is already loaded"};
  std::size_t a = store().graph(kb::Graph::Asserted).size();
  std::size_t d = store().graph(kb::Graph::Derived).size();
  std::size_t before = kb_->rules().rules.size();
  kb_->addRuleFile(path);  // all or nothing: a limit leaves the previous rules in force
  out_ << "loaded " << plural(kb_->rules().rules.size() - before, "rule") << " from " << path
       << ": ";
  printChange(a, d);
}

void ReplSession::loadData(const std::string& path) {
  std::size_t a = store().graph(kb::Graph::Asserted).size();
  std::size_t d = store().graph(kb::Graph::Derived).size();
  std::vector<base::Diagnostic> warnings;
  kb_->change([&](kb::Store& s) {
    kb::RdfLoader loader(s);
    loader.addFile(path);
    warnings = loader.warnings();
    loader.commit();
  });
  for (const auto& w : warnings) err_ << w.format() << '\n';
  out_ << "loaded " << path << ": ";
  printChange(a, d);
}

void ReplSession::printChange(std::size_t assertedBefore, std::size_t derivedBefore) {
  auto delta = [](std::size_t before, std::size_t after) {
    std::string s = after >= before ? "+" + std::to_string(after - before)
                                    : "-" + std::to_string(before - after);
    return s;
  };
  out_ << delta(assertedBefore, store().graph(kb::Graph::Asserted).size()) << " asserted, "
       << delta(derivedBefore, store().graph(kb::Graph::Derived).size()) << " derived (now "
       << store().graph(kb::Graph::Asserted).size() << " asserted, "
       << store().graph(kb::Graph::Derived).size() << " derived)\n";
}

void ReplSession::query(std::string_view text) {
  if (trim(text).empty()) throw UsageError{"query needs a pattern or a SELECT query"};
  kb::Query q = kb::parsePattern(text, store().prefixes(), store().dictionary(), "query");
  std::size_t n = 0;
  Table table = patternTable(store(), q, 0, n);
  if (!q.variables().empty()) table.print(out_);
  out_ << plural(n, "row") << '\n';
}

void ReplSession::sparql(std::string_view text) {
  auto q = sparql::parseQuery(text, store().prefixes(), "query");
  auto result = sparql::runQuery(store(), q);
  printQueryResult(store(), result, 0, out_);
}

void ReplSession::update(std::string_view text) {
  auto request = sparql::parseUpdate(text, store().prefixes(), "update");
  std::size_t a = store().graph(kb::Graph::Asserted).size();
  std::size_t d = store().graph(kb::Graph::Derived).size();
  kb_->change([&](kb::Store& s) { sparql::applyUpdate(s, request); });
  out_ << "updated: ";
  printChange(a, d);
}

void ReplSession::addOrRemove(std::string_view text, bool add) {
  const char* verb = add ? "add" : "remove";
  auto triples = kb::parseTriples(text, store().prefixes(), verb);
  if (triples.empty()) throw UsageError{std::string(verb) + " needs at least one triple"};
  std::size_t a = store().graph(kb::Graph::Asserted).size();
  std::size_t d = store().graph(kb::Graph::Derived).size();
  kb_->change([&](kb::Store& s) {
    auto tx = s.begin();
    if (add) {
      for (const auto& t : triples) tx.add(t[0], t[1], t[2]);
      tx.commit();
      return;
    }
    // All or nothing: every triple must be asserted.
    std::vector<std::string> problems;
    for (const auto& t : triples) {
      kb::Triple id{s.lookup(t[0]), s.lookup(t[1]), s.lookup(t[2])};
      bool known = id.s != kb::kNoTerm && id.p != kb::kNoTerm && id.o != kb::kNoTerm;
      if (known && s.isAsserted(id)) {
        tx.remove(id);
      } else if (known && s.isDerived(id)) {
        problems.push_back(show(id) +
                           " is derived, not asserted: remove what it follows from (see why)");
      } else {
        std::string written = t[0].toNTriples() + " " + t[1].toNTriples() + " " + t[2].toNTriples();
        problems.push_back((known ? show(id) : written) + " is not in the store");
      }
    }
    if (!problems.empty()) {
      std::string msg = "nothing removed:";
      for (const auto& p : problems) msg += "\n  " + p;
      throw UsageError{msg};
    }
    tx.commit();
  });
  out_ << (add ? "added: " : "removed: ");
  printChange(a, d);
}

std::string ReplSession::show(const kb::Triple& t) const {
  return displayTerm(store(), t.s) + " " + displayTerm(store(), t.p) + " " +
         displayTerm(store(), t.o);
}

void ReplSession::why(std::string_view text) {
  auto triples = kb::parseTriples(text, store().prefixes(), "why");
  if (triples.size() != 1) throw UsageError{"why explains one triple at a time"};
  const auto& t = triples[0];
  kb::Triple id{store().lookup(t[0]), store().lookup(t[1]), store().lookup(t[2])};
  bool known = id.s != kb::kNoTerm && id.p != kb::kNoTerm && id.o != kb::kNoTerm;
  if (!known || !store().contains(id)) throw UsageError{"that triple is not in the store"};
  if (store().isAsserted(id)) {
    out_ << show(id) << "  (asserted)\n";
    return;
  }
  if (!kb_->reasoner()) throw UsageError{"no rules are loaded, so nothing can be explained"};
  auto steps = kb_->reasoner()->why(id);
  if (steps.empty()) throw UsageError{show(id) + " is derived but no loaded rule derives it now"};
  std::map<kb::Triple, const reasoner::Justification*> by;
  for (const auto& j : steps) by.emplace(j.conclusion, &j);
  std::set<kb::Triple> shown;
  std::function<void(const kb::Triple&, int)> print = [&](const kb::Triple& f, int depth) {
    out_ << std::string(static_cast<std::size_t>(depth) * 2, ' ') << show(f);
    auto it = by.find(f);
    if (it == by.end()) {
      out_ << "  (asserted)\n";
      return;
    }
    if (!shown.insert(f).second) {
      out_ << "  (explained above)\n";
      return;
    }
    out_ << "  <- " << it->second->rule << '\n';
    for (const auto& p : it->second->premises) print(p, depth + 1);
  };
  print(id, 0);
}

void ReplSession::stats() {
  auto row = [this](const char* item, const std::string& value) {
    out_ << item << std::string(18 - std::strlen(item), ' ') << value << '\n';
  };
  row("asserted triples", std::to_string(store().graph(kb::Graph::Asserted).size()));
  row("derived triples", std::to_string(store().graph(kb::Graph::Derived).size()));
  row("terms", std::to_string(store().dictionary().size()));
  row("prefixes", std::to_string(store().prefixes().entries().size()));
  std::size_t files = 0;
  for (const auto& f : kb_->ruleFiles()) files += f.included ? 0 : 1;
  row("rules", std::to_string(kb_->rules().rules.size()) + " from " + plural(files, "file"));
  row("revision", std::to_string(store().revision()));
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(store().memoryBytes()) / 1048576);
  row("memory", buf);
  row("database", kb_->inMemory() ? "none (in memory)" : kb_->path());
  if (const auto* r = kb_->reasoner()) {
    const auto& st = r->lastStats();
    std::snprintf(buf, sizeof buf, "+%zu -%zu derived in %.3f ms (%zu rounds)", st.derivedAdded,
                  st.derivedRemoved, st.seconds * 1e3, st.rounds);
    row("last reasoning", buf);
  }
}

void ReplSession::exportTo(std::string_view args) {
  auto w = words(args);
  if (w.empty() || w.size() > 2) throw UsageError{"usage: export FILE [asserted|derived]"};
  std::optional<kb::Graph> graph;
  if (w.size() == 2) {
    if (w[1] == "asserted")
      graph = kb::Graph::Asserted;
    else if (w[1] == "derived")
      graph = kb::Graph::Derived;
    else
      throw UsageError{"export: '" + w[1] + "' is not a graph (asserted or derived)"};
  }
  bool turtle = endsWith(w[0], ".ttl");
  if (turtle && graph) throw UsageError{"Turtle export writes the whole store; use a .nt file"};
  std::ofstream file(w[0], std::ios::binary);
  if (!file) throw UsageError{"cannot write " + w[0]};
  if (turtle)
    kb::writeTurtle(store(), file);
  else
    kb::writeNTriples(store(), file, graph);
  if (!file.flush()) throw UsageError{"error writing " + w[0]};
  std::size_t n = graph ? store().graph(*graph).size() : store().size();
  out_ << "wrote " << plural(n, "triple") << " to " << w[0] << '\n';
}

void ReplSession::declarePrefix(std::string_view args) {
  auto [name, rest] = splitWord(args);
  if (name.empty() || name.back() != ':') throw UsageError{"usage: prefix NAME: <IRI>"};
  rest = trim(rest);
  if (rest.size() < 2 || rest.front() != '<' || rest.back() != '>')
    throw UsageError{"usage: prefix NAME: <IRI>"};
  kb_->change([&](kb::Store& s) {
    auto tx = s.begin();
    tx.declarePrefix(std::string(name.substr(0, name.size() - 1)),
                     std::string(rest.substr(1, rest.size() - 2)));
    tx.commit();
  });
}

void ReplSession::listRules() {
  Table table({"rule", "body", "head", "source"});
  const auto& rules = kb_->rules().rules;
  for (const auto& r : rules)
    table.addRow({r.name.empty() ? "-" : r.name, std::to_string(r.body.size()),
                  std::to_string(r.head.size()), r.pos.file + ":" + std::to_string(r.pos.line)});
  table.print(out_);
  out_ << plural(rules.size(), "rule") << '\n';
}

void ReplSession::help(std::string_view topic) {
  topic = trim(topic);
  for (const auto& c : commands_) {
    if (!topic.empty() && c.name != topic) continue;
    if (topic.empty() && c.name == "exit") continue;
    out_ << "  " << c.usage << std::string(c.usage.size() < 34 ? 34 - c.usage.size() : 1, ' ')
         << c.help << '\n';
    if (!topic.empty()) return;
  }
  if (!topic.empty()) throw UsageError{"no command '" + std::string(topic) + "'"};
}

std::vector<std::string> ReplSession::completions(std::string_view line,
                                                  std::size_t wordStart) const {
  std::string_view word = line.substr(wordStart);
  std::vector<std::string> out;
  if (trim(line.substr(0, wordStart)).empty()) {
    for (const auto& c : commands_)
      if (c.name.starts_with(word)) out.push_back(c.name);
    for (const char* kw : {"SELECT", "PREFIX"})
      if (!word.empty() && std::string_view(kw).starts_with(word)) out.push_back(kw);
    return out;
  }
  for (const auto& [prefix, iri] : store().prefixes().entries())
    if ((prefix + ":").starts_with(word)) out.push_back(prefix + ":");
  return out;
}

}  // namespace ontoplan::cli
