// Writes mission-log events until killed: event n has time n and a detail of n repeated 200
// times (so that a torn write would show). After each event it prints n, so a test knows what
// the log acknowledged.
#include <cstdio>
#include <string>

#include "../../sim/src/mission_log.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: log_crash_writer LOG\n");
    return 2;
  }
  ontoplan::sim::detail::MissionLog log(argv[1]);
  for (long n = 1;; ++n) {
    std::string detail;
    for (int k = 0; k < 200; ++k) detail += std::to_string(n) + " ";
    log.event(static_cast<double>(n), "ping", "auv0", detail);
    std::printf("%ld\n", n);
    std::fflush(stdout);
  }
}
