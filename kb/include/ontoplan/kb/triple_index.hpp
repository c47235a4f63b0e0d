#pragma once
// The id-triple table with indexes for every pattern shape.
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "ontoplan/kb/triple.hpp"

namespace ontoplan::kb {

class TripleIndex;

/// Iterates the triples matching one pattern without allocating. Invalidated by any change to
/// the index it came from.
class TripleCursor {
 public:
  TripleCursor() = default;
  bool next(Triple& out) {
    while (i_ < end_) {
      std::uint32_t row = perm_ ? perm_[i_] : i_;
      ++i_;
      if (dead_ && (dead_[row >> 6] >> (row & 63) & 1u)) continue;
      if (filtered_ && !filter_.matches(base_[row])) continue;
      out = base_[row];
      return true;
    }
    if (delta_ != deltaEnd_) {
      out = *delta_++;
      return true;
    }
    return false;
  }

 private:
  friend class TripleIndex;
  const Triple* base_ = nullptr;
  const std::uint32_t* perm_ = nullptr;  // null: rows of base_ in order
  std::uint32_t i_ = 0, end_ = 0;
  const std::uint64_t* dead_ = nullptr;
  bool filtered_ = false;  // a short range scanned with a filter instead of searched
  TriplePattern filter_;
  const Triple* delta_ = nullptr;
  const Triple* deltaEnd_ = nullptr;
};

/// Counts for one predicate, for join ordering.
struct PredicateStats {
  std::size_t triples = 0;
  std::size_t subjects = 0;  // distinct subjects
  std::size_t objects = 0;   // distinct objects
};

/// A set of id triples. The bulk lives in a base run sorted in SPO order (12 bytes a triple)
/// with two permutations of row numbers, POS and OSP (4 bytes each), and start offsets per
/// subject and object id, so every pattern shape is an O(1) or O(log n) range lookup. Recent
/// additions sit in a small delta kept sorted in all three orders; deletions of base rows are
/// tombstones. Both are merged into a new base when they grow past a fraction of it; the
/// rebuild uses counting sorts over the dense ids (linear time).
class TripleIndex {
 public:
  std::size_t size() const { return spo_.size() - deadCount_ + dSpo_.size(); }
  bool contains(const Triple& t) const;
  TripleCursor match(const TriplePattern& pattern) const;
  /// Matching triples counted over the index ranges; deleted base rows are still counted.
  std::size_t estimate(const TriplePattern& pattern) const;
  PredicateStats predicateStats(TermId p) const;

  /// Replaces the contents with `triples` (any order, duplicates allowed).
  void assign(std::vector<Triple> triples);
  /// Adds triples that are not present; `added` must be sorted in SPO order and unique.
  void insert(std::span<const Triple> added);
  /// Removes triples that are present; `removed` must be sorted in SPO order and unique.
  void erase(std::span<const Triple> removed);
  /// Merges delta and tombstones into the base run.
  void compact();
  /// Every triple, sorted in SPO id order.
  std::vector<Triple> triples() const;

  std::size_t memoryBytes() const;

 private:
  struct Range {
    std::uint32_t begin = 0, end = 0;
  };
  Range subjectRows(TermId s) const;
  Range predicateRows(TermId p) const;  // positions in pos_
  Range objectRows(TermId o) const;     // positions in osp_
  std::ptrdiff_t findBaseRow(const Triple& t) const;
  // First position in perm[r) whose key(row) is not less than (or, with upper, greater than) v.
  template <typename Key>
  std::uint32_t searchPermutation(const std::vector<std::uint32_t>& perm,
                                  const std::vector<TermId>& fence, Range r, TermId v, bool upper,
                                  Key key) const;
  void rebuild(std::vector<Triple> spoSorted);
  void buildDense(std::size_t idLimit);
  void buildSparse();
  void buildFencesAndStats(std::size_t idLimit);
  /// Live base rows, the delta and `extra`, merged in SPO order; empties the delta.
  std::vector<Triple> mergedBase(std::span<const Triple> extra);
  bool isDead(std::uint32_t row) const {
    return !dead_.empty() && (dead_[row >> 6] >> (row & 63) & 1u);
  }

  std::vector<Triple> spo_;
  std::vector<std::uint32_t> pos_, osp_;
  std::vector<std::uint32_t> subjectStart_, objectStart_;         // per id, plus one
  std::vector<std::pair<TermId, std::uint32_t>> predicateStart_;  // sorted, plus sentinel
  // Every 64th key of a permutation (o of POS, s of OSP), so that a lookup inside a large
  // predicate or object range binary-searches contiguous memory before touching rows.
  static constexpr std::uint32_t kFence = 64;
  // A bound subject or object with at most this many rows is scanned rather than searched.
  static constexpr std::uint32_t kShortRange = 16;
  std::vector<TermId> posFence_, ospFence_;
  std::vector<std::uint64_t> dead_;
  std::size_t deadCount_ = 0;
  bool dense_ = false;  // per-id offset arrays (large indexes) or searches (small ones)
  std::vector<Triple> dSpo_, dPos_, dOsp_;
  std::unordered_map<TermId, PredicateStats> stats_;
};

/// Sorts triples in SPO order with three counting-sort passes (ids must be < `idLimit`).
void radixSortSpo(std::vector<Triple>& triples, std::size_t idLimit);

}  // namespace ontoplan::kb
