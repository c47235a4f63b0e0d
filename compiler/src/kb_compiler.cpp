#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>

#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/pattern_parser.hpp"
#include "ontoplan/kb/query.hpp"
#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/writer.hpp"

namespace ontoplan::pddl {

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A PDDL name from any text: lower case, letters, digits, '_' and '-', starting with a letter.
std::string sanitize(const std::string& raw) {
  std::string s;
  for (char c : raw) {
    auto u = static_cast<unsigned char>(c);
    s += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : (c == '-' ? '-' : '_');
  }
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) s = "o_" + s;
  return s;
}

// Replaces each ?var of `text` by its value.
std::string substitute(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '?') {
      out += text[i++];
      continue;
    }
    std::size_t j = i + 1;
    while (j < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' || text[j] == '-'))
      ++j;
    auto it = values.find(lower(text.substr(i + 1, j - i - 1)));
    out += it == values.end() ? text.substr(i, j - i) : it->second;
    i = j;
  }
  return out;
}

/// One compilation: objects first (their names are needed everywhere), then init, goal.
class Compiler {
 public:
  Compiler(const kb::Store& s, const Domain& d, const KbMapping& m) : s_(s), d_(d), m_(m) {}

  CompiledProblem run(const std::string& name) {
    objects();
    std::set<std::string> init, goals;
    std::map<std::string, std::string> values;  // fluent -> value text
    std::set<std::string> mapped;
    for (const auto& e : m_.entries) {
      if (e.kind == KbMapping::Entry::Kind::Fact || e.kind == KbMapping::Entry::Kind::Value ||
          e.kind == KbMapping::Entry::Kind::Default)
        mapped.insert(e.name);
      if (e.kind == KbMapping::Entry::Kind::Fact) facts(e, init);
      if (e.kind == KbMapping::Entry::Kind::Value) fluentValues(e, values);
      if (e.kind == KbMapping::Entry::Kind::Goal) goalsOf(e, goals);
    }
    for (const auto& e : m_.entries)
      if (e.kind == KbMapping::Entry::Kind::Default) defaults(e, values);
    for (const auto& [f, v] : values) init.insert("(= " + f + " " + v + ")");
    unmappedStatics(mapped);

    std::string text = "(define (problem " + sanitize(name) + ")\n  (:domain " + d_.name + ")\n";
    text += "  (:objects\n";
    std::map<std::string, std::vector<std::string>> byType;
    for (const auto& [id, obj] : objects_) byType[obj.type].push_back(obj.name);
    for (auto& [type, names] : byType) {
      std::sort(names.begin(), names.end());
      text += "   ";
      for (const auto& n : names) text += " " + n;
      text += " - " + type + "\n";
    }
    text += "  )\n  (:init\n";
    for (const auto& f : init) text += "    " + f + "\n";
    text += "  )\n  (:goal (and\n";
    for (const auto& g : goals) text += "    " + g + "\n";
    text += "  ))\n";
    if (!m_.metric.empty()) text += "  (:metric " + m_.metric + ")\n";
    text += ")\n";
    CompiledProblem out;
    out.problem = parseProblem(text, d_, "<compiled problem>");
    out.text = writeProblem(out.problem);
    out.warnings = std::move(warnings_);
    return out;
  }

 private:
  struct Object {
    std::string name, type;
  };

  kb::Query query(const std::string& pattern) const {
    return kb::parsePattern(pattern, m_.prefixes, s_.dictionary(), m_.file);
  }

  std::string describe(kb::TermId id) const { return s_.dictionary().toNTriples(id); }

  void objects() {
    std::map<kb::TermId, std::string> typeOf;
    for (const auto& e : m_.entries) {
      if (e.kind != KbMapping::Entry::Kind::Object) continue;
      auto q = query(e.pattern);
      std::uint32_t x = q.variable("x");
      for (const auto& row : kb::solve(s_, q)) {
        auto [it, fresh] = typeOf.emplace(row[x], e.type);
        if (fresh || it->second == e.type) continue;
        // The more specific of two types; two unrelated types cannot both be right.
        if (isSubtype(d_, e.type, it->second)) {
          it->second = e.type;
        } else if (!isSubtype(d_, it->second, e.type)) {
          warnings_.push_back(
              base::warningAt(m_.file, e.line, 0,
                              describe(row[x]) + " maps to both " + it->second + " and " + e.type +
                                  " (unrelated types); it is kept as " + it->second));
        }
      }
    }
    // Names: the name property if the mapping gives one, else the IRI's local name.
    std::map<std::string, std::vector<kb::TermId>> byName;
    const auto& dict = s_.dictionary();
    kb::TermId nameProp =
        m_.nameProperty.empty() ? kb::kNoTerm : s_.lookup(kb::Term::iri(m_.nameProperty));
    for (const auto& [id, type] : typeOf) {
      std::string raw;
      if (nameProp != kb::kNoTerm) {
        std::vector<std::string> labels;
        kb::Triple t;
        auto c = s_.match({id, nameProp, kb::kAny});
        while (c.next(t)) labels.push_back(dict.value(t.o));
        std::sort(labels.begin(), labels.end());
        if (!labels.empty()) raw = labels.front();
      }
      if (raw.empty()) {
        raw = dict.value(id);
        auto cut = raw.find_last_of("#/");
        if (cut != std::string::npos && cut + 1 < raw.size()) raw = raw.substr(cut + 1);
      }
      byName[sanitize(raw)].push_back(id);
    }
    for (auto& [base, ids] : byName) {
      std::sort(ids.begin(), ids.end(),
                [&](kb::TermId a, kb::TermId b) { return describe(a) < describe(b); });
      for (std::size_t i = 0; i < ids.size(); ++i)
        objects_[ids[i]] = {i == 0 ? base : base + "_" + std::to_string(i + 1), typeOf[ids[i]]};
    }
  }

  // Binds the template's variables from a solution; false (with a warning) if one of them is
  // not an object.
  bool bind(const KbMapping::Entry& e, const kb::Query& q, std::span<const kb::TermId> row,
            std::map<std::string, std::string>& out) {
    for (std::uint32_t v = 0; v < q.variables().size(); ++v) {
      const std::string& var = q.variables()[v];
      if (var == "value") continue;
      if (e.templateText.find("?" + var) == std::string::npos) continue;
      auto it = objects_.find(row[v]);
      if (it == objects_.end()) {
        warnings_.push_back(base::warningAt(
            m_.file, e.line, 0,
            describe(row[v]) + " has no PDDL type, so " + e.templateText + " leaves it out"));
        return false;
      }
      out[var] = it->second.name;
    }
    return true;
  }

  void facts(const KbMapping::Entry& e, std::set<std::string>& init) {
    auto q = query(e.pattern);
    for (const auto& row : kb::solve(s_, q)) {
      std::map<std::string, std::string> b;
      if (bind(e, q, row, b)) init.insert(substitute(e.templateText, b));
    }
  }

  void fluentValues(const KbMapping::Entry& e, std::map<std::string, std::string>& values) {
    auto q = query(e.pattern);
    std::uint32_t value = q.variable("value");
    for (const auto& row : kb::solve(s_, q)) {
      std::map<std::string, std::string> b;
      if (!bind(e, q, row, b)) continue;
      auto n = s_.dictionary().number(row[value]);
      std::string key = substitute(e.templateText, b);
      if (!n) {
        warnings_.push_back(base::warningAt(
            m_.file, e.line, 0, key + " is " + describe(row[value]) + ", not a number; left out"));
        continue;
      }
      std::string text = formatNumber(n->asDouble());
      auto [it, fresh] = values.emplace(key, text);
      if (!fresh && it->second != text)
        warnings_.push_back(base::warningAt(
            m_.file, e.line, 0,
            key + " has two values, " + it->second + " and " + text + "; kept " + it->second));
    }
  }

  void defaults(const KbMapping::Entry& e, std::map<std::string, std::string>& values) {
    const FunctionDecl* f = nullptr;
    for (const auto& fd : d_.functions)
      if (fd.name == e.name) f = &fd;
    // Every tuple of objects of the parameters' types.
    std::vector<std::vector<std::string>> tuples{{}};
    for (std::size_t i = 0; i < f->parameters.size(); ++i) {
      std::vector<std::string> names;
      if (!e.arguments[i].starts_with("?")) {
        names.push_back(e.arguments[i]);
      } else {
        for (const auto& [id, o] : objects_) {
          bool fits = f->parameters[i].types.empty();
          for (const auto& t : f->parameters[i].types) fits = fits || isSubtype(d_, o.type, t);
          if (fits) names.push_back(o.name);
        }
      }
      std::vector<std::vector<std::string>> next;
      for (const auto& t : tuples)
        for (const auto& n : names) {
          next.push_back(t);
          next.back().push_back(n);
        }
      tuples = std::move(next);
    }
    for (const auto& t : tuples) {
      std::string key = "(" + e.name;
      for (const auto& a : t) key += " " + a;
      key += ")";
      values.emplace(key, formatNumber(e.defaultValue));
    }
  }

  void goalsOf(const KbMapping::Entry& e, std::set<std::string>& goals) {
    auto q = query(e.pattern);
    for (const auto& row : kb::solve(s_, q)) {
      std::map<std::string, std::string> b;
      if (bind(e, q, row, b)) goals.insert(substitute(e.templateText, b));
    }
  }

  // A predicate or function that actions read but never change is static: without a mapping
  // it is false (or undefined) everywhere, which is worth saying.
  void unmappedStatics(const std::set<std::string>& mapped) {
    std::set<std::string> changed;
    std::function<void(const Effect&)> walk = [&](const Effect& e) {
      if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete ||
          (e.kind != Effect::Kind::And && e.kind != Effect::Kind::Timed &&
           e.kind != Effect::Kind::Forall && e.kind != Effect::Kind::When))
        changed.insert(e.atom.name);
      for (const auto& k : e.children) walk(k);
    };
    for (const auto& a : d_.actions)
      if (a.effect) walk(*a.effect);
    for (const auto& p : d_.predicates)
      if (!changed.count(p.name) && !mapped.count(p.name))
        warnings_.push_back(base::warningAt(d_.file, p.pos.line, p.pos.column,
                                            "the domain's static predicate '" + p.name +
                                                "' has no mapping: it is false everywhere"));
    for (const auto& f : d_.functions)
      if (!changed.count(f.name) && !mapped.count(f.name))
        warnings_.push_back(base::warningAt(d_.file, f.pos.line, f.pos.column,
                                            "the domain's static function '" + f.name +
                                                "' has no mapping: it has no value anywhere"));
  }

  const kb::Store& s_;
  const Domain& d_;
  const KbMapping& m_;
  std::map<kb::TermId, Object> objects_;
  std::vector<base::Diagnostic> warnings_;
};

}  // namespace

CompiledProblem compileProblem(const kb::Store& store, const Domain& domain,
                               const KbMapping& mapping, const std::string& problemName) {
  return Compiler(store, domain, mapping).run(problemName);
}

}  // namespace ontoplan::pddl
