#include "ontoplan/kb/pattern_parser.hpp"

#include <array>

#include "query_text_reader.hpp"

namespace ontoplan::kb {

namespace {

/// Parses the rule-body form of a query: triple patterns in parentheses and comparison
/// builtins, collecting every error.
class PatternParser {
 public:
  PatternParser(std::string_view text, const PrefixMap& prefixes, const Dictionary& dict,
                std::string_view source)
      : in_(text, prefixes, dict, source) {}

  Query parse() {
    while (!in_.atEnd()) {
      try {
        item();
      } catch (const base::Diagnostic& d) {
        errors_.push_back(d);
        recover();
      }
      in_.accept(',');
    }
    // A test on a variable no triple pattern binds would silently reject every row.
    if (errors_.empty()) {
      std::vector<bool> bound(query_.variables().size(), false);
      for (const auto& a : query_.atoms())
        for (const QueryTerm* t : {&a.s, &a.p, &a.o})
          if (t->isVariable) bound[t->var] = true;
      for (const auto& [var, at] : testedVariables_)
        if (!bound[var]) {
          try {
            in_.fail(at,
                     "?" + query_.variables()[var] + " is tested but no triple pattern binds it");
          } catch (const base::Diagnostic& d) {
            errors_.push_back(d);
          }
        }
    }
    if (!errors_.empty()) throw base::InputError(errors_);
    return std::move(query_);
  }

 private:
  // After an error: continue after the next ')' so that later items are checked too.
  void recover() {
    auto close = in_.text().find(')', in_.pos());
    in_.setPos(close == std::string_view::npos ? in_.text().size() : close + 1);
  }

  void item() {
    if (in_.accept('(')) {
      QueryAtom a;
      a.s = in_.term(query_);
      std::size_t at = in_.pos();
      a.p = in_.term(query_);
      a.o = in_.term(query_);
      in_.expect(')', "')' after the three terms of a triple pattern");
      if (!a.p.isVariable && a.p.term.kind != TermKind::Iri)
        in_.fail(at, "the predicate of a triple pattern must be an IRI or a variable");
      query_.addAtom(std::move(a));
      return;
    }
    std::size_t start = in_.pos();
    std::string_view name = in_.word();
    if (name.empty()) in_.fail(start, "unexpected " + base::quotedCharAt(in_.text(), start));
    if (in_.peek() != '(')
      in_.fail(start, "expected '(' to start a triple pattern or a builtin call");
    const NamedComparison* builtin = nullptr;
    for (const auto& b : kNamedComparisons)
      if (b.name == name) builtin = &b;
    if (!builtin)
      in_.fail(start, "unknown builtin '" + std::string(name) +
                          "' (queries support equal, notEqual, lessThan, greaterThan, le, ge)");
    in_.expect('(', "'('");
    std::vector<QueryTerm> args;
    while (in_.peek() != ')' && !in_.atEnd()) {
      const std::size_t argAt = in_.here();
      args.push_back(in_.term(query_));
      if (args.back().isVariable) testedVariables_.emplace_back(args.back().var, argAt);
      in_.accept(',');
    }
    in_.expect(')', "')' to close the builtin call");
    if (args.size() != 2)
      in_.fail(start, std::string(name) + " takes 2 arguments, got " + std::to_string(args.size()));
    query_.addFilter({builtin->op, std::move(args[0]), std::move(args[1])});
  }

  QueryTextReader in_;
  Query query_;
  std::vector<base::Diagnostic> errors_;
  std::vector<std::pair<std::uint32_t, std::size_t>> testedVariables_;  // (variable, offset)
};

/// Reads ground triples for add/remove/why, collecting every error.
class TripleListParser {
 public:
  TripleListParser(std::string_view text, const PrefixMap& prefixes, std::string_view source)
      : in_(text, prefixes, emptyDictionary(), source) {}

  std::vector<std::array<Term, 3>> parse() {
    while (!in_.atEnd()) {
      try {
        bool grouped = in_.accept('(');
        std::array<Term, 3> t;
        for (int i = 0; i < 3; ++i) {
          std::size_t at = in_.here();
          QueryTerm q = in_.term(scratch_);
          if (q.isVariable)
            in_.fail(at, "a triple to add, remove or explain cannot contain variables");
          if (i == 1 && q.term.kind != TermKind::Iri) in_.fail(at, "the predicate must be an IRI");
          if (i == 0 && q.term.kind == TermKind::Literal)
            in_.fail(at, "the subject cannot be a literal");
          t[static_cast<std::size_t>(i)] = std::move(q.term);
        }
        if (grouped) in_.expect(')', "')' after the three terms of a triple");
        if (!grouped && !in_.atEnd() && in_.peek() != '(') in_.expect('.', "'.' after a triple");
        in_.accept('.');
        in_.accept(',');
        out_.push_back(std::move(t));
      } catch (const base::Diagnostic& d) {
        errors_.push_back(d);
        // Resume after the next ')' or '.'.
        auto stop = in_.text().find_first_of(").", in_.pos());
        in_.setPos(stop == std::string_view::npos ? in_.text().size() : stop + 1);
      }
    }
    if (!errors_.empty()) throw base::InputError(errors_);
    return std::move(out_);
  }

 private:
  static const Dictionary& emptyDictionary() {
    static const Dictionary empty;
    return empty;
  }
  QueryTextReader in_;
  Query scratch_;
  std::vector<std::array<Term, 3>> out_;
  std::vector<base::Diagnostic> errors_;
};

}  // namespace

std::vector<std::array<Term, 3>> parseTriples(std::string_view text, const PrefixMap& prefixes,
                                              std::string_view source) {
  return TripleListParser(text, prefixes, source).parse();
}

Query parsePattern(std::string_view text, const PrefixMap& prefixes, const Dictionary& dict,
                   std::string_view source) {
  return PatternParser(text, prefixes, dict, source).parse();
}

}  // namespace ontoplan::kb
