// Applying a SPARQL 1.1 Update request to the store's asserted graph (section 3 of the Update
// spec, on the one default graph).
#include "ontoplan/sparql/update.hpp"

#include <set>
#include <stdexcept>

#include "evaluator.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/rdf_io.hpp"

namespace ontoplan::sparql {

namespace {

using detail::Row;

// Fresh blank nodes for one operation (or one solution of a template): labels that no term of
// the store has yet.
class BlankMaker {
 public:
  explicit BlankMaker(const kb::Store& store) : store_(store) {}
  kb::Term operator()(VarId v) {
    auto it = made_.find(v);
    if (it != made_.end()) return it->second;
    kb::Term t;
    do {
      t = kb::Term::blank("u" + std::to_string(store_.revision()) + "_" + std::to_string(++n_));
    } while (store_.dictionary().find(t));
    made_.emplace(v, t);
    return t;
  }
  void nextSolution() { made_.clear(); }

 private:
  const kb::Store& store_;
  std::map<VarId, kb::Term> made_;
  unsigned long n_ = 0;
};

struct Changes {
  std::vector<std::array<kb::Term, 3>> remove, insert;
};

bool isBlankVar(const UpdateRequest& r, const Node& n) {
  return n.isVar && r.variables[n.var].rfind("_:", 0) == 0;
}

// A template instantiated on a solution; triples with an unbound or misplaced term are left
// out (as CONSTRUCT does).
void instantiate(const UpdateRequest& r, const std::vector<TriplePattern>& tpl, const Row* row,
                 detail::TermTable* terms, BlankMaker& blanks,
                 std::vector<std::array<kb::Term, 3>>& out) {
  for (const auto& t : tpl) {
    std::array<kb::Term, 3> parts;
    bool ok = true;
    const Node* nodes[3] = {&t.s, &t.p, &t.o};
    for (int i = 0; i < 3 && ok; ++i) {
      const Node& n = *nodes[i];
      if (!n.isVar) {
        parts[i] = n.term;
      } else if (isBlankVar(r, n)) {
        parts[i] = blanks(n.var);
      } else if (row && (*row)[n.var] != kb::kAny) {
        parts[i] = terms->term((*row)[n.var]);
      } else {
        ok = false;
      }
    }
    if (!ok || parts[0].isLiteral() || !parts[1].isIri()) continue;
    out.push_back(std::move(parts));
  }
}

Changes changesOf(const kb::Store& store, const UpdateRequest& r, const UpdateOperation& op) {
  Changes c;
  BlankMaker blanks(store);
  using K = UpdateOperation::Kind;
  if (op.kind == K::InsertData) {
    instantiate(r, op.insert, nullptr, nullptr, blanks, c.insert);
    return c;
  }
  if (op.kind == K::DeleteData) {
    instantiate(r, op.remove, nullptr, nullptr, blanks, c.remove);
    return c;
  }
  detail::Evaluator ev(store, r.variables);
  ev.setBase(r.base);
  Row empty(r.variables.size(), kb::kAny);
  detail::Rows rows = ev.pattern(op.where, empty);
  for (const auto& row : rows) {
    blanks.nextSolution();
    instantiate(r, op.remove, &row, &ev.terms(), blanks, c.remove);
    instantiate(r, op.insert, &row, &ev.terms(), blanks, c.insert);
  }
  return c;
}

}  // namespace

UpdateStats applyUpdate(kb::Store& store, const UpdateRequest& request) {
  UpdateStats stats;
  using K = UpdateOperation::Kind;
  for (const auto& op : request.operations) {
    auto refuse = [&](const std::string& why) {
      if (!op.silent) throw std::runtime_error(op.verb.empty() ? why : op.verb + ": " + why);
    };
    if (!op.unsupported.empty()) {
      refuse(op.unsupported);
      continue;
    }
    if (op.kind == K::Load) {
      if (op.iri.rfind("http:", 0) == 0 || op.iri.rfind("https:", 0) == 0) {
        refuse("cannot load " + op.iri + ": ontoplan reads files, not the network");
        continue;
      }
      try {
        kb::loadFile(store, kb::pathOfFileIri(op.iri));
      } catch (const base::InputError&) {
        if (!op.silent) throw;
      }
      continue;
    }
    if (op.kind == K::Create) {
      refuse("named graphs are not supported: ontoplan has one default graph");
      continue;
    }
    if (op.kind == K::Transfer) {
      if (op.target != "DEFAULT" || op.destination != "DEFAULT")
        refuse("named graphs are not supported: ontoplan has one default graph");
      continue;  // DEFAULT to DEFAULT changes nothing
    }
    if (op.kind == K::Clear) {
      if (op.target == "NAMED") continue;  // there are none
      if (op.target != "DEFAULT" && op.target != "ALL") {
        refuse("there is no graph <" + op.target + ">: ontoplan has one default graph");
        continue;
      }
      auto all = store.triples(kb::Graph::Asserted);
      auto tx = store.begin();
      for (const auto& t : all) tx.remove(t, kb::Graph::Asserted);
      stats.deleted += tx.commit().assertedRemoved.size();
      continue;
    }
    Changes c = changesOf(store, request, op);
    auto tx = store.begin();
    for (const auto& t : c.remove) tx.remove(t[0], t[1], t[2]);
    for (const auto& t : c.insert) tx.add(t[0], t[1], t[2]);
    const auto& ev = tx.commit();
    stats.deleted += ev.assertedRemoved.size();
    stats.inserted += ev.assertedAdded.size();
  }
  return stats;
}

}  // namespace ontoplan::sparql
