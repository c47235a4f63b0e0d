#include <algorithm>
#include <set>

#include "ontoplan/kb/sparql.hpp"

namespace ontoplan::kb {

namespace {

int kindRank(TermKind k) {
  switch (k) {
    case TermKind::Blank:
      return 0;
    case TermKind::Iri:
      return 1;
    case TermKind::Literal:
      return 2;
  }
  return 3;
}

std::weak_ordering fromPartial(std::partial_ordering p) {
  if (p == std::partial_ordering::less) return std::weak_ordering::less;
  if (p == std::partial_ordering::greater) return std::weak_ordering::greater;
  return std::weak_ordering::equivalent;
}

}  // namespace

std::weak_ordering orderTerms(const Dictionary& dict, TermId a, TermId b) {
  if (a == b) return std::weak_ordering::equivalent;
  if (a == kAny || b == kAny)
    return a == kAny ? std::weak_ordering::less : std::weak_ordering::greater;
  int ka = kindRank(dict.kind(a)), kb = kindRank(dict.kind(b));
  if (ka != kb) return ka <=> kb;
  if (ka == 2) {
    auto na = dict.number(a), nb = dict.number(b);
    if (na && nb) {
      auto c = fromPartial(compare(*na, *nb));
      if (c != 0) return c;
    } else if (na || nb) {
      return na ? std::weak_ordering::less : std::weak_ordering::greater;  // numbers first
    }
  }
  if (auto c = dict.value(a) <=> dict.value(b); c != 0) return c;
  Term ta = dict.term(a), tb = dict.term(b);
  if (auto c = ta.datatype <=> tb.datatype; c != 0) return c;
  return ta.lang <=> tb.lang;
}

SelectResult runSelect(const Store& store, const SelectQuery& query) {
  const auto& vars = query.where.variables();
  SelectResult result;
  if (query.count) {
    result.columns.push_back(query.count->alias);
    std::size_t n = 0;
    if (query.count->distinct) {
      std::set<std::vector<TermId>> seen;
      evaluate(store, query.where, [&](std::span<const TermId> row) {
        std::vector<TermId> key;
        if (query.count->var)
          key.push_back(row[*query.count->var]);
        else
          key.assign(row.begin(), row.end());
        seen.insert(std::move(key));
        return true;
      });
      n = seen.size();
    } else {
      n = evaluate(store, query.where, [](std::span<const TermId>) { return true; });
    }
    // The query has no ORDER BY over a single aggregate row; OFFSET 1 or more removes it.
    result.count =
        query.offset == 0 && query.limit.value_or(1) > 0 ? std::optional(n) : std::nullopt;
    return result;
  }
  for (auto v : query.projection) result.columns.push_back(vars[v]);

  // Without ORDER BY and DISTINCT, stop as soon as OFFSET + LIMIT rows have been seen.
  bool streaming = query.orderBy.empty() && !query.distinct;
  std::size_t wanted = query.limit ? query.offset + *query.limit : SIZE_MAX;
  std::vector<std::vector<TermId>> full;
  std::size_t seen = 0;
  if (!streaming || wanted > 0)
    evaluate(store, query.where, [&](std::span<const TermId> row) {
      if (streaming) {
        if (seen++ >= query.offset) {
          std::vector<TermId> out;
          for (auto v : query.projection) out.push_back(row[v]);
          result.rows.push_back(std::move(out));
        }
        return seen < wanted;
      }
      full.emplace_back(row.begin(), row.end());
      return true;
    });
  if (streaming) return result;

  const auto& dict = store.dictionary();
  if (!query.orderBy.empty())
    std::stable_sort(full.begin(), full.end(), [&](const auto& x, const auto& y) {
      for (const auto& key : query.orderBy) {
        auto c = orderTerms(dict, x[key.var], y[key.var]);
        if (c != 0) return key.descending ? c > 0 : c < 0;
      }
      return false;
    });
  std::set<std::vector<TermId>> distinctRows;
  std::size_t skipped = 0;
  for (const auto& row : full) {
    std::vector<TermId> out;
    for (auto v : query.projection) out.push_back(row[v]);
    if (query.distinct && !distinctRows.insert(out).second) continue;
    if (skipped < query.offset) {
      ++skipped;
      continue;
    }
    if (query.limit && result.rows.size() >= *query.limit) break;
    result.rows.push_back(std::move(out));
  }
  return result;
}

}  // namespace ontoplan::kb
