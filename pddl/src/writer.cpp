#include "ontoplan/pddl/writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace ontoplan::pddl {

namespace {

const char* timeText(TimeSpec t) {
  switch (t) {
    case TimeSpec::AtStart:
      return "at start";
    case TimeSpec::OverAll:
      return "over all";
    case TimeSpec::AtEnd:
      return "at end";
    case TimeSpec::None:
      break;
  }
  return "";
}

std::string termText(const Term& t) {
  return t.isVariable ? "?" + t.name : t.name;
}

std::string typedList(const std::vector<TypedName>& names, bool variables) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += (variables ? "?" : "") + names[i].name;
    bool last = i + 1 == names.size() || names[i + 1].types != names[i].types;
    if (last && !names[i].types.empty()) {
      if (names[i].types.size() == 1) {
        out += " - " + names[i].types[0];
      } else {
        out += " - (either";
        for (const auto& t : names[i].types) out += " " + t;
        out += ")";
      }
    }
  }
  return out;
}

/// Indented output of nested conditions and effects: a conjunction puts each part on its own
/// line, anything else stays on one line.
class Printer {
 public:
  void line(int depth, const std::string& text) {
    out_ += std::string(static_cast<std::size_t>(depth) * 2, ' ') + text + '\n';
  }
  std::string take() { return std::move(out_); }
  void condition(const Condition& c, int depth) {
    if (c.kind == Condition::Kind::And && !c.children.empty()) {
      line(depth, "(and");
      for (const auto& k : c.children) condition(k, depth + 1);
      line(depth, ")");
    } else {
      line(depth, toString(c));
    }
  }
  void effect(const Effect& e, int depth) {
    if (e.kind == Effect::Kind::And && !e.children.empty()) {
      line(depth, "(and");
      for (const auto& k : e.children) effect(k, depth + 1);
      line(depth, ")");
    } else {
      line(depth, effectText(e));
    }
  }
  static std::string effectText(const Effect& e) {
    switch (e.kind) {
      case Effect::Kind::And: {
        std::string s = "(and";
        for (const auto& k : e.children) s += " " + effectText(k);
        return s + ")";
      }
      case Effect::Kind::Add:
        return toString(e.atom);
      case Effect::Kind::Delete:
        return "(not " + toString(e.atom) + ")";
      case Effect::Kind::Forall:
        return "(forall (" + typedList(e.variables, true) + ") " + effectText(e.children[0]) + ")";
      case Effect::Kind::When:
        return "(when " + toString(e.condition) + " " + effectText(e.children[0]) + ")";
      case Effect::Kind::Timed:
        return std::string("(") + timeText(e.time) + " " + effectText(e.children[0]) + ")";
      case Effect::Kind::Assign:
        return "(assign " + toString(e.atom) + " " + toString(e.value) + ")";
      case Effect::Kind::Increase:
        return "(increase " + toString(e.atom) + " " + toString(e.value) + ")";
      case Effect::Kind::Decrease:
        return "(decrease " + toString(e.atom) + " " + toString(e.value) + ")";
      case Effect::Kind::ScaleUp:
        return "(scale-up " + toString(e.atom) + " " + toString(e.value) + ")";
      case Effect::Kind::ScaleDown:
        return "(scale-down " + toString(e.atom) + " " + toString(e.value) + ")";
    }
    return "";
  }

 private:
  std::string out_;
};

void requirementsLine(Printer& p, const std::vector<std::string>& reqs) {
  if (reqs.empty()) return;
  std::string s = "(:requirements";
  for (const auto& r : reqs) s += " :" + r;
  p.line(1, s + ")");
}

}  // namespace

const char* toString(Comparison op) {
  switch (op) {
    case Comparison::Less:
      return "<";
    case Comparison::LessEqual:
      return "<=";
    case Comparison::Equal:
      return "=";
    case Comparison::GreaterEqual:
      return ">=";
    case Comparison::Greater:
      return ">";
  }
  return "=";
}

std::string formatNumber(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string toString(const Atom& a) {
  std::string s = "(" + a.name;
  for (const auto& t : a.args) s += " " + termText(t);
  return s + ")";
}

std::string toString(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Number:
      return e.numberText.empty() ? formatNumber(e.number) : e.numberText;
    case Expr::Kind::Fluent:
      return toString(e.fluent);
    case Expr::Kind::Duration:
      return "?duration";
    case Expr::Kind::TotalTime:
      return "(total-time)";
    case Expr::Kind::Negate:
      return "(- " + toString(e.args[0]) + ")";
    case Expr::Kind::Add:
    case Expr::Kind::Sub:
    case Expr::Kind::Mul:
    case Expr::Kind::Div: {
      const char* op = e.kind == Expr::Kind::Add   ? "+"
                       : e.kind == Expr::Kind::Sub ? "-"
                       : e.kind == Expr::Kind::Mul ? "*"
                                                   : "/";
      return std::string("(") + op + " " + toString(e.args[0]) + " " + toString(e.args[1]) + ")";
    }
  }
  return "";
}

std::string toString(const Condition& c) {
  auto list = [&](const char* head) {
    std::string s = std::string("(") + head;
    for (const auto& k : c.children) s += " " + toString(k);
    return s + ")";
  };
  switch (c.kind) {
    case Condition::Kind::And:
      return c.children.empty() ? "()" : list("and");
    case Condition::Kind::Or:
      return list("or");
    case Condition::Kind::Not:
      return list("not");
    case Condition::Kind::Imply:
      return list("imply");
    case Condition::Kind::Exists:
    case Condition::Kind::Forall:
      return std::string("(") + (c.kind == Condition::Kind::Exists ? "exists" : "forall") + " (" +
             typedList(c.variables, true) + ") " + toString(c.children[0]) + ")";
    case Condition::Kind::Atom:
      return toString(c.atom);
    case Condition::Kind::Equal:
      return "(= " + termText(c.left) + " " + termText(c.right) + ")";
    case Condition::Kind::Compare:
      return std::string("(") + toString(c.op) + " " + toString(c.operands[0]) + " " +
             toString(c.operands[1]) + ")";
    case Condition::Kind::Timed:
      return std::string("(") + timeText(c.time) + " " + toString(c.children[0]) + ")";
  }
  return "";
}

std::string writeDomain(const Domain& d) {
  Printer p;
  p.line(0, "(define (domain " + d.name + ")");
  requirementsLine(p, d.requirements);
  if (!d.types.empty()) p.line(1, "(:types " + typedList(d.types, false) + ")");
  if (!d.constants.empty()) p.line(1, "(:constants " + typedList(d.constants, false) + ")");
  if (!d.predicates.empty()) {
    p.line(1, "(:predicates");
    for (const auto& pr : d.predicates) {
      std::string params = typedList(pr.parameters, true);
      p.line(2, "(" + pr.name + (params.empty() ? "" : " " + params) + ")");
    }
    p.line(1, ")");
  }
  if (!d.functions.empty()) {
    p.line(1, "(:functions");
    for (const auto& f : d.functions) {
      std::string params = typedList(f.parameters, true);
      p.line(2, "(" + f.name + (params.empty() ? "" : " " + params) + ") - " + f.type);
    }
    p.line(1, ")");
  }
  for (const auto& a : d.actions) {
    p.line(0, "");
    p.line(1, std::string(a.durative ? "(:durative-action " : "(:action ") + a.name);
    p.line(2, ":parameters (" + typedList(a.parameters, true) + ")");
    if (a.durative) {
      if (a.duration.size() == 1) {
        p.line(2, std::string(":duration (") + toString(a.duration[0].op) + " ?duration " +
                      toString(a.duration[0].value) + ")");
      } else {
        std::string s = ":duration (and";
        for (const auto& dc : a.duration)
          s += std::string(" (") + toString(dc.op) + " ?duration " + toString(dc.value) + ")";
        p.line(2, s + ")");
      }
    }
    if (a.condition) {
      p.line(2, a.durative ? ":condition" : ":precondition");
      p.condition(*a.condition, 3);
    }
    if (a.effect) {
      p.line(2, ":effect");
      p.effect(*a.effect, 3);
    }
    p.line(1, ")");
  }
  p.line(0, ")");
  return p.take();
}

std::string writeProblem(const Problem& pr) {
  Printer p;
  p.line(0, "(define (problem " + pr.name + ")");
  p.line(1, "(:domain " + pr.domain + ")");
  requirementsLine(p, pr.requirements);
  if (!pr.objects.empty()) {
    p.line(1, "(:objects");
    // One line per type, in the order the types first appear.
    std::vector<std::vector<std::string>> order;
    for (const auto& o : pr.objects)
      if (std::find(order.begin(), order.end(), o.types) == order.end()) order.push_back(o.types);
    for (const auto& types : order) {
      std::vector<TypedName> group;
      for (const auto& o : pr.objects)
        if (o.types == types) group.push_back(o);
      p.line(2, typedList(group, false));
    }
    p.line(1, ")");
  }
  p.line(1, "(:init");
  for (const auto& e : pr.init) {
    switch (e.kind) {
      case InitElement::Kind::Fact:
        p.line(2, toString(e.atom));
        break;
      case InitElement::Kind::FluentValue:
        p.line(2, "(= " + toString(e.atom) + " " +
                      (e.valueText.empty() ? formatNumber(e.value) : e.valueText) + ")");
        break;
      case InitElement::Kind::Timed: {
        std::string fact = e.negated ? "(not " + toString(e.atom) + ")" : toString(e.atom);
        p.line(2, "(at " + (e.timeText.empty() ? formatNumber(e.time) : e.timeText) + " " + fact +
                      ")");
        break;
      }
    }
  }
  p.line(1, ")");
  if (pr.goal) {
    p.line(1, "(:goal");
    p.condition(*pr.goal, 2);
    p.line(1, ")");
  }
  if (pr.metric)
    p.line(1, std::string("(:metric ") + (pr.metric->minimize ? "minimize " : "maximize ") +
                  toString(pr.metric->expression) + ")");
  p.line(0, ")");
  return p.take();
}

}  // namespace ontoplan::pddl
