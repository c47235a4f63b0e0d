#include <serd/serd.h>

#include <algorithm>
#include <ostream>

#include "ontoplan/kb/rdf_io.hpp"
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

std::size_t ostreamSink(const void* buf, std::size_t len, void* stream) {
  static_cast<std::ostream*>(stream)->write(static_cast<const char*>(buf),
                                            static_cast<std::streamsize>(len));
  return len;
}

const std::uint8_t* u8(const std::string& s) {
  return reinterpret_cast<const std::uint8_t*>(s.c_str());
}

}  // namespace

void writeTurtle(const Store& store, std::ostream& out) {
  const Dictionary& dict = store.dictionary();
  SerdEnv* env = serd_env_new(nullptr);
  SerdWriter* writer = serd_writer_new(
      SERD_TURTLE, static_cast<SerdStyle>(SERD_STYLE_ABBREVIATED | SERD_STYLE_CURIED), env, nullptr,
      ostreamSink, &out);
  for (const auto& [prefix, iri] : store.prefixes().entries()) {
    SerdNode name = serd_node_from_string(SERD_LITERAL, u8(prefix));
    SerdNode uri = serd_node_from_string(SERD_URI, u8(iri));
    serd_writer_set_prefix(writer, &name, &uri);
  }
  std::string sv, pv, ov, dt, lang;
  auto node = [&](TermId id, std::string& buf) {
    buf.clear();
    dict.appendValue(id, buf);
    switch (dict.kind(id)) {
      case TermKind::Iri:
        return serd_node_from_string(SERD_URI, u8(buf));
      case TermKind::Blank:
        return serd_node_from_string(SERD_BLANK, u8(buf));
      case TermKind::Literal:
        return serd_node_from_string(SERD_LITERAL, u8(buf));
    }
    return SERD_NODE_NULL;
  };
  for (const auto& t : sortedForExport(store)) {
    SerdNode s = node(t.s, sv), p = node(t.p, pv), o = node(t.o, ov);
    SerdNode dtNode = SERD_NODE_NULL, langNode = SERD_NODE_NULL;
    if (dict.kind(t.o) == TermKind::Literal) {
      lang = std::string(dict.lang(t.o));
      dt = std::string(dict.datatype(t.o));
      if (!lang.empty()) {
        langNode = serd_node_from_string(SERD_LITERAL, u8(lang));
      } else if (dt != vocab::kXsdString) {
        dtNode = serd_node_from_string(SERD_URI, u8(dt));
      }
    }
    serd_writer_write_statement(writer, 0, nullptr, &s, &p, &o, dtNode.buf ? &dtNode : nullptr,
                                langNode.buf ? &langNode : nullptr);
  }
  serd_writer_finish(writer);
  serd_writer_free(writer);
  serd_env_free(env);
  out.flush();
}

}  // namespace ontoplan::kb
