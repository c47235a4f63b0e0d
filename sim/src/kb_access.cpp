// Knowledge-base helpers for the mission.
#include "kb_access.hpp"

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::sim::detail {

kb::TermId KbAccess::type() {
  return store_.intern(kb::Term::iri(std::string(kb::vocab::kRdfType)));
}
kb::TermId KbAccess::label() {
  return store_.intern(kb::Term::iri(std::string(kb::vocab::kRdfs) + "label"));
}

std::vector<kb::TermId> KbAccess::subjects(kb::TermId p, kb::TermId o) const {
  std::vector<kb::TermId> out;
  auto cursor = store_.match({kb::kAny, p, o});
  for (kb::Triple t; cursor.next(t);) out.push_back(t.s);
  return out;
}

std::vector<kb::TermId> KbAccess::objects(kb::TermId s, kb::TermId p) const {
  std::vector<kb::TermId> out;
  auto cursor = store_.match({s, p, kb::kAny});
  for (kb::Triple t; cursor.next(t);) out.push_back(t.o);
  return out;
}

std::optional<double> KbAccess::numberOf(kb::TermId s, kb::TermId p) const {
  for (auto o : objects(s, p))
    if (auto n = store_.dictionary().term(o).number()) return n->asDouble();
  return std::nullopt;
}

std::optional<Eigen::Vector3d> KbAccess::position(kb::TermId s) {
  auto x = numberOf(s, auv("x")), y = numberOf(s, auv("y")), z = numberOf(s, auv("z"));
  if (!x || !y || !z) return std::nullopt;
  return Eigen::Vector3d(*x, *y, *z);
}

std::string KbAccess::labelOf(kb::TermId s) {
  for (auto o : objects(s, label())) return store_.dictionary().term(o).value;
  return store_.dictionary().term(s).value;
}

std::vector<kb::Triple> KbAccess::asserted(kb::TermId s, kb::TermId p) const {
  std::vector<kb::Triple> out;
  auto cursor = store_.graph(kb::Graph::Asserted).match({s, p, kb::kAny});
  for (kb::Triple t; cursor.next(t);) out.push_back(t);
  return out;
}

}  // namespace ontoplan::sim::detail
