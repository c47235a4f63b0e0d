// The Spirit X3 grammar of Jena rule files. This is the only translation unit that includes
// Spirit (it is costly to compile); it only splits the text into directives, rules, clauses
// and term tokens with their offsets. What a token means is decided by the resolver.
#include <boost/spirit/home/x3.hpp>

#include "raw_ast.hpp"

namespace ontoplan::rules::raw {

namespace x3 = boost::spirit::x3;

namespace {

using Iterator = std::string_view::const_iterator;
thread_local Iterator gBegin;  // start of the document, for offsets

std::size_t offsetOf(Iterator it) {
  return static_cast<std::size_t>(it - gBegin);
}

template <typename Range>
Token tokenOf(const Range& r) {
  return Token{std::string(r.begin(), r.end()), offsetOf(r.begin())};
}

// Comments and white space between tokens.
// ASCII classes as explicit sets: Spirit's standard classifiers (x3::space, x3::alpha...)
// assert on bytes >= 0x80, which any file may hold.
const auto space = x3::char_(" \t\n\r\f\v");
const auto alpha = x3::char_("a-zA-Z");
const auto digit = x3::char_("0-9");
const auto alnum = x3::char_("a-zA-Z0-9");
const auto skipper =
    space | (x3::lit('#') >> *(x3::char_ - x3::eol)) | (x3::lit("//") >> *(x3::char_ - x3::eol));

// Tokens (lexemes: no skipping inside). Note that char_("a-z") is a range in X3, so sets of
// punctuation are spelled out as alternatives.
const auto nameChar = alnum | x3::char_('_') | x3::char_('-') | x3::char_('.');
const auto varTok = x3::lexeme['?' >> +(alnum | x3::char_("_"))];
const auto iriTok = x3::lexeme['<' >> *(x3::char_ - x3::char_(">\n")) >> '>'];
const auto pnameTok = x3::lexeme[-(alpha >> *nameChar) >> ':' >> *nameChar];
const auto sqTok = x3::lexeme['\'' >> *(('\\' >> x3::char_) | ~x3::char_("'\\\n")) >> '\''];
const auto dqTok = x3::lexeme['"' >> *(('\\' >> x3::char_) | ~x3::char_("\"\\\n")) >> '"'];
const auto langTok = x3::lexeme['@' >> +(alnum | x3::char_('-'))];
const auto literalTok = x3::lexeme[(sqTok | dqTok) >> -(("^^" >> (iriTok | pnameTok)) | langTok)];
const auto sign = x3::char_('+') | x3::char_('-');
const auto numberTok = x3::lexeme[-sign >> +digit >> -('.' >> +digit) >>
                                  -((x3::char_('e') | x3::char_('E')) >> -sign >> +digit)];
const auto blankTok = x3::lexeme["_:" >> +nameChar];
const auto nameTok = x3::lexeme[alpha >> *(alnum | x3::char_('_'))];
const auto ruleNameTok = x3::lexeme[+nameChar];

// `true` and `false` alone (not the start of a name such as `trueValue` or `true:x`).
const auto boolTok = x3::lexeme[(x3::lit("true") | x3::lit("false")) >>
                                !(nameChar | x3::char_(':') | x3::char_('('))];
const auto plainTermTok =
    x3::raw[varTok | iriTok | literalTok | numberTok | blankTok | boolTok | pnameTok];
// A functor, Jena's structured value: name(term, ...); its arguments do not nest.
const auto functorHead = x3::lexeme[(pnameTok | nameTok) >> '('];
const auto functorTok = x3::raw[functorHead >> -(plainTermTok % -x3::lit(',')) >> ')'];
const auto termTok = x3::raw[functorTok | plainTermTok];

// Semantic actions.
const auto pushTerm = [](auto& ctx) { x3::_val(ctx).terms.push_back(tokenOf(x3::_attr(ctx))); };
const auto startTriple = [](auto& ctx) {
  x3::_val(ctx).builtin = false;
  x3::_val(ctx).offset = offsetOf(x3::_where(ctx).begin());
};
const auto startBuiltin = [](auto& ctx) {
  x3::_val(ctx).builtin = true;
  x3::_val(ctx).name = tokenOf(x3::_attr(ctx));
  x3::_val(ctx).offset = x3::_val(ctx).name.offset;
};

struct triple_class;
struct builtin_class;
struct clause_class;
const x3::rule<triple_class, Clause> triple = "triple pattern";
const x3::rule<builtin_class, Clause> builtin = "builtin call";
const x3::rule<clause_class, Clause> clause = "clause";

struct nested_class;
struct plain_clause_class;
const x3::rule<nested_class, Clause> nestedRule = "backward rule in a head";
const x3::rule<plain_clause_class, Clause> plainClause = "clause";

// Jena accepts commas between a triple pattern's terms too: (?x, rdf:type, ?c).
const auto triple_def = x3::lit('(')[startTriple] > termTok[pushTerm] >
                        -x3::lit(',') > termTok[pushTerm] > -x3::lit(',') > termTok[pushTerm] > ')';
const auto builtin_def = x3::raw[nameTok][startBuiltin] >> '(' >
                         -(termTok[pushTerm] % -x3::lit(',')) > ')';
const auto plainClause_def = triple | builtin;
const auto plainClauses = *(plainClause >> -x3::lit(','));
const auto startNested = [](auto& ctx) {
  x3::_val(ctx).nested = true;
  x3::_val(ctx).offset = offsetOf(x3::_where(ctx).begin());
};
const auto setNestedHead = [](auto& ctx) { x3::_val(ctx).nestedHead = x3::_attr(ctx); };
const auto setNestedBody = [](auto& ctx) { x3::_val(ctx).nestedBody = x3::_attr(ctx); };
const auto nestedRule_def =
    x3::lit('[')[startNested] >> -(x3::lexeme[+nameChar] >> ':' >> !x3::lit(':')) >>
    plainClauses[setNestedHead] >> x3::lit("<-") > plainClauses[setNestedBody] > ']';
const auto clause_def = triple | builtin | nestedRule;
BOOST_SPIRIT_DEFINE(triple, builtin, plainClause, nestedRule, clause)

const auto clauses = *(clause >> -x3::lit(','));

struct rule_class;
struct bare_rule_class;
struct directive_class;
const x3::rule<rule_class, Rule> bracketRule = "rule";
const x3::rule<bare_rule_class, Rule> bareRule = "rule";
const x3::rule<directive_class, Directive> directive = "directive";

const auto setName = [](auto& ctx) { x3::_val(ctx).name = tokenOf(x3::_attr(ctx)); };
const auto setBody = [](auto& ctx) { x3::_val(ctx).body = x3::_attr(ctx); };
const auto setHead = [](auto& ctx) { x3::_val(ctx).head = x3::_attr(ctx); };
const auto setArrow = [](auto& ctx) {
  auto r = x3::_attr(ctx);
  x3::_val(ctx).backward = std::string(r.begin(), r.end()) == "<-";
};
struct arrow_class;
const x3::rule<arrow_class, boost::iterator_range<Iterator>> arrow = "'->' between body and head";
const auto arrow_def = x3::raw[x3::lit("->") | x3::lit("<-")];
BOOST_SPIRIT_DEFINE(arrow)

const auto bracketRule_def =
    x3::lit('[') > -(x3::raw[ruleNameTok][setName] >> ':' >>
                     !x3::lit(':')) > clauses[setBody] > arrow[setArrow] > clauses[setHead] > ']';
const auto bareRule_def = clauses[setBody] >> arrow[setArrow] > clauses[setHead] > '.';

const auto setKind = [](Directive::Kind kind) {
  return [kind](auto& ctx) { x3::_val(ctx).kind = kind; };
};
const auto setPrefixKind = setKind(Directive::Kind::Prefix);
const auto setIncludeKind = setKind(Directive::Kind::Include);
const auto setPrefixName = [](auto& ctx) { x3::_val(ctx).prefix = tokenOf(x3::_attr(ctx)); };
const auto setIri = [](auto& ctx) { x3::_val(ctx).iri = tokenOf(x3::_attr(ctx)); };
const auto prefixNameTok = x3::lexeme[*nameChar >> ':'];

const auto directive_def =
    (x3::raw[x3::lexeme["@prefix" >> !alnum]][setPrefixKind] >
     x3::raw[prefixNameTok][setPrefixName] > x3::raw[iriTok][setIri] > '.') |
    (x3::raw[x3::lexeme["@include" >> !alnum]][setIncludeKind] > x3::raw[iriTok][setIri] > '.');
BOOST_SPIRIT_DEFINE(bracketRule, bareRule, directive)

std::string describe(const std::string& which) {
  if (which.rfind("N5boost", 0) == 0) return "syntax error";  // an unnamed parser
  if (which == "']'") return "expected ']' to close the rule";
  if (which == "')'") return "expected ')'";
  if (which == "'.'") return "expected '.'";
  return "expected " + which;
}

}  // namespace

std::optional<Functor> splitFunctor(const Token& tok) {
  const Iterator saved = gBegin;
  gBegin = std::string_view(tok.text).begin();
  Functor f;
  auto setFunctorName = [&](auto& ctx) { f.name = tokenOf(x3::_attr(ctx)); };
  auto pushArg = [&](auto& ctx) { f.args.push_back(tokenOf(x3::_attr(ctx))); };
  std::string_view text(tok.text);
  Iterator it = text.begin();
  bool ok = x3::phrase_parse(it, text.end(),
                             x3::raw[pnameTok | nameTok][setFunctorName] >> '(' >>
                                 -(plainTermTok[pushArg] % -x3::lit(',')) >> ')' >> x3::eoi,
                             skipper);
  gBegin = saved;
  if (!ok) return std::nullopt;
  f.name.offset += tok.offset;
  for (auto& a : f.args) a.offset += tok.offset;
  return f;
}

Document parseDocument(std::string_view text) {
  Document doc;
  gBegin = text.begin();
  Iterator it = text.begin();
  const Iterator end = text.end();
  auto skipSpace = [&] { x3::phrase_parse(it, end, x3::eps, skipper); };
  while (true) {
    skipSpace();
    if (it == end) break;
    Iterator start = it;
    try {
      Item item;
      if (*it == '@') {
        item.isRule = false;
        if (x3::phrase_parse(it, end, directive, skipper, item.directive)) {
          item.directive.offset = offsetOf(start);
          doc.items.push_back(std::move(item));
          continue;
        }
        doc.errors.push_back({offsetOf(start), "unknown directive (expected @prefix or @include)"});
      } else if (*it == '[') {
        if (x3::phrase_parse(it, end, bracketRule, skipper, item.rule)) {
          item.rule.offset = offsetOf(start);
          doc.items.push_back(std::move(item));
          continue;
        }
        doc.errors.push_back({offsetOf(start), "malformed rule"});
      } else {
        if (x3::phrase_parse(it, end, bareRule, skipper, item.rule)) {
          item.rule.offset = offsetOf(start);
          doc.items.push_back(std::move(item));
          continue;
        }
        doc.errors.push_back({offsetOf(start), "expected a rule, @prefix or @include"});
      }
    } catch (const x3::expectation_failure<Iterator>& e) {
      doc.errors.push_back({offsetOf(e.where()), describe(e.which())});
    }
    // Resynchronise: after the next ']' for a bracketed rule, else after the next line end.
    Iterator from = start + 1;
    Iterator next = std::find(from, end, *start == '[' ? ']' : '\n');
    it = next == end ? end : next + 1;
    if (doc.errors.size() >= 50) break;
  }
  return doc;
}

}  // namespace ontoplan::rules::raw
