#pragma once
// Where the team's conformance data is: ../shared/benchmarks beside the source tree (the W3C
// suites, IPC domains, VAL's verdicts, the PANDORA domains). A user's machine has none of it,
// and the tests that read it skip there.
#include <filesystem>

namespace ontoplan::test_support {

/// ../shared/benchmarks beside the source tree; it may not exist.
inline std::filesystem::path sharedBenchmarks() {
  return std::filesystem::path(ONTOPLAN_SOURCE) / ".." / "shared" / "benchmarks";
}

}  // namespace ontoplan::test_support
