#include "ontoplan/kb/query.hpp"

#include <algorithm>
#include <limits>

namespace ontoplan::kb {

std::uint32_t Query::variable(const std::string& name) {
  for (std::uint32_t i = 0; i < variables_.size(); ++i)
    if (variables_[i] == name) return i;
  variables_.push_back(name);
  return static_cast<std::uint32_t>(variables_.size() - 1);
}

namespace {

double estimateAtom(const Store& store, const QueryAtom& a, const std::vector<bool>& isBound) {
  auto constId = [](const QueryTerm& t) { return t.isVariable ? kAny : t.id; };
  TriplePattern constants{constId(a.s), constId(a.p), constId(a.o)};
  if (constants.s == kNoTerm || constants.p == kNoTerm || constants.o == kNoTerm) return 0;
  double n = static_cast<double>(store.estimate(constants));
  bool sVar = a.s.isVariable && isBound[a.s.var];
  bool oVar = a.o.isVariable && isBound[a.o.var];
  bool pVar = a.p.isVariable && isBound[a.p.var];
  if (!sVar && !oVar && !pVar) return n;
  if (!a.p.isVariable) {
    auto st = store.predicateStats(a.p.id);
    if (sVar && constants.o == kAny) n /= std::max<double>(1, static_cast<double>(st.subjects));
    if (oVar && constants.s == kAny) n /= std::max<double>(1, static_cast<double>(st.objects));
    if (sVar && oVar) n = std::min(n, 1.0);
  } else {
    double terms = std::max<double>(1, static_cast<double>(store.dictionary().size()));
    if (sVar) n /= terms;
    if (oVar) n /= terms;
    if (pVar) n /= 16;
  }
  return std::max(n, 0.5);
}

std::vector<std::uint32_t> filterVars(const QueryFilter& f) {
  std::vector<std::uint32_t> v;
  if (f.lhs.isVariable) v.push_back(f.lhs.var);
  if (f.rhs.isVariable) v.push_back(f.rhs.var);
  return v;
}

struct Operand {
  TermId id = kNoTerm;
  const Term* term = nullptr;  // constant not necessarily in the dictionary
};

std::optional<Number> numberOf(const Dictionary& d, const Operand& x) {
  if (x.id != kNoTerm) return d.number(x.id);
  return x.term->number();
}

TermKind kindOf(const Dictionary& d, const Operand& x) {
  return x.id != kNoTerm ? d.kind(x.id) : x.term->kind;
}

std::string lexicalOf(const Dictionary& d, const Operand& x) {
  if (x.id != kNoTerm) return d.value(x.id);
  return x.term->value;
}

bool sameTerm(const Dictionary& d, const Operand& a, const Operand& b) {
  if (a.id != kNoTerm && b.id != kNoTerm) return a.id == b.id;
  Term ta = a.id != kNoTerm ? d.term(a.id) : *a.term;
  Term tb = b.id != kNoTerm ? d.term(b.id) : *b.term;
  return ta == tb;
}

bool resolve(const QueryTerm& t, std::span<const TermId> row, Operand& out) {
  if (t.isVariable) {
    if (t.var >= row.size() || row[t.var] == kAny) return false;
    out.id = row[t.var];
    return true;
  }
  out.id = t.id;
  out.term = &t.term;
  return true;
}

}  // namespace

bool evaluateFilter(const Dictionary& dict, const QueryFilter& f, std::span<const TermId> row) {
  Operand a, b;
  if (!resolve(f.lhs, row, a) || !resolve(f.rhs, row, b)) return false;
  auto na = numberOf(dict, a), nb = numberOf(dict, b);
  std::partial_ordering order = std::partial_ordering::unordered;
  if (na && nb) {
    order = compare(*na, *nb);
  } else if (f.op == CompareOp::Equal) {
    return sameTerm(dict, a, b);
  } else if (f.op == CompareOp::NotEqual) {
    return !sameTerm(dict, a, b);
  } else if (kindOf(dict, a) == TermKind::Literal && kindOf(dict, b) == TermKind::Literal) {
    order = lexicalOf(dict, a) <=> lexicalOf(dict, b);
  }  // IRIs and blank nodes are only equal or not, never less or greater (as in the reasoner)
  return holds(f.op, order);
}

bool holds(CompareOp op, std::partial_ordering order) {
  switch (op) {
    case CompareOp::Equal:
      return order == 0;
    case CompareOp::NotEqual:
      return order != 0;
    case CompareOp::Less:
      return order < 0;
    case CompareOp::Greater:
      return order > 0;
    case CompareOp::LessEqual:
      return order <= 0;
    case CompareOp::GreaterEqual:
      return order >= 0;
  }
  return false;
}

JoinPlan planJoin(const Store& store, const Query& query) {
  const auto& atoms = query.atoms();
  std::vector<bool> isBound(query.variables().size(), false);
  std::vector<bool> used(atoms.size(), false);
  JoinPlan plan;
  for (std::size_t step = 0; step < atoms.size(); ++step) {
    std::size_t best = atoms.size();
    double bestCost = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      if (used[i]) continue;
      const auto& a = atoms[i];
      bool connected = (a.s.isVariable && isBound[a.s.var]) ||
                       (a.p.isVariable && isBound[a.p.var]) || (a.o.isVariable && isBound[a.o.var]);
      double cost = estimateAtom(store, a, isBound);
      // A cross product is only worth it when the disconnected atom is nearly empty.
      if (step > 0 && !connected) cost = cost * 64 + 1;
      if (best == atoms.size() || cost < bestCost) {
        best = i;
        bestCost = cost;
      }
    }
    used[best] = true;
    plan.order.push_back(best);
    for (const QueryTerm* t : {&atoms[best].s, &atoms[best].p, &atoms[best].o})
      if (t->isVariable) isBound[t->var] = true;
  }
  // Place each filter at the first step where its variables are bound.
  plan.filtersAt.assign(atoms.size(), {});
  std::vector<bool> boundNow(query.variables().size(), false);
  std::vector<bool> placed(query.filters().size(), false);
  for (std::size_t fi = 0; fi < query.filters().size(); ++fi)
    if (filterVars(query.filters()[fi]).empty()) {
      plan.filtersFirst.push_back(fi);
      placed[fi] = true;
    }
  for (std::size_t step = 0; step < plan.order.size(); ++step) {
    const auto& a = atoms[plan.order[step]];
    for (const QueryTerm* t : {&a.s, &a.p, &a.o})
      if (t->isVariable) boundNow[t->var] = true;
    for (std::size_t fi = 0; fi < query.filters().size(); ++fi) {
      if (placed[fi]) continue;
      auto vars = filterVars(query.filters()[fi]);
      if (std::all_of(vars.begin(), vars.end(), [&](std::uint32_t v) { return boundNow[v]; })) {
        plan.filtersAt[step].push_back(fi);
        placed[fi] = true;
      }
    }
  }
  // Filters over variables no atom binds can never hold; keep them so they reject everything.
  for (std::size_t fi = 0; fi < query.filters().size(); ++fi)
    if (!placed[fi]) plan.filtersFirst.push_back(fi);
  return plan;
}

namespace {

class Evaluator {
 public:
  Evaluator(const Store& store, const Query& query,
            const std::function<bool(std::span<const TermId>)>& onRow)
      : store_(store),
        query_(query),
        onRow_(onRow),
        plan_(planJoin(store, query)),
        row_(query.variables().size(), kAny) {}

  std::size_t run() {
    for (auto fi : plan_.filtersFirst)
      if (!evaluateFilter(store_.dictionary(), query_.filters()[fi], row_)) return 0;
    if (query_.atoms().empty()) {
      count_ = 1;
      onRow_(row_);
      return count_;
    }
    step(0);
    return count_;
  }

 private:
  // Returns false when the caller asked to stop.
  bool step(std::size_t k) {
    if (k == plan_.order.size()) {
      ++count_;
      return onRow_(row_);
    }
    const QueryAtom& a = query_.atoms()[plan_.order[k]];
    auto value = [&](const QueryTerm& t) {
      return t.isVariable ? row_[t.var] : t.id;  // row_ holds kAny while unbound
    };
    TriplePattern q{value(a.s), value(a.p), value(a.o)};
    // Variables this atom binds (those unbound before it).
    bool bindS = a.s.isVariable && q.s == kAny;
    bool bindP = a.p.isVariable && q.p == kAny;
    bool bindO = a.o.isVariable && q.o == kAny;
    auto cursor = store_.match(q);
    Triple t;
    bool go = true;
    while (go && cursor.next(t)) {
      if (bindS) row_[a.s.var] = t.s;
      if (bindP) {
        if (bindS && a.p.var == a.s.var && t.p != t.s) continue;
        row_[a.p.var] = t.p;
      }
      if (bindO) {
        if ((bindS && a.o.var == a.s.var && t.o != t.s) ||
            (bindP && a.o.var == a.p.var && t.o != t.p))
          continue;
        row_[a.o.var] = t.o;
      }
      bool pass = true;
      for (auto fi : plan_.filtersAt[k])
        if (!evaluateFilter(store_.dictionary(), query_.filters()[fi], row_)) {
          pass = false;
          break;
        }
      if (pass) go = step(k + 1);
    }
    if (bindS) row_[a.s.var] = kAny;
    if (bindP) row_[a.p.var] = kAny;
    if (bindO) row_[a.o.var] = kAny;
    return go;
  }

  const Store& store_;
  const Query& query_;
  const std::function<bool(std::span<const TermId>)>& onRow_;
  JoinPlan plan_;
  std::vector<TermId> row_;
  std::size_t count_ = 0;
};

}  // namespace

std::size_t evaluate(const Store& store, const Query& query,
                     const std::function<bool(std::span<const TermId>)>& onRow) {
  return Evaluator(store, query, onRow).run();
}

std::vector<std::vector<TermId>> solve(const Store& store, const Query& query) {
  std::vector<std::vector<TermId>> rows;
  evaluate(store, query, [&](std::span<const TermId> row) {
    rows.emplace_back(row.begin(), row.end());
    return true;
  });
  return rows;
}

}  // namespace ontoplan::kb
