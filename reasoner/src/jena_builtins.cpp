// Jena's builtins beyond arithmetic and comparison: datatype tests, strings, time, lists,
// counting, printing, and the functor values of rule terms (see builtin_catalog.hpp).
#include "jena_builtins.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <set>

#include "ontoplan/kb/rdf_parse.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::reasoner {

namespace {

using kb::Number;
using kb::TermId;
namespace vocab = kb::vocab;

// Jena's sameValueAs: numbers by value, other terms by identity.
bool sameValue(const kb::Dictionary& dict, TermId a, TermId b) {
  if (a == b) return true;
  auto x = dict.number(a), y = dict.number(b);
  return x && y && kb::compare(*x, *y) == 0;
}

// The members of the RDF list at `head`, in order; empty when it is not a well-formed list
// (a node without rdf:first or rdf:rest, or a cycle).
std::optional<std::vector<TermId>> listMembers(const BuiltinCall& c, TermId head) {
  if (!c.facts) return std::nullopt;
  auto first = c.dict.findIri(vocab::kRdfFirst), rest = c.dict.findIri(vocab::kRdfRest),
       nil = c.dict.findIri(vocab::kRdfNil);
  std::vector<TermId> out;
  std::set<TermId> seen;
  while (!(nil && head == *nil)) {
    if (!first || !rest || !seen.insert(head).second) return std::nullopt;
    std::optional<TermId> member, next;
    c.facts->match({head, *first, kb::kAny}, [&](const kb::Triple& t) {
      member = t.o;
      return false;
    });
    c.facts->match({head, *rest, kb::kAny}, [&](const kb::Triple& t) {
      next = t.o;
      return false;
    });
    if (!member || !next) return std::nullopt;
    out.push_back(*member);
    head = *next;
  }
  return out;
}

bool contains(const BuiltinCall& c, const std::vector<TermId>& list, TermId x) {
  for (auto m : list)
    if (sameValue(c.dict, m, x)) return true;
  return false;
}

bool listsEqual(const BuiltinCall& c, const std::vector<TermId>& a, const std::vector<TermId>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!sameValue(c.dict, a[i], b[i])) return false;
  return true;
}

bool isFunctor(const kb::Dictionary& dict, TermId id) {
  return dict.kind(id) == kb::TermKind::Literal && dict.datatype(id) == vocab::kFunctor;
}

// Whether literal `id` is a valid value of datatype `dt` (Jena's isDType): any literal is an
// rdfs:Literal; a literal of type dt is; a number is of another numeric type when its lexical
// form is valid there and both are of one family (decimal and its integer types, or double,
// or float). As in Jena, a blank node passes (it may stand for a value of any type).
bool isOfDatatype(const kb::Dictionary& dict, TermId id, std::string_view dt) {
  if (dict.kind(id) == kb::TermKind::Blank) return true;  // Jena: a blank node may be any value
  if (dict.kind(id) != kb::TermKind::Literal) return false;
  if (dt == vocab::kRdfsLiteral) return true;
  std::string_view own = dict.datatype(id);
  if (own == dt) return true;
  if (!kb::isNumericDatatype(own) || !kb::isNumericDatatype(dt)) return false;
  auto family = [](std::string_view t) {
    if (t == vocab::kXsdDouble) return 1;
    if (t == vocab::kXsdFloat) return 2;
    return 0;
  };
  return family(own) == family(dt) && kb::parseNumber(dict.value(id), dt).has_value();
}

// A functor literal's lexical form: name(arg, ...) with each argument in N-Triples form.
std::string functorText(const BuiltinCall& c, std::string_view name, std::size_t from,
                        std::size_t to) {
  std::string s(name);
  s += '(';
  for (std::size_t i = from; i < to; ++i) {
    if (i > from) s += ", ";
    s += c.dict.toNTriples(c.args[i]);
  }
  s += ')';
  return s;
}

// Splits the argument list of a functor literal into N-Triples terms.
std::optional<std::vector<std::string>> functorArgs(std::string_view text, std::string& name) {
  auto open = text.find('(');
  if (open == std::string_view::npos || text.back() != ')') return std::nullopt;
  name = std::string(text.substr(0, open));
  std::vector<std::string> out;
  std::size_t i = open + 1;
  const std::size_t end = text.size() - 1;
  while (i < end) {
    std::size_t start = i;
    if (text[i] == '<') {
      i = text.find('>', i);
      if (i == std::string_view::npos) return std::nullopt;
      ++i;
    } else if (text[i] == '"') {
      for (++i; i < end && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      ++i;
      if (text.substr(i, 3) == "^^<") i = text.find('>', i) + 1;
      if (i < end && text[i] == '@')
        while (i < end && text[i] != ',') ++i;
    } else {
      while (i < end && text[i] != ',') ++i;
    }
    if (i == std::string_view::npos + 1 || i > end) return std::nullopt;
    out.emplace_back(text.substr(start, i - start));
    if (i < end && text.substr(i, 2) != ", ") return std::nullopt;
    i += 2;
  }
  return out;
}

std::string nowAsDateTime() {
  using namespace std::chrono;
  auto t = system_clock::now();
  std::time_t secs = system_clock::to_time_t(t);
  auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&secs, &utc);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(ms));
  return buf;
}

}  // namespace

void addJenaBuiltins(const rules::BuiltinCatalog& catalog,
                     const std::function<void(rules::BuiltinSignature, BuiltinFn)>& add) {
  auto sig = [&](const char* n) { return *catalog.find(n); };
  add(sig("addOne"), [](BuiltinCall& c) {
    auto a = c.number(0);
    if (!a) return false;
    if (a->kind == Number::Kind::Integer) {
      std::int64_t r = 0;
      if (!__builtin_add_overflow(a->integer, 1, &r))
        return c.outputNumber(1, Number::ofInteger(r));
      return c.outputNumber(1, Number::ofDouble(a->asDouble() + 1));
    }
    return c.outputNumber(1, a->kind == Number::Kind::Double ? Number::ofDouble(a->real + 1)
                                                             : Number::ofDecimal(a->real + 1));
  });
  add(sig("strlen"), [](BuiltinCall& c) {
    if (c.dict.kind(c.args[0]) != kb::TermKind::Literal) return false;
    std::int64_t n = 0;
    for (unsigned char ch : c.dict.value(c.args[0]))
      if ((ch & 0xC0) != 0x80) ++n;  // count code points, not bytes
    return c.outputNumber(1, Number::ofInteger(n));
  });
  add(sig("now"), [](BuiltinCall& c) {
    return c.outputTerm(0, c.dict.internLiteral(nowAsDateTime(), vocab::kXsdDateTime));
  });
  auto dtype = [](bool want) {
    return [want](BuiltinCall& c) {
      if (c.dict.kind(c.args[1]) != kb::TermKind::Iri) return false;
      return isOfDatatype(c.dict, c.args[0], c.dict.value(c.args[1])) == want;
    };
  };
  add(sig("isDType"), dtype(true));
  add(sig("notDType"), dtype(false));
  add(sig("isFunctor"), [](BuiltinCall& c) { return isFunctor(c.dict, c.args[0]); });
  add(sig("notFunctor"), [](BuiltinCall& c) { return !isFunctor(c.dict, c.args[0]); });
  add(sig("print"), [](BuiltinCall& c) {
    std::string line;
    for (std::size_t i = 0; i < c.args.size(); ++i) {
      if (i) line += ' ';
      line += c.args[i] == kb::kAny ? std::string("?") : c.dict.toNTriples(c.args[i]);
    }
    std::fprintf(stderr, "%s\n", line.c_str());
    return true;
  });
  auto member = [](bool want) {
    return [want](BuiltinCall& c) {
      auto list = listMembers(c, c.args[0]);
      return list && contains(c, *list, c.args[1]) == want;
    };
  };
  add(sig("listContains"), member(true));
  add(sig("listNotContains"), member(false));
  auto equal = [](bool want) {
    return [want](BuiltinCall& c) {
      auto a = listMembers(c, c.args[0]), b = listMembers(c, c.args[1]);
      return a && b && listsEqual(c, *a, *b) == want;
    };
  };
  add(sig("listEqual"), equal(true));
  add(sig("listNotEqual"), equal(false));
  add(sig("listLength"), [](BuiltinCall& c) {
    auto list = listMembers(c, c.args[0]);
    return list && c.outputNumber(1, Number::ofInteger(static_cast<std::int64_t>(list->size())));
  });
  add(sig("listEntry"), [](BuiltinCall& c) {
    auto list = listMembers(c, c.args[0]);
    auto i = c.number(1);
    if (!list || !i || i->kind != Number::Kind::Integer || i->integer < 0 ||
        i->integer >= static_cast<std::int64_t>(list->size()))
      return false;
    return c.outputTerm(2, (*list)[static_cast<std::size_t>(i->integer)]);
  });
  add(sig("countLiteralValues"), [](BuiltinCall& c) {
    if (!c.facts) return false;
    std::set<TermId> values;
    c.facts->match({c.args[0], c.args[1], kb::kAny}, [&](const kb::Triple& t) {
      if (c.dict.kind(t.o) == kb::TermKind::Literal) values.insert(t.o);
      return true;
    });
    return c.outputNumber(2, Number::ofInteger(static_cast<std::int64_t>(values.size())));
  });
  add(sig(std::string(rules::kFunctorMake).c_str()), [](BuiltinCall& c) {
    std::string text = functorText(c, c.dict.value(c.args[0]), 1, c.args.size() - 1);
    return c.outputTerm(c.args.size() - 1, c.dict.internLiteral(text, vocab::kFunctor));
  });
  add(sig(std::string(rules::kFunctorMatch).c_str()), [](BuiltinCall& c) {
    if (!isFunctor(c.dict, c.args[0])) return false;
    std::string name;
    auto args = functorArgs(c.dict.value(c.args[0]), name);
    if (!args || name != c.dict.value(c.args[1]) || args->size() != c.args.size() - 2) return false;
    std::string text;
    for (const auto& a : *args) text += "<urn:f> <urn:f> " + a + " .\n";
    std::vector<kb::Triple> parsed;
    kb::ParseTarget target{c.dict, parsed, nullptr, {}, {}};
    if (!kb::parseNTriples(text, "functor", target).empty() || parsed.size() != args->size())
      return false;
    for (std::size_t i = 0; i < parsed.size(); ++i)
      if (!c.outputTerm(i + 2, parsed[i].o)) return false;
    return true;
  });
}

}  // namespace ontoplan::reasoner
