// From the grammar's tokens to resolved rules: prefixes expanded, literals decoded, @include
// files read (relative to the including file, cycles refused), then the checks of checker.cpp.
#include <filesystem>
#include <set>

#include "checker.hpp"
#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/kb/literal_text.hpp"
#include "ontoplan/kb/vocabulary.hpp"
#include "ontoplan/rules/parser.hpp"
#include "ontoplan/rules/standard_rule_sets.hpp"
#include "raw_ast.hpp"

namespace ontoplan::rules {

namespace fs = std::filesystem;

std::string Rule::label() const {
  if (!name.empty()) return "rule '" + name + "'";
  return "the rule at " + pos.file + ":" + std::to_string(pos.line);
}

namespace {

constexpr std::string_view kOntoplanNs = "http://ontoplan.org/ns#";

// The rules behind Jena's list head actions: a rule's listMapAsObject(?s, ?p, ?l) asserts
// (?l ontoplan:listMapAsObject listMapAsObject(?s, ?p)), and these walk the list from there
// (so that the reasoner maintains them like any rule, DRed and explanations included).
constexpr std::string_view kListActions = R"(
@prefix ontoplan: <http://ontoplan.org/ns#>.
[listMapAsObject-member: (?l ontoplan:listMapAsObject listMapAsObject(?s, ?p)) (?l rdf:first ?x)
    -> (?s ?p ?x)]
[listMapAsObject-rest: (?l ontoplan:listMapAsObject ?f) (?l rdf:rest ?r) notEqual(?r, rdf:nil)
    -> (?r ontoplan:listMapAsObject ?f)]
[listMapAsSubject-member: (?l ontoplan:listMapAsSubject listMapAsSubject(?p, ?o))
    (?l rdf:first ?x) -> (?x ?p ?o)]
[listMapAsSubject-rest: (?l ontoplan:listMapAsSubject ?f) (?l rdf:rest ?r) notEqual(?r, rdf:nil)
    -> (?r ontoplan:listMapAsSubject ?f)]
[assertDisjointPairs-rest: (?c ontoplan:assertDisjointPairs ?h) (?c rdf:rest ?r)
    notEqual(?r, rdf:nil) -> (?r ontoplan:assertDisjointPairs ?h)]
[assertDisjointPairs-pair: (?c ontoplan:assertDisjointPairs ?h) (?c rdf:first ?x)
    (?d ontoplan:assertDisjointPairs ?h) (?d rdf:first ?y) notEqual(?x, ?y)
    -> (?x owl:differentFrom ?y)]
)";

class Resolver {
 public:
  Resolver(RuleSet& out, std::vector<base::Diagnostic>& errors, const IncludeReader& includes)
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
    auto d = base::diagnosticAt(name_, text_, offset, "");
    return {name_, d.line, d.column};
  }
  void error(std::size_t offset, std::string message) {
    errors_.push_back(base::diagnosticAt(name_, text_, offset, std::move(message)));
  }

  void directive(const raw::Directive& d, const std::string& baseDir,
                 std::vector<std::string>& stack) {
    std::string iri = d.iri.text.substr(1, d.iri.text.size() - 2);
    if (d.kind == raw::Directive::Kind::Prefix) {
      std::string prefix = d.prefix.text.substr(0, d.prefix.text.size() - 1);
      out_.prefixes.set(prefix, iri);
      return;
    }
    // @include <RDFS> (and OWL, OWLMicro, OWLMini, any case): the rule sets Jena builds in.
    if (auto set = standardRuleSet(iri)) {
      std::string key = "<" + set->name + ">";
      for (const auto& open : stack)
        if (open == key) return;  // already being read
      for (const auto& f : out_.files)
        if (f == key) return;  // included once
      stack.push_back(key);
      out_.files.push_back(key);
      Resolver inner(out_, errors_, includes_);
      inner.document(set->text, key, baseDir, stack);
      stack.pop_back();
      return;
    }
    // @include <file>, <file:path> or <file:///path>: relative to the including file, or (as
    // Jena reads it, a URL against the working folder) to the current folder.
    if (iri.rfind("file://", 0) == 0)
      iri = iri.substr(7);
    else if (iri.rfind("file:", 0) == 0)
      iri = iri.substr(5);
    fs::path path = fs::path(iri).is_absolute() ? fs::path(iri) : fs::path(baseDir) / iri;
    std::error_code exists;
    if (!fs::path(iri).is_absolute() && !fs::exists(path, exists) && fs::exists(iri, exists) &&
        !(includes_ && includes_(path.string())))
      path = fs::path(iri);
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
        text = base::readFile(path.string());
      } catch (const base::InputError& e) {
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
    if (s.back() == ')') return functor(tok, std::move(t));
    if (s == "true" || s == "false") {
      t.constant = kb::Term::literal(s, std::string(kb::vocab::kXsdBoolean));
      return t;
    }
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
      t.constant = kb::Term::literal(s, std::string(kb::bareNumberDatatype(s)));
      return t;
    }
    auto iri = expand(s, tok.offset);
    if (!iri) return std::nullopt;
    t.constant = kb::Term::iri(*iri);
    return t;
  }

  std::optional<RuleTerm> functor(const raw::Token& tok, RuleTerm t) {
    auto f = raw::splitFunctor(tok);
    if (!f) {
      error(tok.offset, "malformed functor");
      return std::nullopt;
    }
    t.isFunctor = true;
    t.functor = f->name.text;
    if (t.functor.find(':') != std::string::npos) {
      auto iri = expand(t.functor, f->name.offset);
      if (!iri) return std::nullopt;
      t.functor = *iri;
    }
    bool ok = true;
    for (const auto& a : f->args) {
      auto arg = term(a);
      if (arg)
        t.functorArgs.push_back(std::move(*arg));
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return t;
  }

  std::optional<std::string> expand(const std::string& curie, std::size_t offset) {
    auto iri = out_.prefixes.expand(curie);
    if (!iri) error(offset, "unknown prefix '" + curie.substr(0, curie.find(':') + 1) + "'");
    return iri;
  }

  std::optional<RuleTerm> literal(const raw::Token& tok, RuleTerm t) {
    const std::string& s = tok.text;
    const std::size_t i = kb::closingQuote(s, 0);  // the grammar matched the closing quote
    std::string lex;
    if (auto bad = kb::appendUnescaped(std::string_view(s).substr(1, i - 1), lex)) {
      error(tok.offset + 1 + bad->offset, bad->message);
      return std::nullopt;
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
      for (std::size_t i = 0; i < terms.size(); ++i)
        if (terms[i].isFunctor) {
          error(c.terms[i].offset, "a functor cannot be the argument of a builtin");
          return std::nullopt;
        }
      out.kind = Clause::Kind::Builtin;
      out.builtin = c.name.text;
      out.args = std::move(terms);
      return out;
    }
    out.kind = Clause::Kind::Triple;
    for (int i : {0, 1})
      if (terms[i].isFunctor) {
        error(c.terms[i].offset, std::string("a functor cannot be the ") +
                                     (i == 0 ? "subject" : "predicate") +
                                     " of a triple pattern (Jena allows them as objects only)");
        return std::nullopt;
      }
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
    Rule out;
    out.name = r.name.text;
    out.pos = posAt(r.offset);
    bool ok = true;
    // A backward rule `head <- body` is materialised like `body -> head` (README: Jena's
    // hybrid engine keeps its conclusions from the forward rules; here they see them).
    const auto& body = r.backward ? r.head : r.body;
    const auto& head = r.backward ? r.body : r.head;
    for (const auto& c : body) {
      if (c.nested) {
        error(c.offset, "a backward rule [... <- ...] may stand in a head only");
        ok = false;
        continue;
      }
      auto cl = clause(c);
      if (cl)
        out.body.push_back(std::move(*cl));
      else
        ok = false;
    }
    // A backward rule in the head, `B -> [H <- B2]`, is the forward rule `B, B2 -> H` here.
    std::vector<Rule> generated;
    for (const auto& c : head) {
      if (c.nested) {
        Rule g;
        g.name = (out.name.empty() ? std::string("rule") : out.name) + "/" +
                 std::to_string(generated.size() + 1);
        g.pos = posAt(c.offset);
        g.body = out.body;
        for (const auto* part : {&c.nestedBody, &c.nestedHead})
          for (const auto& inner : *part) {
            auto cl = clause(inner);
            if (!cl) {
              ok = false;
              continue;
            }
            (part == &c.nestedBody ? g.body : g.head).push_back(std::move(*cl));
          }
        generated.push_back(std::move(g));
        continue;
      }
      auto cl = clause(c);
      if (cl)
        out.head.push_back(std::move(*cl));
      else
        ok = false;
    }
    if (!ok) return;
    // A rule whose head held only backward rules (and tabling) has nothing left of its own.
    if (desugar(out) && (!out.head.empty() || generated.empty()))
      out_.rules.push_back(std::move(out));
    for (auto& g : generated)
      if (desugar(g)) out_.rules.push_back(std::move(g));
    if (needListActions_) {
      needListActions_ = false;
      const std::string key = "<ontoplan list actions>";
      for (const auto& f : out_.files)
        if (f == key) return;
      out_.files.push_back(key);
      std::vector<std::string> stack;
      Resolver inner(out_, errors_, includes_);
      inner.document(kListActions, key, ".", stack);
    }
  }

  // Jena's forms that are other forms here: functor values become builtins that build or take
  // apart a functor literal; makeTemp and makeInstance become makeSkolem (a node per rule
  // instance, the same node for the same arguments); head actions that only act when the rule
  // fires (print) move to the end of the body; tabling directives, which only steer Jena's
  // backward engine, are dropped. False when the rule is refused.
  bool desugar(Rule& r) {
    std::vector<Clause> extra;
    auto freshVar = [&](const SourcePos& pos) {
      RuleTerm v;
      v.isVariable = true;
      v.var = "#functor" + std::to_string(++functorCount_);  // no variable of a file has '#'
      v.pos = pos;
      return v;
    };
    auto nameTerm = [](const RuleTerm& f) {
      RuleTerm n;
      n.constant = kb::Term::literal(f.functor);
      n.pos = f.pos;
      return n;
    };
    for (auto& c : r.body) {
      if (c.kind != Clause::Kind::Triple || !c.o.isFunctor) continue;
      RuleTerm f = std::move(c.o);
      c.o = freshVar(f.pos);
      Clause take;
      take.kind = Clause::Kind::Builtin;
      take.builtin = std::string(kFunctorMatch);
      take.pos = f.pos;
      take.args.push_back(c.o);
      take.args.push_back(nameTerm(f));
      for (auto& a : f.functorArgs) take.args.push_back(std::move(a));
      extra.push_back(std::move(take));
    }
    // Head actions over a list's members become a triple that marks the list (its object a
    // functor holding the action's arguments), walked by the helper rules of kListActions.
    for (auto& c : r.head) {
      if (c.kind != Clause::Kind::Builtin) continue;
      const bool toObject = c.builtin == "listMapAsObject",
                 toSubject = c.builtin == "listMapAsSubject";
      const bool pairs = c.builtin == "assertDisjointPairs";
      if (!((toObject || toSubject) && c.args.size() == 3) && !(pairs && c.args.size() == 1))
        continue;
      Clause t;
      t.kind = Clause::Kind::Triple;
      t.pos = c.pos;
      t.p.constant = kb::Term::iri(std::string(kOntoplanNs) + c.builtin);
      t.p.pos = c.pos;
      if (pairs) {
        t.s = c.args[0];
        t.o = c.args[0];
      } else {
        t.s = toObject ? c.args[2] : c.args[0];
        t.o.isFunctor = true;
        t.o.pos = c.pos;
        t.o.functor = c.builtin;
        t.o.functorArgs = toObject ? std::vector<RuleTerm>{c.args[0], c.args[1]}
                                   : std::vector<RuleTerm>{c.args[1], c.args[2]};
      }
      c = std::move(t);
      needListActions_ = true;
    }
    std::vector<Clause> head;
    for (auto& c : r.head) {
      if (c.kind == Clause::Kind::Triple && c.o.isFunctor) {
        RuleTerm f = std::move(c.o);
        c.o = freshVar(f.pos);
        Clause make;
        make.kind = Clause::Kind::Builtin;
        make.builtin = std::string(kFunctorMake);
        make.pos = f.pos;
        make.args.push_back(nameTerm(f));
        for (auto& a : f.functorArgs) make.args.push_back(std::move(a));
        make.args.push_back(c.o);
        extra.push_back(std::move(make));
      } else if (c.kind == Clause::Kind::Builtin &&
                 (c.builtin == "table" || c.builtin == "tableAll")) {
        continue;
      } else if (c.kind == Clause::Kind::Builtin && c.builtin == "print") {
        extra.push_back(std::move(c));
        continue;
      }
      head.push_back(std::move(c));
    }
    r.head = std::move(head);
    std::vector<Clause> body;
    std::vector<RuleTerm> atomVars;
    std::set<std::string> seen;
    for (const auto& c : r.body)
      if (c.kind == Clause::Kind::Triple)
        for (const RuleTerm* t : {&c.s, &c.p, &c.o})
          if (t->isVariable && seen.insert(t->var).second) atomVars.push_back(*t);
    int tempIndex = 0;
    for (auto& c : r.body) {
      if (c.kind == Clause::Kind::Builtin && (c.builtin == "table" || c.builtin == "tableAll"))
        continue;
      if (c.kind == Clause::Kind::Builtin && c.builtin == "makeTemp" && c.args.size() == 1) {
        // A fresh node per rule instance: named by the rule, the call and the whole binding.
        RuleTerm tag;
        std::string where = r.name.empty() ? fs::path(r.pos.file).filename().string() + ":" +
                                                 std::to_string(r.pos.line) + ":" +
                                                 std::to_string(r.pos.column)
                                           : r.name;
        tag.constant = kb::Term::literal("makeTemp " + where + "#" + std::to_string(++tempIndex));
        tag.pos = c.pos;
        c.builtin = "makeSkolem";
        c.args.push_back(tag);
        for (const auto& v : atomVars) c.args.push_back(v);
      } else if (c.kind == Clause::Kind::Builtin && c.builtin == "makeInstance" &&
                 (c.args.size() == 3 || c.args.size() == 4)) {
        // makeInstance(?x, ?p, [?t,] ?v): one node per (x, p[, t]).
        RuleTerm tag;
        tag.constant = kb::Term::literal("makeInstance");
        tag.pos = c.pos;
        std::vector<RuleTerm> args{c.args.back(), tag};
        args.insert(args.end(), c.args.begin(), c.args.end() - 1);
        c.builtin = "makeSkolem";
        c.args = std::move(args);
      }
      body.push_back(std::move(c));
    }
    for (auto& c : extra) body.push_back(std::move(c));
    r.body = std::move(body);
    return true;
  }

  RuleSet& out_;
  std::vector<base::Diagnostic>& errors_;
  const IncludeReader& includes_;
  std::string_view text_;
  std::string name_;
  int functorCount_ = 0;
  bool needListActions_ = false;
};

}  // namespace

RuleSet parseRuleText(std::string_view text, std::string_view name, const std::string& baseDir,
                      const BuiltinCatalog& builtins, const IncludeReader& includes) {
  RuleSet out;
  out.prefixes = kb::PrefixMap::withStandardPrefixes();
  out.prefixes.set("rb", "http://jena.hpl.hp.com/2003/RuleReasoner#");  // Jena's, predefined
  out.files.emplace_back(name);
  std::vector<base::Diagnostic> errors;
  std::vector<std::string> stack;
  std::error_code ec;
  auto self = fs::weakly_canonical(fs::path(std::string(name)), ec);
  stack.push_back(ec ? std::string(name) : self.string());
  Resolver(out, errors, includes).document(text, std::string(name), baseDir, stack);
  checkRules(out, builtins, errors);
  if (!errors.empty()) throw base::InputError(std::move(errors));
  return out;
}

RuleSet parseRuleFile(const std::string& path, const BuiltinCatalog& builtins) {
  std::string text = base::readFile(path);
  auto dir = fs::path(path).parent_path().string();
  return parseRuleText(text, path, dir.empty() ? "." : dir, builtins);
}

}  // namespace ontoplan::rules
