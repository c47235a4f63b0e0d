// The relaxed planning graph's event queue pops what a binary heap of (time, code) pairs pops,
// in the same order, under the push patterns the graph makes and under arbitrary ones.
#include "../../planner/src/event_queue.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <random>
#include <set>

namespace ontoplan::planner::detail {
namespace {

using Event = EventQueue::Event;
using Heap = std::priority_queue<Event, std::vector<Event>, std::greater<>>;

// Runs one random session on both queues: pushes at times drawn from a few durations after the
// last popped time (as the graph pushes), now and then at the popped time itself or before it,
// with codes distinct per time (the graph never pushes one code twice at one time). With
// `spread`, times are scattered so that nearly each has its own, as on distance-based
// durations: the queue's next run then keeps its 4-ary heap.
void compareOnce(EventQueue& queue, std::mt19937& rng, bool earlierPushes, bool spread) {
  queue.clear();
  Heap heap;
  std::set<Event> pushed;
  const double durations[] = {0.001, 1.0, 2.5, 0.001 + 1.0, 7.25, 1e7};
  std::uniform_int_distribution<int> pick(0, 5), codeOf(0, 400), kind(0, 19), burst(0, 8);
  std::uniform_real_distribution<double> jitter(0, 1);
  double now = 0;
  auto push = [&](double t) {
    if (spread) t += jitter(rng);
    std::uint32_t code = static_cast<std::uint32_t>(codeOf(rng));
    if (!pushed.insert({t, code}).second) return;
    queue.push(t, code);
    heap.emplace(t, code);
  };
  for (int i = 0; i < 40; ++i) push(durations[pick(rng)] * (i % 3));
  for (int step = 0; step < 3000 && !heap.empty(); ++step) {
    ASSERT_FALSE(queue.empty());
    const Event want = heap.top();
    heap.pop();
    const Event got = queue.pop();
    ASSERT_EQ(got, want) << "at step " << step;
    now = got.first;
    for (int k = burst(rng); k > 0; --k) {
      const int what = kind(rng);
      if (what == 0)
        push(now);  // at the time being read: in code order among its unread codes
      else if (what == 1 && earlierPushes)
        push(now / 2);  // before it
      else
        push(now + durations[pick(rng)]);
    }
  }
  while (!heap.empty()) {
    ASSERT_EQ(queue.pop(), heap.top());
    heap.pop();
  }
  EXPECT_TRUE(queue.empty());
}

TEST(EventQueue, PopsInTheOrderOfABinaryHeapOfPairs) {
  std::mt19937 rng(20261223);
  EventQueue queue;
  for (int run = 0; run < 80; ++run) compareOnce(queue, rng, false, false);
  EXPECT_FALSE(queue.heapMode());
}

TEST(EventQueue, AnEarlierTimePushedWhileABucketIsReadComesFirst) {
  std::mt19937 rng(7);
  EventQueue queue;
  for (int run = 0; run < 80; ++run) compareOnce(queue, rng, true, false);
}

TEST(EventQueue, SwitchesToTheHeapWhereTimesAreDistinctAndBackAgain) {
  std::mt19937 rng(11);
  EventQueue queue;
  // Runs alternate in pairs: two spread (the second then runs in heap mode), two grouped.
  bool sawHeap = false, sawBuckets = false;
  for (int run = 0; run < 80; ++run) {
    const bool spread = run % 4 < 2;
    compareOnce(queue, rng, run % 3 == 0, spread);
    if (run > 0) (queue.heapMode() ? sawHeap : sawBuckets) = true;
    if (HasFatalFailure()) return;
  }
  EXPECT_TRUE(sawHeap);
  EXPECT_TRUE(sawBuckets);
}

TEST(EventQueue, ClearForgetsEverythingAndNegativeZeroIsZero) {
  EventQueue queue;
  queue.push(1.0, 5);
  queue.push(2.0, 1);
  queue.clear();
  EXPECT_TRUE(queue.empty());
  queue.push(0.0, 9);
  queue.push(-0.0, 3);
  queue.push(0.0, 4);
  EXPECT_EQ(queue.pop(), Event(0.0, 3));
  EXPECT_EQ(queue.pop(), Event(0.0, 4));
  EXPECT_EQ(queue.pop(), Event(0.0, 9));
  EXPECT_TRUE(queue.empty());
}

TEST(EventQueue, ManyDistinctTimesGrowTheTable) {
  EventQueue queue;
  Heap heap;
  for (std::uint32_t i = 0; i < 5000; ++i) {
    const double t = static_cast<double>((i * 7919u) % 3001u) * 0.5;
    queue.push(t, i);
    heap.emplace(t, i);
  }
  while (!heap.empty()) {
    ASSERT_EQ(queue.pop(), heap.top());
    heap.pop();
  }
  EXPECT_TRUE(queue.empty());
}

}  // namespace
}  // namespace ontoplan::planner::detail
