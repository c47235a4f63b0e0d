#pragma once
// The relaxed planning graph's agenda: events (a fact reached, a condition met, an action's
// end due) ordered by time, then by code (internal to planner/).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace ontoplan::planner::detail {

/// A priority queue of (time, code) pairs, popped in increasing (time, code) order, as a
/// binary heap of pairs would pop them, but grouped by time: one bucket of codes per distinct
/// time, found by hashing the time, and a heap of the distinct times only. A graph evaluation
/// pushes thousands of events at a few hundred distinct times (every action of one duration
/// started together ends together), so most pushes are an append and most pops a step through
/// a sorted bucket. Where nearly every event has a time of its own (durations from distances)
/// the buckets only add hashing: a run then keeps its events in a 4-ary heap of integer keys
/// instead, chosen from the number of events per distinct time in the run before (the pop
/// order is the same either way).
class EventQueue {
 public:
  using Event = std::pair<double, std::uint32_t>;

  void clear() {
    if (events_ > 0) heapMode_ = events_ < kEventsPerTime * distinct_;
    events_ = distinct_ = 0;
    lastPopped_ = -1;
    heap_.clear();
    times_.clear();
    current_ = kNone;
    ++stamp_;
    live_ = 0;
    used_ = 0;
  }

  bool empty() const { return live_ == 0; }
  /// This run keeps its events in the 4-ary heap (the run before had few per time).
  bool heapMode() const { return heapMode_; }

  void push(double t, std::uint32_t code) {
    t += 0.0;  // -0 and +0 are one time, as they compare equal
    ++events_;
    if (heapMode_) {
      siftUp(Key{order(t), code});
      ++live_;
      return;
    }
    if (current_ != kNone && t == buckets_[current_].time) return insertCurrent(code);
    std::uint32_t b = find(t);
    if (b == kNone) b = open(t);
    buckets_[b].codes.push_back(code);
    ++live_;
  }

  /// The least event; the queue must not be empty.
  Event pop() {
    if (heapMode_) {
      const Event e{std::bit_cast<double>(unorder(heap_[0].time)), heap_[0].code};
      const Key moved = heap_.back();
      heap_.pop_back();
      if (!heap_.empty()) siftDown(moved);
      --live_;
      if (e.first != lastPopped_) ++distinct_;
      lastPopped_ = e.first;
      return e;
    }
    for (;;) {
      if (current_ != kNone) {
        Bucket& cur = buckets_[current_];
        // A time earlier than the bucket being read can only have come in while it was read:
        // it is put back, unread part kept, and the earlier one read first.
        if (!times_.empty() && times_.front().first < cur.time) {
          cur.codes.erase(cur.codes.begin(),
                          cur.codes.begin() + static_cast<std::ptrdiff_t>(cur.next));
          cur.next = 0;
          times_.emplace_back(cur.time, current_);
          std::push_heap(times_.begin(), times_.end(), std::greater<>());
          current_ = kNone;
          continue;
        }
        if (cur.next < cur.codes.size()) {
          --live_;
          return {cur.time, cur.codes[cur.next++]};
        }
        cur.done = true;
        current_ = kNone;
      }
      std::pop_heap(times_.begin(), times_.end(), std::greater<>());
      current_ = times_.back().second;
      times_.pop_back();
      auto& codes = buckets_[current_].codes;
      std::sort(codes.begin(), codes.end());
    }
  }

 private:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  /// Fewer events per distinct time than this: the next run uses the 4-ary heap.
  static constexpr std::size_t kEventsPerTime = 3;
  struct Bucket {
    double time = 0;
    std::vector<std::uint32_t> codes;
    std::size_t next = 0;  // codes before it are read
    bool done = false;
  };
  /// A heap entry: the time's bits mapped so that unsigned order is the order of the
  /// doubles, then the code (integer comparisons, 16 bytes).
  struct Key {
    std::uint64_t time;
    std::uint32_t code;
    bool operator<(const Key& o) const { return time != o.time ? time < o.time : code < o.code; }
  };
  static std::uint64_t order(double t) {
    const auto b = std::bit_cast<std::uint64_t>(t);
    return b >> 63 ? ~b : b | (std::uint64_t{1} << 63);
  }
  static std::uint64_t unorder(std::uint64_t k) {
    return k >> 63 ? k & ~(std::uint64_t{1} << 63) : ~k;
  }
  /// A 4-ary heap: half the levels of a binary one, the four children on one cache line.
  void siftUp(Key k) {
    std::size_t i = heap_.size();
    heap_.push_back(k);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(k < heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = k;
  }
  void siftDown(Key k) {
    const std::size_t n = heap_.size();
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t last = std::min(first + 4, n);
      for (std::size_t c = first + 1; c < last; ++c)
        if (heap_[c] < heap_[best]) best = c;
      if (!(heap_[best] < k)) break;
      heap_[i] = heap_[best];
      i = best;
    }
    heap_[i] = k;
  }
  struct Slot {
    std::uint64_t stamp = 0;
    std::uint32_t bucket = 0;
  };

  std::size_t slotOf(double t) const {
    return static_cast<std::size_t>((std::bit_cast<std::uint64_t>(t) * 0x9e3779b97f4a7c15ull) >>
                                    (64 - bits_));
  }

  /// The unread bucket of time t, or kNone.
  std::uint32_t find(double t) const {
    if (slots_.empty()) return kNone;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = slotOf(t);; i = (i + 1) & mask) {
      const Slot& s = slots_[i];
      if (s.stamp != stamp_) return kNone;
      const Bucket& b = buckets_[s.bucket];
      if (b.time == t && !b.done) return s.bucket;
    }
  }

  std::uint32_t open(double t) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    ++distinct_;
    const auto b = static_cast<std::uint32_t>(used_++);
    if (b == buckets_.size()) buckets_.emplace_back();
    Bucket& bucket = buckets_[b];
    bucket.time = t;
    bucket.codes.clear();
    bucket.next = 0;
    bucket.done = false;
    place(b);
    times_.emplace_back(t, b);
    std::push_heap(times_.begin(), times_.end(), std::greater<>());
    return b;
  }

  void place(std::uint32_t b) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = slotOf(buckets_[b].time);
    while (slots_[i].stamp == stamp_) i = (i + 1) & mask;
    slots_[i] = {stamp_, b};
  }

  void grow() {
    bits_ = slots_.empty() ? 8 : bits_ + 1;
    slots_.assign(std::size_t{1} << bits_, Slot{});
    ++stamp_;
    for (std::uint32_t b = 0; b < used_; ++b) place(b);
  }

  /// An event at the time of the bucket being read: in code order among its unread codes.
  void insertCurrent(std::uint32_t code) {
    Bucket& cur = buckets_[current_];
    auto from = cur.codes.begin() + static_cast<std::ptrdiff_t>(cur.next);
    cur.codes.insert(std::upper_bound(from, cur.codes.end(), code), code);
    ++live_;
  }

  bool heapMode_ = false;
  std::vector<Key> heap_;                  // the 4-ary heap, in heap mode
  std::size_t events_ = 0, distinct_ = 0;  // pushed, and distinct times, in this run
  double lastPopped_ = -1;
  std::vector<Bucket> buckets_;    // buckets_[0 .. used_) belong to this run
  std::vector<Event> times_;       // min-heap of the unread buckets' times
  std::vector<Slot> slots_;        // open addressing: time -> bucket, valid at stamp_
  std::uint32_t current_ = kNone;  // the bucket being read
  std::uint64_t stamp_ = 1;
  std::size_t live_ = 0, used_ = 0;
  unsigned bits_ = 0;
};

}  // namespace ontoplan::planner::detail
