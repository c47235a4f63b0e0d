// SPARQL 1.1's builtin functions (section 17.4) and XSD casts (17.5).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>

#include "hash_functions.hpp"
#include "literals.hpp"
#include "ontoplan/kb/iri.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "string_functions.hpp"
#include "xpath_regex.hpp"

namespace ontoplan::sparql::detail {

namespace {

namespace vocab = kb::vocab;
using kb::Number;

// Argument compatibility of two string arguments (17.4.3.1.2).
bool compatibleArgs(const kb::Term& a, const kb::Term& b) {
  if (!isStringLike(a) || !isStringLike(b)) return false;
  return b.lang.empty() || a.lang == b.lang;
}

std::size_t codePoints(std::string_view s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

// The byte offset of code point `k` of `s` (s.size() past the end).
std::size_t byteOfCodePoint(std::string_view s, std::size_t k) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;
    if (n == k) return i;
    ++n;
  }
  return s.size();
}

// A string result with the language or datatype of `like` (SUBSTR, UCASE...).
kb::Term sameKind(const kb::Term& like, std::string value) {
  if (!like.lang.empty()) return kb::Term::langLiteral(std::move(value), like.lang);
  return kb::Term::literal(std::move(value));
}

std::string upperAscii(std::string s, bool up) {
  // Unicode case mapping for the Latin-1 and ASCII ranges; other characters unchanged.
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out += static_cast<char>(up ? std::toupper(c) : std::tolower(c));
    } else if (c == 0xC3 && i + 1 < s.size()) {
      unsigned char d = static_cast<unsigned char>(s[i + 1]);
      if (up && d >= 0xA0 && d <= 0xBE && d != 0xB7)
        d = static_cast<unsigned char>(d - 0x20);
      else if (!up && d >= 0x80 && d <= 0x9E && d != 0x97)
        d = static_cast<unsigned char>(d + 0x20);
      out += static_cast<char>(c);
      out += static_cast<char>(d);
      ++i;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string encodeForUri(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

kb::Term integerTerm(std::int64_t v) {
  return kb::Term::literal(std::to_string(v), std::string(vocab::kXsdInteger));
}

// The parts of an xsd:dateTime lexical form: 2010-06-21T11:28:01Z.
struct DateTime {
  int year = 0, month = 0, day = 0, hours = 0, minutes = 0;
  std::string seconds, zone;
};
std::optional<DateTime> parseDateTime(const std::string& s) {
  DateTime d;
  int consumed = 0;
  if (std::sscanf(s.c_str(), "%d-%d-%dT%d:%d:%n", &d.year, &d.month, &d.day, &d.hours, &d.minutes,
                  &consumed) < 5 ||
      consumed == 0)
    return std::nullopt;
  std::size_t i = static_cast<std::size_t>(consumed);
  std::size_t j = i;
  while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
  d.seconds = s.substr(i, j - i);
  d.zone = s.substr(j);
  return d;
}

bool validForCast(const std::string& lexical, std::string_view dt) {
  if (dt == vocab::kXsdBoolean)
    return lexical == "true" || lexical == "false" || lexical == "1" || lexical == "0";
  if (kb::isNumericDatatype(dt)) return kb::parseNumber(lexical, dt).has_value();
  return true;
}

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t\n\r"), b = s.find_last_not_of(" \t\n\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// XPath's cast of a number to a string: integers and decimals without a fraction as digits,
// doubles and floats in decimal notation from 1e-6 to 1e6 and in E notation beyond.
std::string canonicalNumberText(const Number& n, const std::string& dt) {
  if (n.kind == Number::Kind::Integer) return std::to_string(n.integer);
  double x = n.real;
  bool floating = dt == vocab::kXsdDouble || dt == vocab::kXsdFloat;
  if (!std::isfinite(x)) return std::isnan(x) ? "NaN" : x > 0 ? "INF" : "-INF";
  if (floating && x != 0 && (std::fabs(x) < 1e-6 || std::fabs(x) >= 1e6))
    return kb::formatNumber(Number::ofDouble(x));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  std::string out = buf;
  if (out.find('e') != std::string::npos) return kb::formatNumber(n);
  return out == "-0" ? "0" : out;
}

// XSD casts (17.5): from a numeric, boolean or string literal (or an IRI to xsd:string).
std::optional<kb::Term> cast(const kb::Term& v, const std::string& dt) {
  if (dt == vocab::kXsdString) {
    if (v.isBlank()) return std::nullopt;
    // The canonical form of a boolean or number ("0"^^xsd:boolean is "false").
    if (v.isLiteral() && v.datatype == vocab::kXsdBoolean)
      return kb::Term::literal(v.value == "true" || v.value == "1" ? "true" : "false");
    if (auto n = v.isLiteral() && kb::isNumericDatatype(v.datatype) ? v.number() : std::nullopt)
      return kb::Term::literal(canonicalNumberText(*n, v.datatype));
    return kb::Term::literal(v.value);
  }
  if (!v.isLiteral()) return std::nullopt;
  bool fromString = isString(v);
  std::string lex = fromString ? trim(v.value) : v.value;
  auto n = kb::isNumericDatatype(v.datatype) ? v.number() : std::nullopt;
  bool fromBool = v.datatype == vocab::kXsdBoolean;
  if (!fromString && !n && !fromBool && v.datatype != dt) return std::nullopt;
  if (dt == vocab::kXsdBoolean) {
    if (n)
      return kb::Term::literal(n->asDouble() != 0 && !std::isnan(n->asDouble()) ? "true" : "false",
                               dt);
    if (!validForCast(lex, dt)) return std::nullopt;
    return kb::Term::literal(lex == "true" || lex == "1" ? "true" : "false", dt);
  }
  if (kb::isNumericDatatype(dt)) {
    Number value;
    if (fromBool) {
      value = Number::ofInteger(v.value == "true" || v.value == "1" ? 1 : 0);
    } else if (n) {
      value = *n;
    } else {
      auto parsed = kb::parseNumber(lex, dt);
      if (!parsed) return std::nullopt;
      if (dt != vocab::kXsdDouble && dt != vocab::kXsdFloat &&
          lex.find_first_of("eE") != std::string::npos)
        return std::nullopt;
      value = *parsed;
    }
    if (dt == vocab::kXsdDouble || dt == vocab::kXsdFloat) {
      double d = value.asDouble();
      return kb::Term::literal(kb::formatNumber(Number::ofDouble(d)), dt);
    }
    if (dt == vocab::kXsdDecimal) {
      if (!std::isfinite(value.asDouble())) return std::nullopt;
      if (value.kind == Number::Kind::Integer)
        return kb::Term::literal(std::to_string(value.integer), dt);
      return kb::Term::literal(kb::formatNumber(Number::ofDecimal(value.asDouble())), dt);
    }
    // xsd:integer and its subtypes: truncate a decimal or double.
    double d = value.asDouble();
    if (!std::isfinite(d)) return std::nullopt;
    std::int64_t i = value.kind == Number::Kind::Integer ? value.integer
                                                         : static_cast<std::int64_t>(std::trunc(d));
    return kb::Term::literal(std::to_string(i), dt);
  }
  if (dt == vocab::kXsdDateTime) {
    if (!fromString && v.datatype != dt) return std::nullopt;
    if (!parseDateTime(lex)) return std::nullopt;
    return kb::Term::literal(lex, dt);
  }
  return std::nullopt;
}

}  // namespace

Value callFunction(Evaluator& ev, const Expr& e, const Row& row) {
  TermTable& terms = ev.terms();
  const std::string& op = e.op;
  auto val = [&](std::size_t i) { return ev.expr(e.args[i], row); };
  auto term = [&](std::size_t i) -> std::optional<kb::Term> {
    auto v = val(i);
    if (!v) return std::nullopt;
    return terms.term(*v);
  };
  auto make = [&](kb::Term t) -> Value { return terms.intern(t); };
  auto boolean = [&](bool b) -> Value { return ev.boolean(b); };

  if (!e.iri.empty()) {  // an IRI function: the XSD casts
    if (e.args.size() != 1) return std::nullopt;
    auto v = term(0);
    if (!v) return std::nullopt;
    auto r = cast(*v, e.iri);
    if (!r) return std::nullopt;
    return make(*r);
  }
  if (op == "BOUND") return boolean(row[e.args[0].leaf.var] != kb::kAny);
  if (op == "IF") {
    auto c = ev.ebv(val(0));
    if (!c) return std::nullopt;
    return val(*c ? 1 : 2);
  }
  if (op == "COALESCE") {
    for (std::size_t i = 0; i < e.args.size(); ++i)
      if (auto v = val(i)) return v;
    return std::nullopt;
  }
  if (op == "RAND") {
    static thread_local std::mt19937_64 rng(std::random_device{}());
    return make(kb::Term::literal(
        kb::formatNumber(Number::ofDouble(std::uniform_real_distribution<double>(0, 1)(rng))),
        std::string(vocab::kXsdDouble)));
  }
  if (op == "NOW") {
    static const std::string now = [] {
      std::time_t t = std::time(nullptr);
      std::tm utc{};
      gmtime_r(&t, &utc);
      char buf[32];
      std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
      return std::string(buf);
    }();
    return make(kb::Term::literal(now, std::string(vocab::kXsdDateTime)));
  }
  if (op == "UUID" || op == "STRUUID") {
    static thread_local std::mt19937_64 rng(std::random_device{}());
    std::uint64_t a = rng(), b = rng();
    char buf[40];
    std::snprintf(buf, sizeof buf, "%08x-%04x-4%03x-%04x-%012llx", static_cast<unsigned>(a >> 32),
                  static_cast<unsigned>((a >> 16) & 0xFFFF), static_cast<unsigned>(a & 0xFFF),
                  static_cast<unsigned>(((b >> 48) & 0x3FFF) | 0x8000),
                  static_cast<unsigned long long>(b & 0xFFFFFFFFFFFFull));
    if (op == "UUID") return make(kb::Term::iri(std::string("urn:uuid:") + buf));
    return make(kb::Term::literal(buf));
  }
  if (op == "BNODE") {
    // A fresh node per call (one argument: the same node for the same string within a row).
    std::string label = "b" + std::to_string(reinterpret_cast<std::uintptr_t>(&row) % 100000) + "_";
    if (!e.args.empty()) {
      auto v = term(0);
      if (!v || !isString(*v)) return std::nullopt;
      label += v->value;
      for (auto x : row) label += "_" + std::to_string(x);
    } else {
      static thread_local unsigned long counter = 0;
      label += std::to_string(++counter);
    }
    return make(kb::Term::blank(label));
  }

  // Functions of one or more evaluated arguments: an error in any is an error.
  std::vector<kb::Term> a;
  for (std::size_t i = 0; i < e.args.size(); ++i) {
    auto v = term(i);
    if (!v) return std::nullopt;
    a.push_back(std::move(*v));
  }
  if (op == "STR") {
    if (a[0].isBlank()) return std::nullopt;
    return make(kb::Term::literal(a[0].value));
  }
  if (op == "LANG") {
    if (!a[0].isLiteral()) return std::nullopt;
    return make(kb::Term::literal(a[0].lang));
  }
  if (op == "DATATYPE") {
    if (!a[0].isLiteral()) return std::nullopt;
    return make(
        kb::Term::iri(a[0].lang.empty() ? a[0].datatype : std::string(vocab::kRdfLangString)));
  }
  if (op == "LANGMATCHES") {
    if (!a[0].isLiteral() || !a[1].isLiteral()) return std::nullopt;
    std::string tag = upperAscii(a[0].value, false), range = upperAscii(a[1].value, false);
    if (range == "*") return boolean(!tag.empty());
    return boolean(tag == range ||
                   (tag.size() > range.size() && tag.compare(0, range.size(), range) == 0 &&
                    tag[range.size()] == '-'));
  }
  if (op == "IRI") {
    if (a[0].isIri()) return make(a[0]);
    if (!isString(a[0])) return std::nullopt;
    if (!kb::hasScheme(a[0].value) && !ev.base().empty())
      return make(kb::Term::iri(kb::resolveIri(ev.base(), a[0].value)));
    return make(kb::Term::iri(a[0].value));
  }
  if (op == "SAMETERM") return boolean(a[0] == a[1]);
  if (op == "ISIRI") return boolean(a[0].isIri());
  if (op == "ISBLANK") return boolean(a[0].isBlank());
  if (op == "ISLITERAL") return boolean(a[0].isLiteral());
  if (op == "ISNUMERIC")
    return boolean(a[0].isLiteral() && kb::isNumericDatatype(a[0].datatype) && a[0].number());
  if (op == "ABS" || op == "CEIL" || op == "FLOOR" || op == "ROUND") {
    if (!a[0].isLiteral() || !kb::isNumericDatatype(a[0].datatype)) return std::nullopt;
    auto n = a[0].number();
    if (!n) return std::nullopt;
    if (n->kind == Number::Kind::Integer) {
      if (op == "ABS") return make(integerTerm(std::llabs(n->integer)));
      return make(integerTerm(n->integer));
    }
    double x = n->real;
    double r = op == "ABS"     ? std::fabs(x)
               : op == "CEIL"  ? std::ceil(x)
               : op == "FLOOR" ? std::floor(x)
                               : std::floor(x + 0.5);
    return make(
        numericTerm(n->kind == Number::Kind::Double ? Number::ofDouble(r) : Number::ofDecimal(r),
                    a[0].datatype == vocab::kXsdFloat));
  }
  if (op == "STRLEN") {
    if (!isStringLike(a[0])) return std::nullopt;
    return make(integerTerm(static_cast<std::int64_t>(codePoints(a[0].value))));
  }
  if (op == "UCASE" || op == "LCASE") {
    if (!isStringLike(a[0])) return std::nullopt;
    return make(sameKind(a[0], upperAscii(a[0].value, op == "UCASE")));
  }
  if (op == "ENCODE_FOR_URI") {
    if (!isStringLike(a[0])) return std::nullopt;
    return make(kb::Term::literal(encodeForUri(a[0].value)));
  }
  if (op == "CONCAT") {
    std::string out;
    std::string lang;
    bool sameLang = true;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!isStringLike(a[i])) return std::nullopt;
      out += a[i].value;
      if (i == 0)
        lang = a[i].lang;
      else if (a[i].lang != lang)
        sameLang = false;
    }
    if (sameLang && !lang.empty()) return make(kb::Term::langLiteral(out, lang));
    return make(kb::Term::literal(out));
  }
  if (op == "SUBSTR") {
    if (!isStringLike(a[0])) return std::nullopt;
    auto start = a[1].number();
    if (!start || !kb::isNumericDatatype(a[1].datatype)) return std::nullopt;
    double from = std::floor(start->asDouble() + 0.5);
    double len = 1e18;
    if (a.size() > 2) {
      auto l = a[2].number();
      if (!l || !kb::isNumericDatatype(a[2].datatype)) return std::nullopt;
      len = std::floor(l->asDouble() + 0.5);
    }
    // Characters at positions p (1-based) with from <= p < from + len.
    double first = std::max(from, 1.0), last = from + len;  // exclusive
    std::size_t n = codePoints(a[0].value);
    std::string out;
    if (last > first && first <= static_cast<double>(n)) {
      std::size_t b0 = byteOfCodePoint(a[0].value, static_cast<std::size_t>(first) - 1);
      std::size_t endCp =
          last - 1 >= static_cast<double>(n) ? n : static_cast<std::size_t>(last) - 1;
      std::size_t b1 = byteOfCodePoint(a[0].value, endCp);
      out = a[0].value.substr(b0, b1 - b0);
    }
    return make(sameKind(a[0], out));
  }
  if (op == "CONTAINS" || op == "STRSTARTS" || op == "STRENDS" || op == "STRBEFORE" ||
      op == "STRAFTER") {
    if (!compatibleArgs(a[0], a[1])) return std::nullopt;
    const std::string& s = a[0].value;
    const std::string& t = a[1].value;
    if (op == "CONTAINS") return boolean(s.find(t) != std::string::npos);
    if (op == "STRSTARTS") return boolean(s.compare(0, t.size(), t) == 0 && s.size() >= t.size());
    if (op == "STRENDS")
      return boolean(s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0);
    auto at = s.find(t);
    if (at == std::string::npos) return make(kb::Term::literal(""));
    std::string part = op == "STRBEFORE" ? s.substr(0, at) : s.substr(at + t.size());
    if (part.empty() && t.empty() && op == "STRBEFORE") return make(sameKind(a[0], ""));
    return make(sameKind(a[0], part));
  }
  if (op == "STRLANG") {
    if (!isString(a[0]) || !isString(a[1]) || a[1].value.empty()) return std::nullopt;
    return make(kb::Term::langLiteral(a[0].value, upperAscii(a[1].value, false)));
  }
  if (op == "STRDT") {
    if (!isString(a[0]) || !a[1].isIri()) return std::nullopt;
    return make(kb::Term::literal(a[0].value, a[1].value));
  }
  if (op == "REGEX" || op == "REPLACE") {
    std::size_t flagsAt = op == "REGEX" ? 2 : 3;
    if (!isStringLike(a[0]) || !isString(a[1])) return std::nullopt;
    std::string flags;
    if (a.size() > flagsAt) {
      if (!isString(a[flagsAt])) return std::nullopt;
      flags = a[flagsAt].value;
    }
    auto re = XPathRegex::compile(a[1].value, flags);
    if (!re) return std::nullopt;
    if (op == "REGEX") return boolean(re->search(a[0].value));
    if (!isString(a[2])) return std::nullopt;
    auto out = re->replace(a[0].value, a[2].value);
    if (!out) return std::nullopt;
    return make(sameKind(a[0], *out));
  }
  if (op == "YEAR" || op == "MONTH" || op == "DAY" || op == "HOURS" || op == "MINUTES" ||
      op == "SECONDS" || op == "TIMEZONE" || op == "TZ") {
    if (!a[0].isLiteral() || a[0].datatype != vocab::kXsdDateTime) return std::nullopt;
    auto d = parseDateTime(a[0].value);
    if (!d) return std::nullopt;
    if (op == "YEAR") return make(integerTerm(d->year));
    if (op == "MONTH") return make(integerTerm(d->month));
    if (op == "DAY") return make(integerTerm(d->day));
    if (op == "HOURS") return make(integerTerm(d->hours));
    if (op == "MINUTES") return make(integerTerm(d->minutes));
    if (op == "SECONDS")
      return make(kb::Term::literal(d->seconds, std::string(vocab::kXsdDecimal)));
    if (op == "TZ") return make(kb::Term::literal(d->zone));
    // TIMEZONE: an xsd:dayTimeDuration; none without a zone.
    if (d->zone.empty()) return std::nullopt;
    if (d->zone == "Z")
      return make(kb::Term::literal("PT0S", "http://www.w3.org/2001/XMLSchema#dayTimeDuration"));
    int hh = 0, mm = 0;
    if (std::sscanf(d->zone.c_str() + 1, "%d:%d", &hh, &mm) < 1) return std::nullopt;
    std::string dur = std::string(d->zone[0] == '-' ? "-" : "") + "PT" + std::to_string(hh) + "H" +
                      (mm ? std::to_string(mm) + "M" : "");
    return make(kb::Term::literal(dur, "http://www.w3.org/2001/XMLSchema#dayTimeDuration"));
  }
  if (op == "MD5" || op == "SHA1" || op == "SHA256" || op == "SHA384" || op == "SHA512") {
    if (!isString(a[0])) return std::nullopt;  // simple literals and xsd:string only
    auto digest = hexDigest(op, a[0].value);
    if (!digest) return std::nullopt;
    return make(kb::Term::literal(*digest));
  }
  return std::nullopt;
}

}  // namespace ontoplan::sparql::detail
