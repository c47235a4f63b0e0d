#include "term_format.hpp"

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::cli {

std::string displayTerm(const kb::Store& store, kb::TermId id) {
  const auto& dict = store.dictionary();
  switch (dict.kind(id)) {
    case kb::TermKind::Iri: {
      std::string iri = dict.value(id);
      if (auto curie = store.prefixes().shorten(iri)) return *curie;
      return "<" + iri + ">";
    }
    case kb::TermKind::Blank:
      return "_:" + dict.value(id);
    case kb::TermKind::Literal: {
      auto dt = dict.datatype(id);
      if ((dt == kb::vocab::kXsdInteger || dt == kb::vocab::kXsdDecimal ||
           dt == kb::vocab::kXsdDouble || dt == kb::vocab::kXsdBoolean) &&
          (dt == kb::vocab::kXsdBoolean || dict.number(id)))
        return dict.value(id);
      kb::Term t = dict.term(id);
      std::string out = "\"";
      kb::appendEscaped(out, t.value);
      out += '"';
      if (!t.lang.empty()) {
        out += "@" + t.lang;
      } else if (t.datatype != kb::vocab::kXsdString) {
        auto curie = store.prefixes().shorten(t.datatype);
        out += "^^" + (curie ? *curie : "<" + t.datatype + ">");
      }
      return out;
    }
  }
  return {};
}

std::string displayTerm(const kb::Store& store, const std::optional<kb::Term>& t) {
  if (!t) return "";
  if (auto id = store.dictionary().find(*t)) return displayTerm(store, *id);
  if (t->isIri()) {
    if (auto curie = store.prefixes().shorten(t->value)) return *curie;
  } else if (t->isLiteral() && t->lang.empty() && t->number()) {
    return t->value;
  }
  return t->toNTriples();
}

std::vector<std::string> displayRow(const kb::Store& store, std::span<const kb::TermId> row) {
  std::vector<std::string> cells;
  cells.reserve(row.size());
  for (auto id : row) cells.push_back(displayTerm(store, id));
  return cells;
}

}  // namespace ontoplan::cli
