// SPARQL 1.1 property paths (section 9, evaluated as in 18.4): the (subject, object) pairs a
// path connects, with either end possibly fixed; * and + as breadth-first reachability (each
// node once: paths count no duplicates, as the spec's ALP function).
#include <deque>
#include <map>
#include <set>

#include "evaluator.hpp"

namespace ontoplan::sparql::detail {

namespace {

using Pairs = std::vector<std::pair<kb::TermId, kb::TermId>>;

}  // namespace

std::vector<std::pair<kb::TermId, kb::TermId>> Evaluator::pathPairs(const Path& path, kb::TermId s,
                                                                    kb::TermId o) {
  using K = Path::Kind;
  Pairs out;
  auto storeOf = [&](kb::TermId id) {
    if (id == kb::kAny) return kb::kAny;
    kb::TermId sid = terms_.storeId(id);
    return sid == kb::kNoTerm ? kb::kNoTerm : sid;
  };
  switch (path.kind) {
    case K::Iri: {
      auto p = store_.dictionary().find(path.iri);
      kb::TermId ss = storeOf(s), oo = storeOf(o);
      if (!p || ss == kb::kNoTerm || oo == kb::kNoTerm) return out;
      auto c = store_.match({ss, *p, oo});
      kb::Triple t;
      while (c.next(t)) out.emplace_back(t.s, t.o);
      return out;
    }
    case K::Inverse: {
      for (const auto& [a, b] : pathPairs(path.parts[0], o, s)) out.emplace_back(b, a);
      return out;
    }
    case K::Alternative: {
      for (const auto& part : path.parts) {
        auto r = pathPairs(part, s, o);
        out.insert(out.end(), r.begin(), r.end());
      }
      return out;
    }
    case K::Sequence: {
      // Left to right from a fixed subject, else right to left from a fixed object.
      Pairs current = pathPairs(path.parts[0], s, path.parts.size() == 1 ? o : kb::kAny);
      for (std::size_t i = 1; i < path.parts.size(); ++i) {
        bool last = i + 1 == path.parts.size();
        Pairs next;
        std::map<kb::TermId, Pairs> cache;
        for (const auto& [a, mid] : current) {
          auto it = cache.find(mid);
          if (it == cache.end())
            it = cache.emplace(mid, pathPairs(path.parts[i], mid, last ? o : kb::kAny)).first;
          for (const auto& [m2, b] : it->second) next.emplace_back(a, b);
        }
        current = std::move(next);
      }
      return current;
    }
    case K::ZeroOrOne:
    case K::ZeroOrMore:
    case K::OneOrMore: {
      bool zero = path.kind != K::OneOrMore, many = path.kind != K::ZeroOrOne;
      // Start nodes: the fixed subject; or, from a fixed object, walk the inverse; or every
      // node of the graph.
      if (s == kb::kAny && o != kb::kAny) {
        Path inv;
        inv.kind = path.kind;
        Path inner;
        inner.kind = K::Inverse;
        inner.parts.push_back(path.parts[0]);
        inv.parts.push_back(std::move(inner));
        for (const auto& [a, b] : pathPairs(inv, o, kb::kAny)) out.emplace_back(b, a);
        return out;
      }
      std::vector<kb::TermId> starts;
      if (s != kb::kAny) {
        starts.push_back(s);
      } else {
        std::set<kb::TermId> nodes;
        auto c = store_.match({kb::kAny, kb::kAny, kb::kAny});
        kb::Triple t;
        while (c.next(t)) {
          nodes.insert(t.s);
          nodes.insert(t.o);
        }
        starts.assign(nodes.begin(), nodes.end());
      }
      for (kb::TermId start : starts) {
        std::set<kb::TermId> seen;
        std::deque<kb::TermId> frontier;
        if (zero) {
          seen.insert(start);
          if (o == kb::kAny || o == start) out.emplace_back(start, start);
        }
        frontier.push_back(start);
        bool first = true;
        while (!frontier.empty()) {
          checkDeadline();
          kb::TermId n = frontier.front();
          frontier.pop_front();
          for (const auto& [a, b] : pathPairs(path.parts[0], n, kb::kAny)) {
            if (!seen.insert(b).second) continue;
            if (o == kb::kAny || o == b) out.emplace_back(start, b);
            if (many) frontier.push_back(b);
          }
          if (!many && first) break;
          first = false;
        }
      }
      return out;
    }
    case K::Negated: {
      auto in = [&](const std::vector<kb::Term>& set, kb::TermId p) {
        kb::Term t = store_.dictionary().term(p);
        for (const auto& x : set)
          if (x == t) return true;
        return false;
      };
      kb::TermId ss = storeOf(s), oo = storeOf(o);
      if (ss == kb::kNoTerm || oo == kb::kNoTerm) return out;
      bool forward = !path.negatedForward.empty() || path.negatedInverse.empty();
      kb::Triple t;
      if (forward) {
        auto c = store_.match({ss, kb::kAny, oo});
        while (c.next(t))
          if (!in(path.negatedForward, t.p)) out.emplace_back(t.s, t.o);
      }
      if (!path.negatedInverse.empty()) {
        auto c = store_.match({oo, kb::kAny, ss});
        while (c.next(t))
          if (!in(path.negatedInverse, t.p)) out.emplace_back(t.o, t.s);
      }
      return out;
    }
  }
  return out;
}

}  // namespace ontoplan::sparql::detail
