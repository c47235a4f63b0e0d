// Reading mapping files (see kb_compiler.hpp).
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/compiler/kb_compiler.hpp"
#include "ontoplan/kb/pattern_parser.hpp"

namespace ontoplan::pddl {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// The length of the balanced s-expression at the start of `s` (0 if there is none).
std::size_t sexprLength(std::string_view s) {
  if (s.empty() || s[0] != '(') return 0;
  int depth = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')' && --depth == 0) return i + 1;
  }
  return 0;
}

std::vector<std::string> variablesIn(std::string_view s) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '?') continue;
    std::size_t j = i + 1;
    while (j < s.size() &&
           (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' || s[j] == '-'))
      ++j;
    std::string v(s.substr(i + 1, j - i - 1));
    for (auto& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    i = j;
  }
  return out;
}

/// Reads one mapping file line by line, collecting every error.
class MappingReader {
 public:
  MappingReader(std::string_view text, const Domain& d, std::string_view file)
      : text_(text), d_(d), file_(file) {
    m_.file = file_;
    m_.prefixes = kb::PrefixMap::withStandardPrefixes();
  }

  KbMapping read() {
    std::string pending;  // a line continued with '\\'
    unsigned pendingLine = 0;
    auto lines = base::splitLines(text_);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (pending.empty()) pendingLine = static_cast<unsigned>(i + 1);
      std::string_view t = trim(lines[i]);
      if (!t.empty() && t.back() == '\\') {
        pending += std::string(t.substr(0, t.size() - 1)) + " ";
      } else {
        pending += std::string(lines[i]);
        entry(pending, pendingLine);
        pending.clear();
      }
    }
    if (!pending.empty()) entry(pending, pendingLine);  // the file ended inside a continuation
    if (!errors_.empty()) throw base::InputError(std::move(errors_));
    return std::move(m_);
  }

 private:
  void error(unsigned line, std::size_t column, std::string msg) {
    errors_.push_back({file_, line, static_cast<unsigned>(column + 1), std::move(msg)});
  }

  void entry(const std::string& raw, unsigned line) {
    std::string_view s = raw;
    auto hash = s.find('#');
    // '#' starts a comment unless it is inside an IRI (<...#...>).
    while (hash != std::string_view::npos) {
      auto lt = s.rfind('<', hash), gt = s.rfind('>', hash);
      if (lt == std::string_view::npos || (gt != std::string_view::npos && gt > lt)) break;
      hash = s.find('#', hash + 1);
    }
    if (hash != std::string_view::npos) s = s.substr(0, hash);
    std::size_t indent = s.find_first_not_of(" \t");
    if (indent == std::string_view::npos) return;
    std::string_view body = trim(s);
    std::size_t space = body.find_first_of(" \t");
    std::string keyword(body.substr(0, space));
    // Nothing after the keyword: the rest is empty at the end of the line (for its column).
    std::string_view rest =
        space == std::string_view::npos ? body.substr(body.size()) : trim(body.substr(space));
    std::size_t restCol = static_cast<std::size_t>(rest.data() - raw.data());
    if (keyword == "@prefix") return prefix(rest, line, restCol);
    if (keyword == "metric") {
      if (!rest.starts_with("minimize") && !rest.starts_with("maximize"))
        return error(line, restCol, "expected: metric minimize|maximize EXPRESSION");
      m_.metric = std::string(rest);
      return;
    }
    if (keyword == "name") {
      auto iri = m_.prefixes.expand(rest);
      if (rest.starts_with("<") && rest.ends_with(">"))
        iri = std::string(rest.substr(1, rest.size() - 2));
      if (!iri) return error(line, restCol, "expected a property (prefix:name or <iri>)");
      m_.nameProperty = *iri;
      return;
    }
    if (keyword == "action") {
      auto role = parseActionRole(rest, d_, file_, line, restCol, errors_);
      if (!role) return;
      for (const auto& other : m_.actions)
        if (other.action == role->action)
          return error(line, restCol,
                       "the role of " + role->action + " is declared already, at line " +
                           std::to_string(other.line));
      m_.actions.push_back(std::move(*role));
      return;
    }
    KbMapping::Entry e;
    e.line = line;
    if (keyword == "object") {
      e.kind = KbMapping::Entry::Kind::Object;
      std::size_t sp = rest.find_first_of(" \t");
      e.type = std::string(rest.substr(0, sp));
      for (auto& c : e.type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (e.type != "object" && std::none_of(d_.types.begin(), d_.types.end(),
                                             [&](const TypedName& t) { return t.name == e.type; }))
        return error(line, restCol, "the domain has no type '" + e.type + "'");
      if (sp == std::string_view::npos)
        return error(line, restCol, "expected a pattern binding ?x");
      e.pattern = std::string(trim(rest.substr(sp)));
      if (!checkPattern(e.pattern, {"x"}, line, restCol + sp)) return;
      m_.entries.push_back(std::move(e));
      return;
    }
    static const std::map<std::string, KbMapping::Entry::Kind> kinds = {
        {"fact", KbMapping::Entry::Kind::Fact},
        {"value", KbMapping::Entry::Kind::Value},
        {"default", KbMapping::Entry::Kind::Default},
        {"goal", KbMapping::Entry::Kind::Goal}};
    auto k = kinds.find(keyword);
    if (k == kinds.end())
      return error(line, indent,
                   "unknown mapping keyword '" + keyword +
                       "' (object, fact, value, default, goal, metric, name, action, @prefix)");
    e.kind = k->second;
    std::size_t len = sexprLength(rest);
    if (len == 0) return error(line, restCol, "expected a template in parentheses");
    e.templateText = std::string(rest.substr(0, len));
    std::string_view after = trim(rest.substr(len));
    std::size_t afterCol = static_cast<std::size_t>(after.data() - raw.data());
    if (e.kind != KbMapping::Entry::Kind::Goal && !atomTemplate(e, line, restCol)) return;
    if (e.kind == KbMapping::Entry::Kind::Default) {
      char* end = nullptr;
      std::string num(after);
      e.defaultValue = std::strtod(num.c_str(), &end);
      if (num.empty() || *end != '\0') return error(line, afterCol, "expected a number");
      m_.entries.push_back(std::move(e));
      return;
    }
    if (after.empty()) return error(line, afterCol, "expected a pattern after the template");
    e.pattern = std::string(after);
    auto need = variablesIn(e.templateText);
    if (e.kind == KbMapping::Entry::Kind::Value) need.push_back("value");
    if (!checkPattern(e.pattern, need, line, afterCol)) return;
    m_.entries.push_back(std::move(e));
  }

  void prefix(std::string_view rest, unsigned line, std::size_t col) {
    auto colon = rest.find(':');
    auto lt = rest.find('<'), gt = rest.find('>');
    if (colon == std::string_view::npos || lt == std::string_view::npos ||
        gt == std::string_view::npos || gt < lt)
      return error(line, col, "expected @prefix name: <iri>.");
    m_.prefixes.set(std::string(trim(rest.substr(0, colon))),
                    std::string(rest.substr(lt + 1, gt - lt - 1)));
  }

  // (name args...) of a fact, value or default: checked against the domain.
  bool atomTemplate(KbMapping::Entry& e, unsigned line, std::size_t col) {
    std::string inner = e.templateText.substr(1, e.templateText.size() - 2);
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < inner.size()) {
      while (i < inner.size() && std::isspace(static_cast<unsigned char>(inner[i]))) ++i;
      std::size_t j = i;
      while (j < inner.size() && !std::isspace(static_cast<unsigned char>(inner[j]))) ++j;
      if (j > i) words.push_back(inner.substr(i, j - i));
      i = j;
    }
    for (auto& w : words)
      for (auto& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (words.empty() || words[0].find_first_of("()") != std::string::npos) {
      error(line, col, "expected (name arguments...)");
      return false;
    }
    e.name = words[0];
    e.arguments.assign(words.begin() + 1, words.end());
    bool fact = e.kind == KbMapping::Entry::Kind::Fact;
    std::size_t arity = 0;
    bool found = false;
    if (fact) {
      for (const auto& p : d_.predicates)
        if (p.name == e.name) found = true, arity = p.parameters.size();
    } else {
      for (const auto& f : d_.functions)
        if (f.name == e.name) found = true, arity = f.parameters.size();
    }
    if (!found) {
      error(line, col,
            std::string("the domain has no ") + (fact ? "predicate" : "function") + " '" + e.name +
                "'");
      return false;
    }
    if (arity != e.arguments.size()) {
      error(line, col,
            "'" + e.name + "' takes " + std::to_string(arity) + " arguments, the template has " +
                std::to_string(e.arguments.size()));
      return false;
    }
    return true;
  }

  bool checkPattern(const std::string& pattern, const std::vector<std::string>& need, unsigned line,
                    std::size_t col) {
    static const kb::Dictionary empty;
    try {
      auto q = kb::parsePattern(pattern, m_.prefixes, empty, file_);
      std::set<std::string> bound;
      for (const auto& a : q.atoms())
        for (const auto* t : {&a.s, &a.p, &a.o})
          if (t->isVariable) bound.insert(q.variables()[t->var]);
      for (const auto& v : need)
        if (!bound.count(v)) {
          error(line, col, "the pattern does not bind ?" + v);
          return false;
        }
      return true;
    } catch (const base::InputError& e) {
      for (const auto& d : e.diagnostics())
        errors_.push_back({file_, line, static_cast<unsigned>(col + d.column), d.message});
      return false;
    }
  }

  std::string_view text_;
  const Domain& d_;
  std::string file_;
  KbMapping m_;
  std::vector<base::Diagnostic> errors_;
};

}  // namespace

KbMapping parseMapping(std::string_view text, const Domain& domain, std::string_view file) {
  return MappingReader(text, domain, file).read();
}

KbMapping parseMappingFile(const std::string& path, const Domain& domain) {
  return parseMapping(base::readFile(path), domain, path);
}

}  // namespace ontoplan::pddl
