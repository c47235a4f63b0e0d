#include "ontoplan/pddl/validator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ontoplan/pddl/writer.hpp"
#include "world_state.hpp"

namespace ontoplan::pddl {

namespace {

using detail::Bindings;
using detail::Changes;
using detail::Evaluator;
using detail::Footprint;
using detail::WorldState;

struct GroundStep {
  const Action* action = nullptr;
  Bindings bindings;
  double start = 0, duration = 0;
  unsigned line = 0;
  std::string label;  // (name args)
  /// The happenings of its start and its end (the same for an instantaneous action).
  std::size_t startHappening = 0, endHappening = 0;
  double end() const { return start + duration; }
};

struct Event {
  enum class Kind { Start, End, Instant, Timed };
  Kind kind;
  double time;
  std::size_t step = 0;              // Start, End, Instant
  const InitElement* til = nullptr;  // Timed
  // Which part of the action's conditions and effects this event runs.
  TimeSpec when() const {
    return kind == Kind::Start ? TimeSpec::AtStart
           : kind == Kind::End ? TimeSpec::AtEnd
                               : TimeSpec::None;
  }
};

/// Whether a duration meets `?duration op bound`, with VAL's arithmetic (its
/// DurativeActionElement::confirmPrecondition): = within the tolerance (strictly), >= and <=
/// up to the tolerance. The default tolerance is 0.001 here, not VAL's 0.01. (PDDL2.1 has no
/// strict duration constraint; the parser refuses them.)
bool durationFits(double duration, Comparison op, double bound, double tolerance) {
  switch (op) {
    case Comparison::Greater:
      return duration > bound;
    case Comparison::Less:
      return duration < bound;
    case Comparison::GreaterEqual:
      return tolerance >= bound - duration;
    case Comparison::LessEqual:
      return duration - bound <= tolerance;
    case Comparison::Equal:
      return (duration > bound ? duration - bound : bound - duration) < tolerance;
  }
  return false;
}

/// Runs one plan; the first failure ends it with a message.
class Run {
 public:
  Run(const Domain& d, const Problem& p, const Plan& plan, const ValidationOptions& o)
      : d_(d), p_(p), plan_(plan), o_(o), ev_(d, p) {}

  ValidationResult go() {
    try {
      initialState();
      groundSteps();
      events();
      simulate();
      finish();
      result_.valid = true;
    } catch (const Failure& f) {
      result_.valid = false;
      result_.error = f.message;
      result_.failure = f.kind;
    }
    return result_;
  }

 private:
  struct Failure {
    ValidationFailure kind;
    std::string message;
  };
  [[noreturn]] void fail(ValidationFailure kind, std::string m) const {
    throw Failure{kind, std::move(m)};
  }

  std::string where(const GroundStep& s) const {
    return "plan line " + std::to_string(s.line) + ", " + s.label;
  }

  void initialState() {
    for (const auto& e : p_.init) {
      if (e.kind == InitElement::Kind::Fact) state_.facts.insert(ev_.ground(e.atom, {}));
      if (e.kind == InitElement::Kind::FluentValue)
        state_.fluents[ev_.ground(e.atom, {})] = e.value;
    }
  }

  void groundSteps() {
    for (const auto& ps : plan_.steps) {
      GroundStep g;
      g.line = ps.line;
      g.start = ps.time;
      g.label = "(" + ps.action;
      for (const auto& a : ps.args) g.label += " " + a;
      g.label += ")";
      auto it = std::find_if(d_.actions.begin(), d_.actions.end(),
                             [&](const Action& a) { return a.name == ps.action; });
      if (it == d_.actions.end())
        fail(ValidationFailure::Plan, "plan line " + std::to_string(ps.line) +
                                          ": the domain has no action '" + ps.action + "'");
      g.action = &*it;
      if (ps.args.size() != it->parameters.size())
        fail(ValidationFailure::Plan,
             where(g) + ": " + ps.action + " takes " + std::to_string(it->parameters.size()) +
                 " arguments, the plan gives " + std::to_string(ps.args.size()));
      for (std::size_t i = 0; i < ps.args.size(); ++i) {
        const auto& param = it->parameters[i];
        if (!ev_.hasType(ps.args[i], {}))
          fail(ValidationFailure::Plan,
               where(g) + ": '" + ps.args[i] + "' is not an object of the problem");
        if (!ev_.hasType(ps.args[i], param.types))
          fail(ValidationFailure::Plan,
               where(g) + ": '" + ps.args[i] + "' is not of the type of ?" + param.name + " (" +
                   (param.types.empty() ? "object" : param.types[0]) + ")");
        g.bindings[param.name] = ps.args[i];
      }
      if (it->durative) {
        if (!ps.duration)
          fail(ValidationFailure::Plan, where(g) + ": a durative action needs a [duration]");
        if (*ps.duration <= 0)
          fail(ValidationFailure::Plan,
               where(g) + ": the duration must be positive, not " + formatTime(*ps.duration));
        g.duration = *ps.duration;
      }
      steps_.push_back(std::move(g));
    }
  }

  void events() {
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      const auto& s = steps_[i];
      if (s.action->durative) {
        events_.push_back({Event::Kind::Start, s.start, i, nullptr});
        events_.push_back({Event::Kind::End, s.end(), i, nullptr});
      } else {
        events_.push_back({Event::Kind::Instant, s.start, i, nullptr});
      }
    }
    for (const auto& e : p_.init)
      if (e.kind == InitElement::Kind::Timed)
        events_.push_back({Event::Kind::Timed, e.time, 0, &e});
    std::stable_sort(events_.begin(), events_.end(),
                     [](const Event& a, const Event& b) { return a.time < b.time; });
  }

  std::string eventName(const Event& e) const {
    switch (e.kind) {
      case Event::Kind::Start:
        return "the start of " + steps_[e.step].label;
      case Event::Kind::End:
        return "the end of " + steps_[e.step].label;
      case Event::Kind::Instant:
        return steps_[e.step].label;
      case Event::Kind::Timed:
        return "the timed literal " + std::string(e.til->negated ? "(not (" : "(") +
               ev_.ground(e.til->atom, {}) + (e.til->negated ? "))" : ")");
    }
    return "";
  }

  // What an event reads and writes: the conditions of its snap (at start or at end) and the
  // duration's fluents, and its effects. Not the over-all condition: in PDDL2.1 it holds on
  // the open interval between the two snaps, so achieving or ending it at the time of the
  // start or the end is no interference (VAL alike).
  Footprint footprintOf(const Event& e) {
    Footprint f;
    if (e.kind == Event::Kind::Timed) {
      (e.til->negated ? f.deletes : f.adds).insert(ev_.ground(e.til->atom, {}));
      return f;
    }
    GroundStep& s = steps_[e.step];
    const Action& a = *s.action;
    const Condition* c = a.condition ? &*a.condition : nullptr;
    TimeSpec when = e.when();
    for (auto* part : Evaluator::timed(c, when)) ev_.footprint(*part, s.bindings, f);
    if (e.kind == Event::Kind::Start)
      for (const auto& dc : a.duration) ev_.footprint(dc.value, s.bindings, f);
    if (a.effect) ev_.footprint(*a.effect, state_, s.bindings, s.duration, when, f);
    return f;
  }

  static std::string clash(const Footprint& a, const Footprint& b) {
    auto meet = [](const std::set<std::string>& x, const std::set<std::string>& y) {
      for (const auto& k : x)
        if (y.count(k)) return k;
      return std::string();
    };
    for (const auto* w : {&a.adds, &a.deletes, &a.updates, &a.additive})
      if (auto k = meet(*w, b.reads); !k.empty()) return k;
    for (const auto* w : {&b.adds, &b.deletes, &b.updates, &b.additive})
      if (auto k = meet(*w, a.reads); !k.empty()) return k;
    if (auto k = meet(a.adds, b.deletes); !k.empty()) return k;
    if (auto k = meet(b.adds, a.deletes); !k.empty()) return k;
    if (auto k = meet(a.updates, b.updates); !k.empty()) return k;
    if (auto k = meet(a.updates, b.additive); !k.empty()) return k;
    if (auto k = meet(b.updates, a.additive); !k.empty()) return k;
    return {};
  }

  static std::string show(const std::string& key) {
    return key.starts_with("=") ? "the fluent (" + key.substr(1) + ")" : "(" + key + ")";
  }

  void checkConditions(const Event& e, double t) {
    if (e.kind == Event::Kind::Timed) return;
    GroundStep& s = steps_[e.step];
    const Action& a = *s.action;
    const Condition* c = a.condition ? &*a.condition : nullptr;
    TimeSpec when = e.when();
    if (e.kind == Event::Kind::Start) {
      for (const auto& dc : a.duration) {
        double v = ev_.value(dc.value, state_, s.bindings, s.duration);
        if (!durationFits(s.duration, dc.op, v, o_.tolerance))
          fail(ValidationFailure::Duration,
               where(s) + ", time " + formatTime(t) + ": the duration " + formatTime(s.duration) +
                   " breaks (" + toString(dc.op) + " ?duration " + toString(dc.value) +
                   "), which is " + formatNumber(v) + " here");
      }
    }
    const char* label = when == TimeSpec::AtStart ? "at start condition"
                        : when == TimeSpec::AtEnd ? "at end condition"
                                                  : "precondition";
    for (auto* part : Evaluator::timed(c, when)) {
      std::string why;
      if (!ev_.holds(*part, state_, s.bindings, s.duration, &why))
        fail(ValidationFailure::Condition, where(s) + ", time " + formatTime(t) + ": " + label +
                                               " " + toString(*part) + " does not hold: " + why);
    }
  }

  // The over-all conditions of the actions open after happening k: started at or before it,
  // ending after it.
  void checkInvariants(std::size_t k, double t) {
    for (const auto& s : steps_) {
      if (!s.action->durative || s.startHappening > k || s.endHappening <= k) continue;
      const Condition* c = s.action->condition ? &*s.action->condition : nullptr;
      for (auto* part : Evaluator::timed(c, TimeSpec::OverAll)) {
        Bindings b = s.bindings;
        std::string why;
        if (!ev_.holds(*part, state_, b, s.duration, &why))
          fail(ValidationFailure::Invariant, where(s) + " (from " + formatTime(s.start) + " to " +
                                                 formatTime(s.end()) + "): over all condition " +
                                                 toString(*part) + " is broken at time " +
                                                 formatTime(t) + ": " + why);
      }
    }
  }

  void apply(const std::vector<Event>& happening) {
    Changes ch;
    for (const auto& e : happening) {
      if (e.kind == Event::Kind::Timed) {
        (e.til->negated ? ch.deletes : ch.adds).push_back(ev_.ground(e.til->atom, {}));
        continue;
      }
      GroundStep& s = steps_[e.step];
      if (!s.action->effect) continue;
      TimeSpec when = e.when();
      ev_.collect(*s.action->effect, state_, s.bindings, s.duration, when, ch);
    }
    for (const auto& k : ch.deletes) state_.facts.erase(k);
    for (const auto& k : ch.adds) state_.facts.insert(k);
    for (const auto& u : ch.updates) {
      auto it = state_.fluents.find(u.fluent);
      if (u.kind != Effect::Kind::Assign && it == state_.fluents.end())
        throw std::runtime_error("(" + u.fluent + ") has no value to update");
      double& v = state_.fluents[u.fluent];
      switch (u.kind) {
        case Effect::Kind::Assign:
          v = u.value;
          break;
        case Effect::Kind::Increase:
          v += u.value;
          break;
        case Effect::Kind::Decrease:
          v -= u.value;
          break;
        case Effect::Kind::ScaleUp:
          v *= u.value;
          break;
        case Effect::Kind::ScaleDown:
          v /= u.value;
          break;
        default:
          break;
      }
    }
  }

  void simulate() {
    // Events within a tenth of the tolerance of a happening's first event are that happening
    // (VAL's grouping): the rest, however close, are later happenings in time order.
    std::vector<std::vector<Event>> happenings;
    for (std::size_t i = 0; i < events_.size();) {
      const double first = events_[i].time;
      happenings.emplace_back();
      for (; i < events_.size() && events_[i].time <= first + o_.tolerance / 10; ++i) {
        const Event& e = events_[i];
        if (e.kind == Event::Kind::Start || e.kind == Event::Kind::Instant)
          steps_[e.step].startHappening = happenings.size() - 1;
        if (e.kind == Event::Kind::End || e.kind == Event::Kind::Instant)
          steps_[e.step].endHappening = happenings.size() - 1;
        happenings.back().push_back(e);
      }
    }
    for (std::size_t k = 0; k < happenings.size(); ++k) {
      const auto& happening = happenings[k];
      const double t = happening.front().time;
      ++result_.happenings;
      try {
        for (const auto& e : happening) checkConditions(e, t);
        std::vector<Footprint> prints;
        for (const auto& e : happening) prints.push_back(footprintOf(e));
        for (std::size_t a = 0; a < happening.size(); ++a)
          for (std::size_t b = a + 1; b < happening.size(); ++b)
            if (auto key = clash(prints[a], prints[b]); !key.empty())
              fail(ValidationFailure::Interference,
                   "time " + formatTime(t) + ": " + eventName(happening[a]) + " and " +
                       eventName(happening[b]) + " happen together and interfere on " + show(key));
        apply(happening);
        checkInvariants(k, t);
      } catch (const std::runtime_error& e) {
        fail(ValidationFailure::Evaluation, "time " + formatTime(t) + ": " + e.what());
      }
      for (const auto& e : happening)
        if (e.kind != Event::Kind::Timed) result_.makespan = std::max(result_.makespan, e.time);
    }
  }

  void finish() {
    if (p_.goal) {
      Bindings b;
      std::string why;
      bool ok = false;
      try {
        ok = ev_.holds(*p_.goal, state_, b, 0, &why);
      } catch (const std::runtime_error& e) {
        why = e.what();
      }
      if (!ok)
        fail(ValidationFailure::Goal, "the goal does not hold at the end of the plan: " + why);
    }
    if (p_.metric) {
      try {
        result_.metric = ev_.value(p_.metric->expression, state_, {}, 0, result_.makespan);
      } catch (const std::runtime_error& e) {
        fail(ValidationFailure::Metric, std::string("the metric cannot be evaluated: ") + e.what());
      }
    }
  }

  const Domain& d_;
  const Problem& p_;
  const Plan& plan_;
  const ValidationOptions& o_;
  Evaluator ev_;
  WorldState state_;
  std::vector<GroundStep> steps_;
  std::vector<Event> events_;
  ValidationResult result_;
};

}  // namespace

ValidationResult validate(const Domain& domain, const Problem& problem, const Plan& plan,
                          const ValidationOptions& options) {
  return Run(domain, problem, plan, options).go();
}

}  // namespace ontoplan::pddl
