#pragma once
// The terms a query sees (internal to sparql/): the store's dictionary, read only, and the
// terms the query itself makes (BIND, CONCAT, aggregates...), which get ids above the store's.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ontoplan/kb/dictionary.hpp"

namespace ontoplan::sparql::detail {

class TermTable {
 public:
  static constexpr kb::TermId kLocalBase = 0x80000000u;
  explicit TermTable(const kb::Dictionary& dict) : dict_(dict) {}

  /// The id of `t`: the store's if it has it, else a local one.
  kb::TermId intern(const kb::Term& t);
  /// The store's id of `id`'s term (kNoTerm when only the query knows it).
  kb::TermId storeId(kb::TermId id) const;
  kb::Term term(kb::TermId id) const;
  kb::TermKind kind(kb::TermId id) const;
  std::optional<kb::Number> number(kb::TermId id) const;
  const kb::Dictionary& dictionary() const { return dict_; }

 private:
  const kb::Dictionary& dict_;
  std::vector<kb::Term> local_;
  std::unordered_map<std::string, kb::TermId> localIds_;  // by N-Triples form
};

}  // namespace ontoplan::sparql::detail
