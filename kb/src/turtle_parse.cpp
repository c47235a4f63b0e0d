// Turtle through serd: serd reports statements with CURIEs and relative IRIs unexpanded, so this
// sink keeps a SerdEnv of the document's @base and @prefix and expands each node itself.
#include <serd/serd.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "ontoplan/base/limits.hpp"
#include "ontoplan/kb/iri.hpp"
#include "ontoplan/kb/literal_text.hpp"
#include "ontoplan/kb/rdf_parse.hpp"

namespace ontoplan::kb {

namespace {

struct TurtleSink {
  std::string_view text;
  std::string fileName;
  ParseTarget* target;
  SerdEnv* env;  // the document's prefixes (namespaces resolved here), no base
  std::vector<base::Diagnostic> errors;
  std::size_t maxErrors;
  std::string scratch;
  std::string base;  // the current base IRI (RFC 3986 resolution is ours, not serd's)

  std::string nodeString(const SerdNode* n) {
    return std::string(reinterpret_cast<const char*>(n->buf), n->n_bytes);
  }

  // Position of the first use of `curie` in the text, for the unknown-prefix message.
  base::Diagnostic locate(const std::string& token, std::string message) {
    for (std::size_t from = 0; (from = text.find(token, from)) != std::string_view::npos; ++from) {
      bool boundary = from == 0 || std::strchr(" \t\r\n;,([{^", text[from - 1]) != nullptr;
      if (boundary) return base::diagnosticAt(fileName, text, from, std::move(message));
    }
    return base::Diagnostic{fileName, 0, 0, std::move(message)};
  }

  // Expands a URI or CURIE node to an absolute IRI; records an error and returns false if not.
  bool expand(const SerdNode* n, std::string& out) {
    if (n->type == SERD_URI) {
      const std::string ref = nodeString(n);
      if (hasScheme(ref)) {
        out = ref;
        return true;
      }
      if (base.empty()) {
        errors.push_back(locate("<" + ref + ">", "relative IRI <" + ref + "> with no base"));
        return false;
      }
      out = resolveIri(base, ref);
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
  std::string iri;
  if (!sink->expand(uri, iri)) return SERD_SUCCESS;  // the error is recorded
  sink->base = std::move(iri);
  return SERD_SUCCESS;
}

SerdStatus onPrefix(void* handle, const SerdNode* name, const SerdNode* uri) {
  auto* sink = static_cast<TurtleSink*>(handle);
  std::string iri;
  if (!sink->expand(uri, iri)) return SERD_SUCCESS;
  SerdNode resolved = serd_node_from_substring(
      SERD_URI, reinterpret_cast<const std::uint8_t*>(iri.data()), iri.size());
  SerdStatus st = serd_env_set_prefix(sink->env, name, &resolved);
  if (st == SERD_SUCCESS && sink->target->prefixes)
    sink->target->prefixes->set(sink->nodeString(name), iri);
  return st;
}

SerdStatus onStatement(void* handle, SerdStatementFlags, const SerdNode* graph,
                       const SerdNode* subject, const SerdNode* predicate, const SerdNode* object,
                       const SerdNode* datatype, const SerdNode* lang) {
  auto* sink = static_cast<TurtleSink*>(handle);
  if (sink->errors.size() >= sink->maxErrors) return SERD_FAILURE;
  if (graph && graph->type != SERD_NOTHING) {
    std::string name = sink->nodeString(graph);
    std::string shown = graph->type == SERD_BLANK ? "_:" + name : "<" + name + ">";
    if (graph->type == SERD_CURIE) shown = name;
    sink->errors.push_back(sink->locate(shown, "a statement in the named graph " + shown +
                                                   ": ontoplan loads the default graph only"));
    return SERD_SUCCESS;
  }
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

/// What a pass over the text finds before serd reads it: where blank-node property lists and
/// collections first nest deeper than the limit (serd reads them recursively); the first
/// numeric escape that is no character (a lone UTF-16 surrogate such as \uD800, or past
/// U+10FFFF: serd takes them); the first NUL byte outside a string (inside one it is a
/// character, and is handed to serd escaped). Strings, IRIs and comments are skipped as
/// Turtle reads them.
struct Scan {
  std::size_t tooDeep = std::string_view::npos, badEscape = std::string_view::npos,
              strayNul = std::string_view::npos;
  std::string escapeError;
};

// The numeric escape whose backslash is text[i]: noted when it is no character (a malformed
// one serd reports itself); i moves to its last byte.
void checkEscape(std::string_view text, std::size_t& i, Scan& scan) {
  if (i + 1 >= text.size()) return;
  const char e = text[i + 1];
  if (e != 'u' && e != 'U') {
    ++i;  // an escaped character: skip it (an escaped backslash ends here)
    return;
  }
  const NumericEscape n = readNumericEscape(text, i);
  const bool noCharacter = n.problem == NumericEscapeProblem::LoneSurrogate ||
                           n.problem == NumericEscapeProblem::OutOfRange;
  if (scan.badEscape == std::string_view::npos && noCharacter) {
    scan.badEscape = i;
    scan.escapeError = n.message(text.substr(i, n.length));
  }
  i += std::min(n.length, text.size() - i) - 1;
}

Scan scanText(std::string_view text, std::size_t limit) {
  Scan scan;
  std::size_t depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') {  // a comment to the end of the line
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '<') {  // an IRI
      while (i + 1 < text.size() && text[i + 1] != '>' && text[i + 1] != '\n') {
        ++i;
        if (text[i] == '\\') checkEscape(text, i, scan);
      }
    } else if (c == '"' || c == '\'') {
      const bool longString = text.substr(i, 3) == std::string(3, c);
      const std::string_view close = longString ? std::string_view(&text[i], 3) : text.substr(i, 1);
      i += longString ? 3 : 1;
      while (i < text.size() && text.substr(i, close.size()) != close) {
        if (text[i] == '\\') checkEscape(text, i, scan);
        if (!longString && text[i] == '\n') break;
        ++i;
      }
      i += close.size() - 1;
    } else if (c == '[' || c == '(') {
      if (++depth > limit && scan.tooDeep == std::string_view::npos) scan.tooDeep = i;
    } else if ((c == ']' || c == ')') && depth > 0) {
      --depth;
    } else if (c == '\0' && scan.strayNul == std::string_view::npos) {
      scan.strayNul = i;
    }
  }
  return scan;
}

}  // namespace

std::vector<base::Diagnostic> parseTurtle(std::string_view text, std::string_view fileName,
                                          ParseTarget target, std::size_t maxErrors,
                                          RdfSyntax syntax) {
  TurtleSink sink{
      text, std::string(fileName), &target, serd_env_new(nullptr), {}, maxErrors, {}, target.base};
  SerdReader* reader = serd_reader_new(syntax == RdfSyntax::TriG     ? SERD_TRIG
                                       : syntax == RdfSyntax::NQuads ? SERD_NQUADS
                                                                     : SERD_TURTLE,
                                       &sink, nullptr, onBase, onPrefix, onStatement, nullptr);
  serd_reader_set_strict(reader, true);
  serd_reader_set_error_sink(reader, onError, &sink);
  if (!target.blankPrefix.empty())
    serd_reader_add_blank_prefix(reader,
                                 reinterpret_cast<const std::uint8_t*>(target.blankPrefix.c_str()));
  // serd applies the blank prefix itself; do not apply it twice.
  target.blankPrefix.clear();

  const Scan scan = scanText(text, base::maxNesting());
  if (scan.tooDeep != std::string_view::npos) {
    sink.errors.push_back(base::diagnosticAt(sink.fileName, text, scan.tooDeep,
                                             "blank nodes and collections nest deeper than " +
                                                 std::to_string(base::maxNesting()) +
                                                 " (--max-nesting)"));
  } else if (scan.badEscape != std::string_view::npos) {
    sink.errors.push_back(
        base::diagnosticAt(sink.fileName, text, scan.badEscape, scan.escapeError));
  } else if (scan.strayNul != std::string_view::npos) {
    sink.errors.push_back(base::diagnosticAt(sink.fileName, text, scan.strayNul,
                                             "NUL byte outside a string (binary file?)"));
  } else {
    // serd stops at a NUL: one inside a string (Turtle allows it) is given to it escaped.
    std::string copy;
    copy.reserve(text.size());
    for (char c : text) {
      if (c == '\0')
        copy += "\\u0000";
      else
        copy += c;
    }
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
