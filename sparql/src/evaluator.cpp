// SPARQL 1.1's algebra (section 18.5) over rows of ids: basic graph patterns through the
// store's join planner, joins, optionals, unions, minus, filters, binds, values, sub-selects,
// grouping and aggregates, and the four query forms.
#include "evaluator.hpp"
#include "scope.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "ontoplan/kb/query.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/sparql/evaluate.hpp"

namespace ontoplan::sparql {

namespace detail {

bool compatible(const Row& a, const Row& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != kb::kAny && b[i] != kb::kAny && a[i] != b[i]) return false;
  return true;
}

Row merge(const Row& a, const Row& b) {
  Row out = a;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (out[i] == kb::kAny) out[i] = b[i];
  return out;
}

namespace {

Rows joinRows(const Rows& a, const Rows& b, Evaluator& ev) {
  Rows out;
  for (const auto& x : a) {
    ev.checkDeadline();
    for (const auto& y : b)
      if (compatible(x, y)) out.push_back(merge(x, y));
  }
  return out;
}

bool sharesABoundVariable(const Row& a, const Row& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != kb::kAny && b[i] != kb::kAny) return true;
  return false;
}

}  // namespace

kb::TermId Evaluator::boolean(bool b) {
  return terms_.intern(
      kb::Term::literal(b ? "true" : "false", std::string(kb::vocab::kXsdBoolean)));
}

Rows Evaluator::bgp(const std::vector<TriplePattern>& triples, const Row& seed) {
  kb::Query q;
  std::vector<VarId> back;  // kb variable index -> query variable
  std::map<VarId, std::uint32_t> index;
  bool impossible = false;
  auto term = [&](const Node& n) -> kb::QueryTerm {
    kb::TermId bound = n.isVar ? seed[n.var] : kb::kAny;
    if (n.isVar && bound == kb::kAny) {
      auto it = index.find(n.var);
      if (it == index.end()) {
        std::uint32_t k = q.variable(std::to_string(n.var));
        back.push_back(n.var);
        it = index.emplace(n.var, k).first;
      }
      return kb::QueryTerm::variable(it->second);
    }
    kb::Term t = n.isVar ? terms_.term(bound) : n.term;
    kb::TermId id =
        n.isVar ? terms_.storeId(bound) : store_.dictionary().find(t).value_or(kb::kNoTerm);
    if (id == kb::kNoTerm) impossible = true;
    return kb::QueryTerm::constant(id, std::move(t));
  };
  std::vector<const TriplePattern*> paths;
  for (const auto& t : triples) {
    if (t.path) {
      paths.push_back(&t);
      continue;
    }
    q.addAtom({term(t.s), term(t.p), term(t.o)});
  }
  Rows rows;
  if (impossible) return rows;
  if (q.atoms().empty()) {
    rows.push_back(seed);
  } else {
    kb::evaluate(store_, q, [&](std::span<const kb::TermId> r) {
      checkDeadline();
      Row row = seed;
      for (std::size_t k = 0; k < back.size(); ++k) row[back[k]] = r[k];
      rows.push_back(std::move(row));
      return true;
    });
  }
  for (const TriplePattern* t : paths) {
    Rows next;
    for (const auto& row : rows) {
      auto value = [&](const Node& n) {
        if (n.isVar) return row[n.var];
        return terms_.intern(n.term);
      };
      kb::TermId s = value(t->s), o = value(t->o);
      for (const auto& [ps, po] : pathPairs(*t->path, s, o)) {
        Row r = row;
        if (t->s.isVar) {
          if (r[t->s.var] != kb::kAny && r[t->s.var] != ps) continue;
          r[t->s.var] = ps;
        }
        if (t->o.isVar) {
          if (r[t->o.var] != kb::kAny && r[t->o.var] != po) continue;
          r[t->o.var] = po;
        }
        next.push_back(std::move(r));
      }
    }
    rows = std::move(next);
  }
  return rows;
}

Rows Evaluator::pattern(const Pattern& p, const Row& seed) {
  using K = Pattern::Kind;
  checkDeadline();
  switch (p.kind) {
    case K::Empty:
      return {seed};
    case K::Bgp:
      return bgp(p.triples, seed);
    case K::Join: {
      Rows rows = pattern(p.children[0], seed);
      for (std::size_t i = 1; i < p.children.size(); ++i) {
        Rows right = pattern(p.children[i], seed);
        rows = joinRows(rows, right, *this);
      }
      return rows;
    }
    case K::LeftJoin: {
      Rows left = pattern(p.children[0], seed);
      Rows right = pattern(p.children[1], seed);
      Rows out;
      for (const auto& a : left) {
        checkDeadline();
        bool any = false;
        for (const auto& b : right) {
          if (!compatible(a, b)) continue;
          Row m = merge(a, b);
          bool keep = true;
          for (const auto& f : p.filters) {
            auto v = ebv(expr(f, m));
            if (!v || !*v) {
              keep = false;
              break;
            }
          }
          if (!keep) continue;
          any = true;
          out.push_back(std::move(m));
        }
        if (!any) out.push_back(a);
      }
      return out;
    }
    case K::Union: {
      Rows out;
      for (const auto& c : p.children) {
        Rows r = pattern(c, seed);
        out.insert(out.end(), r.begin(), r.end());
      }
      return out;
    }
    case K::Minus: {
      Rows left = pattern(p.children[0], seed);
      Rows right = pattern(p.children[1], Row(width_, kb::kAny));
      Rows out;
      for (const auto& a : left) {
        bool removed = false;
        for (const auto& b : right)
          if (compatible(a, b) && sharesABoundVariable(a, b)) {
            removed = true;
            break;
          }
        if (!removed) out.push_back(a);
      }
      return out;
    }
    case K::Filter: {
      Rows rows = pattern(p.children[0], seed);
      Rows out;
      for (auto& r : rows) {
        bool keep = true;
        for (const auto& f : p.filters) {
          auto v = ebv(expr(f, r));
          if (!v || !*v) {
            keep = false;
            break;
          }
        }
        if (keep) out.push_back(std::move(r));
      }
      return out;
    }
    case K::Extend: {
      Rows rows = pattern(p.children[0], seed);
      for (auto& r : rows) {
        if (r[p.var] != kb::kAny) continue;
        Value v = expr(p.expr, r);
        if (v) r[p.var] = *v;
      }
      return rows;
    }
    case K::Values: {
      Rows out;
      for (const auto& vr : p.valueRows) {
        Row r(width_, kb::kAny);
        for (std::size_t i = 0; i < p.valueVars.size(); ++i)
          if (vr[i]) r[p.valueVars[i]] = terms_.intern(*vr[i]);
        if (compatible(r, seed)) out.push_back(merge(seed, r));
      }
      return out;
    }
    case K::Unsupported:
      throw std::runtime_error(p.unsupported);
    case K::SubSelect: {
      Rows sub = select(*p.query, Row(width_, kb::kAny), nullptr);
      Rows out;
      for (auto& r : sub)
        if (compatible(r, seed)) out.push_back(merge(seed, r));
      return out;
    }
  }
  return {};
}

void Evaluator::inScope(const Pattern& p, std::vector<VarId>& out) const {
  std::vector<VarId> all;
  inScopeVariables(p, all);
  for (VarId v : all)
    if (names_[v].rfind("_:", 0) != 0) out.push_back(v);
}

void Evaluator::group(const Query& q, Rows& rows) {
  std::map<std::vector<kb::TermId>, std::size_t> index;
  std::vector<std::vector<kb::TermId>> keys;
  std::vector<Rows> members;
  for (auto& r : rows) {
    std::vector<kb::TermId> key;
    for (const auto& g : q.groupBy) key.push_back(expr(g, r).value_or(kb::kAny));
    auto [it, fresh] = index.emplace(key, members.size());
    if (fresh) {
      keys.push_back(key);
      members.emplace_back();
    }
    members[it->second].push_back(std::move(r));
  }
  if (members.empty() && q.groupBy.empty()) {
    keys.emplace_back();
    members.emplace_back();
  }
  Rows out;
  for (std::size_t g = 0; g < members.size(); ++g) {
    Row r(width_, kb::kAny);
    for (std::size_t i = 0; i < q.groupBy.size(); ++i) {
      const Expr& e = q.groupBy[i];
      if (q.groupAs[i])
        r[*q.groupAs[i]] = keys[g][i];
      else if (e.kind == Expr::Kind::Leaf && e.leaf.isVar)
        r[e.leaf.var] = keys[g][i];
    }
    for (const auto& a : q.aggregates) {
      Value v = aggregateValue(a.call, members[g]);
      if (v) r[a.slot] = *v;
    }
    out.push_back(std::move(r));
  }
  rows = std::move(out);
}

Rows Evaluator::select(const Query& q, const Row& seed, std::vector<VarId>* columns) {
  Rows rows = pattern(q.where, seed);
  if (q.grouped) {
    group(q, rows);
    Rows kept;
    for (auto& r : rows) {
      bool keep = true;
      for (const auto& h : q.having) {
        auto v = ebv(expr(h, r));
        if (!v || !*v) keep = false;
      }
      if (keep) kept.push_back(std::move(r));
    }
    rows = std::move(kept);
  }
  for (const auto& p : q.projection)
    if (p.expr)
      for (auto& r : rows) {
        Value v = expr(*p.expr, r);
        if (v) r[p.var] = *v;
      }
  if (!q.orderBy.empty()) {
    std::vector<std::pair<std::vector<kb::TermId>, std::size_t>> keyed;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::vector<kb::TermId> key;
      for (const auto& k : q.orderBy) key.push_back(expr(k.expr, rows[i]).value_or(kb::kAny));
      keyed.emplace_back(std::move(key), i);
    }
    std::stable_sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
      for (std::size_t k = 0; k < q.orderBy.size(); ++k) {
        int c = orderCompare(a.first[k], b.first[k]);
        if (c != 0) return q.orderBy[k].descending ? c > 0 : c < 0;
      }
      return false;
    });
    Rows sorted;
    for (auto& [key, i] : keyed) sorted.push_back(std::move(rows[i]));
    rows = std::move(sorted);
  }
  std::vector<VarId> cols;
  if (q.selectAll) {
    inScope(q.where, cols);
  } else {
    for (const auto& p : q.projection) cols.push_back(p.var);
  }
  Rows projected;
  std::set<Row> seen;
  for (const auto& r : rows) {
    Row out(width_, kb::kAny);
    for (VarId v : cols) out[v] = r[v];
    if (q.distinct && !seen.insert(out).second) continue;  // REDUCED may keep them all
    projected.push_back(std::move(out));
  }
  std::size_t from = std::min(q.offset, projected.size());
  std::size_t to = q.limit ? std::min(projected.size(), from + *q.limit) : projected.size();
  Rows sliced(projected.begin() + static_cast<std::ptrdiff_t>(from),
              projected.begin() + static_cast<std::ptrdiff_t>(to));
  if (columns) *columns = cols;
  return sliced;
}

}  // namespace detail

QueryResult runQuery(const kb::Store& store, const Query& query, const QueryOptions& options) {
  if (!query.from.empty())
    throw std::runtime_error("FROM is not supported: ontoplan queries its one default graph");
  detail::Evaluator ev(store, query.variables);
  ev.setBase(query.base);
  ev.setDeadline(options.deadline);
  QueryResult out;
  out.form = query.form;
  detail::Row empty(query.variables.size(), kb::kAny);
  auto value = [&](kb::TermId id) -> std::optional<kb::Term> {
    if (id == kb::kAny) return std::nullopt;
    return ev.terms().term(id);
  };
  switch (query.form) {
    case Query::Form::Select: {
      std::vector<VarId> cols;
      auto rows = ev.select(query, empty, &cols);
      for (VarId v : cols) out.columns.push_back(query.variables[v]);
      for (const auto& r : rows) {
        std::vector<std::optional<kb::Term>> row;
        for (VarId v : cols) row.push_back(value(r[v]));
        out.rows.push_back(std::move(row));
      }
      out.ordered = !query.orderBy.empty();
      break;
    }
    case Query::Form::Ask: {
      Query q = query;
      q.limit = 1;
      q.selectAll = true;
      out.boolean = !ev.select(q, empty, nullptr).empty();
      break;
    }
    case Query::Form::Construct: {
      Query q = query;
      q.selectAll = true;
      auto rows = ev.select(q, empty, nullptr);
      std::set<std::array<std::string, 3>> seen;
      std::size_t counter = 0;
      for (const auto& r : rows) {
        ++counter;
        std::map<VarId, kb::Term> blanks;
        for (const auto& t : query.construct) {
          std::array<std::optional<kb::Term>, 3> parts;
          const Node* nodes[3] = {&t.s, &t.p, &t.o};
          for (int i = 0; i < 3; ++i) {
            const Node& n = *nodes[i];
            if (!n.isVar) {
              parts[i] = n.term;
            } else if (query.variables[n.var].rfind("_:", 0) == 0) {
              auto it = blanks.find(n.var);
              if (it == blanks.end())
                it = blanks
                         .emplace(n.var, kb::Term::blank("c" + std::to_string(counter) + "_" +
                                                         std::to_string(n.var)))
                         .first;
              parts[i] = it->second;
            } else {
              parts[i] = value(r[n.var]);
            }
          }
          if (!parts[0] || !parts[1] || !parts[2] || parts[0]->isLiteral() || !parts[1]->isIri())
            continue;
          std::array<std::string, 3> key{parts[0]->toNTriples(), parts[1]->toNTriples(),
                                         parts[2]->toNTriples()};
          if (!seen.insert(key).second) continue;
          out.triples.push_back({*parts[0], *parts[1], *parts[2]});
        }
      }
      break;
    }
    case Query::Form::Describe: {
      std::vector<kb::Term> targets;
      std::vector<detail::Row> rows;
      if (!query.describe.empty() || query.selectAll) {
        Query q = query;
        q.selectAll = true;
        rows = ev.select(q, empty, nullptr);
      }
      for (const auto& n : query.describe) {
        if (!n.isVar) {
          targets.push_back(n.term);
          continue;
        }
        for (const auto& r : rows)
          if (auto t = value(r[n.var])) targets.push_back(*t);
      }
      if (query.selectAll)
        for (const auto& r : rows)
          for (VarId v = 0; v < query.variables.size(); ++v)
            if (query.variables[v].rfind("_:", 0) != 0)
              if (auto t = value(r[v])) targets.push_back(*t);
      std::set<std::array<std::string, 3>> seen;
      for (const auto& t : targets) {
        auto id = store.dictionary().find(t);
        if (!id) continue;
        auto c = store.match({*id, kb::kAny, kb::kAny});
        kb::Triple tr;
        while (c.next(tr)) {
          auto& d = store.dictionary();
          std::array<std::string, 3> key{d.toNTriples(tr.s), d.toNTriples(tr.p),
                                         d.toNTriples(tr.o)};
          if (!seen.insert(key).second) continue;
          out.triples.push_back({d.term(tr.s), d.term(tr.p), d.term(tr.o)});
        }
      }
      break;
    }
  }
  return out;
}

}  // namespace ontoplan::sparql
