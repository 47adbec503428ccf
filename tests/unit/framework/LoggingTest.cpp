#include "framework/Logging.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <algorithm>
#include <sstream>

#include "framework/ExecutionContext.h"

using namespace splkit;

TEST(Logging, EveryLineNamesItsThreadAndModule) {
  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  addLogSink(sink);
  const auto level = log().level();
  setLogLevel(spdlog::level::info);
  {
    ExecutionContext ctx;
    ctx.threadName = "action";
    ctx.moduleName = "PoseMotion";
    ScopedContext scope(ctx);
    log().info("hello {}", 42);
  }
  log().info("outside");
  setLogLevel(level);
  auto& sinks = log().sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), sink), sinks.end());
  const std::string text = captured.str();
  EXPECT_NE(text.find("[action/PoseMotion] hello 42"), std::string::npos) << text;
  EXPECT_NE(text.find("[main] outside"), std::string::npos) << text;
}

TEST(Logging, LevelNamesAreParsedStrictly) {
  spdlog::level::level_enum l = spdlog::level::info;
  EXPECT_TRUE(parseLogLevel("warn", l));
  EXPECT_EQ(l, spdlog::level::warn);
  EXPECT_TRUE(parseLogLevel("off", l));
  EXPECT_FALSE(parseLogLevel("loud", l));
}
