#include "ontoplan/kb/term.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

namespace {

constexpr std::array<std::string_view, 13> kIntegerTypes = {"integer",
                                                            "int",
                                                            "long",
                                                            "short",
                                                            "byte",
                                                            "nonNegativeInteger",
                                                            "positiveInteger",
                                                            "negativeInteger",
                                                            "nonPositiveInteger",
                                                            "unsignedInt",
                                                            "unsignedLong",
                                                            "unsignedShort",
                                                            "unsignedByte"};

std::string_view xsdLocal(std::string_view datatype) {
  if (datatype.size() <= vocab::kXsd.size() ||
      datatype.substr(0, vocab::kXsd.size()) != vocab::kXsd)
    return {};
  return datatype.substr(vocab::kXsd.size());
}

bool isIntegerType(std::string_view local) {
  for (auto t : kIntegerTypes)
    if (t == local) return true;
  return false;
}

std::string_view trimSpace(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n'))
    s.remove_suffix(1);
  return s;
}

std::optional<double> parseReal(std::string_view s, bool allowExponent) {
  if (s.empty()) return std::nullopt;
  if (allowExponent) {
    if (s == "INF" || s == "+INF") return HUGE_VAL;
    if (s == "-INF") return -HUGE_VAL;
    if (s == "NaN") return std::nan("");
  }
  std::string_view body = s;
  if (body.front() == '+') body.remove_prefix(1);
  if (body.empty()) return std::nullopt;
  bool digits = false;
  for (char c : body) {
    if (c >= '0' && c <= '9') {
      digits = true;
      continue;
    }
    if (c == '.' || c == '-' || c == '+') continue;
    if (allowExponent && (c == 'e' || c == 'E')) continue;
    return std::nullopt;
  }
  if (!digits) return std::nullopt;
  double v = 0;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (ec != std::errc() || ptr != body.data() + body.size()) return std::nullopt;
  return v;
}

}  // namespace

std::partial_ordering compare(const Number& a, const Number& b) {
  if (a.kind == Number::Kind::Integer && b.kind == Number::Kind::Integer)
    return a.integer <=> b.integer;
  return a.asDouble() <=> b.asDouble();
}

Term Term::iri(std::string iri) {
  return Term{TermKind::Iri, std::move(iri), {}, {}};
}
Term Term::blank(std::string label) {
  return Term{TermKind::Blank, std::move(label), {}, {}};
}
Term Term::literal(std::string lexical, std::string datatype) {
  if (datatype.empty()) datatype = std::string(vocab::kXsdString);
  return Term{TermKind::Literal, std::move(lexical), std::move(datatype), {}};
}
Term Term::langLiteral(std::string lexical, std::string lang) {
  for (char& c : lang)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return Term{TermKind::Literal, std::move(lexical), std::string(vocab::kRdfLangString),
              std::move(lang)};
}
Term Term::integer(std::int64_t v) {
  return literal(std::to_string(v), std::string(vocab::kXsdInteger));
}
Term Term::decimal(double v) {
  return literal(formatNumber(Number::ofDecimal(v)), std::string(vocab::kXsdDecimal));
}
Term Term::real(double v) {
  return literal(formatNumber(Number::ofDouble(v)), std::string(vocab::kXsdDouble));
}
Term Term::boolean(bool v) {
  return literal(v ? "true" : "false", std::string(vocab::kXsdBoolean));
}

std::optional<Number> Term::number() const {
  if (kind != TermKind::Literal) return std::nullopt;
  return parseNumber(value, datatype);
}

bool isNumericDatatype(std::string_view datatype) {
  auto local = xsdLocal(datatype);
  return isIntegerType(local) || local == "decimal" || local == "double" || local == "float";
}

std::optional<Number> parseNumber(std::string_view lexical, std::string_view datatype) {
  auto local = xsdLocal(datatype);
  if (local.empty()) return std::nullopt;
  auto s = trimSpace(lexical);
  if (isIntegerType(local)) {
    if (s.empty()) return std::nullopt;
    std::string_view body = s;
    if (body.front() == '+') body.remove_prefix(1);
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
    if (ec != std::errc() || ptr != body.data() + body.size()) return std::nullopt;
    return Number::ofInteger(v);
  }
  if (local == "decimal") {
    auto v = parseReal(s, false);
    if (!v) return std::nullopt;
    return Number::ofDecimal(*v);
  }
  if (local == "double" || local == "float") {
    auto v = parseReal(s, true);
    if (!v) return std::nullopt;
    return Number::ofDouble(*v);
  }
  return std::nullopt;
}

std::string formatNumber(const Number& n) {
  switch (n.kind) {
    case Number::Kind::Integer:
      return std::to_string(n.integer);
    case Number::Kind::Decimal: {
      if (!std::isfinite(n.real)) return std::isnan(n.real) ? "NaN" : (n.real > 0 ? "INF" : "-INF");
      std::array<char, 64> buf{};
      auto [ptr, ec] =
          std::to_chars(buf.data(), buf.data() + buf.size(), n.real, std::chars_format::fixed);
      std::string s(buf.data(), ec == std::errc() ? ptr : buf.data());
      if (s.find('.') == std::string::npos) s += ".0";
      return s;
    }
    case Number::Kind::Double: {
      if (std::isnan(n.real)) return "NaN";
      if (std::isinf(n.real)) return n.real > 0 ? "INF" : "-INF";
      std::array<char, 64> buf{};
      auto [ptr, ec] =
          std::to_chars(buf.data(), buf.data() + buf.size(), n.real, std::chars_format::scientific);
      std::string s(buf.data(), ec == std::errc() ? ptr : buf.data());
      // to_chars writes 1.5e+00; XML Schema's canonical form is 1.5E0.
      auto e = s.find('e');
      if (e == std::string::npos) return s;
      std::string mantissa = s.substr(0, e);
      if (mantissa.find('.') == std::string::npos) mantissa += ".0";
      int exponent = std::stoi(s.substr(e + 1));
      return mantissa + "E" + std::to_string(exponent);
    }
  }
  return {};
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

void appendEscaped(std::string& out, std::string_view text) {
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned char>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
}

std::string Term::toNTriples() const {
  std::string out;
  switch (kind) {
    case TermKind::Iri:
      out.reserve(value.size() + 2);
      out += '<';
      for (char c : value) {
        // What IRIREF does not allow as it is (a \u escape may have given it) is escaped.
        if (static_cast<unsigned char>(c) <= 0x20 || std::strchr("<>\"{}|^`\\", c)) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned char>(c));
          out += buf;
        } else {
          out += c;
        }
      }
      out += '>';
      break;
    case TermKind::Blank:
      out = "_:" + value;
      break;
    case TermKind::Literal:
      out += '"';
      appendEscaped(out, value);
      out += '"';
      if (!lang.empty()) {
        out += '@';
        out += lang;
      } else if (datatype != vocab::kXsdString) {
        out += "^^<";
        out += datatype;
        out += '>';
      }
      break;
  }
  return out;
}

}  // namespace ontoplan::kb
