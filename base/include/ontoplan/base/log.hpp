#pragma once
// One log for every library: named channels with levels, behind spdlog (which no header of
// ontoplan includes, so that the cost of its headers stays in one translation unit).
#include <functional>
#include <string>
#include <string_view>

namespace ontoplan::base {

/// How much a log line matters, from the finest trace to errors.
enum class LogLevel { Trace, Debug, Info, Warning, Error, Off };

/// A named channel of the log ("planner", "sim", ...). Lines below its level cost one
/// comparison: ask enabled() before building an expensive one.
class LogChannel {
 public:
  explicit LogChannel(std::string name);
  bool enabled(LogLevel level) const;
  void write(LogLevel level, std::string_view text) const;
  void trace(std::string_view text) const { write(LogLevel::Trace, text); }
  void debug(std::string_view text) const { write(LogLevel::Debug, text); }
  void info(std::string_view text) const { write(LogLevel::Info, text); }
  void warning(std::string_view text) const { write(LogLevel::Warning, text); }
  void error(std::string_view text) const { write(LogLevel::Error, text); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  void* logger_;  // the spdlog logger, owned by spdlog's registry
};

/// The channel of that name, made on first use at the level the configuration gives it.
const LogChannel& logChannel(const std::string& name);

/// Sets levels from text as spdlog writes them: "debug" for every channel,
/// "planner=trace,sim=debug" per channel, or both ("warn,planner=debug"). Channels start at
/// `warning`, or at what the environment variable ONTOPLAN_LOG says (read on first use).
/// Returns false (and changes nothing) when the text names no level.
bool setLogLevels(std::string_view spec);

/// Where log lines go: by default stderr as "[channel] [level] text"; an embedding program may
/// take them instead (its function is called under a lock, one line at a time). An empty
/// function restores stderr.
void setLogSink(
    std::function<void(LogLevel, std::string_view channel, std::string_view text)> sink);

/// printf into a string, for log lines.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace ontoplan::base
