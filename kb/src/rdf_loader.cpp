#include <algorithm>

#include "ontoplan/kb/file_contents.hpp"
#include "ontoplan/kb/huge_pages.hpp"

#include "ontoplan/kb/rdf_io.hpp"

namespace ontoplan::kb {

std::optional<RdfSyntax> syntaxForPath(std::string_view path) {
  auto dot = path.rfind('.');
  if (dot == std::string_view::npos) return std::nullopt;
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "nt" || ext == "ntriples") return RdfSyntax::NTriples;
  if (ext == "ttl" || ext == "turtle") return RdfSyntax::Turtle;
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

void RdfLoader::addFile(const std::string& path, std::optional<RdfSyntax> syntax) {
  if (!syntax) syntax = syntaxForPath(path);
  if (!syntax) {
    errors_.push_back({path, 0, 0, "unknown RDF syntax (expected a .nt or .ttl file name)"});
    return;
  }
  try {
    FileContents text(path);
    addText(text.view(), *syntax, path);
  } catch (const InputError& e) {
    errors_.insert(errors_.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
}

void RdfLoader::addText(std::string_view text, RdfSyntax syntax, std::string_view name) {
  // RDF text is UTF-8; an ill-formed byte is an error here rather than a hazard later (serd's
  // writer reads past its buffer on one).
  if (auto bad = firstInvalidUtf8(text); bad != std::string_view::npos) {
    errors_.push_back(diagnosticAt(name, text, bad, "invalid UTF-8"));
    return;
  }
  detail::reserveHuge(triples_, triples_.size() + text.size() / 90);  // ~100 bytes a line
  ParseTarget target{store_.dictionary(), triples_, &prefixes_, nextBlankPrefix()};
  auto errs = syntax == RdfSyntax::NTriples ? parseNTriples(text, name, target)
                                            : parseTurtle(text, name, target);
  errors_.insert(errors_.end(), errs.begin(), errs.end());
}

ChangeEvent RdfLoader::commit() {
  if (!errors_.empty()) {
    auto errs = errors_;
    rollback();
    throw InputError(std::move(errs));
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
