#pragma once
// How many random cases a sampling test draws: all of them in the optimised build, fewer under
// AddressSanitizer. The sanitiser looks for memory errors on the paths the cases take, which a
// fraction of them walks as well; the statistical power of the property is the optimised run's,
// which draws every case (both builds run in CI).
#include <cstddef>

namespace ontoplan::test_support {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// `full` cases in the optimised build, `sanitized` under the sanitisers.
constexpr std::size_t sampleCount(std::size_t full, std::size_t sanitized) {
  return kSanitized ? sanitized : full;
}

}  // namespace ontoplan::test_support
