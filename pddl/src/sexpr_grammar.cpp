// The PDDL lexer in Spirit X3: the only translation unit of pddl/ that includes Spirit.
#include <boost/spirit/home/x3.hpp>
#include <charconv>
#include <cmath>
#include <string>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/base/huge_pages.hpp"
#include "ontoplan/base/limits.hpp"
#include "sexpr.hpp"

namespace ontoplan::pddl::detail {

namespace x3 = boost::spirit::x3;

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/// Where a token the lexer refused ends: a space, a bracket or a comment.
bool endsBadToken(char c) {
  return isSpace(c) || c == '(' || c == ')' || c == ';';
}

/// The message for the refused token text[at, end): a number written as C writes it (an
/// exponent, a leading point) with the PDDL spelling of its value, a number run into a name,
/// or the first character no PDDL token starts with.
std::string whatIsWrongWith(std::string_view text, std::size_t at, std::size_t end) {
  const std::string token(text.substr(at, end - at));
  const char c = token[0];
  const bool numeric =
      (c >= '0' && c <= '9') || c == '.' ||
      (c == '-' && token.size() > 1 && ((token[1] >= '0' && token[1] <= '9') || token[1] == '.'));
  if (!numeric) return "unexpected character " + base::quotedCharAt(text, at);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec == std::errc() && ptr == token.data() + token.size() && std::isfinite(value)) {
    char buf[400];
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
    const std::string pddl = r.ec == std::errc() ? std::string(buf, r.ptr) : token;
    return "'" + token +
           "' is not a PDDL number (digits, then optionally '.' and digits; no "
           "exponent): write " +
           pddl;
  }
  return "'" + token +
         "' is not a PDDL number (digits, then optionally '.' and digits) nor a "
         "name (a letter first)";
}

}  // namespace

SExprFile readSExpressions(std::string_view text, std::string_view file) {
  SExprFile out;
  out.text = text;
  // A NUL byte is in no text file: one error, not one per word of a binary file.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    throw base::InputError({base::diagnosticAt(
        file, text, nul, "byte 0x00: this is not a text file (PDDL is plain text)")});
  auto& nodes = out.nodes;
  base::detail::reserveHuge(nodes, text.size() / 5 + 16);
  std::vector<std::uint32_t> open;
  std::vector<base::Diagnostic> errors;
  const char* base = text.data();
  auto offsetOf = [base](auto it) { return static_cast<std::uint32_t>(&*it - base); };

  // Actions read the matched range from raw[]'s attribute.
  const std::size_t maxDepth = base::maxNesting();
  bool tooDeep = false;
  auto onOpen = [&](auto& ctx) {
    if (open.size() >= maxDepth && !tooDeep) {
      tooDeep = true;  // the readers after the lexer recurse: refuse what would exhaust the stack
      errors.push_back(base::diagnosticAt(
          file, text, offsetOf(x3::_attr(ctx).begin()),
          "lists nest deeper than " + std::to_string(maxDepth) + " (--max-nesting)"));
    }
    open.push_back(static_cast<std::uint32_t>(nodes.size()));
    nodes.push_back({SNode::Kind::List, offsetOf(x3::_attr(ctx).begin()), 0, 0});
  };
  auto onClose = [&](auto& ctx) {
    if (open.empty()) {
      errors.push_back(
          base::diagnosticAt(file, text, offsetOf(x3::_attr(ctx).begin()), "unmatched ')'"));
      return;
    }
    nodes[open.back()].end = static_cast<std::uint32_t>(nodes.size());
    open.pop_back();
  };
  auto atom = [&](SNode::Kind kind) {
    return [&, kind](auto& ctx) {
      auto range = x3::_attr(ctx);
      auto n = static_cast<std::uint32_t>(nodes.size());
      nodes.push_back({kind, offsetOf(range.begin()), n + 1,
                       static_cast<std::uint32_t>(range.end() - range.begin())});
    };
  };

  // ASCII classes as explicit sets: Spirit's standard classifiers (x3::space, x3::alpha...)
  // assert on bytes >= 0x80, which any file may hold.
  const auto space = x3::char_(" \t\n\r\f\v");
  const auto alpha = x3::char_("a-zA-Z");
  const auto digit = x3::char_("0-9");
  const auto alnum = x3::char_("a-zA-Z0-9");
  auto nameChar = alnum | x3::char_("_-");
  // lexeme[]: no skipping inside a token.
  auto name = x3::lexeme[alpha >> *nameChar];
  auto number = x3::lexeme[-x3::lit('-') >> +digit >> -('.' >> *digit) >> !nameChar];
  // A '-' before a digit or a point begins a number, or a token that is not PDDL.
  auto op = x3::lit("<=") | x3::lit(">=") | x3::char_("<>=+*/") |
            x3::lexeme[x3::lit('-') >> !(digit | '.')];
  auto token = x3::raw[x3::lit('(')][onOpen] | x3::raw[x3::lit(')')][onClose] |
               x3::raw[number][atom(SNode::Kind::Number)] |
               x3::raw[x3::lexeme['?' >> name]][atom(SNode::Kind::Variable)] |
               x3::raw[x3::lexeme[':' >> name]][atom(SNode::Kind::Keyword)] |
               x3::raw[name][atom(SNode::Kind::Symbol)] | x3::raw[op][atom(SNode::Kind::Symbol)];
  auto comment = ';' >> *(x3::char_ - x3::eol);
  auto skipper = space | comment;

  // A token that is not PDDL is named and skipped, up to the next space, bracket or comment,
  // so that the brackets after it still match and the user sees every bad token at once (the
  // first kBadTokensShown).
  constexpr std::size_t kBadTokensShown = 10;
  std::size_t badTokens = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  for (;;) {
    x3::phrase_parse(first, last, *token, skipper);
    auto at = static_cast<std::size_t>(first - base);
    while (at < text.size() && isSpace(text[at])) ++at;
    if (at >= text.size()) break;
    if (++badTokens > kBadTokensShown) {
      errors.push_back(base::diagnosticAt(file, text, at, "and more tokens that are not PDDL"));
      break;
    }
    std::size_t end = at + 1;
    while (end < text.size() && !endsBadToken(text[end])) ++end;
    errors.push_back(base::diagnosticAt(file, text, at, whatIsWrongWith(text, at, end)));
    first = base + end;
  }
  // Each position costs a scan of the text before it: name the first few, count the rest.
  constexpr std::size_t kUnclosedShown = 10;
  // (Unknown when the reading stopped at too many bad tokens.)
  if (badTokens > kBadTokensShown) open.clear();
  for (std::size_t k = 0; k < open.size() && k < kUnclosedShown; ++k)
    errors.push_back(base::diagnosticAt(file, text, nodes[open[k]].offset, "'(' is never closed"));
  if (open.size() > kUnclosedShown)
    errors.push_back(base::diagnosticAt(
        file, text, nodes[open[kUnclosedShown]].offset,
        "and " + std::to_string(open.size() - kUnclosedShown) + " more '(' never closed"));
  if (!errors.empty()) throw base::InputError(std::move(errors));
  return out;
}

}  // namespace ontoplan::pddl::detail
