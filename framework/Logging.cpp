#include "framework/Logging.h"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <cstdlib>

#include "framework/ExecutionContext.h"

namespace splkit {

namespace {

class OriginFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg&, const std::tm&, spdlog::memory_buf_t& dest) override {
    const ExecutionContext& ctx = currentContext();
    std::string origin = ctx.threadName;
    if (ctx.moduleName != nullptr && ctx.moduleName[0] != '\0') {
      origin += '/';
      origin += ctx.moduleName;
    }
    dest.append(origin.data(), origin.data() + origin.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<OriginFlag>(); }
};

std::unique_ptr<spdlog::formatter> makeFormatter() {
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<OriginFlag>('*').set_pattern("%H:%M:%S.%e %^%l%$ [%*] %v");
  return formatter;
}

std::shared_ptr<spdlog::logger> makeLogger() {
  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>("splkit", sink);
  logger->set_formatter(makeFormatter());
  spdlog::level::level_enum level = spdlog::level::info;
  if (const char* env = std::getenv("SPLKIT_LOG_LEVEL")) parseLogLevel(env, level);
  logger->set_level(level);
  return logger;
}

}  // namespace

bool parseLogLevel(const std::string& name, spdlog::level::level_enum& level) {
  const auto parsed = spdlog::level::from_str(name);
  // from_str answers "off" for anything it does not know; only accept "off" when it was asked for.
  if (parsed == spdlog::level::off && name != "off") return false;
  level = parsed;
  return true;
}

spdlog::logger& log() {
  static std::shared_ptr<spdlog::logger> logger = makeLogger();
  return *logger;
}

void setLogLevel(spdlog::level::level_enum level) {
  log().set_level(level);
}

}  // namespace splkit

namespace splkit {

void addLogSink(const spdlog::sink_ptr& sink) {
  sink->set_formatter(makeFormatter());
  log().sinks().push_back(sink);
}

}  // namespace splkit
