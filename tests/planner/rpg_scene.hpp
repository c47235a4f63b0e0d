#pragma once
// A ground task with a state reached by a script of snaps, and its relaxed plan there: the
// fixture of the heuristic's tests on small domains of their own.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../../planner/src/snap_transition.hpp"
#include "../../planner/src/temporal_rpg.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/planner/grounder.hpp"

namespace ontoplan::planner::test {

/// A domain and problem, ground, and the state a script of snaps leads to from the initial one.
struct RpgScene {
  RpgScene(const std::string& domainText, const std::string& problemText)
      : domain(pddl::parseDomain(domainText)),
        parsed(pddl::parseProblem(problemText, domain)),
        grounded(ground(domain, parsed)),
        transition(grounded.task),
        state(detail::initialState(grounded.task)) {}
  std::uint32_t action(const std::string& text) const {
    const auto& actions = grounded.task.actions;
    for (std::uint32_t a = 0; a < actions.size(); ++a)
      if (actions[a].text() == text) return a;
    ADD_FAILURE() << "no ground action " << text;
    return 0;
  }
  /// Starts the action, 0.001 after the snap before.
  void start(const std::string& text) {
    apply(detail::StepKind::Start, action(text));
    starts.push_back(time);
    time += 0.001;
  }
  void end(const std::string& text) {
    const auto a = action(text);
    const auto it = std::find_if(state.open.begin(), state.open.end(),
                                 [&](const detail::OpenAction& o) { return o.action == a; });
    ASSERT_NE(it, state.open.end()) << text;
    starts.erase(starts.begin() + (it - state.open.begin()));
    apply(detail::StepKind::End, static_cast<std::uint32_t>(it - state.open.begin()));
  }
  /// The heuristic in the state, every fact taken as true since 0.
  detail::RpgResult evaluate(bool repairDeletedGoals = false) const {
    detail::TemporalRpg rpg(grounded.task, 0.001);
    return rpg.evaluate(state, std::vector<double>(grounded.task.facts.size(), 0), starts, false, 0,
                        detail::AchieverChoice::Earliest, repairDeletedGoals);
  }
  /// The starts of the relaxed plan, in its order.
  std::vector<std::string> relaxedStarts(const detail::RpgResult& r) const {
    std::vector<std::string> out;
    for (const auto& s : r.relaxedPlan)
      if (!s.end) out.push_back(grounded.task.actions[s.action].text());
    return out;
  }

  pddl::Domain domain;
  pddl::Problem parsed;
  GroundingResult grounded;
  detail::SnapTransition transition;
  detail::State state;
  std::vector<double> starts;  // of the open actions, in state.open's order
  double time = 0;

 private:
  void apply(detail::StepKind kind, std::uint32_t id) {
    detail::State next;
    detail::Step step;
    ASSERT_TRUE(transition.apply(state, kind, id, ++depth, next, step));
    state = std::move(next);
  }
  std::uint32_t depth = 0;
};

}  // namespace ontoplan::planner::test
