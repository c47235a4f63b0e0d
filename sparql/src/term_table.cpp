#include "term_table.hpp"

namespace ontoplan::sparql::detail {

kb::TermId TermTable::intern(const kb::Term& t) {
  if (auto id = dict_.find(t)) return *id;
  std::string key = t.toNTriples();
  auto it = localIds_.find(key);
  if (it != localIds_.end()) return it->second;
  kb::TermId id = kLocalBase + static_cast<kb::TermId>(local_.size());
  local_.push_back(t);
  localIds_.emplace(std::move(key), id);
  return id;
}

kb::TermId TermTable::storeId(kb::TermId id) const {
  return id >= kLocalBase ? kb::kNoTerm : id;
}

kb::Term TermTable::term(kb::TermId id) const {
  return id >= kLocalBase ? local_[id - kLocalBase] : dict_.term(id);
}

kb::TermKind TermTable::kind(kb::TermId id) const {
  return id >= kLocalBase ? local_[id - kLocalBase].kind : dict_.kind(id);
}

std::optional<kb::Number> TermTable::number(kb::TermId id) const {
  return id >= kLocalBase ? local_[id - kLocalBase].number() : dict_.number(id);
}

}  // namespace ontoplan::sparql::detail
