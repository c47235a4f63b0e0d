#include "reader.hpp"

#include "ontoplan/base/huge_pages.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace ontoplan::pddl::detail {

namespace {

bool isTimeWord(std::string_view s) {
  return s == "start" || s == "end";
}

std::optional<Comparison> comparisonOf(std::string_view s) {
  if (s == "<") return Comparison::Less;
  if (s == "<=") return Comparison::LessEqual;
  if (s == "=") return Comparison::Equal;
  if (s == ">=") return Comparison::GreaterEqual;
  if (s == ">") return Comparison::Greater;
  return std::nullopt;
}

bool equalsIgnoringCase(std::string_view s, std::string_view lowerCase) {
  if (s.size() != lowerCase.size()) return false;
  for (std::size_t k = 0; k < s.size(); ++k) {
    char c = s[k];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lowerCase[k]) return false;
  }
  return true;
}

}  // namespace

Reader::Reader(const SExprFile& f, std::string_view file) : f_(f), file_(file) {
  lineStarts_.push_back(0);
  bool ascii = true;
  for (std::uint32_t i = 0; i < f.text.size(); ++i) {
    if (f.text[i] == '\n') {
      lineStarts_.push_back(i + 1);
      asciiLine_.push_back(ascii);
      ascii = true;
    } else if (static_cast<unsigned char>(f.text[i]) >= 0x80) {
      ascii = false;
    }
  }
  asciiLine_.push_back(ascii);
}

SourcePos Reader::positionOf(std::uint32_t offset) const {
  std::size_t k = lastLine_;
  if (!(lineStarts_[k] <= offset && (k + 1 == lineStarts_.size() || offset < lineStarts_[k + 1]))) {
    if (k + 1 < lineStarts_.size() && offset >= lineStarts_[k + 1] &&
        (k + 2 == lineStarts_.size() || offset < lineStarts_[k + 2])) {
      ++k;  // the next line: the common case when reading forward
    } else {
      auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
      k = static_cast<std::size_t>(it - lineStarts_.begin()) - 1;
    }
    lastLine_ = k;
  }
  std::uint32_t start = lineStarts_[k];
  auto column = asciiLine_[k] ? static_cast<unsigned>(offset - start + 1)
                              : base::columnOf(f_.text.substr(start), offset - start);
  return {static_cast<unsigned>(k + 1), column};
}

double Reader::number(Index i) const {
  const auto t = text(i);
  double v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec == std::errc::result_out_of_range || !std::isfinite(v))
    fail(i, "the number " + std::string(t.size() > 40 ? t.substr(0, 40) : t) +
                (t.size() > 40 ? "..." : "") + " is too large for a double");
  return v;
}

void Reader::fail(Index i, std::string message) const {
  SourcePos p = pos(i);
  throw base::Diagnostic{file_, p.line, p.column, std::move(message)};
}

std::vector<Reader::Index> Reader::children(Index list) const {
  std::vector<Index> out;
  for (Index c = list + 1; c < node(list).end; c = node(c).end) out.push_back(c);
  return out;
}

std::string Reader::lower(std::string_view s) const {
  std::string out(s);
  for (auto& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string Reader::symbol(Index i, const char* what) const {
  if (node(i).kind != SNode::Kind::Symbol) fail(i, std::string("expected ") + what);
  return lower(text(i));
}

std::string Reader::keyword(Index i) const {
  if (node(i).kind != SNode::Kind::Keyword) fail(i, "expected a keyword such as :parameters");
  return lower(text(i).substr(1));
}

// (define (KIND NAME) sections...): returns the section indexes.
std::vector<Reader::Index> Reader::defineHeader(Index top, const char* kind, std::string& name) {
  if (!isList(top)) fail(top, "expected (define ...)");
  auto items = children(top);
  if (items.empty() || symbol(items[0], "define") != "define") fail(top, "expected (define ...)");
  if (items.size() < 2 || !isList(items[1])) fail(top, std::string("expected (") + kind + " NAME)");
  auto head = children(items[1]);
  if (head.size() != 2 || symbol(head[0], kind) != kind)
    fail(items[1], std::string("expected (") + kind + " NAME)");
  name = symbol(head[1], "a name");
  return {items.begin() + 2, items.end()};
}

std::vector<std::string> Reader::requirements(const std::vector<Index>& items) {
  static const std::vector<std::string> supported = {"strips",
                                                     "typing",
                                                     "negative-preconditions",
                                                     "disjunctive-preconditions",
                                                     "equality",
                                                     "existential-preconditions",
                                                     "universal-preconditions",
                                                     "quantified-preconditions",
                                                     "conditional-effects",
                                                     "numeric-fluents",
                                                     "fluents",
                                                     "durative-actions",
                                                     "duration-inequalities",
                                                     "timed-initial-literals",
                                                     "adl",
                                                     "action-costs"};
  std::vector<std::string> out;
  for (std::size_t k = 1; k < items.size(); ++k) {
    try {
      std::string r = keyword(items[k]);
      if (std::find(supported.begin(), supported.end(), r) == supported.end())
        fail(items[k], "requirement :" + r + " is not supported");
      out.push_back(r);
    } catch (const base::Diagnostic& d) {
      record(d);
    }
  }
  return out;
}

// name... [- type | - (either t...)] ...
std::vector<TypedName> Reader::typedList(const std::vector<Index>& items, bool variables) {
  std::vector<TypedName> out;
  std::size_t untyped = 0;  // first entry still waiting for its type
  for (std::size_t k = 0; k < items.size(); ++k) {
    Index i = items[k];
    if (node(i).kind == SNode::Kind::Symbol && text(i) == "-") {
      if (k + 1 >= items.size()) fail(i, "expected a type after '-'");
      Index t = items[++k];
      std::vector<std::string> types;
      if (isList(t)) {
        auto e = children(t);
        if (e.empty() || symbol(e[0], "either") != "either")
          fail(t, "expected a type name or (either type...)");
        for (std::size_t j = 1; j < e.size(); ++j) types.push_back(symbol(e[j], "a type name"));
      } else {
        types.push_back(symbol(t, "a type name"));
      }
      if (untyped == out.size()) fail(i, "'-' must follow the names it types");
      for (std::size_t j = untyped; j < out.size(); ++j) out[j].types = types;
      untyped = out.size();
      continue;
    }
    bool isVar = node(i).kind == SNode::Kind::Variable;
    if (variables && !isVar) fail(i, "expected a variable (?name)");
    if (!variables && node(i).kind != SNode::Kind::Symbol) fail(i, "expected a name");
    out.push_back({lower(isVar ? text(i).substr(1) : text(i)), {}, pos(i)});
  }
  return out;
}

Term Reader::term(Index i) const {
  const SNode& n = node(i);
  if (n.kind == SNode::Kind::Variable) return {true, lower(text(i).substr(1)), pos(i)};
  if (n.kind == SNode::Kind::Symbol) return {false, lower(text(i)), pos(i)};
  fail(i, "expected a variable or a constant");
}

Atom Reader::atom(Index list, bool allowVariables) const {
  Index first = list + 1, end = node(list).end;
  if (first >= end) fail(list, "expected (predicate arguments...)");
  Atom a{symbol(first, "a predicate or function name"), {}, pos(list)};
  a.args.reserve(end - first - 1);
  for (Index c = node(first).end; c < end; c = node(c).end) {
    Term t = term(c);
    if (t.isVariable && !allowVariables) fail(c, "variables are not allowed here");
    a.args.push_back(std::move(t));
  }
  return a;
}

Expr Reader::expr(Index i) const {
  const SNode& n = node(i);
  Expr e;
  e.pos = pos(i);
  if (n.kind == SNode::Kind::Number) {
    e.kind = Expr::Kind::Number;
    e.numberText = std::string(text(i));
    e.number = number(i);
    return e;
  }
  if (n.kind == SNode::Kind::Variable) {
    if (lower(text(i)) != "?duration")
      fail(i, "a variable is not a number here (only ?duration, in durative actions)");
    e.kind = Expr::Kind::Duration;
    return e;
  }
  if (n.kind == SNode::Kind::Symbol && lower(text(i)) == "total-time") {
    e.kind = Expr::Kind::TotalTime;
    return e;
  }
  if (n.kind == SNode::Kind::Symbol && !comparisonOf(lower(text(i))) && text(i) != "+" &&
      text(i) != "-" && text(i) != "*" && text(i) != "/") {
    // A function without arguments written without parentheses (IPC 2002's total-fuel-used).
    e.kind = Expr::Kind::Fluent;
    e.fluent = {lower(text(i)), {}, pos(i)};
    return e;
  }
  if (!isList(i)) fail(i, "expected a number or (function arguments...)");
  auto items = children(i);
  if (items.empty()) fail(i, "empty expression");
  std::string head = node(items[0]).kind == SNode::Kind::Symbol ? lower(text(items[0])) : "";
  if (head == "+" || head == "-" || head == "*" || head == "/") {
    if (items.size() == 2 && head == "-") {
      e.kind = Expr::Kind::Negate;
    } else if (items.size() == 3) {
      e.kind = head == "+"   ? Expr::Kind::Add
               : head == "-" ? Expr::Kind::Sub
               : head == "*" ? Expr::Kind::Mul
                             : Expr::Kind::Div;
    } else if (items.size() > 3 && (head == "+" || head == "*")) {
      // (+ a b c) is ((a + b) + c).
      Expr acc = expr(items[1]);
      for (std::size_t k = 2; k < items.size(); ++k) {
        Expr next;
        next.kind = head == "+" ? Expr::Kind::Add : Expr::Kind::Mul;
        next.pos = e.pos;
        next.args = {std::move(acc), expr(items[k])};
        acc = std::move(next);
      }
      return acc;
    } else {
      fail(i, "'" + head + "' takes two operands");
    }
    for (std::size_t k = 1; k < items.size(); ++k) e.args.push_back(expr(items[k]));
    return e;
  }
  if (head == "total-time" && items.size() == 1) {
    e.kind = Expr::Kind::TotalTime;
    return e;
  }
  e.kind = Expr::Kind::Fluent;
  e.fluent = atom(i, true);
  return e;
}

Condition Reader::condition(Index i, bool durative) const {
  Condition c;
  c.pos = pos(i);
  if (!isList(i)) fail(i, "expected a condition in parentheses");
  auto items = children(i);
  if (items.empty()) return c;  // () is the empty conjunction
  if (node(items[0]).kind != SNode::Kind::Symbol)
    fail(items[0], "expected a predicate or a connective");
  std::string head = lower(text(items[0]));
  auto sub = [&](std::size_t from) {
    for (std::size_t k = from; k < items.size(); ++k)
      c.children.push_back(condition(items[k], durative));
  };
  auto arity = [&](std::size_t n) {
    if (items.size() != n + 1)
      fail(i, "'" + head + "' takes " + std::to_string(n) + (n == 1 ? " argument" : " arguments"));
  };
  if (head == "and") {
    sub(1);
  } else if (head == "or") {
    c.kind = Condition::Kind::Or;
    sub(1);
  } else if (head == "not") {
    arity(1);
    c.kind = Condition::Kind::Not;
    sub(1);
  } else if (head == "imply") {
    arity(2);
    c.kind = Condition::Kind::Imply;
    sub(1);
  } else if (head == "exists" || head == "forall") {
    arity(2);
    c.kind = head == "exists" ? Condition::Kind::Exists : Condition::Kind::Forall;
    if (!isList(items[1])) fail(items[1], "expected (?variables...)");
    c.variables = const_cast<Reader*>(this)->typedList(children(items[1]), true);
    c.children.push_back(condition(items[2], durative));
  } else if (durative && items.size() == 3 &&
             ((head == "at" && node(items[1]).kind == SNode::Kind::Symbol &&
               isTimeWord(lower(text(items[1])))) ||
              (head == "over" && lower(text(items[1])) == "all"))) {
    c.kind = Condition::Kind::Timed;
    std::string when = lower(text(items[1]));
    c.time = head == "over"    ? TimeSpec::OverAll
             : when == "start" ? TimeSpec::AtStart
                               : TimeSpec::AtEnd;
    c.children.push_back(condition(items[2], false));
  } else if (auto op = comparisonOf(head)) {
    arity(2);
    bool terms = !isList(items[1]) && !isList(items[2]) &&
                 node(items[1]).kind != SNode::Kind::Number &&
                 node(items[2]).kind != SNode::Kind::Number &&
                 lower(text(items[1])) != "?duration" && lower(text(items[2])) != "?duration";
    if (*op == Comparison::Equal && terms) {
      c.kind = Condition::Kind::Equal;
      c.left = term(items[1]);
      c.right = term(items[2]);
    } else {
      c.kind = Condition::Kind::Compare;
      c.op = *op;
      c.operands = {expr(items[1]), expr(items[2])};
    }
  } else if (head == "preference") {
    fail(i, "preferences are not supported");
  } else {
    c.kind = Condition::Kind::Atom;
    c.atom = atom(i, true);
  }
  return c;
}

Effect Reader::effect(Index i, bool durative) const {
  Effect e;
  e.pos = pos(i);
  if (!isList(i)) fail(i, "expected an effect in parentheses");
  auto items = children(i);
  if (items.empty()) return e;
  if (node(items[0]).kind != SNode::Kind::Symbol)
    fail(items[0], "expected a predicate or an effect");
  std::string head = lower(text(items[0]));
  auto arity = [&](std::size_t n) {
    if (items.size() != n + 1)
      fail(i, "'" + head + "' takes " + std::to_string(n) + (n == 1 ? " argument" : " arguments"));
  };
  if (head == "and") {
    for (std::size_t k = 1; k < items.size(); ++k) e.children.push_back(effect(items[k], durative));
  } else if (head == "not") {
    arity(1);
    e.kind = Effect::Kind::Delete;
    if (!isList(items[1])) fail(items[1], "expected (predicate arguments...)");
    e.atom = atom(items[1], true);
  } else if (head == "forall") {
    arity(2);
    e.kind = Effect::Kind::Forall;
    if (!isList(items[1])) fail(items[1], "expected (?variables...)");
    e.variables = const_cast<Reader*>(this)->typedList(children(items[1]), true);
    e.children.push_back(effect(items[2], durative));
  } else if (head == "when") {
    arity(2);
    e.kind = Effect::Kind::When;
    e.condition = condition(items[1], durative);
    e.children.push_back(effect(items[2], durative));
  } else if (head == "assign" || head == "increase" || head == "decrease" || head == "scale-up" ||
             head == "scale-down") {
    arity(2);
    e.kind = head == "assign"     ? Effect::Kind::Assign
             : head == "increase" ? Effect::Kind::Increase
             : head == "decrease" ? Effect::Kind::Decrease
             : head == "scale-up" ? Effect::Kind::ScaleUp
                                  : Effect::Kind::ScaleDown;
    if (isList(items[1]))
      e.atom = atom(items[1], true);
    else  // a function without arguments, written without parentheses
      e.atom = {symbol(items[1], "(function arguments...)"), {}, pos(items[1])};
    if (isList(items[2]) && !children(items[2]).empty() &&
        lower(text(children(items[2])[0])) == "*" && durative && children(items[2]).size() == 3 &&
        (lower(text(children(items[2])[1])) == "#t" || lower(text(children(items[2])[2])) == "#t"))
      fail(items[2], "continuous effects (#t) are not supported");
    e.value = expr(items[2]);
  } else if (durative && items.size() == 3 && head == "at" &&
             node(items[1]).kind == SNode::Kind::Symbol && isTimeWord(lower(text(items[1])))) {
    e.kind = Effect::Kind::Timed;
    e.time = lower(text(items[1])) == "start" ? TimeSpec::AtStart : TimeSpec::AtEnd;
    e.children.push_back(effect(items[2], false));
  } else {
    e.kind = Effect::Kind::Add;
    e.atom = atom(i, true);
  }
  return e;
}

std::vector<DurationConstraint> Reader::durationConstraints(Index i) const {
  if (!isList(i)) fail(i, "expected a duration constraint such as (= ?duration 10)");
  auto items = children(i);
  if (items.empty()) return {};
  std::string head = node(items[0]).kind == SNode::Kind::Symbol ? lower(text(items[0])) : "";
  if (head == "and") {
    std::vector<DurationConstraint> out;
    for (std::size_t k = 1; k < items.size(); ++k)
      for (auto& d : durationConstraints(items[k])) out.push_back(std::move(d));
    return out;
  }
  if (head == "at") fail(i, "duration constraints at start or at end are not supported");
  auto op = comparisonOf(head);
  if (!op || *op == Comparison::Less || *op == Comparison::Greater)
    fail(i, "expected (= ?duration e), (<= ?duration e) or (>= ?duration e)");
  if (items.size() != 3 || node(items[1]).kind != SNode::Kind::Variable ||
      lower(text(items[1])) != "?duration")
    fail(i, "a duration constraint compares ?duration with an expression");
  return {{*op, expr(items[2]), pos(i)}};
}

Action Reader::action(Index list, bool durative) {
  auto items = children(list);
  Action a;
  a.durative = durative;
  a.pos = pos(list);
  if (items.size() < 2) fail(list, "expected the action's name");
  a.name = symbol(items[1], "the action's name");
  for (std::size_t k = 2; k < items.size(); k += 2) {
    std::string key = keyword(items[k]);
    if (k + 1 >= items.size()) fail(items[k], ":" + key + " needs a value");
    Index v = items[k + 1];
    if (key == "parameters") {
      if (!isList(v)) fail(v, "expected (?parameters...)");
      a.parameters = typedList(children(v), true);
    } else if (key == "duration" && durative) {
      a.duration = durationConstraints(v);
    } else if ((key == "precondition" && !durative) || (key == "condition" && durative)) {
      a.condition = condition(v, durative);
    } else if (key == "effect") {
      a.effect = effect(v, durative);
    } else {
      fail(items[k],
           ":" + key + " is not part of " + (durative ? "a :durative-action" : "an :action"));
    }
  }
  if (durative && a.duration.empty()) fail(list, "a durative action needs a :duration");
  return a;
}

Domain Reader::domain() {
  Domain d;
  d.file = file_;
  if (f_.nodes.empty()) {
    record({file_, 1, 1, "empty file: expected (define (domain NAME) ...)"});
    return d;
  }
  std::vector<Index> sections;
  try {
    sections = defineHeader(0, "domain", d.name);
  } catch (const base::Diagnostic& e) {
    record(e);
    return d;
  }
  if (node(0).end != f_.nodes.size())
    record(base::diagnosticAt(file_, f_.text, node(node(0).end).offset,
                              "unexpected text after the domain"));
  for (Index s : sections) {
    try {
      if (!isList(s)) fail(s, "expected a section such as (:predicates ...)");
      auto items = children(s);
      if (items.empty()) fail(s, "empty section");
      std::string key = keyword(items[0]);
      std::vector<Index> rest(items.begin() + 1, items.end());
      if (key == "requirements") {
        d.requirements = requirements(items);
      } else if (key == "types") {
        d.types = typedList(rest, false);
      } else if (key == "constants") {
        d.constants = typedList(rest, false);
      } else if (key == "predicates") {
        for (Index p : rest) {
          try {
            if (!isList(p)) fail(p, "expected (predicate ?parameters...)");
            auto parts = children(p);
            if (parts.empty()) fail(p, "expected (predicate ?parameters...)");
            d.predicates.push_back({symbol(parts[0], "a predicate name"),
                                    typedList({parts.begin() + 1, parts.end()}, true), pos(p)});
          } catch (const base::Diagnostic& e) {
            record(e);
          }
        }
      } else if (key == "functions") {
        for (std::size_t k = 0; k < rest.size(); ++k) {
          Index p = rest[k];
          if (node(p).kind == SNode::Kind::Symbol && text(p) == "-") {
            if (k + 1 >= rest.size()) fail(p, "expected a type after '-'");
            std::string type = symbol(rest[++k], "a function type");
            if (type != "number") fail(rest[k], "only numeric functions are supported (- number)");
            continue;
          }
          if (!isList(p)) fail(p, "expected (function ?parameters...)");
          auto parts = children(p);
          if (parts.empty()) fail(p, "expected (function ?parameters...)");
          d.functions.push_back({symbol(parts[0], "a function name"),
                                 typedList({parts.begin() + 1, parts.end()}, true), "number",
                                 pos(p)});
        }
      } else if (key == "action" || key == "durative-action") {
        d.actions.push_back(action(s, key == "durative-action"));
      } else if (key == "derived" || key == "constraints" || key == "process" || key == "event") {
        fail(items[0], ":" + key + " is not supported");
      } else {
        fail(items[0], "unknown domain section :" + key);
      }
    } catch (const base::Diagnostic& e) {
      record(e);
    }
  }
  return d;
}

InitElement Reader::initElement(Index i) const {
  InitElement e;
  e.pos = pos(i);
  if (!isList(i)) fail(i, "expected a fact in parentheses");
  // Most elements are plain facts or (= (f args) number): read those without building the
  // list of children or lower-casing the head.
  const Index end = node(i).end;
  if (i + 1 < end && node(i + 1).kind == SNode::Kind::Symbol) {
    std::string_view head = text(i + 1);
    const Index second = node(i + 1).end;
    if (head == "=") {
      if (second < end && isList(second)) {
        const Index third = node(second).end;
        if (third + 1 == end && node(third).kind == SNode::Kind::Number) {
          e.kind = InitElement::Kind::FluentValue;
          e.atom = atom(second, false);
          e.valueText = std::string(text(third));
          e.value = number(third);
          return e;
        }
      }
    } else if (!equalsIgnoringCase(head, "not") &&
               !(equalsIgnoringCase(head, "at") && second < end &&
                 node(second).kind == SNode::Kind::Number)) {
      e.atom = atom(i, false);
      return e;
    }
  }
  auto items = children(i);
  if (items.empty()) fail(i, "empty fact");
  std::string head = node(items[0]).kind == SNode::Kind::Symbol ? lower(text(items[0])) : "";
  if (head == "=" && (items.size() != 3 || !isList(items[1]))) {
    if (items.size() >= 2 && !isList(items[1]))
      fail(items[1], "a function in (= ...) is written in parentheses: (= (" +
                         std::string(text(items[1])) + " ...) NUMBER)");
    if (items.size() < 3) fail(i, "(= (function args) NUMBER) needs a value after the function");
    fail(items[3], "(= (function args) NUMBER) takes one value; this is one too many");
  }
  if (head == "=") {
    e.kind = InitElement::Kind::FluentValue;
    e.atom = atom(items[1], false);
    if (node(items[2]).kind != SNode::Kind::Number) fail(items[2], "expected a number");
    e.valueText = std::string(text(items[2]));
    e.value = number(items[2]);
    return e;
  }
  if (head == "at" && items.size() == 3 && node(items[1]).kind == SNode::Kind::Number) {
    e.kind = InitElement::Kind::Timed;
    e.timeText = std::string(text(items[1]));
    e.time = number(items[1]);
    Index lit = items[2];
    if (!isList(lit)) fail(lit, "expected a fact after the time");
    auto parts = children(lit);
    if (!parts.empty() && lower(text(parts[0])) == "not") {
      if (parts.size() != 2 || !isList(parts[1])) fail(lit, "expected (not (fact))");
      e.negated = true;
      lit = parts[1];
    }
    e.atom = atom(lit, false);
    return e;
  }
  if (head == "not")
    fail(i, "(not ...) in :init: facts not listed are false already (closed world)");
  e.atom = atom(i, false);
  return e;
}

Problem Reader::problem() {
  Problem p;
  p.file = file_;
  if (f_.nodes.empty()) {
    record({file_, 1, 1, "empty file: expected (define (problem NAME) ...)"});
    return p;
  }
  std::vector<Index> sections;
  try {
    sections = defineHeader(0, "problem", p.name);
  } catch (const base::Diagnostic& e) {
    record(e);
    return p;
  }
  if (node(0).end != f_.nodes.size())
    record(base::diagnosticAt(file_, f_.text, node(node(0).end).offset,
                              "unexpected text after the problem"));
  for (Index s : sections) {
    try {
      if (!isList(s)) fail(s, "expected a section such as (:init ...)");
      auto items = children(s);
      if (items.empty()) fail(s, "empty section");
      std::string key = keyword(items[0]);
      if (key == "domain") {
        if (items.size() != 2) fail(s, "expected (:domain NAME)");
        p.domain = symbol(items[1], "the domain's name");
      } else if (key == "requirements") {
        p.requirements = requirements(items);
      } else if (key == "objects") {
        p.objects = typedList({items.begin() + 1, items.end()}, false);
      } else if (key == "init") {
        base::detail::reserveHuge(p.init, p.init.size() + items.size());  // no regrowth copies
        for (std::size_t k = 1; k < items.size(); ++k) {
          try {
            p.init.push_back(initElement(items[k]));
          } catch (const base::Diagnostic& e) {
            record(e);
          }
        }
      } else if (key == "goal") {
        if (items.size() != 2) fail(s, "expected (:goal CONDITION)");
        p.goal = condition(items[1], false);
      } else if (key == "metric") {
        if (items.size() != 3) fail(s, "expected (:metric minimize|maximize EXPRESSION)");
        std::string dir = symbol(items[1], "minimize or maximize");
        if (dir != "minimize" && dir != "maximize") fail(items[1], "expected minimize or maximize");
        p.metric = Metric{dir == "minimize", expr(items[2]), pos(s)};
      } else if (key == "constraints" || key == "length") {
        fail(items[0], ":" + key + " is not supported");
      } else {
        fail(items[0], "unknown problem section :" + key);
      }
    } catch (const base::Diagnostic& e) {
      record(e);
    }
  }
  if (p.domain.empty()) record({file_, 1, 1, "the problem names no (:domain ...)"});
  return p;
}

}  // namespace ontoplan::pddl::detail
