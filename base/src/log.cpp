// The log's channels over spdlog: one registry, one sink shared by every channel.
#include "ontoplan/base/log.hpp"

#include <spdlog/cfg/helpers.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

namespace ontoplan::base {

namespace {

LogLevel fromSpdlog(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::trace:
      return LogLevel::Trace;
    case spdlog::level::debug:
      return LogLevel::Debug;
    case spdlog::level::info:
      return LogLevel::Info;
    case spdlog::level::warn:
      return LogLevel::Warning;
    case spdlog::level::err:
    case spdlog::level::critical:
      return LogLevel::Error;
    default:
      return LogLevel::Off;
  }
}

spdlog::level::level_enum toSpdlog(LogLevel level) {
  switch (level) {
    case LogLevel::Trace:
      return spdlog::level::trace;
    case LogLevel::Debug:
      return spdlog::level::debug;
    case LogLevel::Info:
      return spdlog::level::info;
    case LogLevel::Warning:
      return spdlog::level::warn;
    case LogLevel::Error:
      return spdlog::level::err;
    case LogLevel::Off:
      break;
  }
  return spdlog::level::off;
}

const char* levelName(LogLevel level) {
  switch (level) {
    case LogLevel::Trace:
      return "trace";
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warning:
      return "warning";
    case LogLevel::Error:
      return "error";
    case LogLevel::Off:
      break;
  }
  return "off";
}

using SinkFunction = std::function<void(LogLevel, std::string_view, std::string_view)>;

/// Every channel writes here: to the embedding program's function, or to stderr.
class ChannelSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  void take(SinkFunction f) {
    std::lock_guard<std::mutex> lock(mutex_);
    function_ = std::move(f);
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    const LogLevel level = fromSpdlog(msg.level);
    const std::string_view channel(msg.logger_name.data(), msg.logger_name.size());
    const std::string_view text(msg.payload.data(), msg.payload.size());
    if (function_) return function_(level, channel, text);
    std::fprintf(stderr, "[%.*s] [%s] %.*s\n", static_cast<int>(channel.size()), channel.data(),
                 levelName(level), static_cast<int>(text.size()), text.data());
  }
  void flush_() override { std::fflush(stderr); }

 private:
  SinkFunction function_;
};

/// Whether every item of a level spec ("debug", "planner=trace,sim=debug") names a level.
bool validSpec(std::string_view spec) {
  if (spec.empty()) return false;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const auto comma = spec.find(',', start);
    std::string_view item =
        spec.substr(start, comma == std::string_view::npos ? spec.npos : comma - start);
    const auto eq = item.find('=');
    if (eq != std::string_view::npos) {
      if (eq == 0) return false;
      item = item.substr(eq + 1);
    }
    const std::string name(item);
    if (name != "off" && spdlog::level::from_str(name) == spdlog::level::off) return false;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return true;
}

struct Registry {
  std::mutex mutex;
  std::shared_ptr<ChannelSink> sink = std::make_shared<ChannelSink>();
  std::map<std::string, std::unique_ptr<LogChannel>> channels;

  Registry() {
    spdlog::set_level(spdlog::level::warn);
    const char* env = std::getenv("ONTOPLAN_LOG");
    if (env && *env) {
      if (validSpec(env))
        spdlog::cfg::helpers::load_levels(env);
      else
        std::fprintf(stderr,
                     "ontoplan: ONTOPLAN_LOG='%s' is not a log level spec (a level, or "
                     "channel=level, separated by commas; levels trace, debug, info, warning, "
                     "error, off): ignored\n",
                     env);
    }
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

LogChannel::LogChannel(std::string name) : name_(std::move(name)) {
  auto logger = std::make_shared<spdlog::logger>(name_, registry().sink);
  spdlog::initialize_logger(logger);  // registers it, at the level configured for its name
  logger_ = logger.get();
}

bool LogChannel::enabled(LogLevel level) const {
  return static_cast<spdlog::logger*>(logger_)->should_log(toSpdlog(level));
}

void LogChannel::write(LogLevel level, std::string_view text) const {
  auto* logger = static_cast<spdlog::logger*>(logger_);
  const auto l = toSpdlog(level);
  if (logger->should_log(l)) logger->log(l, spdlog::string_view_t(text.data(), text.size()));
}

const LogChannel& logChannel(const std::string& name) {
  auto& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto& channel = r.channels[name];
  if (!channel) channel = std::make_unique<LogChannel>(name);
  return *channel;
}

bool setLogLevels(std::string_view spec) {
  registry();
  if (!validSpec(spec)) return false;
  spdlog::cfg::helpers::load_levels(std::string(spec));
  return true;
}

void setLogSink(SinkFunction sink) {
  registry().sink->take(std::move(sink));
}

std::string formatted(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, format, again);
  va_end(again);
  return out;
}

}  // namespace ontoplan::base
