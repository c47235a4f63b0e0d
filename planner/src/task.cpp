#include "ontoplan/planner/task.hpp"

#include <algorithm>
#include <cmath>

namespace ontoplan::planner {

NumExpr NumExpr::constant(double v) {
  NumExpr e;
  e.nodes.push_back({Op::Const, 0, 0, v});
  return e;
}

bool NumExpr::readsDuration() const {
  return std::any_of(nodes.begin(), nodes.end(),
                     [](const Node& n) { return n.op == Op::Duration; });
}

std::vector<FluentId> NumExpr::fluents() const {
  std::vector<FluentId> out;
  for (const auto& n : nodes)
    if (n.op == Op::Fluent && std::find(out.begin(), out.end(), n.a) == out.end())
      out.push_back(n.a);
  return out;
}

namespace {

double eval(const NumExpr& e, std::uint32_t i, const std::vector<double>& values, double duration) {
  const auto& n = e.nodes[i];
  switch (n.op) {
    case NumExpr::Op::Const:
      return n.value;
    case NumExpr::Op::Fluent:
      return n.a < values.size() ? values[n.a] : std::numeric_limits<double>::quiet_NaN();
    case NumExpr::Op::Duration:
      return duration;
    case NumExpr::Op::Neg:
      return -eval(e, n.a, values, duration);
    case NumExpr::Op::Add:
      return eval(e, n.a, values, duration) + eval(e, n.b, values, duration);
    case NumExpr::Op::Sub:
      return eval(e, n.a, values, duration) - eval(e, n.b, values, duration);
    case NumExpr::Op::Mul:
      return eval(e, n.a, values, duration) * eval(e, n.b, values, duration);
    case NumExpr::Op::Div: {
      double d = eval(e, n.b, values, duration);
      return d == 0 ? std::numeric_limits<double>::quiet_NaN() : eval(e, n.a, values, duration) / d;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double evaluate(const NumExpr& e, const std::vector<double>& values, double duration) {
  if (e.nodes.empty()) return 0;
  return eval(e, static_cast<std::uint32_t>(e.nodes.size() - 1), values, duration);
}

bool compare(double lhs, pddl::Comparison op, double rhs) {
  if (std::isnan(lhs) || std::isnan(rhs)) return false;
  switch (op) {
    case pddl::Comparison::Less:
      return lhs < rhs;
    case pddl::Comparison::LessEqual:
      return lhs <= rhs;
    case pddl::Comparison::Equal:
      return lhs == rhs;
    case pddl::Comparison::GreaterEqual:
      return lhs >= rhs;
    case pddl::Comparison::Greater:
      return lhs > rhs;
  }
  return false;
}

bool holds(const NumCondition& c, const std::vector<double>& values) {
  return compare(evaluate(c.lhs, values), c.op, evaluate(c.rhs, values));
}

std::string GroundAction::text() const {
  std::string s = "(" + name;
  for (const auto& a : args) s += ' ' + a;
  return s + ')';
}

}  // namespace ontoplan::planner

namespace ontoplan::planner {

namespace {

std::string exprText(const Task& t, const NumExpr& e, std::uint32_t i) {
  const auto& n = e.nodes[i];
  switch (n.op) {
    case NumExpr::Op::Const: {
      std::string s = std::to_string(n.value);
      s.erase(s.find_last_not_of('0') + 1);
      if (!s.empty() && s.back() == '.') s.pop_back();
      return s;
    }
    case NumExpr::Op::Fluent:
      return n.a < t.fluents.size() ? "(" + t.fluents[n.a] + ")" : "total-time";
    case NumExpr::Op::Duration:
      return "?duration";
    case NumExpr::Op::Neg:
      return "(- " + exprText(t, e, n.a) + ")";
    default: {
      const char* op = n.op == NumExpr::Op::Add   ? "+"
                       : n.op == NumExpr::Op::Sub ? "-"
                       : n.op == NumExpr::Op::Mul ? "*"
                                                  : "/";
      return std::string("(") + op + " " + exprText(t, e, n.a) + " " + exprText(t, e, n.b) + ")";
    }
  }
}

void conditionText(const Task& t, const char* label, const ConditionSet& c, std::string& out) {
  if (c.empty()) return;
  out += std::string("  ") + label + ":";
  for (auto f : c.positive) out += " (" + t.facts[f] + ")";
  for (auto f : c.negative) out += " (not (" + t.facts[f] + "))";
  static const char* ops[] = {"<", "<=", "=", ">=", ">"};
  for (auto i : c.numeric) {
    const auto& nc = t.numConditions[i];
    out += std::string(" (") + ops[static_cast<int>(nc.op)] + " " + toText(t, nc.lhs) + " " +
           toText(t, nc.rhs) + ")";
  }
  out += '\n';
}

void effectText(const Task& t, const char* label, const EffectSet& e, std::string& out) {
  if (e.add.empty() && e.del.empty() && e.numeric.empty()) return;
  out += std::string("  ") + label + ":";
  for (auto f : e.add) out += " (" + t.facts[f] + ")";
  for (auto f : e.del) out += " (not (" + t.facts[f] + "))";
  for (const auto& n : e.numeric) {
    const char* k = n.kind == pddl::Effect::Kind::Assign     ? "assign"
                    : n.kind == pddl::Effect::Kind::Increase ? "increase"
                    : n.kind == pddl::Effect::Kind::Decrease ? "decrease"
                    : n.kind == pddl::Effect::Kind::ScaleUp  ? "scale-up"
                                                             : "scale-down";
    out += std::string(" (") + k + " (" + t.fluents[n.fluent] + ") " + toText(t, n.value) + ")";
  }
  out += '\n';
}

}  // namespace

std::string toText(const Task& t, const NumExpr& e) {
  if (e.nodes.empty()) return "0";
  return exprText(t, e, static_cast<std::uint32_t>(e.nodes.size() - 1));
}

std::string describe(const Task& t) {
  std::string out;
  out += "facts " + std::to_string(t.facts.size()) + ", fluents " +
         std::to_string(t.fluents.size()) + ", actions " + std::to_string(t.actions.size()) + "\n";
  out += "init:";
  for (auto f : t.initialFacts) out += " (" + t.facts[f] + ")";
  for (std::size_t i = 0; i < t.fluents.size(); ++i)
    out += " (= (" + t.fluents[i] + ") " + std::to_string(t.initialValues[i]) + ")";
  out += '\n';
  conditionText(t, "goal", t.goal, out);
  for (const auto& a : t.actions) {
    out += a.text() + (a.durative ? " durative" : "") + "\n";
    for (const auto& [op, bound] : a.duration) {
      static const char* ops[] = {"<", "<=", "=", ">=", ">"};
      out += std::string("  duration ") + ops[static_cast<int>(op)] + " " + toText(t, bound) + "\n";
    }
    conditionText(t, "at start", a.atStart, out);
    conditionText(t, "over all", a.overAll, out);
    conditionText(t, "at end", a.atEnd, out);
    effectText(t, "start effects", a.startEffects, out);
    effectText(t, "end effects", a.endEffects, out);
  }
  return out;
}

}  // namespace ontoplan::planner
