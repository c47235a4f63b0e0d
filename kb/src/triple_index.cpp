#include "ontoplan/kb/triple_index.hpp"

#include <algorithm>
#include <iterator>

#include "ontoplan/base/huge_pages.hpp"

namespace ontoplan::kb {

namespace {

struct SpoLess {
  bool operator()(const Triple& a, const Triple& b) const {
    if (a.s != b.s) return a.s < b.s;
    if (a.p != b.p) return a.p < b.p;
    return a.o < b.o;
  }
};
struct PosLess {
  bool operator()(const Triple& a, const Triple& b) const {
    if (a.p != b.p) return a.p < b.p;
    if (a.o != b.o) return a.o < b.o;
    return a.s < b.s;
  }
};
struct OspLess {
  bool operator()(const Triple& a, const Triple& b) const {
    if (a.o != b.o) return a.o < b.o;
    if (a.s != b.s) return a.s < b.s;
    return a.p < b.p;
  }
};

// Delta range for a pattern: picks the order whose prefix the bound positions form.
std::pair<const Triple*, const Triple*> deltaRange(const std::vector<Triple>& spo,
                                                   const std::vector<Triple>& pos,
                                                   const std::vector<Triple>& osp,
                                                   const TriplePattern& q) {
  bool s = q.s != kAny, p = q.p != kAny, o = q.o != kAny;
  auto span = [](const std::vector<Triple>& v, auto lo, auto hi) {
    const Triple* b = v.data();
    const Triple* e = v.data() + v.size();
    return std::pair{std::lower_bound(b, e, Triple{}, lo), std::upper_bound(b, e, Triple{}, hi)};
  };
  if (!s && !p && !o) return {spo.data(), spo.data() + spo.size()};
  if (s && (p || !o)) {  // s, sp, spo
    auto key = [&](const Triple& t) { return std::tuple{t.s, p ? t.p : 0u, o ? t.o : 0u}; };
    auto qk = std::tuple{q.s, p ? q.p : 0u, o ? q.o : 0u};
    return span(
        spo, [&](const Triple& t, const Triple&) { return key(t) < qk; },
        [&](const Triple&, const Triple& t) { return qk < key(t); });
  }
  if (p) {  // p, po
    auto key = [&](const Triple& t) { return std::tuple{t.p, o ? t.o : 0u}; };
    auto qk = std::tuple{q.p, o ? q.o : 0u};
    return span(
        pos, [&](const Triple& t, const Triple&) { return key(t) < qk; },
        [&](const Triple&, const Triple& t) { return qk < key(t); });
  }
  // o, os
  auto key = [&](const Triple& t) { return std::tuple{t.o, s ? t.s : 0u}; };
  auto qk = std::tuple{q.o, s ? q.s : 0u};
  return span(
      osp, [&](const Triple& t, const Triple&) { return key(t) < qk; },
      [&](const Triple&, const Triple& t) { return qk < key(t); });
}

// Stable counting sort of `rows` by key(row), keys < limit. Also returns the start offsets.
template <typename Key>
void countingSort(const std::vector<std::uint32_t>& in, std::vector<std::uint32_t>& out,
                  std::vector<std::uint32_t>& start, std::size_t limit, Key key) {
  base::detail::assignHuge(start, limit + 1, 0u);
  for (auto r : in) ++start[key(r) + 1];
  for (std::size_t i = 1; i <= limit; ++i) start[i] += start[i - 1];
  std::vector<std::uint32_t> next;
  base::detail::reserveHuge(next, limit);
  next.assign(start.begin(), start.end() - 1);
  base::detail::resizeHuge(out, in.size());
  for (auto r : in) out[next[key(r)]++] = r;
}

}  // namespace

void radixSortSpo(std::vector<Triple>& triples, std::size_t idLimit) {
  // Often sorted already (a closure handed over, a delta that was compacted): one linear pass.
  if (std::is_sorted(triples.begin(), triples.end(), SpoLess{})) return;
  if (triples.size() < 2048) {
    std::sort(triples.begin(), triples.end(), SpoLess{});
    return;
  }
  std::vector<Triple> tmp;
  base::detail::resizeHuge(tmp, triples.size());
  std::vector<std::uint32_t> count;
  base::detail::assignHuge(count, idLimit + 1, 0u);
  auto pass = [&](auto field) {
    std::fill(count.begin(), count.end(), 0);
    for (const auto& t : triples) ++count[field(t) + 1];
    for (std::size_t i = 1; i <= idLimit; ++i) count[i] += count[i - 1];
    for (const auto& t : triples) tmp[count[field(t)]++] = t;
    triples.swap(tmp);
  };
  pass([](const Triple& t) { return t.o; });
  pass([](const Triple& t) { return t.p; });
  pass([](const Triple& t) { return t.s; });
}

void TripleIndex::assign(std::vector<Triple> triples) {
  TermId maxId = 0;
  for (const auto& t : triples) maxId = std::max({maxId, t.s, t.p, t.o});
  radixSortSpo(triples, triples.empty() ? 1 : std::size_t(maxId) + 1);
  triples.erase(std::unique(triples.begin(), triples.end()), triples.end());
  dSpo_.clear();
  dPos_.clear();
  dOsp_.clear();
  rebuild(std::move(triples));
}

void TripleIndex::rebuild(std::vector<Triple> spoSorted) {
  spo_ = std::move(spoSorted);
  spo_.shrink_to_fit();
  dead_.clear();
  deadCount_ = 0;
  TermId maxId = 0;
  for (const auto& t : spo_) maxId = std::max({maxId, t.s, t.p, t.o});
  std::size_t limit = spo_.empty() ? 0 : std::size_t(maxId) + 1;
  auto n = static_cast<std::uint32_t>(spo_.size());
  // A small index over a large dictionary (a reasoner's delta) sorts by comparison and
  // searches instead of keeping offset arrays sized by the largest id.
  dense_ = n >= 64 && limit <= std::size_t(n) * 64;
  if (dense_)
    buildDense(limit);
  else
    buildSparse();
  pos_.shrink_to_fit();
  osp_.shrink_to_fit();
  buildFencesAndStats(limit);
}

void TripleIndex::buildDense(std::size_t limit) {
  auto n = static_cast<std::uint32_t>(spo_.size());
  base::detail::assignHuge(subjectStart_, limit + 1, 0u);
  for (const auto& t : spo_) ++subjectStart_[t.s + 1];
  for (std::size_t i = 1; i <= limit; ++i) subjectStart_[i] += subjectStart_[i - 1];

  // SPO rows stably sorted by object give OSP; OSP stably sorted by predicate gives POS.
  std::vector<std::uint32_t> rows;
  base::detail::resizeHuge(rows, n);
  for (std::uint32_t i = 0; i < n; ++i) rows[i] = i;
  countingSort(rows, osp_, objectStart_, limit, [&](std::uint32_t r) { return spo_[r].o; });
  std::vector<std::uint32_t> predicateCount;
  countingSort(osp_, pos_, predicateCount, limit, [&](std::uint32_t r) { return spo_[r].p; });
  predicateStart_.clear();
  for (std::size_t p = 0; p < limit; ++p)
    if (predicateCount[p + 1] != predicateCount[p])
      predicateStart_.emplace_back(static_cast<TermId>(p), predicateCount[p]);
  predicateStart_.emplace_back(kAny, n);
}

void TripleIndex::buildSparse() {
  auto n = static_cast<std::uint32_t>(spo_.size());
  subjectStart_.clear();
  objectStart_.clear();
  osp_.resize(n);
  pos_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) osp_[i] = pos_[i] = i;
  std::sort(osp_.begin(), osp_.end(),
            [&](std::uint32_t a, std::uint32_t b) { return OspLess{}(spo_[a], spo_[b]); });
  std::sort(pos_.begin(), pos_.end(),
            [&](std::uint32_t a, std::uint32_t b) { return PosLess{}(spo_[a], spo_[b]); });
  predicateStart_.clear();
  for (std::uint32_t i = 0; i < n; ++i)
    if (i == 0 || spo_[pos_[i]].p != spo_[pos_[i - 1]].p)
      predicateStart_.emplace_back(spo_[pos_[i]].p, i);
  predicateStart_.emplace_back(kAny, n);
}

void TripleIndex::buildFencesAndStats(std::size_t limit) {
  auto n = static_cast<std::uint32_t>(spo_.size());
  posFence_.clear();
  ospFence_.clear();
  for (std::uint32_t i = 0; i < n; i += kFence) {
    posFence_.push_back(spo_[pos_[i]].o);
    ospFence_.push_back(spo_[osp_[i]].s);
  }
  // Per-predicate statistics: distinct (s, p) pairs in SPO order give the subjects of p,
  // distinct (p, o) pairs in POS order its objects.
  std::size_t predicates = predicateStart_.size() - 1;
  std::vector<PredicateStats> perPredicate(predicates);
  std::vector<std::uint32_t> slotOfPredicate(dense_ ? limit : 0, 0);
  for (std::size_t k = 0; k < predicates; ++k) {
    if (dense_) slotOfPredicate[predicateStart_[k].first] = static_cast<std::uint32_t>(k);
    perPredicate[k].triples = predicateStart_[k + 1].second - predicateStart_[k].second;
  }
  auto slotOf = [&](TermId p) -> std::size_t {
    if (dense_) return slotOfPredicate[p];
    auto it = std::lower_bound(predicateStart_.begin(), predicateStart_.end() - 1, p,
                               [](const auto& e, TermId v) { return e.first < v; });
    return static_cast<std::size_t>(it - predicateStart_.begin());
  };
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || spo_[i].s != spo_[i - 1].s || spo_[i].p != spo_[i - 1].p)
      ++perPredicate[slotOf(spo_[i].p)].subjects;
  for (std::size_t k = 0; k < predicates; ++k)
    for (std::uint32_t i = predicateStart_[k].second; i < predicateStart_[k + 1].second; ++i)
      if (i == predicateStart_[k].second || spo_[pos_[i]].o != spo_[pos_[i - 1]].o)
        ++perPredicate[k].objects;
  stats_.clear();
  for (std::size_t k = 0; k < predicates; ++k)
    stats_.emplace(predicateStart_[k].first, perPredicate[k]);
}

TripleIndex::Range TripleIndex::subjectRows(TermId s) const {
  if (!dense_) {
    auto lo =
        std::partition_point(spo_.begin(), spo_.end(), [&](const Triple& t) { return t.s < s; });
    auto hi = std::partition_point(lo, spo_.end(), [&](const Triple& t) { return t.s <= s; });
    return {static_cast<std::uint32_t>(lo - spo_.begin()),
            static_cast<std::uint32_t>(hi - spo_.begin())};
  }
  if (std::size_t(s) + 1 >= subjectStart_.size()) return {};
  return {subjectStart_[s], subjectStart_[s + 1]};
}

TripleIndex::Range TripleIndex::objectRows(TermId o) const {
  if (!dense_) {
    auto lo = std::partition_point(osp_.begin(), osp_.end(),
                                   [&](std::uint32_t r) { return spo_[r].o < o; });
    auto hi = std::partition_point(lo, osp_.end(), [&](std::uint32_t r) { return spo_[r].o <= o; });
    return {static_cast<std::uint32_t>(lo - osp_.begin()),
            static_cast<std::uint32_t>(hi - osp_.begin())};
  }
  if (std::size_t(o) + 1 >= objectStart_.size()) return {};
  return {objectStart_[o], objectStart_[o + 1]};
}

TripleIndex::Range TripleIndex::predicateRows(TermId p) const {
  auto it = std::lower_bound(predicateStart_.begin(), predicateStart_.end(), p,
                             [](const auto& e, TermId v) { return e.first < v; });
  if (it == predicateStart_.end() || it->first != p) return {};
  return {it->second, std::next(it)->second};
}

std::ptrdiff_t TripleIndex::findBaseRow(const Triple& t) const {
  auto r = subjectRows(t.s);
  auto b = spo_.begin() + r.begin, e = spo_.begin() + r.end;
  auto it = std::lower_bound(b, e, t, SpoLess{});
  if (it == e || *it != t) return -1;
  return it - spo_.begin();
}

bool TripleIndex::contains(const Triple& t) const {
  auto row = findBaseRow(t);
  if (row >= 0 && !isDead(static_cast<std::uint32_t>(row))) return true;
  return std::binary_search(dSpo_.begin(), dSpo_.end(), t, SpoLess{});
}

template <typename Key>
std::uint32_t TripleIndex::searchPermutation(const std::vector<std::uint32_t>& perm,
                                             const std::vector<TermId>& fence, Range r, TermId v,
                                             bool upper, Key key) const {
  auto before = [&](TermId k) { return upper ? k <= v : k < v; };
  std::uint32_t lo = r.begin, hi = r.end;
  // Narrow with the fence: fence[f] is the key at position f * kFence.
  std::uint32_t f0 = (r.begin + kFence - 1) / kFence, f1 = r.end / kFence;  // fences inside
  if (f0 < f1) {
    auto b = fence.begin() + f0, e = fence.begin() + f1;
    auto it = std::partition_point(b, e, before);
    auto f = static_cast<std::uint32_t>(it - fence.begin());
    if (f > f0) lo = (f - 1) * kFence;
    if (f < f1) hi = f * kFence;
  }
  auto pb = perm.begin() + lo, pe = perm.begin() + hi;
  auto it = std::partition_point(pb, pe, [&](std::uint32_t row) { return before(key(spo_[row])); });
  return static_cast<std::uint32_t>(it - perm.begin());
}

TripleCursor TripleIndex::match(const TriplePattern& q) const {
  TripleCursor c;
  if (q.s == kNoTerm || q.p == kNoTerm || q.o == kNoTerm) return c;
  c.base_ = spo_.data();
  c.dead_ = dead_.empty() ? nullptr : dead_.data();
  bool s = q.s != kAny, p = q.p != kAny, o = q.o != kAny;
  if (!s && !p && !o) {
    c.end_ = static_cast<std::uint32_t>(spo_.size());
  } else if (s && (p || !o)) {
    auto r = subjectRows(q.s);
    c.i_ = r.begin;
    c.end_ = r.end;
    if (p) {
      auto b = spo_.begin() + r.begin, e = spo_.begin() + r.end;
      auto key = [&](const Triple& t) { return std::pair{t.p, o ? t.o : 0u}; };
      auto qk = std::pair{q.p, o ? q.o : 0u};
      auto lo = std::partition_point(b, e, [&](const Triple& t) { return key(t) < qk; });
      auto hi = std::partition_point(lo, e, [&](const Triple& t) { return !(qk < key(t)); });
      c.i_ = static_cast<std::uint32_t>(lo - spo_.begin());
      c.end_ = static_cast<std::uint32_t>(hi - spo_.begin());
    }
  } else if (auto ro = objectRows(q.o); o && ro.end - ro.begin <= kShortRange) {
    // (? p o) or (s ? o) with a rarely used object: scan its rows.
    c.perm_ = osp_.data();
    c.i_ = ro.begin;
    c.end_ = ro.end;
    c.filtered_ = p || s;
    c.filter_ = q;
  } else if (auto rs = subjectRows(q.s); s && o && rs.end - rs.begin <= kShortRange) {
    c.i_ = rs.begin;  // (s ? o) with a subject of few triples
    c.end_ = rs.end;
    c.filtered_ = true;
    c.filter_ = q;
  } else if (p) {
    auto r = predicateRows(q.p);
    c.perm_ = pos_.data();
    c.i_ = r.begin;
    c.end_ = r.end;
    if (o) {
      auto key = [](const Triple& t) { return t.o; };
      c.i_ = searchPermutation(pos_, posFence_, r, q.o, false, key);
      c.end_ = searchPermutation(pos_, posFence_, {c.i_, r.end}, q.o, true, key);
    }
  } else {
    auto r = objectRows(q.o);
    c.perm_ = osp_.data();
    c.i_ = r.begin;
    c.end_ = r.end;
    if (s) {
      auto key = [](const Triple& t) { return t.s; };
      c.i_ = searchPermutation(osp_, ospFence_, r, q.s, false, key);
      c.end_ = searchPermutation(osp_, ospFence_, {c.i_, r.end}, q.s, true, key);
    }
  }
  auto [db, de] = deltaRange(dSpo_, dPos_, dOsp_, q);
  c.delta_ = db;
  c.deltaEnd_ = de;
  return c;
}

std::size_t TripleIndex::estimate(const TriplePattern& q) const {
  auto c = match(q);
  std::size_t n = (c.end_ - c.i_) + static_cast<std::size_t>(c.deltaEnd_ - c.delta_);
  return n;
}

PredicateStats TripleIndex::predicateStats(TermId p) const {
  auto it = stats_.find(p);
  PredicateStats st = it == stats_.end() ? PredicateStats{} : it->second;
  auto [db, de] = deltaRange(dSpo_, dPos_, dOsp_, TriplePattern{kAny, p, kAny});
  std::size_t d = static_cast<std::size_t>(de - db);
  st.triples += d;
  st.subjects = std::max<std::size_t>(st.subjects, st.triples ? 1 : 0);
  st.objects = std::max<std::size_t>(st.objects, st.triples ? 1 : 0);
  return st;
}

void TripleIndex::insert(std::span<const Triple> added) {
  if (added.empty()) return;
  if (size() == 0 || (added.size() >= spo_.size() / 4 && added.size() > 4096)) {
    // A first load or a large batch: merge straight into a new base.
    rebuild(mergedBase(added));
    return;
  }
  auto mergeInto = [&](std::vector<Triple>& delta, auto less) {
    auto mid = delta.size();
    delta.insert(delta.end(), added.begin(), added.end());
    std::sort(delta.begin() + static_cast<std::ptrdiff_t>(mid), delta.end(), less);
    std::inplace_merge(delta.begin(), delta.begin() + static_cast<std::ptrdiff_t>(mid), delta.end(),
                       less);
  };
  mergeInto(dSpo_, SpoLess{});
  mergeInto(dPos_, PosLess{});
  mergeInto(dOsp_, OspLess{});
  std::size_t limit = std::max<std::size_t>(4096, spo_.size() / 16);
  if (dSpo_.size() > limit) compact();
}

std::vector<Triple> TripleIndex::mergedBase(std::span<const Triple> extra) {
  // Live base rows and the delta, in one ordered pass; then `extra` (sorted SPO) merged in.
  std::vector<Triple> merged;
  base::detail::reserveHuge(merged, size() + extra.size());
  std::size_t r = 0, d = 0;
  while (r < spo_.size() || d < dSpo_.size()) {
    if (r < spo_.size() && isDead(static_cast<std::uint32_t>(r))) {
      ++r;
      continue;
    }
    if (d == dSpo_.size() || (r < spo_.size() && SpoLess{}(spo_[r], dSpo_[d]))) {
      merged.push_back(spo_[r++]);
    } else {
      merged.push_back(dSpo_[d++]);
    }
  }
  if (!extra.empty()) {
    auto mid = merged.size();
    merged.insert(merged.end(), extra.begin(), extra.end());
    std::inplace_merge(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(mid),
                       merged.end(), SpoLess{});
  }
  for (auto* delta : {&dSpo_, &dPos_, &dOsp_}) std::vector<Triple>().swap(*delta);
  return merged;
}

void TripleIndex::erase(std::span<const Triple> removed) {
  if (removed.empty()) return;
  std::vector<Triple> fromDelta;
  for (const auto& t : removed) {
    auto row = findBaseRow(t);
    if (row >= 0 && !isDead(static_cast<std::uint32_t>(row))) {
      if (dead_.empty()) dead_.assign((spo_.size() + 63) / 64, 0);
      dead_[std::size_t(row) >> 6] |= std::uint64_t{1} << (row & 63);
      ++deadCount_;
      auto it = stats_.find(t.p);
      if (it != stats_.end() && it->second.triples > 0) --it->second.triples;
    } else {
      fromDelta.push_back(t);
    }
  }
  if (!fromDelta.empty()) {
    auto drop = [&](std::vector<Triple>& delta, auto less) {
      std::vector<Triple> gone = fromDelta;
      std::sort(gone.begin(), gone.end(), less);
      std::vector<Triple> kept;
      kept.reserve(delta.size());
      std::set_difference(delta.begin(), delta.end(), gone.begin(), gone.end(),
                          std::back_inserter(kept), less);
      delta.swap(kept);
    };
    drop(dSpo_, SpoLess{});
    drop(dPos_, PosLess{});
    drop(dOsp_, OspLess{});
  }
  if (deadCount_ > 4096 && deadCount_ > spo_.size() / 4) compact();
}

void TripleIndex::compact() {
  if (dSpo_.empty() && deadCount_ == 0) return;
  rebuild(mergedBase({}));
}

std::vector<Triple> TripleIndex::triples() const {
  std::vector<Triple> out;
  out.reserve(size());
  auto c = match({});
  Triple t;
  while (c.next(t)) out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t TripleIndex::memoryBytes() const {
  return spo_.capacity() * sizeof(Triple) + (pos_.capacity() + osp_.capacity()) * 4 +
         (posFence_.capacity() + ospFence_.capacity()) * 4 +
         (subjectStart_.capacity() + objectStart_.capacity()) * 4 +
         predicateStart_.capacity() * sizeof(predicateStart_[0]) + dead_.capacity() * 8 +
         (dSpo_.capacity() + dPos_.capacity() + dOsp_.capacity()) * sizeof(Triple) +
         stats_.size() * (sizeof(PredicateStats) + 32);
}

}  // namespace ontoplan::kb
