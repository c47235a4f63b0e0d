#pragma once
// Small read and write helpers over the knowledge base for the mission's vocabulary (auv: for
// the ontology, mission: for the instances the simulation creates).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ontoplan/kb/store.hpp"

namespace ontoplan::sim::detail {

inline constexpr const char* kAuv = "http://ontoplan.org/auv#";
inline constexpr const char* kMission = "http://ontoplan.org/mission#";

class KbAccess {
 public:
  explicit KbAccess(kb::Store& store) : store_(store) {}

  kb::TermId auv(const std::string& local) { return store_.intern(kb::Term::iri(kAuv + local)); }
  kb::TermId mission(const std::string& local) {
    return store_.intern(kb::Term::iri(kMission + local));
  }
  kb::TermId type();
  kb::TermId label();
  kb::TermId number(double v) { return store_.intern(kb::Term::real(v)); }
  kb::TermId text(const std::string& s) { return store_.intern(kb::Term::literal(s)); }

  /// Subjects s with (s p o).
  std::vector<kb::TermId> subjects(kb::TermId p, kb::TermId o) const;
  /// Objects o with (s p o).
  std::vector<kb::TermId> objects(kb::TermId s, kb::TermId p) const;
  std::optional<double> numberOf(kb::TermId s, kb::TermId p) const;
  /// (auv:x, auv:y, auv:z) of s, when it has all three.
  std::optional<Eigen::Vector3d> position(kb::TermId s);
  std::string labelOf(kb::TermId s);
  bool has(kb::TermId s, kb::TermId p, kb::TermId o) const {
    return store_.contains(kb::Triple{s, p, o});
  }
  /// Every asserted (s p ?) triple, for replacing a value.
  std::vector<kb::Triple> asserted(kb::TermId s, kb::TermId p) const;

  kb::Store& store() { return store_; }

 private:
  kb::Store& store_;
};

}  // namespace ontoplan::sim::detail
