#include "ontoplan/kb/prefix_map.hpp"

#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

namespace {

bool isSafeLocal(std::string_view local) {
  if (local.empty()) return true;
  if (local.front() == '-' || local.front() == '.' || local.back() == '.') return false;
  for (char c : local) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

PrefixMap PrefixMap::withStandardPrefixes() {
  PrefixMap m;
  m.set("rdf", std::string(vocab::kRdf));
  m.set("rdfs", std::string(vocab::kRdfs));
  m.set("owl", std::string(vocab::kOwl));
  m.set("xsd", std::string(vocab::kXsd));
  return m;
}

void PrefixMap::set(std::string prefix, std::string iri) {
  entries_.insert_or_assign(std::move(prefix), std::move(iri));
}

std::optional<std::string_view> PrefixMap::get(std::string_view prefix) const {
  auto it = entries_.find(prefix);
  if (it == entries_.end()) return std::nullopt;
  return std::string_view(it->second);
}

std::optional<std::string> PrefixMap::expand(std::string_view curie) const {
  auto colon = curie.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  auto ns = get(curie.substr(0, colon));
  if (!ns) return std::nullopt;
  std::string out(*ns);
  out += curie.substr(colon + 1);
  return out;
}

std::optional<std::string> PrefixMap::shorten(std::string_view iri) const {
  const std::string* bestPrefix = nullptr;
  std::size_t bestLen = 0;
  for (const auto& [prefix, ns] : entries_) {
    if (ns.size() <= bestLen || iri.size() < ns.size() || iri.substr(0, ns.size()) != ns) continue;
    if (!isSafeLocal(iri.substr(ns.size()))) continue;
    bestPrefix = &prefix;
    bestLen = ns.size();
  }
  if (!bestPrefix) return std::nullopt;
  return *bestPrefix + ":" + std::string(iri.substr(bestLen));
}

}  // namespace ontoplan::kb
