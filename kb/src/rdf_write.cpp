#include <algorithm>
#include <cctype>
#include <ostream>

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/term.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

std::vector<Triple> sortedForExport(const Store& store, std::optional<Graph> graph) {
  std::vector<Triple> triples = graph ? store.triples(*graph) : store.triples();
  const Dictionary& dict = store.dictionary();
  // Rank every used term by its N-Triples text, then sort triples by rank.
  std::vector<TermId> used;
  used.reserve(triples.size());
  for (const auto& t : triples) {
    used.push_back(t.s);
    used.push_back(t.p);
    used.push_back(t.o);
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<std::pair<std::string, TermId>> texts;
  texts.reserve(used.size());
  for (TermId id : used) texts.emplace_back(dict.toNTriples(id), id);
  std::sort(texts.begin(), texts.end());
  std::vector<std::uint32_t> rank(dict.size(), 0);
  for (std::size_t i = 0; i < texts.size(); ++i)
    rank[texts[i].second] = static_cast<std::uint32_t>(i);
  std::sort(triples.begin(), triples.end(), [&](const Triple& a, const Triple& b) {
    if (a.s != b.s) return rank[a.s] < rank[b.s];
    if (a.p != b.p) return rank[a.p] < rank[b.p];
    return rank[a.o] < rank[b.o];
  });
  return triples;
}

void writeNTriples(const Store& store, std::ostream& out, std::optional<Graph> graph) {
  const Dictionary& dict = store.dictionary();
  std::string line;
  for (const auto& t : sortedForExport(store, graph)) {
    line.clear();
    line += dict.toNTriples(t.s);
    line += ' ';
    line += dict.toNTriples(t.p);
    line += ' ';
    line += dict.toNTriples(t.o);
    line += " .\n";
    out << line;
  }
}

namespace {

bool isAlnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}

// Whether `lexical` reads back as a bare Turtle number or boolean of this datatype (INTEGER,
// DECIMAL, DOUBLE, true/false): only then may it be written unquoted.
bool bareForm(std::string_view lexical, std::string_view datatype) {
  auto digits = [](std::string_view s, std::size_t& i) {
    const std::size_t from = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - from;
  };
  std::size_t i = 0;
  if (datatype == vocab::kXsdBoolean) return lexical == "true" || lexical == "false";
  if (i < lexical.size() && (lexical[i] == '+' || lexical[i] == '-')) ++i;
  if (datatype == vocab::kXsdInteger) return digits(lexical, i) > 0 && i == lexical.size();
  if (datatype == vocab::kXsdDecimal) {
    digits(lexical, i);
    if (i >= lexical.size() || lexical[i] != '.') return false;
    ++i;
    return digits(lexical, i) > 0 && i == lexical.size();
  }
  if (datatype == vocab::kXsdDouble) {
    const std::size_t whole = digits(lexical, i);
    std::size_t fraction = 0;
    if (i < lexical.size() && lexical[i] == '.') {
      ++i;
      fraction = digits(lexical, i);
    }
    if (whole + fraction == 0 || i >= lexical.size() || (lexical[i] != 'e' && lexical[i] != 'E'))
      return false;
    ++i;
    if (i < lexical.size() && (lexical[i] == '+' || lexical[i] == '-')) ++i;
    return digits(lexical, i) > 0 && i == lexical.size();
  }
  return false;
}

// A local name that needs no escape in a prefixed name (a conservative subset of PN_LOCAL).
bool plainLocalName(std::string_view local) {
  if (local.empty()) return true;
  if (!isAlnum(local.front()) && local.front() != '_') return false;
  if (local.back() == '.') return false;
  for (char c : local)
    if (!isAlnum(c) && c != '_' && c != '-' && c != '.') return false;
  return true;
}

// A prefix name every Turtle reader takes (ASCII: serd refuses some of PN_PREFIX's
// non-ASCII characters, such as U+00B7); others are not used in the export.
bool plainPrefix(std::string_view prefix) {
  if (prefix.empty()) return true;
  if (!std::isalpha(static_cast<unsigned char>(prefix.front())) || prefix.back() == '.')
    return false;
  for (char c : prefix)
    if (!isAlnum(c) && c != '_' && c != '-' && c != '.') return false;
  return true;
}

void appendString(std::string& out, std::string_view text) {
  out += '"';
  appendEscaped(out, text);  // the N-Triples escapes (term.hpp), valid in Turtle too
  out += '"';
}

/// Writes terms as Turtle: prefixed names where a prefix covers an IRI and the rest is a
/// plain local name, bare numbers and booleans only where their lexical form reads back as one.
class TurtleTerms {
 public:
  TurtleTerms(const Dictionary& dict, const PrefixMap& prefixes) : dict_(dict) {
    for (const auto& [prefix, iri] : prefixes.entries())
      if (plainPrefix(prefix)) namespaces_.emplace_back(iri, prefix);
    // The longest namespace first: the most specific prefix wins.
    std::sort(namespaces_.begin(), namespaces_.end(), [](const auto& a, const auto& b) {
      return a.first.size() != b.first.size() ? a.first.size() > b.first.size() : a < b;
    });
  }

  void iri(std::string& out, std::string_view iri) const {
    for (const auto& [ns, prefix] : namespaces_)
      if (iri.starts_with(ns) && plainLocalName(iri.substr(ns.size()))) {
        out += prefix;
        out += ':';
        out += iri.substr(ns.size());
        return;
      }
    out += Term::iri(std::string(iri)).toNTriples();
  }

  void term(std::string& out, TermId id) const {
    switch (dict_.kind(id)) {
      case TermKind::Iri: {
        std::string value;
        dict_.appendValue(id, value);
        iri(out, value);
        return;
      }
      case TermKind::Blank:
        out += dict_.toNTriples(id);
        return;
      case TermKind::Literal: {
        std::string lexical;
        dict_.appendValue(id, lexical);
        const std::string_view lang = dict_.lang(id), dt = dict_.datatype(id);
        if (lang.empty() && bareForm(lexical, dt)) {
          out += lexical;
          return;
        }
        appendString(out, lexical);
        if (!lang.empty()) {
          out += '@';
          out += lang;
        } else if (dt != vocab::kXsdString) {
          out += "^^";
          iri(out, dt);
        }
        return;
      }
    }
  }

 private:
  const Dictionary& dict_;
  std::vector<std::pair<std::string, std::string>> namespaces_;  // IRI, prefix
};

}  // namespace

void writeTurtle(const Store& store, std::ostream& out) {
  const Dictionary& dict = store.dictionary();
  std::string text;
  bool declared = false;
  for (const auto& [prefix, iri] : store.prefixes().entries()) {
    if (!plainPrefix(prefix)) continue;
    out << "@prefix " << prefix << ": " << Term::iri(iri).toNTriples() << " .\n";
    declared = true;
  }
  if (declared) out << '\n';
  const TurtleTerms terms(dict, store.prefixes());
  const TermId rdfType = dict.find(Term::iri(std::string(vocab::kRdfType))).value_or(kNoTerm);
  const auto triples = sortedForExport(store);
  for (std::size_t i = 0; i < triples.size(); ++i) {
    const Triple& t = triples[i];
    text.clear();
    const bool sameSubject = i > 0 && triples[i - 1].s == t.s;
    const bool samePredicate = sameSubject && triples[i - 1].p == t.p;
    if (!sameSubject) {
      terms.term(text, t.s);
      text += ' ';
    } else if (samePredicate) {
      text += ", ";
    } else {
      text += " ;\n    ";
    }
    if (!samePredicate) {
      if (t.p == rdfType)
        text += 'a';
      else
        terms.term(text, t.p);
      text += ' ';
    }
    terms.term(text, t.o);
    if (i + 1 == triples.size() || triples[i + 1].s != t.s) text += " .\n";
    out << text;
  }
  out.flush();
}

}  // namespace ontoplan::kb
