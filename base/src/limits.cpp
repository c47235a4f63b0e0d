// The parsers' process-wide limits.
#include "ontoplan/base/limits.hpp"

#include <atomic>

namespace ontoplan::base {
namespace {
std::atomic<std::size_t> nestingLimit{kDefaultMaxNesting};
}

std::size_t maxNesting() {
  return nestingLimit.load(std::memory_order_relaxed);
}
void setMaxNesting(std::size_t depth) {
  nestingLimit.store(depth, std::memory_order_relaxed);
}

}  // namespace ontoplan::base
