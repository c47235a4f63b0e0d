#pragma once
// What the process holds in memory, and what the machine has: the memory limits of reasoning
// and planning are checked against these.
#include <cstddef>

namespace ontoplan::base {

/// The process's resident memory in bytes (Linux: /proc/self/statm), or 0 where unknown.
std::size_t residentBytes();
/// The machine's physical memory in bytes, or 0 where unknown.
std::size_t physicalMemoryBytes();
/// A memory limit that fits the machine: half its physical memory (4 GiB where unknown), in MB.
std::size_t defaultMemoryLimitMB();

}  // namespace ontoplan::base
