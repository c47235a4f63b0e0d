#pragma once
// Dictionary encoding: every distinct RDF term gets a dense 32-bit id.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ontoplan/kb/term.hpp"

namespace ontoplan::kb {

using TermId = std::uint32_t;
/// Not a term: the id of a constant that the dictionary does not hold.
inline constexpr TermId kNoTerm = 0xFFFFFFFFu;

/// Maps terms to dense ids 0, 1, 2, ... and back. Terms live in one byte arena as compact keys:
/// an IRI is stored as (namespace id, local name), a literal as (datatype-or-language id,
/// lexical form), so the long shared parts are stored once. Lookup is one hash probe sequence
/// (open addressing, linear probing). Not thread-safe for writers.
class Dictionary {
 public:
  Dictionary();

  TermId intern(const Term& term);
  TermId internIri(std::string_view iri);
  TermId internBlank(std::string_view label);
  /// `datatype` empty means xsd:string, or rdf:langString when `lang` is set.
  TermId internLiteral(std::string_view lexical, std::string_view datatype,
                       std::string_view lang = {});

  std::optional<TermId> find(const Term& term) const;
  std::optional<TermId> findIri(std::string_view iri) const;

  std::size_t size() const { return offsets_.size() - 1; }
  Term term(TermId id) const;
  TermKind kind(TermId id) const { return static_cast<TermKind>(key(id).front()); }
  /// Appends the IRI, blank label or lexical form of `id` to `out`.
  void appendValue(TermId id, std::string& out) const;
  std::string value(TermId id) const;
  /// The datatype IRI of a literal (xsd:string for plain, rdf:langString for tagged).
  std::string_view datatype(TermId id) const;
  std::string_view lang(TermId id) const;
  std::optional<Number> number(TermId id) const;
  std::string toNTriples(TermId id) const { return term(id).toNTriples(); }

  /// Forgets every id >= `newSize` (used to roll back a failed load).
  void truncate(std::size_t newSize);
  /// Bytes held by the arena, offsets, hashes and hash table.
  std::size_t memoryBytes() const;
  /// Releases the growth slack of the arena and offsets (after a bulk load).
  void shrinkToFit();

 private:
  struct TransparentHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  struct SideTable {  // namespaces, or literal suffixes ("<datatype>" or "@lang")
    std::vector<std::string> values;
    std::unordered_map<std::string, std::uint32_t, TransparentHash, std::equal_to<>> ids;
    std::uint32_t lastId = 0;  // consecutive terms often share a namespace
    std::uint32_t intern(std::string_view v);
    std::optional<std::uint32_t> find(std::string_view v) const;
  };

  bool encodeIri(std::string_view iri, std::string& key, bool create) const;
  bool encodeLiteral(std::string_view lexical, std::string_view datatype, std::string_view lang,
                     std::string& key, bool create) const;
  std::optional<TermId> lookup(std::string_view key, std::uint32_t hash) const;
  TermId insert(std::string_view key);
  // An arena entry is [id: 4 bytes][key length: varint][key], so that a probe that lands on
  // an entry finds key and id in one cache line.
  std::string_view keyAt(std::uint32_t entry) const;
  TermId idAt(std::uint32_t entry) const;
  std::string_view key(TermId id) const { return keyAt(offsets_[id]); }
  void rehash(std::size_t capacity);
  void eraseFromTable(TermId id);

  std::string arena_;
  std::vector<std::uint32_t> offsets_;  // entry offset per id, plus the arena end
  // Open addressing: a slot holds (hash << 32 | entry offset + 1), 0 when empty, so a probe
  // rejects most mismatches without touching the arena.
  std::vector<std::uint64_t> slots_;
  std::size_t mask_ = 0;
  mutable SideTable namespaces_;
  mutable SideTable suffixes_;
  std::string scratch_;
};

}  // namespace ontoplan::kb
