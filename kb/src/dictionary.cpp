#include "ontoplan/kb/dictionary.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <stdexcept>

#include "ontoplan/base/huge_pages.hpp"
#include "ontoplan/kb/vocabulary.hpp"

namespace ontoplan::kb {

namespace {

std::uint32_t hashKey(std::string_view key) {
  auto h = std::hash<std::string_view>{}(key);
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

void putVarint(std::string& out, std::uint32_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

std::uint32_t getVarint(std::string_view& in) {
  std::uint32_t v = 0;
  int shift = 0;
  while (!in.empty()) {
    auto b = static_cast<unsigned char>(in.front());
    in.remove_prefix(1);
    v |= static_cast<std::uint32_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) break;
    shift += 7;
  }
  return v;
}

std::size_t namespaceEnd(std::string_view iri) {
  auto pos = iri.find_last_of("#/:");
  return pos == std::string_view::npos ? 0 : pos + 1;
}

}  // namespace

std::uint32_t Dictionary::SideTable::intern(std::string_view v) {
  if (auto id = find(v)) return *id;
  auto id = static_cast<std::uint32_t>(values.size());
  values.emplace_back(v);
  ids.emplace(values.back(), id);
  return id;
}

std::optional<std::uint32_t> Dictionary::SideTable::find(std::string_view v) const {
  if (lastId < values.size() && values[lastId] == v) return lastId;
  auto it = ids.find(v);
  if (it == ids.end()) return std::nullopt;
  const_cast<SideTable*>(this)->lastId = it->second;  // a cache, not state
  return it->second;
}

Dictionary::Dictionary() {
  offsets_.push_back(0);
  rehash(1024);
  namespaces_.intern("");
}

void Dictionary::shrinkToFit() {
  if (arena_.capacity() > arena_.size() + arena_.size() / 8) arena_.shrink_to_fit();
  if (offsets_.capacity() > offsets_.size() + offsets_.size() / 8) offsets_.shrink_to_fit();
}

bool Dictionary::encodeIri(std::string_view iri, std::string& key, bool create) const {
  auto split = namespaceEnd(iri);
  std::uint32_t ns = 0;
  if (split > 0) {
    auto found = create ? std::optional(namespaces_.intern(iri.substr(0, split)))
                        : namespaces_.find(iri.substr(0, split));
    if (!found) return false;
    ns = *found;
  }
  key.clear();
  key += static_cast<char>(TermKind::Iri);
  putVarint(key, ns);
  key += iri.substr(split);
  return true;
}

bool Dictionary::encodeLiteral(std::string_view lexical, std::string_view datatype,
                               std::string_view lang, std::string& key, bool create) const {
  std::string suffix;
  if (!lang.empty()) {
    suffix.reserve(lang.size() + 1);
    suffix += '@';
    for (char c : lang) suffix += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  } else {
    suffix = datatype.empty() ? std::string(vocab::kXsdString) : std::string(datatype);
  }
  auto found = create ? std::optional(suffixes_.intern(suffix)) : suffixes_.find(suffix);
  if (!found) return false;
  key.clear();
  key += static_cast<char>(TermKind::Literal);
  putVarint(key, *found);
  key += lexical;
  return true;
}

namespace {
std::uint64_t slotOf(std::uint32_t hash, std::uint32_t entry) {
  return (std::uint64_t{hash} << 32) | (std::uint64_t{entry} + 1);
}
std::uint32_t entryOf(std::uint64_t slot) {
  return static_cast<std::uint32_t>((slot & 0xFFFFFFFFu) - 1);
}
std::uint32_t hashOf(std::uint64_t slot) {
  return static_cast<std::uint32_t>(slot >> 32);
}
}  // namespace

std::string_view Dictionary::keyAt(std::uint32_t entry) const {
  std::string_view rest(arena_.data() + entry + 4, arena_.size() - entry - 4);
  std::uint32_t len = getVarint(rest);
  return rest.substr(0, len);
}

TermId Dictionary::idAt(std::uint32_t entry) const {
  TermId id;
  std::memcpy(&id, arena_.data() + entry, sizeof id);
  return id;
}

std::optional<TermId> Dictionary::lookup(std::string_view k, std::uint32_t hash) const {
  for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
    auto slot = slots_[i];
    if (slot == 0) return std::nullopt;
    if (hashOf(slot) == hash && keyAt(entryOf(slot)) == k) return idAt(entryOf(slot));
  }
}

TermId Dictionary::insert(std::string_view k) {
  auto hash = hashKey(k);
  if (auto id = lookup(k, hash)) return *id;
  if (arena_.size() + k.size() > 0xFFFFFFF0u) throw std::length_error("dictionary arena is full");
  if ((size() + 1) * 10 > slots_.size() * 7) rehash(slots_.size() * 2);
  auto id = static_cast<TermId>(size());
  if (arena_.size() + k.size() + 9 > arena_.capacity())
    base::detail::reserveHuge(arena_, std::max<std::size_t>(arena_.capacity() * 2, 1 << 16));
  if (offsets_.size() == offsets_.capacity())
    base::detail::reserveHuge(offsets_, offsets_.size() * 2);
  auto entry = static_cast<std::uint32_t>(arena_.size());
  arena_.append(reinterpret_cast<const char*>(&id), sizeof id);
  putVarint(arena_, static_cast<std::uint32_t>(k.size()));
  arena_ += k;
  offsets_.back() = entry;
  offsets_.push_back(static_cast<std::uint32_t>(arena_.size()));
  std::size_t i = hash & mask_;
  while (slots_[i] != 0) i = (i + 1) & mask_;
  slots_[i] = slotOf(hash, entry);
  return id;
}

void Dictionary::rehash(std::size_t capacity) {
  std::vector<std::uint64_t> old;
  base::detail::assignHuge(old, capacity, std::uint64_t{0});
  old.swap(slots_);
  mask_ = capacity - 1;
  for (auto slot : old) {
    if (slot == 0) continue;
    std::size_t i = hashOf(slot) & mask_;
    while (slots_[i] != 0) i = (i + 1) & mask_;
    slots_[i] = slot;
  }
}

TermId Dictionary::intern(const Term& term) {
  switch (term.kind) {
    case TermKind::Iri:
      return internIri(term.value);
    case TermKind::Blank:
      return internBlank(term.value);
    case TermKind::Literal:
      return internLiteral(term.value, term.datatype, term.lang);
  }
  return kNoTerm;
}

TermId Dictionary::internIri(std::string_view iri) {
  encodeIri(iri, scratch_, true);
  return insert(scratch_);
}

TermId Dictionary::internBlank(std::string_view label) {
  scratch_.clear();
  scratch_ += static_cast<char>(TermKind::Blank);
  scratch_ += label;
  return insert(scratch_);
}

TermId Dictionary::internLiteral(std::string_view lexical, std::string_view datatype,
                                 std::string_view lang) {
  encodeLiteral(lexical, datatype, lang, scratch_, true);
  return insert(scratch_);
}

std::optional<TermId> Dictionary::find(const Term& term) const {
  std::string k;
  switch (term.kind) {
    case TermKind::Iri:
      if (!encodeIri(term.value, k, false)) return std::nullopt;
      break;
    case TermKind::Blank:
      k += static_cast<char>(TermKind::Blank);
      k += term.value;
      break;
    case TermKind::Literal:
      if (!encodeLiteral(term.value, term.datatype, term.lang, k, false)) return std::nullopt;
      break;
  }
  return lookup(k, hashKey(k));
}

std::optional<TermId> Dictionary::findIri(std::string_view iri) const {
  std::string k;
  if (!encodeIri(iri, k, false)) return std::nullopt;
  return lookup(k, hashKey(k));
}

void Dictionary::appendValue(TermId id, std::string& out) const {
  auto k = key(id);
  auto kind = static_cast<TermKind>(k.front());
  k.remove_prefix(1);
  if (kind == TermKind::Iri) {
    out += namespaces_.values[getVarint(k)];
  } else if (kind == TermKind::Literal) {
    getVarint(k);
  }
  out += k;
}

std::string Dictionary::value(TermId id) const {
  std::string out;
  appendValue(id, out);
  return out;
}

std::string_view Dictionary::datatype(TermId id) const {
  auto k = key(id);
  if (static_cast<TermKind>(k.front()) != TermKind::Literal) return {};
  k.remove_prefix(1);
  const std::string& suffix = suffixes_.values[getVarint(k)];
  if (!suffix.empty() && suffix.front() == '@') return vocab::kRdfLangString;
  return suffix;
}

std::string_view Dictionary::lang(TermId id) const {
  auto k = key(id);
  if (static_cast<TermKind>(k.front()) != TermKind::Literal) return {};
  k.remove_prefix(1);
  std::string_view suffix = suffixes_.values[getVarint(k)];
  if (suffix.empty() || suffix.front() != '@') return {};
  return suffix.substr(1);
}

Term Dictionary::term(TermId id) const {
  Term t;
  t.kind = kind(id);
  appendValue(id, t.value);
  if (t.kind == TermKind::Literal) {
    t.datatype = std::string(datatype(id));
    t.lang = std::string(lang(id));
  }
  return t;
}

std::optional<Number> Dictionary::number(TermId id) const {
  auto k = key(id);
  if (static_cast<TermKind>(k.front()) != TermKind::Literal) return std::nullopt;
  k.remove_prefix(1);
  const std::string& suffix = suffixes_.values[getVarint(k)];
  return parseNumber(k, suffix);
}

void Dictionary::eraseFromTable(TermId id) {
  auto hash = hashKey(key(id));
  std::size_t i = hash & mask_;
  while (slots_[i] != slotOf(hash, offsets_[id])) i = (i + 1) & mask_;
  // Backward-shift deletion keeps linear probing correct without tombstones.
  std::size_t hole = i;
  for (std::size_t j = (hole + 1) & mask_; slots_[j] != 0; j = (j + 1) & mask_) {
    std::size_t home = hashOf(slots_[j]) & mask_;
    bool between = hole <= j ? (home <= hole || home > j) : (home <= hole && home > j);
    if (between) {
      slots_[hole] = slots_[j];
      hole = j;
    }
  }
  slots_[hole] = 0;
}

void Dictionary::truncate(std::size_t newSize) {
  while (size() > newSize) {
    TermId id = static_cast<TermId>(size() - 1);
    eraseFromTable(id);
    offsets_.pop_back();
    arena_.resize(offsets_.back());
  }
}

std::size_t Dictionary::memoryBytes() const {
  std::size_t side = 0;
  for (const auto& v : namespaces_.values) side += v.size() + 64;
  for (const auto& v : suffixes_.values) side += v.size() + 64;
  return arena_.capacity() + offsets_.capacity() * 4 + slots_.capacity() * 8 + side;
}

}  // namespace ontoplan::kb
