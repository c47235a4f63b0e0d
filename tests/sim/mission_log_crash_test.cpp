// A real kill -9 of a process writing the mission log, many times: after each reopen every
// acknowledged event is there, in order, whole, and nothing else.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "../../sim/src/mission_log.hpp"
#include "ontoplan/sim/mission_log.hpp"

namespace ontoplan::sim {
namespace {

TEST(MissionLog, KilledWriterLosesNoEventAndLeavesNoPartialOne) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "crash_mission.db";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  std::mt19937 rng(11);
  long acknowledged = 0;
  for (int round = 0; round < 12; ++round) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::dup2(fds[1], 1);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execl(ONTOPLAN_LOG_CRASH_WRITER, ONTOPLAN_LOG_CRASH_WRITER, path.c_str(), nullptr);
      ::_exit(127);
    }
    ::close(fds[1]);
    FILE* in = ::fdopen(fds[0], "r");
    const int wanted = 1 + static_cast<int>(rng() % 20);
    char line[64];
    for (int i = 0; i < wanted && std::fgets(line, sizeof line, in); ++i)
      acknowledged = std::max(acknowledged, std::stol(line));
    ::usleep(static_cast<useconds_t>(rng() % 3000));  // usually in the middle of a write
    ::kill(pid, SIGKILL);
    while (std::fgets(line, sizeof line, in))
      acknowledged = std::max(acknowledged, std::stol(line));
    std::fclose(in);
    int status = 0;
    ::waitpid(pid, &status, 0);

    // The writer restarts numbering at 1 each round: the log holds every round's events.
    const auto events = readMissionLog(path.string());
    ASSERT_FALSE(events.empty()) << "round " << round;
    long expected = 0;  // the number the next event of this round should carry
    long seen = 0;
    for (const auto& e : events) {
      const long n = static_cast<long>(e.time);
      if (n == 1) expected = 1;  // a new round
      ASSERT_EQ(n, expected) << "round " << round << ": an event is missing or out of order";
      std::string whole;
      for (int k = 0; k < 200; ++k) whole += std::to_string(n) + " ";
      ASSERT_EQ(e.detail, whole) << "round " << round << ": event " << n << " is torn";
      ++expected;
      seen = n;
    }
    ASSERT_GE(seen, acknowledged) << "round " << round << ": an acknowledged event was lost";
    ASSERT_LE(seen, acknowledged + 1) << "round " << round;
    acknowledged = 0;
  }
}

TEST(MissionLog, ALogFileHoldsOneMission) {
  const auto path = (std::filesystem::path(::testing::TempDir()) / "one_mission.db").string();
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  {
    detail::MissionLog first(path);
    first.event(1, "ping", "auv0", "first mission");
    first.event(2, "end", "", "first mission");
  }
  {
    detail::MissionLog second(path);
    second.event(5, "ping", "auv1", "second mission");
  }
  const auto events = readMissionLog(path);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].detail, "second mission");
  EXPECT_EQ(events[0].vehicle, "auv1");
}

}  // namespace
}  // namespace ontoplan::sim
