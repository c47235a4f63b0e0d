// The log: channels at their own levels, lines to the embedding program's sink, level specs
// checked before anything changes.
#include "ontoplan/base/log.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ontoplan::base {
namespace {

struct Captured {
  LogLevel level;
  std::string channel, text;
};

/// Takes the log's lines for one test, and puts stderr and the default levels back after.
class LogCapture {
 public:
  LogCapture() {
    setLogSink([this](LogLevel level, std::string_view channel, std::string_view text) {
      lines.push_back({level, std::string(channel), std::string(text)});
    });
  }
  ~LogCapture() {
    setLogSink({});
    setLogLevels("warning");
  }
  std::vector<Captured> lines;
};

TEST(Log, ChannelsWriteAtTheirOwnLevels) {
  LogCapture capture;
  const auto& planner = logChannel("test-planner");
  const auto& sim = logChannel("test-sim");
  EXPECT_EQ(&planner, &logChannel("test-planner"));  // one channel per name
  ASSERT_TRUE(setLogLevels("warning"));
  planner.debug("hidden");
  planner.warning("shown");
  EXPECT_FALSE(planner.enabled(LogLevel::Info));
  ASSERT_TRUE(setLogLevels("error,test-planner=debug"));
  EXPECT_TRUE(planner.enabled(LogLevel::Debug));
  EXPECT_FALSE(planner.enabled(LogLevel::Trace));
  EXPECT_FALSE(sim.enabled(LogLevel::Warning));
  planner.debug(formatted("h %g, depth %u", 2.5, 7u));
  planner.trace("too fine");
  sim.warning("below error");
  sim.error("an error");
  ASSERT_EQ(capture.lines.size(), 3u);
  EXPECT_EQ(capture.lines[0].text, "shown");
  EXPECT_EQ(capture.lines[0].level, LogLevel::Warning);
  EXPECT_EQ(capture.lines[1].channel, "test-planner");
  EXPECT_EQ(capture.lines[1].text, "h 2.5, depth 7");
  EXPECT_EQ(capture.lines[1].level, LogLevel::Debug);
  EXPECT_EQ(capture.lines[2].channel, "test-sim");
  EXPECT_EQ(capture.lines[2].level, LogLevel::Error);
  // A channel made after the levels were set takes the level given for its name.
  ASSERT_TRUE(setLogLevels("off,test-later=trace"));
  EXPECT_TRUE(logChannel("test-later").enabled(LogLevel::Trace));
  EXPECT_FALSE(planner.enabled(LogLevel::Error));
}

TEST(Log, ASpecThatNamesNoLevelChangesNothing) {
  LogCapture capture;
  ASSERT_TRUE(setLogLevels("test-spec=debug"));
  for (const char* bad : {"", "loud", "test-spec=loud", "=debug", "debug,test-spec=", "info,,x"})
    EXPECT_FALSE(setLogLevels(bad)) << bad;
  EXPECT_TRUE(logChannel("test-spec").enabled(LogLevel::Debug));
  EXPECT_FALSE(logChannel("test-spec").enabled(LogLevel::Trace));
}

TEST(Log, FormattedWritesAnyLength) {
  const std::string long_(5000, 'x');
  EXPECT_EQ(formatted("%s|%d", long_.c_str(), 42), long_ + "|42");
  EXPECT_EQ(formatted("none"), "none");
}

}  // namespace
}  // namespace ontoplan::base
