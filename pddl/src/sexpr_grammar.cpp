// The PDDL lexer in Spirit X3: the only translation unit of pddl/ that includes Spirit.
#include <boost/spirit/home/x3.hpp>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/base/huge_pages.hpp"
#include "ontoplan/base/limits.hpp"
#include "sexpr.hpp"

namespace ontoplan::pddl::detail {

namespace x3 = boost::spirit::x3;

SExprFile readSExpressions(std::string_view text, std::string_view file) {
  SExprFile out;
  out.text = text;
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
  auto op = x3::lit("<=") | x3::lit(">=") | x3::char_("<>=+*/-");
  auto token = x3::raw[x3::lit('(')][onOpen] | x3::raw[x3::lit(')')][onClose] |
               x3::raw[number][atom(SNode::Kind::Number)] |
               x3::raw[x3::lexeme['?' >> name]][atom(SNode::Kind::Variable)] |
               x3::raw[x3::lexeme[':' >> name]][atom(SNode::Kind::Keyword)] |
               x3::raw[name][atom(SNode::Kind::Symbol)] | x3::raw[op][atom(SNode::Kind::Symbol)];
  auto comment = ';' >> *(x3::char_ - x3::eol);
  auto skipper = space | comment;

  const char* first = text.data();
  const char* last = first + text.size();
  x3::phrase_parse(first, last, *token, skipper);
  if (first != last) {
    std::size_t at = static_cast<std::size_t>(first - base);
    while (at < text.size() &&
           (text[at] == ' ' || text[at] == '\t' || text[at] == '\n' || text[at] == '\r'))
      ++at;
    if (at < text.size())
      errors.push_back(base::diagnosticAt(file, text, at,
                                          "unexpected character " + base::quotedCharAt(text, at)));
  }
  // Each position costs a scan of the text before it: name the first few, count the rest.
  constexpr std::size_t kUnclosedShown = 10;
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
