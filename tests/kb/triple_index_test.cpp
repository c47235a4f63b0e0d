// Every pattern shape against a brute-force scan, on random data with inserts, erases and
// compactions.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "ontoplan/kb/triple_index.hpp"

using namespace ontoplan::kb;

namespace {

std::vector<Triple> scan(const std::set<Triple>& all, const TriplePattern& q) {
  std::vector<Triple> out;
  for (const auto& t : all)
    if (q.matches(t)) out.push_back(t);
  return out;
}

std::vector<Triple> lookup(const TripleIndex& index, const TriplePattern& q) {
  std::vector<Triple> out;
  auto c = index.match(q);
  Triple t;
  while (c.next(t)) out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

Triple randomTriple(std::mt19937& rng, TermId ids) {
  // Few predicates, as in real data.
  return {static_cast<TermId>(rng() % ids), static_cast<TermId>(rng() % 7),
          static_cast<TermId>(rng() % ids)};
}

void checkAllShapes(const TripleIndex& index, const std::set<Triple>& truth, std::mt19937& rng,
                    TermId ids, int probes) {
  ASSERT_EQ(index.size(), truth.size());
  for (int k = 0; k < probes; ++k) {
    Triple t = randomTriple(rng, ids + 3);  // sometimes ids the index never saw
    if (!truth.empty() && rng() % 2) {
      auto it = truth.begin();
      std::advance(it, static_cast<long>(rng() % truth.size()));
      t = *it;
    }
    for (int shape = 0; shape < 8; ++shape) {
      TriplePattern q{shape & 1 ? t.s : kAny, shape & 2 ? t.p : kAny, shape & 4 ? t.o : kAny};
      if (shape == 0 && k > 2) continue;  // the full scan is slow; a few suffice
      ASSERT_EQ(lookup(index, q), scan(truth, q)) << "shape " << shape << " k " << k;
      EXPECT_GE(index.estimate(q), scan(truth, q).size());
    }
    EXPECT_EQ(index.contains(t), truth.count(t) == 1);
  }
}

}  // namespace

TEST(TripleIndex, EmptyIndexMatchesNothing) {
  TripleIndex index;
  EXPECT_EQ(index.size(), 0u);
  EXPECT_TRUE(lookup(index, {}).empty());
  EXPECT_TRUE(lookup(index, {1, 2, 3}).empty());
  EXPECT_FALSE(index.contains({0, 0, 0}));
}

TEST(TripleIndex, UnknownConstantMatchesNothing) {
  TripleIndex index;
  index.assign({{1, 2, 3}});
  EXPECT_TRUE(lookup(index, {kNoTerm, kAny, kAny}).empty());
  EXPECT_EQ(lookup(index, {1, kAny, kAny}).size(), 1u);
}

TEST(TripleIndex, AssignSortsAndDeduplicates) {
  std::mt19937 rng(7);
  std::vector<Triple> data;
  std::set<Triple> truth;
  for (int i = 0; i < 20000; ++i) {
    auto t = randomTriple(rng, 300);
    data.push_back(t);
    data.push_back(t);
    truth.insert(t);
  }
  TripleIndex index;
  index.assign(data);
  checkAllShapes(index, truth, rng, 300, 300);
}

TEST(TripleIndex, RandomUpdatesMatchBruteForce) {
  std::mt19937 rng(42);
  const TermId ids = 60;
  TripleIndex index;
  std::set<Triple> truth;
  for (int round = 0; round < 24; ++round) {
    // Batches of different sizes exercise the delta, the large-batch path and compaction.
    int adds = round % 5 == 0 ? 6000 : static_cast<int>(rng() % 400) + 1;
    std::set<Triple> fresh;
    for (int i = 0; i < adds; ++i) {
      auto t = randomTriple(rng, ids);
      if (!truth.count(t)) fresh.insert(t);
    }
    std::vector<Triple> batch(fresh.begin(), fresh.end());
    index.insert(batch);
    truth.insert(fresh.begin(), fresh.end());

    int removes =
        round % 7 == 3 ? static_cast<int>(truth.size() / 2) : static_cast<int>(rng() % 300);
    std::set<Triple> gone;
    for (int i = 0; i < removes && !truth.empty(); ++i) {
      auto it = truth.begin();
      std::advance(it, static_cast<long>(rng() % truth.size()));
      gone.insert(*it);
    }
    std::vector<Triple> rem(gone.begin(), gone.end());
    index.erase(rem);
    for (const auto& t : gone) truth.erase(t);
    checkAllShapes(index, truth, rng, ids, 40);
    if (round % 6 == 5) {
      index.compact();
      checkAllShapes(index, truth, rng, ids, 20);
    }
  }
}

TEST(TripleIndex, SparseDataScansShortRanges) {
  // Many ids, few triples each: bound subjects and objects take the short-range scan.
  std::mt19937 rng(9);
  TripleIndex index;
  std::set<Triple> truth;
  std::vector<Triple> data;
  for (int i = 0; i < 6000; ++i) {
    auto t = randomTriple(rng, 4000);
    if (truth.insert(t).second) data.push_back(t);
  }
  index.assign(data);
  checkAllShapes(index, truth, rng, 4000, 400);
  std::vector<Triple> gone(truth.begin(), std::next(truth.begin(), 500));
  index.erase(gone);
  for (const auto& t : gone) truth.erase(t);
  checkAllShapes(index, truth, rng, 4000, 400);
}

TEST(TripleIndex, PredicateStatsCountDistinctSubjectsAndObjects) {
  TripleIndex index;
  index.assign({{1, 9, 2}, {1, 9, 3}, {4, 9, 3}, {5, 8, 5}});
  auto st = index.predicateStats(9);
  EXPECT_EQ(st.triples, 3u);
  EXPECT_EQ(st.subjects, 2u);
  EXPECT_EQ(st.objects, 2u);
  EXPECT_EQ(index.predicateStats(7).triples, 0u);
}

TEST(TripleIndex, RadixSortEqualsStdSort) {
  std::mt19937 rng(3);
  std::vector<Triple> v;
  for (int i = 0; i < 10000; ++i) v.push_back(randomTriple(rng, 5000));
  auto expected = v;
  std::sort(expected.begin(), expected.end());
  radixSortSpo(v, 5000);
  EXPECT_EQ(v, expected);
}
