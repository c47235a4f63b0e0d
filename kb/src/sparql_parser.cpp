#include <array>
#include <cctype>

#include "ontoplan/kb/sparql.hpp"
#include "query_text_reader.hpp"

namespace ontoplan::kb {

namespace {

constexpr std::array<std::string_view, 8> kUnsupportedInWhere = {
    "OPTIONAL", "UNION", "MINUS", "BIND", "VALUES", "GRAPH", "SERVICE", "SELECT"};

/// Recursive descent over the supported SELECT subset; the first error ends the parse.
class SparqlParser {
 public:
  SparqlParser(std::string_view text, const PrefixMap& prefixes, const Dictionary& dict,
               std::string_view source)
      : in_(text, prefixes, dict, source, /*comments=*/true) {}

  SelectQuery parse() {
    prologue();
    std::size_t selectAt = in_.here();
    if (!in_.acceptKeyword("SELECT")) {
      for (auto form : {"CONSTRUCT", "ASK", "DESCRIBE", "INSERT", "DELETE", "LOAD", "CLEAR"})
        if (in_.acceptKeyword(form))
          in_.fail(selectAt, std::string(form) + " queries are not supported (only SELECT)");
      in_.fail(selectAt, "expected SELECT");
    }
    selectClause();
    in_.acceptKeyword("WHERE");
    in_.expect('{', "'{' to open the WHERE clause");
    groupPattern();
    solutionModifiers();
    if (!in_.atEnd()) in_.fail(in_.pos(), "unexpected text after the end of the query");
    checkVariables();
    return std::move(q_);
  }

 private:
  void prologue() {
    while (true) {
      std::size_t at = in_.here();
      if (in_.acceptKeyword("BASE")) in_.fail(at, "BASE is not supported; write full IRIs");
      if (!in_.acceptKeyword("PREFIX")) return;
      in_.skip();
      std::size_t nameAt = in_.pos();
      std::string_view name = in_.word();
      if (!in_.accept(':')) in_.fail(nameAt, "expected a prefix name ending in ':'");
      in_.skip();
      std::size_t iriAt = in_.pos();
      if (in_.peek() != '<') in_.fail(iriAt, "expected <iri> after the prefix name");
      QueryTerm iri = in_.term(q_.where);
      in_.prefixes().set(std::string(name), iri.term.value);
    }
  }

  void selectClause() {
    if (in_.acceptKeyword("DISTINCT")) {
      q_.distinct = true;
    } else {
      in_.acceptKeyword("REDUCED");  // allowed to drop duplicates: keeping them all is correct
    }
    if (in_.accept('*')) {
      star_ = true;
      return;
    }
    bool any = false;
    while (true) {
      char c = in_.peek();
      if (c == '?' || c == '$') {
        std::size_t at = in_.pos();
        QueryTerm v = in_.term(q_.where);
        mentioned_.push_back({v.var, at});
        q_.projection.push_back(v.var);
        any = true;
      } else if (c == '(') {
        aggregate();
        any = true;
      } else {
        break;
      }
    }
    if (!any) in_.fail(in_.pos(), "expected variables, '*' or (COUNT(...) AS ?name) after SELECT");
    if (q_.count && !q_.projection.empty())
      in_.fail(countAt_,
               "COUNT cannot be combined with other variables (GROUP BY is not supported)");
  }

  void aggregate() {
    countAt_ = in_.here();
    in_.expect('(', "'('");
    std::size_t at = in_.here();
    if (!in_.acceptKeyword("COUNT")) {
      std::string_view w = in_.peekWord();
      in_.fail(at, w.empty() ? std::string("expected COUNT")
                             : "'" + std::string(w) + "' is not supported (only COUNT)");
    }
    if (q_.count) in_.fail(countAt_, "only one COUNT per query is supported");
    SelectQuery::Count count;
    in_.expect('(', "'(' after COUNT");
    count.distinct = in_.acceptKeyword("DISTINCT");
    if (!in_.accept('*')) {
      std::size_t varAt = in_.here();
      if (in_.peek() != '?' && in_.peek() != '$') in_.fail(varAt, "expected '*' or a variable");
      QueryTerm v = in_.term(q_.where);
      count.var = v.var;
      mentioned_.push_back({v.var, varAt});
    }
    in_.expect(')', "')' to close COUNT(");
    std::size_t asAt = in_.here();
    if (!in_.acceptKeyword("AS")) in_.fail(asAt, "expected AS ?name after COUNT(...)");
    in_.skip();
    if (in_.peek() != '?' && in_.peek() != '$') in_.fail(in_.pos(), "expected a variable after AS");
    std::size_t nameStart = in_.pos() + 1;
    in_.term(aliases_);
    count.alias = std::string(in_.text().substr(nameStart, in_.pos() - nameStart));
    in_.expect(')', "')' to close (COUNT(...) AS ?name)");
    q_.count = std::move(count);
  }

  void groupPattern() {
    while (true) {
      char c = in_.peek();
      if (c == '}') {
        in_.expect('}', "'}'");
        return;
      }
      if (c == '\0') in_.fail(in_.pos(), "expected '}' to close the WHERE clause");
      if (c == '.') {
        in_.accept('.');
        continue;
      }
      std::size_t at = in_.pos();
      if (in_.acceptKeyword("FILTER")) {
        filter();
        continue;
      }
      if (c == '{') in_.fail(at, "nested group patterns are not supported");
      std::string_view w = in_.peekWord();
      for (auto kw : kUnsupportedInWhere) {
        std::string upper(w);
        for (auto& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        if (!w.empty() && upper == kw && in_.text().substr(at + w.size(), 1) != ":")
          in_.fail(at, std::string(kw) + " is not supported in this SPARQL subset");
      }
      triples();
    }
  }

  // subject predicate object (, object)* (; predicate object ...)*
  void triples() {
    QueryTerm s = in_.term(q_.where);
    while (true) {
      std::size_t pAt = in_.here();
      QueryTerm p = in_.term(q_.where);
      if (!p.isVariable && p.term.kind != TermKind::Iri)
        in_.fail(pAt, "the predicate of a triple pattern must be an IRI or a variable");
      while (true) {
        QueryTerm o = in_.term(q_.where);
        q_.where.addAtom({s, p, o});
        if (!in_.accept(',')) break;
      }
      if (!in_.accept(';')) break;
      while (in_.accept(';')) {
      }
      char c = in_.peek();
      if (c == '.' || c == '}') break;
    }
    char c = in_.peek();
    if (c == '\0') in_.fail(in_.pos(), "expected '}' to close the WHERE clause");
    if (c != '.' && c != '}' && !in_.acceptKeyword("FILTER"))
      in_.fail(in_.pos(), "expected '.', ';', ',' or '}' after a triple pattern");
    else if (c != '.' && c != '}')
      filter();
  }

  void filter() {
    in_.skip();
    std::size_t at = in_.pos();
    if (in_.peek() != '(') {
      std::string_view w = in_.peekWord();
      in_.fail(at, w.empty() ? std::string("expected '(' after FILTER")
                             : "the function '" + std::string(w) +
                                   "' is not supported in FILTER (only comparisons)");
    }
    in_.expect('(', "'('");
    conjunction();
    in_.expect(')', "')' to close FILTER(");
  }

  void conjunction() {
    while (true) {
      comparison();
      if (in_.startsWith("&&")) {
        in_.setPos(in_.pos() + 2);
        continue;
      }
      if (in_.startsWith("||"))
        in_.fail(in_.pos(), "'||' in FILTER is not supported (write one query per alternative)");
      return;
    }
  }

  void comparison() {
    if (in_.peek() == '(') {
      in_.accept('(');
      conjunction();
      in_.expect(')', "')'");
      return;
    }
    std::size_t at = in_.pos();
    if (in_.peek() == '!') in_.fail(at, "'!' in FILTER is not supported");
    if (in_.peek() != '?' && in_.peek() != '$' && !in_.peekWord().empty() &&
        in_.text().substr(at + in_.peekWord().size(), 1) == "(")
      in_.fail(at, "the function '" + std::string(in_.peekWord()) +
                       "' is not supported in FILTER (only comparisons)");
    QueryTerm lhs = in_.term(q_.where);
    noteVariable(lhs, at);
    in_.skip();
    std::size_t opAt = in_.pos();
    CompareOp op;
    if (in_.startsWith("<=")) {
      op = CompareOp::LessEqual;
    } else if (in_.startsWith(">=")) {
      op = CompareOp::GreaterEqual;
    } else if (in_.startsWith("!=")) {
      op = CompareOp::NotEqual;
    } else if (in_.startsWith("=")) {
      op = CompareOp::Equal;
    } else if (in_.startsWith("<")) {
      op = CompareOp::Less;
    } else if (in_.startsWith(">")) {
      op = CompareOp::Greater;
    } else {
      in_.fail(opAt, "expected a comparison (=, !=, <, >, <=, >=)");
    }
    bool two =
        op == CompareOp::LessEqual || op == CompareOp::GreaterEqual || op == CompareOp::NotEqual;
    in_.setPos(opAt + (two ? 2 : 1));
    in_.skip();
    std::size_t rhsAt = in_.pos();
    QueryTerm rhs = in_.term(q_.where);
    noteVariable(rhs, rhsAt);
    q_.where.addFilter({op, std::move(lhs), std::move(rhs)});
  }

  void solutionModifiers() {
    std::size_t at = in_.here();
    if (in_.acceptKeyword("GROUP")) in_.fail(at, "GROUP BY is not supported");
    if (in_.acceptKeyword("HAVING")) in_.fail(at, "HAVING is not supported");
    if (in_.acceptKeyword("ORDER")) {
      if (!in_.acceptKeyword("BY")) in_.fail(in_.pos(), "expected BY after ORDER");
      while (true) {
        std::size_t keyAt = in_.pos();
        SelectQuery::OrderKey key;
        bool wrapped = false;
        if (in_.acceptKeyword("DESC")) {
          key.descending = true;
          wrapped = true;
        } else if (in_.acceptKeyword("ASC")) {
          wrapped = true;
        }
        if (wrapped) in_.expect('(', "'(' after ASC/DESC");
        in_.skip();
        keyAt = in_.pos();
        if (in_.peek() != '?' && in_.peek() != '$') {
          if (!wrapped && !q_.orderBy.empty()) break;
          in_.fail(keyAt, "ORDER BY supports variables only");
        }
        QueryTerm v = in_.term(q_.where);
        key.var = v.var;
        mentioned_.push_back({v.var, keyAt});
        if (wrapped) in_.expect(')', "')'");
        q_.orderBy.push_back(key);
        char c = in_.peek();
        std::string_view w = in_.peekWord();
        bool more = c == '?' || c == '$' || w == "ASC" || w == "DESC" || w == "asc" || w == "desc";
        if (!more) break;
      }
    }
    for (int i = 0; i < 2; ++i) {
      if (in_.acceptKeyword("LIMIT")) {
        q_.limit = count("LIMIT");
      } else if (in_.acceptKeyword("OFFSET")) {
        q_.offset = count("OFFSET");
      }
    }
  }

  std::size_t count(const char* what) {
    in_.skip();
    std::size_t at = in_.pos();
    std::size_t n = 0;
    std::size_t digits = 0;
    while (in_.pos() < in_.text().size() &&
           std::isdigit(static_cast<unsigned char>(in_.text()[in_.pos()]))) {
      if (n > (SIZE_MAX - 9) / 10) in_.fail(at, std::string(what) + " is too large");
      n = n * 10 + static_cast<std::size_t>(in_.text()[in_.pos()] - '0');
      in_.setPos(in_.pos() + 1);
      ++digits;
    }
    if (digits == 0) in_.fail(at, std::string("expected a non-negative integer after ") + what);
    return n;
  }

  void noteVariable(const QueryTerm& t, std::size_t at) {
    if (t.isVariable) mentioned_.push_back({t.var, at});
  }

  // Every variable that is selected, counted, ordered or filtered must occur in a triple
  // pattern: otherwise it is unbound in every solution, which is almost always a typo.
  void checkVariables() {
    std::vector<bool> inPattern(q_.where.variables().size(), false);
    for (const auto& a : q_.where.atoms())
      for (const QueryTerm* t : {&a.s, &a.p, &a.o})
        if (t->isVariable) inPattern[t->var] = true;
    for (const auto& [var, at] : mentioned_)
      if (!inPattern[var])
        in_.fail(at, "?" + q_.where.variables()[var] + " does not occur in a triple pattern");
    if (star_) {
      for (std::uint32_t v = 0; v < inPattern.size(); ++v)
        if (inPattern[v]) q_.projection.push_back(v);
    }
  }

  QueryTextReader in_;
  SelectQuery q_;
  Query aliases_;  // names after AS live apart from the pattern's variables
  bool star_ = false;
  std::size_t countAt_ = 0;
  std::vector<std::pair<std::uint32_t, std::size_t>> mentioned_;
};

}  // namespace

SelectQuery parseSparqlSelect(std::string_view text, const PrefixMap& prefixes,
                              const Dictionary& dict, std::string_view source) {
  try {
    return SparqlParser(text, prefixes, dict, source).parse();
  } catch (const Diagnostic& d) {
    throw InputError({d});
  }
}

bool looksLikeSparql(std::string_view text) {
  static const Dictionary empty;
  QueryTextReader in(text, {}, empty, "", /*comments=*/true);
  return in.acceptKeyword("PREFIX") || in.acceptKeyword("BASE") || in.acceptKeyword("SELECT");
}

}  // namespace ontoplan::kb
