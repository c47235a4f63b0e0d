#include "brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_set>

namespace ontoplan::oracle {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Snap {
  int action = 0;
  bool end = false;
};

struct SnapSets {
  Facts pre = 0, negPre = 0, add = 0, del = 0;
};

SnapSets snapOf(const TinyAction& a, bool end) {
  return end ? SnapSets{a.endPre, a.endNegPre, a.endAdd, a.endDel}
             : SnapSets{a.startPre, a.startNegPre, a.startAdd, a.startDel};
}

bool applicable(const SnapSets& s, Facts facts) {
  return (facts & s.pre) == s.pre && (facts & s.negPre) == 0;
}

/// Two snaps at one time interfere when one changes what the other reads, or one adds what
/// the other deletes (VAL's mutual exclusion).
bool interfere(const SnapSets& x, const SnapSets& y) {
  const Facts readsX = x.pre | x.negPre, readsY = y.pre | y.negPre;
  const Facts writesX = x.add | x.del, writesY = y.add | y.del;
  return (writesX & readsY) || (writesY & readsX) || (x.add & y.del) || (y.add & x.del);
}

bool invariantHolds(const TinyAction& a, Facts facts) {
  return (facts & a.overAll) == a.overAll && (facts & a.overAllNeg) == 0;
}

/// A state of the search: the world after `happenings` happenings, and the all-pairs shortest
/// distances of the temporal network over the origin (node 0) and the happenings (1..k):
/// t_j - t_i <= dist(i, j).
struct Frontier {
  Facts facts = 0;
  std::vector<std::pair<int, int>> open;  // (action, happening of its start), by action
  std::vector<int> used;                  // instances started, per action
  int happenings = 0;
  std::vector<double> dist;  // (happenings + 1)^2, row-major
  std::size_t archive = 0;   // its entry in the archive (for the plan)
  double d(int i, int j) const { return dist[static_cast<std::size_t>(i * (happenings + 1) + j)]; }
};

/// What is kept of every state for the plan: its parent and the snaps of its last happening.
struct Archived {
  std::size_t parent = 0;
  std::vector<Snap> snaps;
};

std::string keyOf(const Frontier& f) {
  std::string key;
  auto put = [&](std::int64_t x) { key.append(reinterpret_cast<const char*>(&x), sizeof x); };
  put(f.facts);
  for (int u : f.used) put(u);
  std::vector<int> nodes{f.happenings};
  for (auto [a, i] : f.open) {
    put(a);
    nodes.push_back(i);
  }
  for (int i : nodes)
    for (int j : nodes) {
      double v = f.d(i, j);
      put(std::isinf(v) ? std::numeric_limits<std::int64_t>::max() : std::llround(v * 1e6));
    }
  return key;
}

/// Adds happening n = f.happenings + 1 with its constraints; false when the network has no
/// solution.
bool extend(const Frontier& f, const std::vector<std::pair<int, std::pair<double, double>>>& ends,
            double separation, Frontier& out) {
  const int k = f.happenings, n = k + 1, size = n + 1;
  std::vector<double> d(static_cast<std::size_t>(size * size), kInf);
  auto at = [&](int i, int j) -> double& { return d[static_cast<std::size_t>(i * size + j)]; };
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j) at(i, j) = f.d(i, j);
  at(n, n) = 0;
  // Edges into n (t_n - t_i <= ub) and out of n (t_y - t_n <= w): t_n >= t_k + separation
  // (the first happening at >= 0), and lb <= t_n - t_start <= ub for each end.
  std::vector<std::pair<int, double>> in, outEdges;
  outEdges.emplace_back(k, k == 0 ? 0.0 : -separation);
  for (auto [start, bounds] : ends) {
    in.emplace_back(start, bounds.second);
    outEdges.emplace_back(start, -bounds.first);
  }
  for (int x = 0; x <= k; ++x)
    for (auto [y, w] : in) at(x, n) = std::min(at(x, n), f.d(x, y) + w);
  for (int x = 0; x <= k; ++x)
    for (auto [y, w] : outEdges) at(n, x) = std::min(at(n, x), w + f.d(y, x));
  for (int x = 0; x <= k; ++x)
    if (at(x, n) + at(n, x) < -1e-9) return false;
  for (int x = 0; x <= k; ++x)
    for (int y = 0; y <= k; ++y) at(x, y) = std::min(at(x, y), at(x, n) + at(n, y));
  out.dist = std::move(d);
  out.happenings = n;
  return true;
}

}  // namespace

OracleResult bruteForce(const TinyTask& task, const OracleLimits& limits) {
  OracleResult result;
  const int nActions = static_cast<int>(task.actions.size());
  std::vector<Archived> archive{{}};
  Frontier root;
  root.facts = task.init;
  root.used.assign(task.actions.size(), 0);
  root.dist = {0};
  std::unordered_set<std::string> seen{keyOf(root)};
  std::vector<Frontier> layer{root};
  auto goal = [&](const Frontier& f) {
    return f.open.empty() && (f.facts & task.goal) == task.goal;
  };
  auto finish = [&](const Frontier& f) {
    std::vector<std::pair<int, std::vector<Snap>>> happenings;  // (index, snaps)
    int index = f.happenings;
    for (std::size_t a = f.archive; a != 0; a = archive[a].parent, --index)
      happenings.emplace_back(index, archive[a].snaps);
    std::reverse(happenings.begin(), happenings.end());
    auto time = [&](int i) { return -f.d(i, 0); };
    std::vector<OracleStep> plan;
    std::vector<std::pair<int, int>> started;  // (action, happening)
    for (const auto& [i, snaps] : happenings)
      for (const auto& s : snaps) {
        if (!s.end) {
          started.emplace_back(s.action, i);
          continue;
        }
        auto it = std::find_if(started.begin(), started.end(),
                               [&](const auto& p) { return p.first == s.action; });
        plan.push_back({s.action, time(it->second), time(i) - time(it->second)});
        started.erase(it);
      }
    std::sort(plan.begin(), plan.end(),
              [](const OracleStep& a, const OracleStep& b) { return a.start < b.start; });
    result.plan = std::move(plan);
  };
  if (goal(root)) {
    finish(root);
    return result;
  }
  for (int depth = 0; depth < limits.maxHappenings && !layer.empty(); ++depth) {
    std::vector<Frontier> next;
    for (const Frontier& f : layer) {
      // The snaps that may happen now, each alone.
      std::vector<Snap> candidates;
      for (const auto& [a, i] : f.open)
        if (applicable(snapOf(task.actions[a], true), f.facts)) candidates.push_back({a, true});
      for (int a = 0; a < nActions; ++a) {
        bool isOpen =
            std::any_of(f.open.begin(), f.open.end(), [&](const auto& p) { return p.first == a; });
        if (!isOpen && f.used[a] < limits.maxInstancesPerAction &&
            applicable(snapOf(task.actions[a], false), f.facts))
          candidates.push_back({a, false});
      }
      // Every set of up to maxSnapsPerHappening of them that do not interfere.
      std::vector<Snap> chosen;
      auto tryHappening = [&]() {
        Frontier g;
        Facts add = 0, del = 0;
        std::vector<std::pair<int, std::pair<double, double>>> ends;
        g.open = f.open;
        g.used = f.used;
        for (const auto& s : chosen) {
          const TinyAction& a = task.actions[s.action];
          SnapSets x = snapOf(a, s.end);
          add |= x.add;
          del |= x.del;
          if (s.end) {
            auto it = std::find_if(g.open.begin(), g.open.end(),
                                   [&](const auto& p) { return p.first == s.action; });
            ends.push_back({it->second, {a.minDuration, a.maxDuration}});
            g.open.erase(it);
          } else {
            g.open.emplace_back(s.action, f.happenings + 1);
            ++g.used[s.action];
          }
        }
        std::sort(g.open.begin(), g.open.end());
        g.facts = (f.facts & ~del) | add;
        for (const auto& [a, i] : g.open)
          if (!invariantHolds(task.actions[a], g.facts)) return false;
        if (!extend(f, ends, limits.separation, g)) return false;
        // An open action that can no longer end within its longest duration is a dead end.
        for (const auto& [a, i] : g.open)
          if (-g.d(g.happenings, i) + limits.separation > task.actions[a].maxDuration + 1e-9)
            return false;
        if (!seen.insert(keyOf(g)).second) return false;
        g.archive = archive.size();
        archive.push_back({f.archive, chosen});
        if (goal(g)) {
          finish(g);
          return true;
        }
        next.push_back(std::move(g));
        return false;
      };
      std::function<bool(std::size_t)> choose = [&](std::size_t from) -> bool {
        for (std::size_t c = from; c < candidates.size(); ++c) {
          const Snap& s = candidates[c];
          bool clash = false;
          for (const auto& o : chosen)
            if (o.action == s.action || interfere(snapOf(task.actions[o.action], o.end),
                                                  snapOf(task.actions[s.action], s.end)))
              clash = true;
          if (clash) continue;
          chosen.push_back(s);
          if (tryHappening()) return true;
          if (static_cast<int>(chosen.size()) < limits.maxSnapsPerHappening && choose(c + 1))
            return true;
          chosen.pop_back();
        }
        return false;
      };
      if (choose(0)) {
        result.states = seen.size();
        return result;
      }
      if (seen.size() > limits.maxStates) {
        result.states = seen.size();
        return result;
      }
    }
    layer = std::move(next);
  }
  result.states = seen.size();
  result.complete = true;
  return result;
}

bool oracleAccepts(const TinyTask& task, const std::vector<OracleStep>& plan, double tolerance,
                   std::string* why) {
  auto fail = [&](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  struct Event {
    double time;
    std::size_t step;
    bool end;
  };
  std::vector<Event> events;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const OracleStep& s = plan[i];
    if (s.action < 0 || s.action >= static_cast<int>(task.actions.size()))
      return fail("no such action");
    const TinyAction& a = task.actions[static_cast<std::size_t>(s.action)];
    if (!(s.duration > 0)) return fail(a.name + ": the duration must be positive");
    bool fits = a.minDuration == a.maxDuration ? std::fabs(s.duration - a.minDuration) < tolerance
                                               : tolerance >= a.minDuration - s.duration &&
                                                     s.duration - a.maxDuration <= tolerance;
    if (!fits) return fail(a.name + ": duration out of bounds");
    events.push_back({s.start, i, false});
    events.push_back({s.start + s.duration, i, true});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& x, const Event& y) { return x.time < y.time; });
  std::vector<std::size_t> startAt(plan.size()), endAt(plan.size());
  std::vector<std::vector<Event>> happenings;
  for (std::size_t i = 0; i < events.size();) {
    const double first = events[i].time;
    happenings.emplace_back();
    for (; i < events.size() && events[i].time <= first + tolerance / 10; ++i) {
      (events[i].end ? endAt : startAt)[events[i].step] = happenings.size() - 1;
      happenings.back().push_back(events[i]);
    }
  }
  Facts facts = task.init;
  for (std::size_t h = 0; h < happenings.size(); ++h) {
    const auto& happening = happenings[h];
    std::vector<SnapSets> snaps;
    for (const auto& e : happening) {
      const TinyAction& a = task.actions[static_cast<std::size_t>(plan[e.step].action)];
      snaps.push_back(snapOf(a, e.end));
      if (!applicable(snaps.back(), facts))
        return fail(a.name + (e.end ? " end" : " start") + ": condition false");
    }
    for (std::size_t x = 0; x < snaps.size(); ++x)
      for (std::size_t y = x + 1; y < snaps.size(); ++y)
        if (interfere(snaps[x], snaps[y])) return fail("interfering snaps at one happening");
    Facts add = 0, del = 0;
    for (const auto& s : snaps) {
      add |= s.add;
      del |= s.del;
    }
    facts = (facts & ~del) | add;
    for (std::size_t i = 0; i < plan.size(); ++i)
      if (startAt[i] <= h && h < endAt[i] &&
          !invariantHolds(task.actions[static_cast<std::size_t>(plan[i].action)], facts))
        return fail(task.actions[static_cast<std::size_t>(plan[i].action)].name +
                    ": invariant broken");
  }
  if ((facts & task.goal) != task.goal) return fail("goal false at the end");
  return true;
}

}  // namespace ontoplan::oracle
