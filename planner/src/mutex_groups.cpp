#include "mutex_groups.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>

namespace ontoplan::planner::detail {

namespace {

/// "at auv0 wp1" -> ("at", "auv0"); a fact without arguments has no owner.
std::pair<std::string, std::string> predicateAndOwner(const std::string& fact) {
  auto a = fact.find(' ');
  if (a == std::string::npos) return {fact, ""};
  auto b = fact.find(' ', a + 1);
  return {fact.substr(0, a), fact.substr(a + 1, b == std::string::npos ? b : b - a - 1)};
}

}  // namespace

std::vector<std::int64_t> atMostOneGroups(const Task& task) {
  const std::size_t F = task.facts.size();
  std::map<std::string, std::size_t> predicateIndex, ownerIndex;
  std::vector<std::size_t> pred(F), owner(F);
  std::vector<char> owned(F, 0);
  for (std::size_t f = 0; f < F; ++f) {
    auto [p, o] = predicateAndOwner(task.facts[f]);
    pred[f] = predicateIndex.emplace(p, predicateIndex.size()).first->second;
    owned[f] = !o.empty();
    owner[f] = ownerIndex.emplace(o, ownerIndex.size()).first->second;
  }
  // A predicate with two initial facts for one owner is in no at-most-one group (it would
  // spoil any group it joined: "can_observe_pillar auv0 ..." beside "at auv0 wp0").
  std::vector<char> several(predicateIndex.size(), 0);
  {
    std::map<std::pair<std::size_t, std::size_t>, int> count;
    for (auto f : task.initialFacts)
      if (owned[f] && ++count[{pred[f], owner[f]}] > 1) several[pred[f]] = 1;
  }
  // Candidate groups: predicates exchanged for one owner by some action.
  std::vector<std::size_t> parent(predicateIndex.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> linked(predicateIndex.size(), 0);
  for (const auto& a : task.actions)
    for (auto d : a.startEffects.del) {
      if (!owned[d] || several[pred[d]] ||
          !std::binary_search(a.atStart.positive.begin(), a.atStart.positive.end(), d))
        continue;
      for (const auto* adds : {&a.startEffects.add, &a.endEffects.add})
        for (auto x : *adds)
          if (owned[x] && !several[pred[x]] && owner[x] == owner[d]) {
            parent[find(pred[x])] = find(pred[d]);
            linked[pred[x]] = linked[pred[d]] = 1;
          }
    }
  std::vector<char> valid(predicateIndex.size(), 1);
  auto groupOf = [&](FactId f) -> std::int64_t {
    if (!owned[f] || !linked[pred[f]]) return -1;
    return static_cast<std::int64_t>(find(pred[f]));
  };
  // Verify: per action and owner, adds <= deletes of required facts at the start.
  for (const auto& a : task.actions) {
    std::map<std::pair<std::int64_t, std::size_t>, int> balance;
    for (auto d : a.startEffects.del)
      if (auto g = groupOf(d);
          g >= 0 && std::binary_search(a.atStart.positive.begin(), a.atStart.positive.end(), d))
        ++balance[{g, owner[d]}];
    for (const auto* adds : {&a.startEffects.add, &a.endEffects.add})
      for (auto x : *adds)
        if (auto g = groupOf(x); g >= 0) --balance[{g, owner[x]}];
    for (const auto& [key, b] : balance)
      if (b < 0) valid[static_cast<std::size_t>(key.first)] = 0;
  }
  for (const auto& tl : task.timedLiterals)
    if (auto g = groupOf(tl.fact); g >= 0 && tl.add) valid[static_cast<std::size_t>(g)] = 0;
  std::map<std::pair<std::int64_t, std::size_t>, int> initial;
  for (auto f : task.initialFacts)
    if (auto g = groupOf(f); g >= 0 && ++initial[{g, owner[f]}] > 1)
      valid[static_cast<std::size_t>(g)] = 0;
  std::vector<std::int64_t> out(F, -1);
  const auto owners = static_cast<std::int64_t>(ownerIndex.size());
  for (std::size_t f = 0; f < F; ++f)
    if (auto g = groupOf(static_cast<FactId>(f)); g >= 0 && valid[static_cast<std::size_t>(g)])
      out[f] = g * owners + static_cast<std::int64_t>(owner[f]);
  return out;
}

}  // namespace ontoplan::planner::detail
