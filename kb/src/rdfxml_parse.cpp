// RDF/XML through raptor2 (Debian's libraptor2, the parser Redland and many tools use; serd
// reads no RDF/XML). raptor hands back statements with absolute IRIs; blank node ids are
// scoped to the document with the target's prefix. raptor may not fetch anything: external
// entities, file and network access are disabled.
#include <raptor2.h>

#include <cstring>

#include "ontoplan/kb/prefix_map.hpp"
#include "ontoplan/kb/rdf_parse.hpp"

namespace ontoplan::kb {

namespace {

struct RdfXmlSink {
  raptor_parser* parser = nullptr;
  std::string fileName;
  ParseTarget* target;
  std::vector<base::Diagnostic> errors;
  std::size_t maxErrors;
};

std::string text(const unsigned char* s, std::size_t n) {
  return std::string(reinterpret_cast<const char*>(s), n);
}

TermId intern(RdfXmlSink& sink, raptor_term* t) {
  Dictionary& d = sink.target->dictionary;
  switch (t->type) {
    case RAPTOR_TERM_TYPE_URI: {
      std::size_t n = 0;
      const unsigned char* s = raptor_uri_as_counted_string(t->value.uri, &n);
      return d.internIri(text(s, n));
    }
    case RAPTOR_TERM_TYPE_BLANK:
      return d.internBlank(sink.target->blankPrefix +
                           text(t->value.blank.string, t->value.blank.string_len));
    case RAPTOR_TERM_TYPE_LITERAL: {
      std::string lexical = text(t->value.literal.string, t->value.literal.string_len);
      std::string datatype, lang;
      if (t->value.literal.datatype) {
        std::size_t n = 0;
        const unsigned char* s = raptor_uri_as_counted_string(t->value.literal.datatype, &n);
        datatype = text(s, n);
      }
      if (t->value.literal.language) {
        lang = text(t->value.literal.language, t->value.literal.language_len);
        for (auto& c : lang) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      }
      return d.internLiteral(lexical, datatype, lang);
    }
    default:
      return kNoTerm;
  }
}

void onStatement(void* data, raptor_statement* st) {
  auto* sink = static_cast<RdfXmlSink*>(data);
  TermId s = intern(*sink, st->subject), p = intern(*sink, st->predicate),
         o = intern(*sink, st->object);
  if (s == kNoTerm || p == kNoTerm || o == kNoTerm) return;
  sink->target->triples.push_back({s, p, o});
}

// The document's xmlns declarations become prefixes, as Turtle's @prefix do.
void onNamespace(void* data, raptor_namespace* ns) {
  auto* sink = static_cast<RdfXmlSink*>(data);
  if (!sink->target->prefixes) return;
  const unsigned char* prefix = raptor_namespace_get_prefix(ns);
  raptor_uri* uri = raptor_namespace_get_uri(ns);
  if (!uri) return;
  std::size_t n = 0;
  const unsigned char* s = raptor_uri_as_counted_string(uri, &n);
  std::string name = prefix ? reinterpret_cast<const char*>(prefix) : "";
  if (name == "xml") return;
  sink->target->prefixes->set(name, text(s, n));
}

void onLog(void* data, raptor_log_message* message) {
  auto* sink = static_cast<RdfXmlSink*>(data);
  if (message->level < RAPTOR_LOG_LEVEL_ERROR || sink->errors.size() >= sink->maxErrors) return;
  unsigned line = 0, column = 0;
  raptor_locator* at = message->locator;
  if (!at && sink->parser) at = raptor_parser_get_locator(sink->parser);
  if (at) {
    line = at->line > 0 ? static_cast<unsigned>(at->line) : 0;
    column = at->column > 0 ? static_cast<unsigned>(at->column) : 0;
  }
  std::string text = message->text ? message->text : "RDF/XML error";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  sink->errors.push_back({sink->fileName, line, column, text});
}

}  // namespace

std::vector<base::Diagnostic> parseRdfXml(std::string_view input, std::string_view fileName,
                                          ParseTarget target, std::size_t maxErrors) {
  RdfXmlSink sink{nullptr, std::string(fileName), &target, {}, maxErrors};
  raptor_world* world = raptor_new_world();
  raptor_world_set_log_handler(world, &sink, onLog);
  raptor_parser* parser = raptor_new_parser(world, "rdfxml");
  if (!parser) {
    raptor_free_world(world);
    return {{sink.fileName, 0, 0, "raptor has no RDF/XML parser"}};
  }
  sink.parser = parser;
  raptor_parser_set_option(parser, RAPTOR_OPTION_NO_NET, nullptr, 1);
  raptor_parser_set_option(parser, RAPTOR_OPTION_NO_FILE, nullptr, 1);
  raptor_parser_set_statement_handler(parser, &sink, onStatement);
  raptor_parser_set_namespace_handler(parser, &sink, onNamespace);
  std::string base = target.base.empty() ? "urn:ontoplan:no-base" : target.base;
  raptor_uri* baseUri = raptor_new_uri(world, reinterpret_cast<const unsigned char*>(base.c_str()));
  if (raptor_parser_parse_start(parser, baseUri) == 0) {
    raptor_parser_parse_chunk(parser, reinterpret_cast<const unsigned char*>(input.data()),
                              input.size(), 1);
  } else if (sink.errors.empty()) {
    sink.errors.push_back({sink.fileName, 0, 0, "cannot start the RDF/XML parser"});
  }
  raptor_free_uri(baseUri);
  raptor_free_parser(parser);
  raptor_free_world(world);
  return sink.errors;
}

}  // namespace ontoplan::kb
