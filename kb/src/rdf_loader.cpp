#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

#include "ontoplan/base/file_contents.hpp"
#include "ontoplan/base/huge_pages.hpp"

#include "ontoplan/kb/rdf_io.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

std::optional<RdfSyntax> syntaxForPath(std::string_view path) {
  auto dot = path.rfind('.');
  if (dot == std::string_view::npos) return std::nullopt;
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "nt" || ext == "ntriples") return RdfSyntax::NTriples;
  if (ext == "ttl" || ext == "turtle") return RdfSyntax::Turtle;
  if (ext == "nq" || ext == "nquads") return RdfSyntax::NQuads;
  if (ext == "trig") return RdfSyntax::TriG;
  if (ext == "rdf" || ext == "owl" || ext == "xml") return RdfSyntax::RdfXml;
  return std::nullopt;
}

RdfLoader::RdfLoader(Store& store) : store_(store), mark_(store.dictionary().size()) {}

RdfLoader::~RdfLoader() {
  if (!done_) rollback();
}

void RdfLoader::rollback() {
  store_.dictionary().truncate(mark_);
  triples_.clear();
  done_ = true;
}

std::string RdfLoader::nextBlankPrefix() {
  // Unique across commits and documents: revision of the coming commit, document number.
  return "r" + std::to_string(store_.revision() + 1) + "d" + std::to_string(++documents_) + "_";
}

std::string pathOfFileIri(std::string_view iri) {
  std::string_view p = iri;
  if (p.rfind("file://", 0) == 0)
    p.remove_prefix(7);
  else if (p.rfind("file:", 0) == 0)
    p.remove_prefix(5);
  std::string out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
    if (p[i] == '%' && i + 2 < p.size() && hex(p[i + 1]) && hex(p[i + 2])) {
      out += static_cast<char>(std::stoi(std::string(p.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += p[i];
    }
  }
  return out;
}

std::string fileIri(const std::string& path) {
  std::error_code ec;
  std::string abs = std::filesystem::absolute(path, ec).lexically_normal().string();
  if (ec) abs = path;
  std::string out = "file://";
  const char* hex = "0123456789ABCDEF";
  for (unsigned char c : abs) {
    if (std::isalnum(c) || std::strchr("/-._~!$&'()*+,;=:@", c)) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

void RdfLoader::addFile(const std::string& path, std::optional<RdfSyntax> syntax,
                        std::string base) {
  if (!syntax) syntax = syntaxForPath(path);
  if (!syntax) {
    errors_.push_back({path, 0, 0,
                       "unknown RDF syntax (expected a file name ending in .nt, .ttl, .nq, .trig, "
                       ".rdf, .owl or .xml)"});
    return;
  }
  try {
    base::FileContents text(path);
    addText(text.view(), *syntax, path, base.empty() ? fileIri(path) : std::move(base));
  } catch (const base::InputError& e) {
    errors_.insert(errors_.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
}

void RdfLoader::addText(std::string_view text, RdfSyntax syntax, std::string_view name,
                        std::string base) {
  // RDF text is UTF-8; an ill-formed byte is an error here rather than a hazard later (serd's
  // writer reads past its buffer on one).
  if (auto bad = base::firstInvalidUtf8(text); bad != std::string_view::npos) {
    errors_.push_back(base::diagnosticAt(name, text, bad, "invalid UTF-8"));
    return;
  }
  const std::size_t first = triples_.size();
  base::detail::reserveHuge(triples_, triples_.size() + text.size() / 90);  // ~100 bytes a line
  ParseTarget target{store_.dictionary(), triples_, &prefixes_, nextBlankPrefix(), std::move(base)};
  auto errs = syntax == RdfSyntax::NTriples ? parseNTriples(text, name, target)
              : syntax == RdfSyntax::RdfXml ? parseRdfXml(text, name, target)
                                            : parseTurtle(text, name, target, 20, syntax);
  errors_.insert(errors_.end(), errs.begin(), errs.end());
  if (!errs.empty()) return;
  // Ill-typed literals load as written; say where (the first place the lexical form is quoted).
  const Dictionary& dict = store_.dictionary();
  std::vector<TermId> reported;
  for (std::size_t i = first; i < triples_.size() && warnings_.size() < 20; ++i) {
    const TermId o = triples_[i].o;
    if (dict.kind(o) != TermKind::Literal ||
        std::find(reported.begin(), reported.end(), o) != reported.end())
      continue;
    const std::string_view dt = dict.datatype(o);
    std::string lexical;
    dict.appendValue(o, lexical);
    if (validLexicalForm(lexical, dt)) continue;
    reported.push_back(o);
    std::size_t at = std::string_view::npos;
    for (char q : {'"', '\''})
      if (at == std::string_view::npos) at = text.find(q + lexical + q);
    const std::string message =
        "\"" + lexical + "\" is not a valid <" + std::string(dt) + "> (kept as written)";
    base::Diagnostic d = at == std::string_view::npos
                             ? base::Diagnostic{std::string(name), 0, 0, message}
                             : base::diagnosticAt(name, text, at, message);
    d.severity = base::Severity::Warning;
    warnings_.push_back(std::move(d));
  }
}

bool validLexicalForm(std::string_view s, std::string_view dt) {
  auto digits = [&](std::size_t& i) {
    const std::size_t from = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - from;
  };
  std::size_t i = 0;
  auto sign = [&] {
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  };
  if (dt == vocab::kXsdBoolean) return s == "true" || s == "false" || s == "1" || s == "0";
  if (dt == vocab::kXsdInteger) {
    sign();
    return digits(i) > 0 && i == s.size();
  }
  const bool isDouble = dt == vocab::kXsdDouble || dt == "http://www.w3.org/2001/XMLSchema#float";
  if (dt != vocab::kXsdDecimal && !isDouble) return true;
  if (isDouble && (s == "INF" || s == "-INF" || s == "+INF" || s == "NaN")) return true;
  sign();
  std::size_t n = digits(i);
  if (i < s.size() && s[i] == '.') {
    ++i;
    n += digits(i);
  }
  if (n == 0) return false;
  if (isDouble && i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    sign();
    if (digits(i) == 0) return false;
  }
  return i == s.size();
}

ChangeEvent RdfLoader::commit() {
  if (!errors_.empty()) {
    auto errs = errors_;
    rollback();
    throw base::InputError(std::move(errs));
  }
  auto tx = store_.begin();
  tx.addAll(std::move(triples_));
  triples_ = {};
  for (const auto& [p, iri] : prefixes_.entries()) tx.declarePrefix(p, iri);
  try {
    ChangeEvent ev = tx.commit();
    store_.dictionary().shrinkToFit();
    done_ = true;
    return ev;
  } catch (...) {
    rollback();
    throw;
  }
}

ChangeEvent loadFile(Store& store, const std::string& path, std::optional<RdfSyntax> syntax) {
  RdfLoader loader(store);
  loader.addFile(path, syntax);
  return loader.commit();
}

}  // namespace ontoplan::kb
