// FactSet's set operations give, bit for bit, what the same operations on a vector of flags
// give, for sizes on both sides of a word boundary.
#include "../../planner/src/search_node.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ontoplan::planner::detail {
namespace {

struct Pair {
  FactSet bits;
  std::vector<char> flags;
};

Pair randomSet(std::size_t n, std::mt19937& rng, double density) {
  Pair p{FactSet(n), std::vector<char>(n, 0)};
  std::bernoulli_distribution in(density);
  for (FactId f = 0; f < n; ++f)
    if (in(rng)) {
      p.bits.set(f);
      p.flags[f] = 1;
    }
  return p;
}

void expectSame(const Pair& p) {
  bool any = false;
  for (FactId f = 0; f < p.flags.size(); ++f) {
    EXPECT_EQ(p.bits.test(f), p.flags[f] != 0) << "fact " << f;
    any = any || p.flags[f];
  }
  EXPECT_EQ(p.bits.any(), any);
}

TEST(FactSet, IntersectAndUniteAgreeWithFlags) {
  std::mt19937 rng(7);
  for (std::size_t n : {1u, 63u, 64u, 65u, 130u, 1000u})
    for (double density : {0.0, 0.02, 0.5, 1.0})
      for (int round = 0; round < 20; ++round) {
        auto a = randomSet(n, rng, density), b = randomSet(n, rng, 0.5);
        auto meet = a, join = a;
        meet.bits.intersectWith(b.bits);
        join.bits.uniteWith(b.bits);
        for (std::size_t f = 0; f < n; ++f) {
          meet.flags[f] = a.flags[f] && b.flags[f];
          join.flags[f] = a.flags[f] || b.flags[f];
        }
        expectSame(meet);
        expectSame(join);
      }
}

TEST(FactSet, AnySeesTheLastBitOfTheLastWord) {
  FactSet s(130);
  EXPECT_FALSE(s.any());
  s.set(129);
  EXPECT_TRUE(s.any());
  s.reset(129);
  EXPECT_FALSE(s.any());
  FactSet none;
  EXPECT_FALSE(none.any());
}

}  // namespace
}  // namespace ontoplan::planner::detail
