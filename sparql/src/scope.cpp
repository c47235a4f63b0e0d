#include "scope.hpp"

#include <algorithm>

namespace ontoplan::sparql::detail {

void inScopeVariables(const Pattern& p, std::vector<VarId>& out) {
  auto add = [&](VarId v) {
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  };
  for (const auto& t : p.triples)
    for (const Node* n : {&t.s, &t.p, &t.o})
      if (n->isVar) add(n->var);
  for (const auto& c : p.children) inScopeVariables(c, out);
  if (p.kind == Pattern::Kind::Extend) add(p.var);
  for (VarId v : p.valueVars) add(v);
  if (p.kind == Pattern::Kind::SubSelect) {
    if (p.query->selectAll)
      inScopeVariables(p.query->where, out);
    else
      for (const auto& pr : p.query->projection) add(pr.var);
  }
}

}  // namespace ontoplan::sparql::detail
