#pragma once
// Transparent huge pages for big arrays (the store's indexes, the PDDL reader's node and init
// arrays).
//
// Loading a million triples touches some 100 MB of fresh memory; with 4 KiB pages the page
// faults and TLB misses cost as much as the parsing (measured: 1.07 s vs 0.65 s per 1M
// triples); on this VM class a first touch costs some 8 us per 4 KiB page, so a 37 MB PDDL
// problem spent 0.5 of its 1.1 s parse in page faults. Debian's default THP mode is "madvise",
// so large buffers are advised explicitly.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <iterator>

namespace ontoplan::base::detail {

inline void adviseHugePages(const void* data, std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  if (bytes < 2 * kHuge) return;
  auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

/// reserve() that advises huge pages for the new block before it is first touched.
template <typename Container>
void reserveHuge(Container& c, std::size_t n) {
  if (n <= c.capacity()) return;
  Container fresh;
  fresh.reserve(n);
  adviseHugePages(fresh.data(), n * sizeof(*fresh.data()));
  fresh.insert(fresh.end(), std::make_move_iterator(c.begin()), std::make_move_iterator(c.end()));
  c.swap(fresh);
}

/// resize() with huge pages for a large new block.
template <typename Container>
void resizeHuge(Container& c, std::size_t n) {
  reserveHuge(c, n);
  c.resize(n);
}

/// assign(n, value) with huge pages for a large new block.
template <typename Container, typename T>
void assignHuge(Container& c, std::size_t n, const T& value) {
  c.clear();
  reserveHuge(c, n);
  c.assign(n, value);
}

}  // namespace ontoplan::base::detail
