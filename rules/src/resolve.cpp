// From the grammar's tokens to resolved rules: prefixes expanded, literals decoded, @include
// files read (relative to the including file, cycles refused), then the checks of checker.cpp.
#include <filesystem>
#include <set>

#include "checker.hpp"
#include "ontoplan/kb/diagnostic.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/rules/parser.hpp"
#include "raw_ast.hpp"

namespace ontoplan::rules {

namespace fs = std::filesystem;

std::string Rule::label() const {
  if (!name.empty()) return "rule '" + name + "'";
  return "the rule at " + pos.file + ":" + std::to_string(pos.line);
}

namespace {

class Resolver {
 public:
  Resolver(RuleSet& out, std::vector<kb::Diagnostic>& errors, const IncludeReader& includes)
      : out_(out), errors_(errors), includes_(includes) {}

  void document(std::string_view text, const std::string& name, const std::string& baseDir,
                std::vector<std::string>& stack) {
    text_ = text;
    name_ = name;
    raw::Document doc = raw::parseDocument(text);
    for (const auto& e : doc.errors) error(e.offset, e.message);
    for (auto& item : doc.items) {
      if (!item.isRule) {
        directive(item.directive, baseDir, stack);
        continue;
      }
      rule(item.rule);
    }
  }

 private:
  SourcePos posAt(std::size_t offset) const {
    auto d = kb::diagnosticAt(name_, text_, offset, "");
    return {name_, d.line, d.column};
  }
  void error(std::size_t offset, std::string message) {
    errors_.push_back(kb::diagnosticAt(name_, text_, offset, std::move(message)));
  }

  void directive(const raw::Directive& d, const std::string& baseDir,
                 std::vector<std::string>& stack) {
    std::string iri = d.iri.text.substr(1, d.iri.text.size() - 2);
    if (d.kind == raw::Directive::Kind::Prefix) {
      std::string prefix = d.prefix.text.substr(0, d.prefix.text.size() - 1);
      out_.prefixes.set(prefix, iri);
      return;
    }
    // @include <file>: relative to the including file.
    fs::path path = fs::path(iri).is_absolute() ? fs::path(iri) : fs::path(baseDir) / iri;
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    std::string key = ec ? path.string() : canonical.string();
    for (const auto& open : stack)
      if (open == key) {
        error(d.iri.offset, "cyclic @include of " + iri);
        return;
      }
    std::string text;
    if (auto given = includes_ ? includes_(path.string()) : std::nullopt) {
      text = std::move(*given);
    } else {
      try {
        text = kb::readFile(path.string());
      } catch (const kb::InputError& e) {
        error(d.iri.offset, "cannot include " + iri + ": " + e.diagnostics().front().message);
        return;
      }
    }
    stack.push_back(key);
    out_.files.push_back(path.string());
    out_.included.emplace_back(path.string(), text);
    Resolver inner(out_, errors_, includes_);
    inner.document(text, path.string(), path.parent_path().string(), stack);
    stack.pop_back();
  }

  std::optional<RuleTerm> term(const raw::Token& tok) {
    RuleTerm t;
    t.pos = posAt(tok.offset);
    const std::string& s = tok.text;
    char c = s.front();
    if (c == '?') {
      t.isVariable = true;
      t.var = s.substr(1);
      return t;
    }
    if (c == '<') {
      t.constant = kb::Term::iri(s.substr(1, s.size() - 2));
      return t;
    }
    if (c == '_') {
      t.constant = kb::Term::blank(s.substr(2));
      return t;
    }
    if (c == '\'' || c == '"') return literal(tok, t);
    if ((c >= '0' && c <= '9') || c == '+' || c == '-') {
      bool exp = s.find_first_of("eE") != std::string::npos;
      bool dot = s.find('.') != std::string::npos;
      std::string dt(exp   ? kb::vocab::kXsdDouble
                     : dot ? kb::vocab::kXsdDecimal
                           : kb::vocab::kXsdInteger);
      t.constant = kb::Term::literal(s, dt);
      return t;
    }
    auto iri = expand(s, tok.offset);
    if (!iri) return std::nullopt;
    t.constant = kb::Term::iri(*iri);
    return t;
  }

  std::optional<std::string> expand(const std::string& curie, std::size_t offset) {
    auto iri = out_.prefixes.expand(curie);
    if (!iri) error(offset, "unknown prefix '" + curie.substr(0, curie.find(':') + 1) + "'");
    return iri;
  }

  std::optional<RuleTerm> literal(const raw::Token& tok, RuleTerm t) {
    const std::string& s = tok.text;
    char quote = s.front();
    std::string lex;
    std::size_t i = 1;
    for (; i < s.size() && s[i] != quote; ++i) {
      if (s[i] == '\\' && i + 1 < s.size()) {
        char e = s[++i];
        switch (e) {
          case 'n':
            lex += '\n';
            break;
          case 't':
            lex += '\t';
            break;
          case 'r':
            lex += '\r';
            break;
          default:
            lex += e;
        }
      } else {
        lex += s[i];
      }
    }
    std::string rest = s.substr(i + 1);
    if (rest.rfind("^^", 0) == 0) {
      std::string dt = rest.substr(2);
      std::string dtIri;
      if (!dt.empty() && dt.front() == '<') {
        dtIri = dt.substr(1, dt.size() - 2);
      } else {
        auto e = expand(dt, tok.offset + i + 3);
        if (!e) return std::nullopt;
        dtIri = *e;
      }
      if (kb::isNumericDatatype(dtIri) && !kb::parseNumber(lex, dtIri)) {
        error(tok.offset, "'" + lex + "' is not a valid " + dt);
        return std::nullopt;
      }
      t.constant = kb::Term::literal(lex, dtIri);
    } else if (!rest.empty() && rest.front() == '@') {
      t.constant = kb::Term::langLiteral(lex, rest.substr(1));
    } else {
      t.constant = kb::Term::literal(lex);
    }
    return t;
  }

  std::optional<Clause> clause(const raw::Clause& c) {
    Clause out;
    out.pos = posAt(c.offset);
    bool ok = true;
    std::vector<RuleTerm> terms;
    for (const auto& tok : c.terms) {
      auto t = term(tok);
      if (!t)
        ok = false;
      else
        terms.push_back(std::move(*t));
    }
    if (!ok) return std::nullopt;
    if (c.builtin) {
      out.kind = Clause::Kind::Builtin;
      out.builtin = c.name.text;
      out.args = std::move(terms);
      return out;
    }
    out.kind = Clause::Kind::Triple;
    out.s = terms[0];
    out.p = terms[1];
    out.o = terms[2];
    if (!out.p.isVariable && !out.p.constant.isIri()) {
      error(c.terms[1].offset, "the predicate of a triple pattern must be an IRI or a variable");
      return std::nullopt;
    }
    if (!out.s.isVariable && out.s.constant.isLiteral()) {
      error(c.terms[0].offset, "a literal cannot be the subject of a triple pattern");
      return std::nullopt;
    }
    return out;
  }

  void rule(const raw::Rule& r) {
    if (r.backward) {
      error(r.offset,
            "backward rules (<-) are not supported: ontoplan's reasoner is forward "
            "chaining; write the rule as body -> head");
      return;
    }
    Rule out;
    out.name = r.name.text;
    out.pos = posAt(r.offset);
    bool ok = true;
    for (const auto& c : r.body) {
      auto cl = clause(c);
      if (cl)
        out.body.push_back(std::move(*cl));
      else
        ok = false;
    }
    for (const auto& c : r.head) {
      auto cl = clause(c);
      if (cl)
        out.head.push_back(std::move(*cl));
      else
        ok = false;
    }
    if (ok) out_.rules.push_back(std::move(out));
  }

  RuleSet& out_;
  std::vector<kb::Diagnostic>& errors_;
  const IncludeReader& includes_;
  std::string_view text_;
  std::string name_;
};

}  // namespace

RuleSet parseRuleText(std::string_view text, std::string_view name, const std::string& baseDir,
                      const BuiltinCatalog& builtins, const IncludeReader& includes) {
  RuleSet out;
  out.prefixes = kb::PrefixMap::withStandardPrefixes();
  out.files.emplace_back(name);
  std::vector<kb::Diagnostic> errors;
  std::vector<std::string> stack;
  std::error_code ec;
  auto self = fs::weakly_canonical(fs::path(std::string(name)), ec);
  stack.push_back(ec ? std::string(name) : self.string());
  Resolver(out, errors, includes).document(text, std::string(name), baseDir, stack);
  checkRules(out, builtins, errors);
  if (!errors.empty()) throw kb::InputError(std::move(errors));
  return out;
}

RuleSet parseRuleFile(const std::string& path, const BuiltinCatalog& builtins) {
  std::string text = kb::readFile(path);
  auto dir = fs::path(path).parent_path().string();
  return parseRuleText(text, path, dir.empty() ? "." : dir, builtins);
}

}  // namespace ontoplan::rules
