#include "tiny_task.hpp"

namespace ontoplan::oracle {

namespace {

/// splitmix64: the same numbers on every platform (std's distributions are not specified).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return below(100) < percent; }

 private:
  std::uint64_t state_;
};

std::string literals(Facts positive, Facts negative, const char* when, int n) {
  std::string out;
  for (int p = 0; p < n; ++p) {
    if (positive >> p & 1) out += std::string(" (") + when + " (p" + std::to_string(p) + "))";
    if (negative >> p & 1) out += std::string(" (") + when + " (not (p" + std::to_string(p) + ")))";
  }
  return out;
}

}  // namespace

bool TinyTask::negativeConditions() const {
  for (const auto& a : actions)
    if (a.startNegPre | a.overAllNeg | a.endNegPre) return true;
  return false;
}

bool TinyTask::durationInequalities() const {
  for (const auto& a : actions)
    if (a.minDuration != a.maxDuration) return true;
  return false;
}

TinyTask randomTinyTask(std::uint64_t seed) {
  Random r(seed * 0x2545f4914f6cdd1dull + 1);
  TinyTask t;
  t.propositions = 2 + r.below(5);
  const int nActions = 2 + r.below(3);
  const bool negative = r.chance(30);
  auto mask = [&](int percent) {
    Facts m = 0;
    for (int p = 0; p < t.propositions; ++p)
      if (r.chance(percent)) m |= Facts{1} << p;
    return m;
  };
  for (int i = 0; i < nActions; ++i) {
    TinyAction a;
    a.name = "a" + std::to_string(i);
    a.startPre = mask(20);
    a.overAll = mask(12);
    a.endPre = mask(12);
    if (negative) {
      a.startNegPre = mask(8) & ~a.startPre;
      a.overAllNeg = mask(8) & ~a.overAll;
      a.endNegPre = mask(8) & ~a.endPre;
    }
    a.startAdd = mask(25);
    a.startDel = mask(12) & ~a.startAdd;
    a.endAdd = mask(30);
    a.endDel = mask(12) & ~a.endAdd;
    a.minDuration = 1 + r.below(10);
    a.maxDuration = r.chance(25) ? a.minDuration + r.below(8) : a.minDuration;
    t.actions.push_back(a);
  }
  t.init = mask(35);
  t.goal = 0;
  const int goals = 1 + r.below(3);
  Facts added = 0;
  for (const auto& a : t.actions) added |= a.startAdd | a.endAdd;
  for (int g = 0; g < goals; ++g) {
    int p = r.below(t.propositions);
    // Mostly a proposition some action adds (else most tasks are trivially unsolvable).
    for (int tries = 0; tries < 8 && !(added >> p & 1) && r.chance(90); ++tries)
      p = r.below(t.propositions);
    t.goal |= Facts{1} << p;
  }
  if ((t.init & t.goal) == t.goal) t.init &= ~(t.goal & (~t.goal + 1));  // lowest goal false
  return t;
}

std::string domainText(const TinyTask& t) {
  std::string out = "(define (domain tiny)\n  (:requirements :durative-actions";
  if (t.negativeConditions()) out += " :negative-preconditions";
  if (t.durationInequalities()) out += " :duration-inequalities";
  out += ")\n  (:predicates";
  for (int p = 0; p < t.propositions; ++p) out += " (p" + std::to_string(p) + ")";
  out += ")\n";
  for (const auto& a : t.actions) {
    out += "  (:durative-action " + a.name + " :parameters ()\n    :duration ";
    if (a.minDuration == a.maxDuration)
      out += "(= ?duration " + std::to_string(a.minDuration) + ")";
    else
      out += "(and (>= ?duration " + std::to_string(a.minDuration) + ") (<= ?duration " +
             std::to_string(a.maxDuration) + "))";
    out += "\n    :condition (and" +
           literals(a.startPre, a.startNegPre, "at start", t.propositions) +
           literals(a.overAll, a.overAllNeg, "over all", t.propositions) +
           literals(a.endPre, a.endNegPre, "at end", t.propositions) + ")";
    out += "\n    :effect (and" + literals(a.startAdd, a.startDel, "at start", t.propositions) +
           literals(a.endAdd, a.endDel, "at end", t.propositions) + "))\n";
  }
  return out + ")\n";
}

std::string problemText(const TinyTask& t) {
  std::string out = "(define (problem tiny-p) (:domain tiny)\n  (:init";
  for (int p = 0; p < t.propositions; ++p)
    if (t.init >> p & 1) out += " (p" + std::to_string(p) + ")";
  out += ")\n  (:goal (and";
  for (int p = 0; p < t.propositions; ++p)
    if (t.goal >> p & 1) out += " (p" + std::to_string(p) + ")";
  return out + ")))\n";
}

}  // namespace ontoplan::oracle
