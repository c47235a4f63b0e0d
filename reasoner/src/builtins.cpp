#include "ontoplan/reasoner/builtins.hpp"

#include "jena_builtins.hpp"

#include <cmath>
#include <map>
#include <optional>

#include "ontoplan/kb/query.hpp"
#include "ontoplan/kb/triple.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/rules/java_regex.hpp"

namespace ontoplan::reasoner {

namespace {

using kb::Number;
using kb::TermId;

std::optional<Number> num(BuiltinCall& c, std::size_t i) {
  return c.number(i);
}

bool outputNumber(BuiltinCall& c, std::size_t i, const Number& n) {
  return c.outputNumber(i, n);
}

// The kind of a result of two operands: integer op integer stays integer (except quotient).
Number::Kind widest(const Number& a, const Number& b) {
  if (a.kind == Number::Kind::Double || b.kind == Number::Kind::Double) return Number::Kind::Double;
  if (a.kind == Number::Kind::Decimal || b.kind == Number::Kind::Decimal)
    return Number::Kind::Decimal;
  return Number::Kind::Integer;
}

Number make(Number::Kind k, double v) {
  return k == Number::Kind::Double ? Number::ofDouble(v) : Number::ofDecimal(v);
}

BuiltinFn arithmetic(char op) {
  return [op](BuiltinCall& c) {
    auto a = num(c, 0), b = num(c, 1);
    if (!a || !b) return false;
    auto k = widest(*a, *b);
    if (k == Number::Kind::Integer && op != '/') {
      std::int64_t r = 0;
      bool overflow = false;
      switch (op) {
        case '+':
          overflow = __builtin_add_overflow(a->integer, b->integer, &r);
          break;
        case '-':
          overflow = __builtin_sub_overflow(a->integer, b->integer, &r);
          break;
        case '*':
          overflow = __builtin_mul_overflow(a->integer, b->integer, &r);
          break;
        case 'm':
          r = std::min(a->integer, b->integer);
          break;
        case 'M':
          r = std::max(a->integer, b->integer);
          break;
      }
      if (!overflow) return outputNumber(c, 2, Number::ofInteger(r));
      k = Number::Kind::Double;
    }
    double x = a->asDouble(), y = b->asDouble(), r = 0;
    switch (op) {
      case '+':
        r = x + y;
        break;
      case '-':
        r = x - y;
        break;
      case '*':
        r = x * y;
        break;
      case '/':
        if (y == 0) return false;  // no result rather than infinity
        r = x / y;
        if (k == Number::Kind::Integer) k = Number::Kind::Decimal;
        break;
      case 'm':
        r = std::min(x, y);
        break;
      case 'M':
        r = std::max(x, y);
        break;
    }
    return outputNumber(c, 2, make(k, r));
  };
}

BuiltinFn unaryMath(double (*f)(double)) {
  return [f](BuiltinCall& c) {
    auto a = num(c, 0);
    if (!a) return false;
    double r = f(a->asDouble());
    if (!std::isfinite(r)) return false;
    return outputNumber(c, 1, Number::ofDouble(r));
  };
}

using kb::CompareOp;

// Numbers compare by value; other terms are equal when identical and ordered by lexical form
// (literals only: an IRI is neither less nor greater than anything).
BuiltinFn comparison(CompareOp op) {
  return [op](BuiltinCall& c) {
    auto a = c.number(0), b = c.number(1);
    std::partial_ordering o = std::partial_ordering::unordered;
    if (a && b) {
      o = kb::compare(*a, *b);
    } else if (NumberScratch::isScratch(c.args[0]) || NumberScratch::isScratch(c.args[1])) {
      return op == CompareOp::NotEqual;  // a number against a term that is not one
    } else if (op == CompareOp::Equal || op == CompareOp::NotEqual) {
      return (c.args[0] == c.args[1]) == (op == CompareOp::Equal);
    } else if (c.dict.kind(c.args[0]) == kb::TermKind::Literal &&
               c.dict.kind(c.args[1]) == kb::TermKind::Literal) {
      o = c.dict.value(c.args[0]) <=> c.dict.value(c.args[1]);
    }
    return kb::holds(op, o);
  };
}

std::uint64_t fnv(std::string_view s, std::uint64_t h) {
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

TermId internNumber(kb::Dictionary& d, const Number& n) {
  switch (n.kind) {
    case Number::Kind::Integer:
      return d.internLiteral(kb::formatNumber(n), kb::vocab::kXsdInteger);
    case Number::Kind::Decimal:
      return d.internLiteral(kb::formatNumber(n), kb::vocab::kXsdDecimal);
    case Number::Kind::Double:
      return d.internLiteral(kb::formatNumber(n), kb::vocab::kXsdDouble);
  }
  return kb::kNoTerm;
}

TermId NumberScratch::add(const Number& n) {
  values_.push_back(n);
  return kBase + static_cast<TermId>(values_.size() - 1);
}

std::optional<Number> NumberScratch::number(const kb::Dictionary& dict, TermId id) {
  if (isScratch(id)) return values_[id - kBase];
  if (id == kb::kAny || id == kb::kNoTerm) return std::nullopt;
  if (cache_.empty()) cache_.resize(kCacheSize);
  Cached& slot = cache_[id % kCacheSize];
  if (slot.id != id) {
    auto n = dict.number(id);
    slot = {id, n.has_value(), n.value_or(Number{})};
  }
  if (!slot.isNumber) return std::nullopt;
  return slot.value;
}

TermId NumberScratch::intern(kb::Dictionary& dict, TermId id) const {
  return isScratch(id) ? internNumber(dict, values_[id - kBase]) : id;
}

TermId NumberScratch::find(const kb::Dictionary& dict, TermId id) const {
  if (!isScratch(id)) return id;
  const Number& n = values_[id - kBase];
  auto dt = n.kind == Number::Kind::Integer   ? kb::vocab::kXsdInteger
            : n.kind == Number::Kind::Decimal ? kb::vocab::kXsdDecimal
                                              : kb::vocab::kXsdDouble;
  return dict.find(kb::Term::literal(kb::formatNumber(n), std::string(dt))).value_or(kb::kNoTerm);
}

std::optional<Number> BuiltinCall::number(std::size_t i) const {
  if (scratch) return scratch->number(dict, args[i]);
  return dict.number(args[i]);
}

bool BuiltinCall::outputTerm(std::size_t i, TermId value) {
  if (args[i] == kb::kAny) {
    args[i] = value;
    return true;
  }
  if (args[i] == value) return true;
  auto a = dict.number(args[i]), b = dict.number(value);
  return a && b && kb::compare(*a, *b) == 0;
}

bool BuiltinCall::outputNumber(std::size_t i, const Number& n) {
  if (args[i] == kb::kAny) {
    args[i] = scratch ? scratch->add(n) : internNumber(dict, n);
    return true;
  }
  auto bound = number(i);
  return bound && kb::compare(*bound, n) == 0;
}

void BuiltinRegistry::add(rules::BuiltinSignature sig, BuiltinFn fn) {
  fns_[sig.name] = std::move(fn);
  catalog_.declare(std::move(sig));
}

const BuiltinFn* BuiltinRegistry::find(std::string_view name) const {
  auto it = fns_.find(name);
  return it == fns_.end() ? nullptr : &it->second;
}

BuiltinRegistry BuiltinRegistry::standard() {
  BuiltinRegistry r;
  r.catalog_ = rules::BuiltinCatalog::standard();  // noValue has no function: evaluated inline
  const auto& std = rules::BuiltinCatalog::standard();
  auto sig = [&](const char* n) { return *std.find(n); };
  for (const auto& c : kb::kNamedComparisons) r.add(*std.find(c.name), comparison(c.op));
  r.add(sig("sum"), arithmetic('+'));
  r.add(sig("difference"), arithmetic('-'));
  r.add(sig("product"), arithmetic('*'));
  r.add(sig("quotient"), arithmetic('/'));
  r.add(sig("min"), arithmetic('m'));
  r.add(sig("max"), arithmetic('M'));
  r.add(sig("absolute"), [](BuiltinCall& c) {
    auto a = num(c, 0);
    if (!a) return false;
    if (a->kind == Number::Kind::Integer)
      return a->integer != INT64_MIN &&
             outputNumber(c, 1, Number::ofInteger(std::llabs(a->integer)));
    return outputNumber(c, 1, make(a->kind, std::fabs(a->real)));
  });
  r.add(sig("sqrt"), unaryMath([](double x) { return std::sqrt(x); }));
  r.add(sig("sin"), unaryMath([](double x) { return std::sin(x); }));
  r.add(sig("cos"), unaryMath([](double x) { return std::cos(x); }));
  r.add(sig("atan2"), [](BuiltinCall& c) {
    auto y = num(c, 0), x = num(c, 1);
    if (!y || !x) return false;
    return outputNumber(c, 2, Number::ofDouble(std::atan2(y->asDouble(), x->asDouble())));
  });
  r.add(sig("pi"), [](BuiltinCall& c) { return outputNumber(c, 0, Number::ofDouble(M_PI)); });
  for (const char* n :
       {"equal",      "notEqual", "lessThan", "greaterThan", "le",    "ge",       "sum",
        "difference", "product",  "quotient", "min",         "max",   "absolute", "sqrt",
        "sin",        "cos",      "atan2",    "pi",          "bound", "unbound"})
    r.numeric_.insert(n);
  auto kindIs = [](kb::TermKind k, bool want) {
    return [k, want](BuiltinCall& c) { return (c.dict.kind(c.args[0]) == k) == want; };
  };
  r.add(sig("isLiteral"), kindIs(kb::TermKind::Literal, true));
  r.add(sig("notLiteral"), kindIs(kb::TermKind::Literal, false));
  r.add(sig("isBNode"), kindIs(kb::TermKind::Blank, true));
  r.add(sig("notBNode"), kindIs(kb::TermKind::Blank, false));
  r.add(sig("bound"), [](BuiltinCall& c) {
    for (auto a : c.args)
      if (a == kb::kAny) return false;
    return true;
  });
  r.add(sig("unbound"), [](BuiltinCall& c) {
    for (auto a : c.args)
      if (a != kb::kAny) return false;
    return true;
  });
  auto concat = [](bool iri) {
    return [iri](BuiltinCall& c) {
      std::string s;
      for (std::size_t i = 0; i + 1 < c.args.size(); ++i) c.dict.appendValue(c.args[i], s);
      TermId v = iri ? c.dict.internIri(s) : c.dict.internLiteral(s, {});
      return c.outputTerm(c.args.size() - 1, v);
    };
  };
  r.add(sig("strConcat"), concat(false));
  r.add(sig("uriConcat"), concat(true));
  r.add(sig("makeSkolem"), [](BuiltinCall& c) {
    // A blank node named by a hash of the arguments' N-Triples forms: the same arguments give
    // the same node in every run and after reopening a persisted store.
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 1; i < c.args.size(); ++i) {
      h = fnv(c.dict.toNTriples(c.args[i]), h);
      h = fnv("\x1f", h);
    }
    char label[24];
    std::snprintf(label, sizeof label, "sk%016llx", static_cast<unsigned long long>(h));
    return c.outputTerm(0, c.dict.internBlank(label));
  });
  r.add(sig("regex"), [](BuiltinCall& c) {
    // Java's syntax, the whole text (Jena's regex). A constant pattern was checked when the
    // rules were read; one bound from the data that does not compile matches nothing.
    static thread_local std::map<std::string, std::optional<rules::JavaRegex>> cache;
    std::string pattern = c.dict.value(c.args[1]);
    auto it = cache.find(pattern);
    if (it == cache.end()) {
      std::optional<rules::JavaRegex> compiled;
      try {
        compiled.emplace(pattern);
      } catch (const rules::RegexError&) {
      }
      it = cache.emplace(pattern, std::move(compiled)).first;
    }
    if (!it->second) return false;
    std::vector<std::string> groups;
    if (!it->second->matches(c.dict.value(c.args[0]), &groups)) return false;
    for (std::size_t i = 2; i < c.args.size(); ++i) {
      const std::size_t g = i - 2;
      TermId v = c.dict.internLiteral(g < groups.size() ? groups[g] : std::string(), {});
      if (!c.outputTerm(i, v)) return false;
    }
    return true;
  });
  addJenaBuiltins(
      std, [&](rules::BuiltinSignature s, BuiltinFn fn) { r.add(std::move(s), std::move(fn)); });
  r.numeric_.insert("addOne");
  return r;
}

}  // namespace ontoplan::reasoner
