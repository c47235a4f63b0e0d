#include "ontoplan/base/memory.hpp"

#include <cstdio>

#include <unistd.h>

namespace ontoplan::base {

std::size_t residentBytes() {
  std::size_t bytes = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    unsigned long pages = 0, resident = 0;
    if (std::fscanf(f, "%lu %lu", &pages, &resident) == 2)
      bytes = resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    std::fclose(f);
  }
  return bytes;
}

std::size_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(size)
                               : 0;
}

std::size_t defaultMemoryLimitMB() {
  const std::size_t physical = physicalMemoryBytes();
  return physical == 0 ? 4096 : physical / 2 / (1024 * 1024);
}

}  // namespace ontoplan::base
