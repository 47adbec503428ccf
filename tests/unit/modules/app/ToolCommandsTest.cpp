// The tools' numeric flags are refused by their validators (CliChecks.h) while the command line is
// parsed, naming the flag and a readable range.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "modules/app/Command.h"

namespace splkit {
namespace {

// CLI11's message for `args` (the program name first), or "" when they parse.
std::string toolParseError(std::unique_ptr<Command> command, std::vector<std::string> args) {
  CLI::App app("splkit");
  command->add(app);
  std::vector<const char*> argv;
  argv.push_back("splkit");
  for (const auto& a : args)
    argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(ToolCommands, RenderFlagsAreRangeChecked) {
  EXPECT_EQ(toolParseError(renderCommand(), {"render", "x.png", "--seed", "-1"}),
            "--seed: '-1' is negative (0..2^64-1)");
  EXPECT_EQ(toolParseError(renderCommand(), {"render", "x.png", "--noise", "inf"}),
            "--noise: 'inf' is not a finite number");
  EXPECT_EQ(toolParseError(renderCommand(), {"render", "x.png", "--robot", "1e9,0,0"}),
            "--robot: 1e+09 is out of range -10..10");
  EXPECT_EQ(toolParseError(renderCommand(), {"render", "x.png", "--ball", "0,nan"}),
            "--ball: 'nan' is not a finite number");
  EXPECT_EQ(toolParseError(renderCommand(), {"render", "x.png", "--colour-temperature", "1e6"}),
            "--colour-temperature: 1e+06 is out of range 2000..12000 K");
  EXPECT_EQ(toolParseError(renderCommand(), {"render", "x.png", "--robot", "-2,0.5,3.1", "--ball", "1,0",
                                             "--seed", "18446744073709551615", "--blur", "0.5"}),
            "");
}

TEST(ToolCommands, VisionFlagsAreRangeChecked) {
  EXPECT_EQ(toolParseError(visionCommand(), {"vision", "x.png", "--head-yaw", "nan"}),
            "--head-yaw: 'nan' is not a finite number");
  EXPECT_EQ(toolParseError(visionCommand(), {"vision", "x.png", "--torso-roll", "4"}),
            "--torso-roll: 4 is out of range -1.5708..1.5708 rad");
  EXPECT_EQ(toolParseError(visionCommand(), {"vision", "x.png", "--fov", "1e9,20"}),
            "--fov: 1e+09 is out of range 10..170 degrees");
  EXPECT_EQ(toolParseError(visionCommand(), {"vision", "x.png", "--head-pitch", "0.3", "--fov", "61,48"}),
            "");
}

}  // namespace
}  // namespace splkit
