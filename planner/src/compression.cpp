#include "compression.hpp"
#include "contains.hpp"

#include <algorithm>

namespace ontoplan::planner::detail {

std::vector<char> compressionSafeActions(const Task& task, CompressionRule rule) {
  auto sets = compressionSafeSets(task);
  return rule == CompressionRule::AsPopf ? std::move(sets.asPopf) : std::move(sets.losesNoPlan);
}

CompressionSafeSets compressionSafeSets(const Task& task) {
  const std::size_t F = task.facts.size();
  std::vector<char> neededFalse(F, 0), neededTrue(F, 0), touchedByTimedLiteral(F, 0),
      lockLike(F, 1);
  for (auto f : task.goal.negative) neededFalse[f] = 1;
  for (const auto& tl : task.timedLiterals) touchedByTimedLiteral[tl.fact] = 1;
  for (const auto& a : task.actions) {
    for (const auto* c : {&a.atStart, &a.overAll, &a.atEnd}) {
      for (auto f : c->negative) neededFalse[f] = 1;
      for (auto f : c->positive) neededTrue[f] = 1;
    }
    // Whoever needs f must hold it as a lock: over all and deleted at the end, or taken
    // at the start.
    for (auto f : a.overAll.positive)
      if (!a.endEffects.deletes(f)) lockLike[f] = 0;
    for (auto f : a.atStart.positive)
      if (!contains(a.overAll.positive, f) && !a.startEffects.deletes(f)) lockLike[f] = 0;
    for (auto f : a.atEnd.positive)
      if (!contains(a.overAll.positive, f)) lockLike[f] = 0;
  }
  for (auto f : task.goal.positive) lockLike[f] = 0, neededTrue[f] = 1;
  // The snaps that delete f without needing it (a start: not a condition at start or over
  // all; an end: not at end or over all), counted per fact; each action's own start stands
  // apart, for its end re-adding what its start took is no loss.
  std::vector<std::uint32_t> blindDeleters(F, 0);
  auto startDeletesBlindly = [](const GroundAction& a, FactId f) {
    return !contains(a.atStart.positive, f) && !contains(a.overAll.positive, f);
  };
  for (const auto& a : task.actions) {
    for (auto f : a.startEffects.del)
      if (!a.startEffects.adds(f) && startDeletesBlindly(a, f)) ++blindDeleters[f];
    for (auto f : a.endEffects.del)
      if (!a.endEffects.adds(f) && !contains(a.atEnd.positive, f) &&
          !contains(a.overAll.positive, f))
        ++blindDeleters[f];
  }
  CompressionSafeSets sets{std::vector<char>(task.actions.size(), 0),
                           std::vector<char>(task.actions.size(), 0)};
  for (std::size_t i = 0; i < task.actions.size(); ++i) {
    const auto& a = task.actions[i];
    if (!a.durative || !a.atEnd.numeric.empty() || !a.endEffects.numeric.empty()) continue;
    bool ok = true, noBlindDeleter = true;
    for (auto f : a.atEnd.positive) ok = ok && contains(a.overAll.positive, f);
    for (auto f : a.atEnd.negative) ok = ok && contains(a.overAll.negative, f);
    for (auto f : a.endEffects.add) {
      ok = ok && !neededFalse[f] && !touchedByTimedLiteral[f];
      // Where another snap deletes f blindly, the end giving f comes after it in a plan that
      // needs f afterwards: ended at once, it would come first and lose that plan.
      const std::uint32_t own = a.startEffects.deletes(f) && startDeletesBlindly(a, f) ? 1 : 0;
      noBlindDeleter = noBlindDeleter && !(neededTrue[f] && blindDeleters[f] > own);
    }
    for (auto f : a.endEffects.del) {
      if (a.endEffects.adds(f) || (!neededTrue[f] && !touchedByTimedLiteral[f])) continue;
      ok = ok && lockLike[f] && !touchedByTimedLiteral[f] && contains(a.overAll.positive, f);
    }
    sets.asPopf[i] = ok ? 1 : 0;
    sets.losesNoPlan[i] = ok && noBlindDeleter ? 1 : 0;
  }
  return sets;
}

}  // namespace ontoplan::planner::detail
