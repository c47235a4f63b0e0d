#include "fact_mutexes.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <string>

namespace ontoplan::planner::detail {

namespace {

/// A ground fact's predicate and arguments, as numbers.
struct ParsedFact {
  std::uint32_t predicate = 0;
  std::vector<std::uint32_t> args;
};

std::uint32_t intern(std::map<std::string, std::uint32_t>& names, const std::string& s) {
  return names.emplace(s, static_cast<std::uint32_t>(names.size())).first->second;
}

}  // namespace

FactMutexes::FactMutexes(const Task& task) {
  const std::size_t F = task.facts.size();
  std::map<std::string, std::uint32_t> predicates, objects;
  std::vector<ParsedFact> facts(F);
  std::vector<std::uint32_t> arity;
  for (std::size_t f = 0; f < F; ++f) {
    const std::string& text = task.facts[f];
    std::size_t at = text.find(' ');
    facts[f].predicate = intern(predicates, text.substr(0, at));
    while (at != std::string::npos) {
      const std::size_t next = text.find(' ', at + 1);
      facts[f].args.push_back(intern(objects, text.substr(at + 1, next - at - 1)));
      at = next;
    }
    if (arity.size() <= facts[f].predicate) arity.resize(facts[f].predicate + 1, 0);
    arity[facts[f].predicate] =
        std::max(arity[facts[f].predicate], static_cast<std::uint32_t>(facts[f].args.size()));
  }
  // An argument place ("slot") of each predicate.
  std::vector<std::uint32_t> slotBase(arity.size() + 1, 0);
  for (std::size_t p = 0; p < arity.size(); ++p) slotBase[p + 1] = slotBase[p] + arity[p];
  const std::uint32_t S = slotBase.back();
  auto slot = [&](FactId f, std::size_t i) { return slotBase[facts[f].predicate] + i; };
  // A place where two initial facts share their owner can be in no group.
  std::vector<char> excluded(S, 0);
  {
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (auto f : task.initialFacts)
      for (std::size_t i = 0; i < facts[f].args.size(); ++i)
        if (!seen.insert({slot(f, i), facts[f].args[i]}).second) excluded[slot(f, i)] = 1;
  }
  std::vector<std::uint32_t> parent(S);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto required = [](const GroundAction& a, FactId d) {
    return std::binary_search(a.atStart.positive.begin(), a.atStart.positive.end(), d);
  };
  std::vector<char> linked(S, 0);
  for (const auto& a : task.actions)
    for (auto d : a.startEffects.del) {
      if (!required(a, d)) continue;
      for (const auto* adds : {&a.startEffects.add, &a.endEffects.add})
        for (auto x : *adds)
          for (std::size_t i = 0; i < facts[d].args.size(); ++i)
            for (std::size_t j = 0; j < facts[x].args.size(); ++j) {
              const auto sd = slot(d, i), sx = slot(x, j);
              if (facts[d].args[i] != facts[x].args[j] || excluded[sd] || excluded[sx]) continue;
              parent[find(sx)] = find(sd);
              linked[sd] = linked[sx] = 1;
            }
    }
  // Each fact's memberships: (group, owner), one per linked place.
  using Key = std::pair<std::uint32_t, std::uint32_t>;
  std::vector<std::vector<Key>> keys(F);
  for (std::size_t f = 0; f < F; ++f)
    for (std::size_t i = 0; i < facts[f].args.size(); ++i)
      if (const auto s = slot(static_cast<FactId>(f), i); linked[s] && !excluded[s])
        keys[f].push_back({find(s), facts[f].args[i]});
  std::vector<char> invalid(S, 0);
  for (const auto& a : task.actions) {
    std::map<Key, int> balance;
    for (auto d : a.startEffects.del)
      if (required(a, d))
        for (const auto& k : keys[d]) ++balance[k];
    for (const auto* adds : {&a.startEffects.add, &a.endEffects.add})
      for (auto x : *adds)
        for (const auto& k : keys[x]) --balance[k];
    for (const auto& [k, b] : balance)
      if (b < 0) invalid[k.first] = 1;
  }
  for (const auto& tl : task.timedLiterals)
    if (tl.add)
      for (const auto& k : keys[tl.fact]) invalid[k.first] = 1;
  {
    std::map<Key, int> initial;
    for (auto f : task.initialFacts)
      for (const auto& k : keys[f])
        if (++initial[k] > 1) invalid[k.first] = 1;
  }
  std::map<Key, std::uint32_t> instanceIds;
  instancesOf_.resize(F);
  for (std::size_t f = 0; f < F; ++f)
    for (const auto& k : keys[f]) {
      if (invalid[k.first]) continue;
      const auto id =
          instanceIds.emplace(k, static_cast<std::uint32_t>(instanceIds.size())).first->second;
      if (id == members_.size()) members_.emplace_back();
      if (members_[id].empty() || members_[id].back() != f)
        members_[id].push_back(static_cast<FactId>(f));
      instancesOf_[f].push_back(id);
    }
  for (auto& v : instancesOf_) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  // An instance with one member says nothing.
  for (auto& v : instancesOf_)
    v.erase(std::remove_if(v.begin(), v.end(), [&](auto id) { return members_[id].size() < 2; }),
            v.end());
}

bool FactMutexes::mutex(FactId a, FactId b) const {
  if (a == b) return false;
  const auto &x = instancesOf_[a], &y = instancesOf_[b];
  for (std::size_t i = 0, j = 0; i < x.size() && j < y.size();) {
    if (x[i] == y[j]) return true;
    x[i] < y[j] ? ++i : ++j;
  }
  return false;
}

std::vector<FactId> FactMutexes::mutexWith(FactId f) const {
  std::vector<FactId> out;
  for (auto id : instancesOf_[f])
    for (auto g : members_[id])
      if (g != f) out.push_back(g);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ontoplan::planner::detail
