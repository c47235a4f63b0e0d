#include "ontoplan/knowledge/knowledge_base.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/rules/parser.hpp"

namespace ontoplan::knowledge {

namespace fs = std::filesystem;

rules::RuleSet parseStoredRules(const std::vector<kb::StoredRuleFile>& files) {
  std::map<std::string, std::string> included;
  for (const auto& f : files)
    if (f.included) included[f.name] = f.text;
  const rules::IncludeReader reader = [&](const std::string& path) -> std::optional<std::string> {
    auto it = included.find(path);
    if (it == included.end()) return std::nullopt;
    return it->second;
  };
  rules::RuleSet all;
  all.prefixes = kb::PrefixMap::withStandardPrefixes();
  for (const auto& f : files) {
    if (f.included) continue;
    const auto dir = fs::path(f.name).parent_path().string();
    auto one = rules::parseRuleText(f.text, f.name, dir.empty() ? "." : dir,
                                    rules::BuiltinCatalog::standard(), reader);
    all.rules.insert(all.rules.end(), one.rules.begin(), one.rules.end());
    all.files.insert(all.files.end(), one.files.begin(), one.files.end());
    all.included.insert(all.included.end(), one.included.begin(), one.included.end());
    for (const auto& [prefix, iri] : one.prefixes.entries()) all.prefixes.set(prefix, iri);
  }
  return all;
}

KnowledgeBase::KnowledgeBase(const std::string& path, KnowledgeBaseOptions options)
    : path_(path.empty() ? ":memory:" : path),
      options_(options),
      store_(std::make_unique<kb::Store>()) {
  db_ = std::make_unique<kb::SqliteStore>(path_, *store_, options_.durability);
  attachStoredRules();
}

KnowledgeBase::~KnowledgeBase() {
  if (reasoner_) reasoner_->detach();
}

void KnowledgeBase::attachStoredRules() {
  if (reasoner_) reasoner_->detach();
  reasoner_.reset();
  rules_ = parseStoredRules(db_->ruleFiles());
  if (rules_.rules.empty()) return;
  reasoner_ = std::make_unique<reasoner::Reasoner>(
      *store_, rules_, reasoner::BuiltinRegistry::standard(), options_.reasoning);
  reasoner_->attach();  // the stored derived graph is the rules' closure already
}

void KnowledgeBase::reload() {
  if (reasoner_) reasoner_->detach();
  reasoner_.reset();
  auto fresh = std::make_unique<kb::Store>();
  db_->rebind(*fresh);
  store_ = std::move(fresh);
  attachStoredRules();
}

bool KnowledgeBase::refresh() {
  if (inMemory() || !db_->databaseMoved()) return false;
  reload();
  return true;
}

void KnowledgeBase::change(const std::function<void(kb::Store&)>& fn) {
  for (int attempt = 0;; ++attempt) {
    try {
      kb::CommitGroup group(*store_);  // the write lock; throws StaleView if another wrote
      try {
        fn(*store_);
        group.close();
      } catch (...) {
        group.abandon();
        throw;
      }
      return;
    } catch (const kb::StaleView&) {
      reload();
      if (attempt >= options_.staleRetries) throw;
    } catch (...) {
      reload();  // the database holds the state before the change: so does the view again
      throw;
    }
  }
}

void KnowledgeBase::setRules(std::vector<kb::StoredRuleFile> files, rules::RuleSet rules) {
  if (reasoner_) reasoner_->detach();
  reasoner_.reset();
  db_->setRuleFiles(std::move(files));
  rules_ = std::move(rules);
  if (rules_.rules.empty()) {
    // No rules: no conclusions.
    auto tx = store_->begin();
    for (const auto& t : store_->triples(kb::Graph::Derived)) tx.remove(t, kb::Graph::Derived);
    tx.commit();
    return;
  }
  reasoner_ = std::make_unique<reasoner::Reasoner>(
      *store_, rules_, reasoner::BuiltinRegistry::standard(), options_.reasoning);
  reasoner_->materialize();
  reasoner_->attach();
}

void KnowledgeBase::addRuleFile(const std::string& path) {
  const std::string text = base::readFile(path);
  const auto dir = fs::path(path).parent_path().string();
  auto added = rules::parseRuleText(text, path, dir.empty() ? "." : dir);  // checks it first
  change([&](kb::Store&) {
    for (const auto& f : db_->ruleFiles())  // as the database has them now
      if (!f.included && f.name == path)
        throw base::InputError({{path, 0, 0, "this rule file is loaded already"}});
    auto files = db_->ruleFiles();
    files.push_back({path, text, false});
    for (const auto& [name, body] : added.included) {
      kb::StoredRuleFile inc{name, body, true};
      if (std::find(files.begin(), files.end(), inc) == files.end()) files.push_back(inc);
    }
    auto rules = parseStoredRules(files);
    setRules(std::move(files), std::move(rules));
  });
}

void KnowledgeBase::clearRules() {
  change([&](kb::Store&) { setRules({}, rules::RuleSet{}); });
}

}  // namespace ontoplan::knowledge
