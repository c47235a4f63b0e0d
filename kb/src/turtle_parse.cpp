// Turtle through serd: serd reports statements with CURIEs and relative IRIs unexpanded, so this
// sink keeps a SerdEnv of the document's @base and @prefix and expands each node itself.
#include <serd/serd.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "ontoplan/kb/limits.hpp"
#include "ontoplan/kb/rdf_parse.hpp"

namespace ontoplan::kb {

namespace {

struct TurtleSink {
  std::string_view text;
  std::string fileName;
  ParseTarget* target;
  SerdEnv* env;
  std::vector<Diagnostic> errors;
  std::size_t maxErrors;
  std::string scratch;

  std::string nodeString(const SerdNode* n) {
    return std::string(reinterpret_cast<const char*>(n->buf), n->n_bytes);
  }

  // Position of the first use of `curie` in the text, for the unknown-prefix message.
  Diagnostic locate(const std::string& token, std::string message) {
    for (std::size_t from = 0; (from = text.find(token, from)) != std::string_view::npos; ++from) {
      bool boundary = from == 0 || std::strchr(" \t\r\n;,([{", text[from - 1]) != nullptr;
      if (boundary) return diagnosticAt(fileName, text, from, std::move(message));
    }
    return Diagnostic{fileName, 0, 0, std::move(message)};
  }

  // Expands a URI or CURIE node to an absolute IRI; records an error and returns false if not.
  bool expand(const SerdNode* n, std::string& out) {
    if (n->type == SERD_URI && serd_uri_string_has_scheme(n->buf)) {
      out.assign(reinterpret_cast<const char*>(n->buf), n->n_bytes);
      return true;
    }
    SerdNode full = serd_env_expand_node(env, n);
    if (full.buf == nullptr) {
      std::string tok = nodeString(n);
      if (n->type == SERD_CURIE) {
        auto colon = tok.find(':');
        std::string prefix = tok.substr(0, colon);
        errors.push_back(locate(prefix + ":", "unknown prefix '" + prefix + ":' in " + tok));
      } else {
        errors.push_back(locate("<" + tok + ">", "relative IRI <" + tok + "> with no @base"));
      }
      return false;
    }
    out.assign(reinterpret_cast<const char*>(full.buf), full.n_bytes);
    serd_node_free(&full);
    return true;
  }

  bool term(const SerdNode* n, const SerdNode* datatype, const SerdNode* lang, TermId& id) {
    Dictionary& dict = target->dictionary;
    switch (n->type) {
      case SERD_URI:
      case SERD_CURIE: {
        if (!expand(n, scratch)) return false;
        id = dict.internIri(scratch);
        return true;
      }
      case SERD_BLANK: {
        id = dict.internBlank(target->blankPrefix + nodeString(n));
        return true;
      }
      case SERD_LITERAL: {
        std::string lex = nodeString(n);
        if (lang && lang->buf) {
          id = dict.internLiteral(lex, {}, nodeString(lang));
        } else if (datatype && datatype->buf) {
          std::string dt;
          if (!expand(datatype, dt)) return false;
          id = dict.internLiteral(lex, dt);
        } else {
          id = dict.internLiteral(lex, {});
        }
        return true;
      }
      default:
        return false;
    }
  }
};

SerdStatus onBase(void* handle, const SerdNode* uri) {
  auto* sink = static_cast<TurtleSink*>(handle);
  return serd_env_set_base_uri(sink->env, uri);
}

SerdStatus onPrefix(void* handle, const SerdNode* name, const SerdNode* uri) {
  auto* sink = static_cast<TurtleSink*>(handle);
  SerdStatus st = serd_env_set_prefix(sink->env, name, uri);
  if (st == SERD_SUCCESS && sink->target->prefixes) {
    SerdNode full = serd_env_expand_node(sink->env, uri);
    std::string iri = full.buf ? std::string(reinterpret_cast<const char*>(full.buf), full.n_bytes)
                               : sink->nodeString(uri);
    if (full.buf) serd_node_free(&full);
    sink->target->prefixes->set(sink->nodeString(name), iri);
  }
  return st;
}

SerdStatus onStatement(void* handle, SerdStatementFlags, const SerdNode*, const SerdNode* subject,
                       const SerdNode* predicate, const SerdNode* object, const SerdNode* datatype,
                       const SerdNode* lang) {
  auto* sink = static_cast<TurtleSink*>(handle);
  if (sink->errors.size() >= sink->maxErrors) return SERD_FAILURE;
  TermId s, p, o;
  bool ok = sink->term(subject, nullptr, nullptr, s);
  ok = sink->term(predicate, nullptr, nullptr, p) && ok;
  ok = sink->term(object, datatype, lang, o) && ok;
  if (ok) {
    if (sink->target->dictionary.kind(p) != TermKind::Iri) {
      sink->errors.push_back({sink->fileName, 0, 0, "predicate is not an IRI"});
    } else {
      sink->target->triples.push_back({s, p, o});
    }
  }
  return SERD_SUCCESS;
}

SerdStatus onError(void* handle, const SerdError* error) {
  auto* sink = static_cast<TurtleSink*>(handle);
  char buf[512];
  va_list args;
  va_copy(args, *error->args);
  std::vsnprintf(buf, sizeof buf, error->fmt, args);
  va_end(args);
  std::string msg(buf);
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  if (sink->errors.size() < sink->maxErrors)
    sink->errors.push_back({sink->fileName, error->line, error->col + 1, msg});
  return SERD_SUCCESS;
}

/// Where blank-node property lists and collections first nest deeper than `limit` (serd reads
/// them recursively), outside strings, IRIs and comments; npos when they do not.
std::size_t tooDeepAt(std::string_view text, std::size_t limit) {
  std::size_t depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') {  // a comment to the end of the line
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '<') {  // an IRI
      while (i + 1 < text.size() && text[i + 1] != '>' && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool longString = text.substr(i, 3) == std::string(3, c);
      const std::string_view close = longString ? std::string_view(&text[i], 3) : text.substr(i, 1);
      i += longString ? 3 : 1;
      while (i < text.size() && text.substr(i, close.size()) != close) {
        if (text[i] == '\\' && i + 1 < text.size()) ++i;  // an escaped character
        if (!longString && text[i] == '\n') break;
        ++i;
      }
      i += close.size() - 1;
    } else if (c == '[' || c == '(') {
      if (++depth > limit) return i;
    } else if ((c == ']' || c == ')') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

}  // namespace

std::vector<Diagnostic> parseTurtle(std::string_view text, std::string_view fileName,
                                    ParseTarget target, std::size_t maxErrors) {
  TurtleSink sink{text, std::string(fileName), &target, serd_env_new(nullptr), {}, maxErrors, {}};
  SerdReader* reader =
      serd_reader_new(SERD_TURTLE, &sink, nullptr, onBase, onPrefix, onStatement, nullptr);
  serd_reader_set_strict(reader, true);
  serd_reader_set_error_sink(reader, onError, &sink);
  if (!target.blankPrefix.empty())
    serd_reader_add_blank_prefix(reader,
                                 reinterpret_cast<const std::uint8_t*>(target.blankPrefix.c_str()));
  // serd applies the blank prefix itself; do not apply it twice.
  target.blankPrefix.clear();

  const std::size_t deep = tooDeepAt(text, maxNesting());
  const std::size_t nul = text.find('\0');
  if (deep != std::string_view::npos) {
    sink.errors.push_back(diagnosticAt(sink.fileName, text, deep,
                                       "blank nodes and collections nest deeper than " +
                                           std::to_string(maxNesting()) + " (--max-nesting)"));
  } else if (nul != std::string_view::npos) {
    sink.errors.push_back(
        diagnosticAt(sink.fileName, text, nul, "NUL byte in input (binary file?)"));
  } else {
    std::string copy(text);  // serd reads a NUL-terminated string
    FILE* f = fmemopen(copy.data(), copy.size(), "r");
    if (f) {
      SerdStatus st = serd_reader_read_file_handle(
          reader, f, reinterpret_cast<const std::uint8_t*>(sink.fileName.c_str()));
      std::fclose(f);
      if (st != SERD_SUCCESS && st != SERD_FAILURE && sink.errors.empty())
        sink.errors.push_back(
            {sink.fileName, 0, 0,
             serd_strerror(st) ? reinterpret_cast<const char*>(serd_strerror(st)) : "parse error"});
    } else if (!copy.empty()) {
      sink.errors.push_back({sink.fileName, 0, 0, "cannot read input"});
    }
  }
  serd_reader_free(reader);
  serd_env_free(sink.env);
  return sink.errors;
}

}  // namespace ontoplan::kb
