#include "modules/app/CommandLine.h"

#include <gtest/gtest.h>
#include <yaml-cpp/exceptions.h>

#include <new>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "modules/app/CliChecks.h"

namespace splkit {
namespace {

struct CliResult {
  int code = -1;
  std::string out, err;
};

// The program's command line with these arguments (after "splkit"); only parsing runs for bad ones.
CliResult cliRun(std::vector<const char*> args) {
  args.insert(args.begin(), "splkit");
  std::ostringstream out, err;
  CliResult r;
  r.code = runCommandLine(static_cast<int>(args.size()), args.data(), out, err, "1.2.3");
  r.out = out.str();
  r.err = err.str();
  return r;
}

void expectCliError(std::vector<const char*> args, const std::string& message) {
  const CliResult r = cliRun(std::move(args));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, message + "\n");
}

TEST(CommandLine, UnknownSubcommandIsNamedWithTheLegalOnes) {
  expectCliError(
      {"frob"},
      "splkit: unknown subcommand 'frob' (subcommands: sim, scenarios, modules, bench, vision, render, "
      "gc, ahp, train-ball)");
  expectCliError({},
                 "splkit: a subcommand is required (subcommands: sim, scenarios, modules, bench, vision, "
                 "render, gc, ahp, train-ball)");
  expectCliError({"gc", "frob"}, "splkit gc: unknown subcommand 'frob' (subcommands: decode)");
  expectCliError({"--frob"}, "splkit: unknown flag '--frob' (see splkit --help)");
}

TEST(CommandLine, UnknownFlagAndArgumentNameTheSubcommand) {
  expectCliError({"sim", "--frob"}, "splkit sim: unknown flag '--frob' (see splkit sim --help)");
  expectCliError({"sim", "extra"}, "splkit sim: unexpected argument 'extra' (see splkit sim --help)");
  expectCliError({"sim", "a", "b"}, "splkit sim: unexpected argument 'a' and 1 more (see splkit sim --help)");
}

TEST(CommandLine, BadValuesNameTheFlagAndTheBound) {
  expectCliError({"sim", "--duration", "1e12"},
                 "splkit sim: --duration: 1e+12 is out of range 0.001..604800 s");
  expectCliError({"sim", "--duration", "nan"}, "splkit sim: --duration: 'nan' is not a finite number");
  expectCliError({"sim", "--duration"}, "splkit sim: --duration: needs a value (see splkit sim --help)");
  expectCliError({"sim", "--seed", "-1"}, "splkit sim: --seed: '-1' is negative (0..2^64-1)");
  expectCliError({"sim", "--physics-threads", "65"},
                 "splkit sim: --physics-threads: 65 is out of range 1..64");
  expectCliError({"sim", "--fidelity", "fast"},
                 "splkit sim: --fidelity: 'fast' is not one of dynamic, kinematic");
  expectCliError({"sim", "--out", ""}, "splkit sim: --out: an empty path");
  expectCliError(
      {"bench", "memory", "--json", "/nonexistent/splkit/b.json"},
      "splkit bench: --json /nonexistent/splkit/b.json: no folder /nonexistent/splkit to write it in");
  expectCliError({"bench", "sim", "--seconds", "nan"},
                 "splkit bench: --seconds: 'nan' is not a finite number");
  expectCliError(
      {"bench", "vision", "--settings", "nominal,foo"},
      "splkit bench: --settings: 'foo' is not one of nominal, noisiest, darkest, bright, warm_3000K, "
      "cool_8000K, blurred");
  expectCliError(
      {"bench", "frob"},
      "splkit bench: NAME: 'frob' is not one of memory, controller, sim, teamcomm, allocation, walk, "
      "kick, vision, lola, localisation");
  expectCliError({"gc", "decode", "--version", "abc", "x"},
                 "splkit gc decode: --version: 'abc' is not a whole number (0..255)");
}

TEST(CommandLine, MissingArgumentIsNamed) {
  expectCliError(
      {"bench"},
      "splkit bench: missing argument NAME (memory | controller | sim | teamcomm | allocation | walk | "
      "kick | vision | lola | localisation)");
  const CliResult r = cliRun({"gc", "decode"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("splkit gc decode: missing argument FILE (", 0), 0u) << r.err;
}

TEST(CommandLine, LogLevelAndConfigProblemsAreCommandLineErrors) {
  const CliResult level = cliRun({"--log-level", "bogus", "scenarios"});
  EXPECT_EQ(level.code, 2);
  EXPECT_EQ(
      level.err,
      "splkit scenarios: --log-level: 'bogus' is not a level (trace, debug, info, warn, error, critical or "
      "off)\n");
  expectCliError({"--config", "/nonexistent/splkit-config", "scenarios"},
                 "splkit scenarios: --config /nonexistent/splkit-config: no such folder");
  expectCliError({"--config", "/proc/self/status", "scenarios"},
                 "splkit scenarios: --config /proc/self/status: not a folder");
  expectCliError(
      {"--config", "/", "scenarios"},
      "splkit scenarios: --config /: not a configuration folder (no threads.yaml, modules.yaml, robots/, "
      "scenarios/)");
}

TEST(CommandLine, AnEmptyLogLevelAndAFlagWithAValueAreRefused) {
  const CliResult empty = cliRun({"--log-level", "", "scenarios"});
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.err.find("--log-level: '' is not a level"), std::string::npos) << empty.err;
  expectCliError({"sim", "--quiet=7"}, "splkit sim: --quiet: a flag takes no value (see splkit sim --help)");
  expectCliError({"sim", "--realtime=no"},
                 "splkit sim: --realtime: a flag takes no value (see splkit sim --help)");
}

TEST(CommandLine, UnknownModuleListsTheKnownOnes) {
  const CliResult r = cliRun({"modules", "frob"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("splkit modules: unknown module 'frob' (modules: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("MotionScript"), std::string::npos) << r.err;
}

TEST(CommandLine, HelpAndVersionExitZero) {
  const CliResult help = cliRun({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("SUBCOMMAND"), std::string::npos);
  EXPECT_EQ(help.err, "");
  const CliResult simHelp = cliRun({"sim", "--help"});
  EXPECT_EQ(simHelp.code, 0);
  EXPECT_NE(simHelp.out.find("--duration"), std::string::npos);
  const CliResult version = cliRun({"--version"});
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out, "splkit 1.2.3\n");
}

TEST(CommandLine, NoCli11ExitCodeLeaks) {
  const std::vector<std::vector<const char*>> bad = {{"frob"},
                                                     {"sim", "--frob"},
                                                     {"sim", "--seed"},
                                                     {"sim", "--seed", "x"},
                                                     {"bench"},
                                                     {"ahp"},
                                                     {"gc"},
                                                     {"vision"},
                                                     {"render"},
                                                     {"-x"}};
  for (const auto& args : bad) {
    const CliResult r = cliRun(args);
    EXPECT_EQ(r.code, 2) << args.front() << ": " << r.err;
    EXPECT_EQ(r.err.rfind("splkit", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find("Run with --help"), std::string::npos) << r.err;
  }
}

// The line for what a run threw.
CliResult failureOf(const std::exception_ptr& e, const std::string& command = "sim") {
  std::ostringstream err;
  CliResult r;
  r.code = reportRunFailure(command, e, err);
  r.err = err.str();
  return r;
}

TEST(CommandLine, RunFailuresKeepSplkitTextAndHideLibraryText) {
  const CliResult mine = failureOf(std::make_exception_ptr(std::runtime_error("x.yaml:3:1: bad pose")));
  EXPECT_EQ(mine.code, 1);
  EXPECT_EQ(mine.err, "splkit sim: x.yaml:3:1: bad pose\n");

  const CliResult oom = failureOf(std::make_exception_ptr(std::bad_alloc()), "ahp");
  EXPECT_EQ(oom.code, 1);
  EXPECT_EQ(oom.err.rfind("splkit ahp: out of memory while running splkit ahp", 0), 0u) << oom.err;
  EXPECT_EQ(oom.err.find("bad_alloc"), std::string::npos) << oom.err;

  const CliResult std = failureOf(std::make_exception_ptr(std::out_of_range("map::at")));
  EXPECT_EQ(std.code, 1);
  EXPECT_EQ(std.err, "splkit sim: internal error (please report it): std::out_of_range (map::at)\n");

  const CliResult json =
      failureOf(std::make_exception_ptr(nlohmann::json::type_error::create(302, "x", nullptr)));
  EXPECT_EQ(json.err.rfind("splkit sim: internal error", 0), 0u) << json.err;
  EXPECT_EQ(json.err.find("[json.exception"), std::string::npos) << json.err;

  const CliResult cv =
      failureOf(std::make_exception_ptr(cv::Exception(-215, "a > 0", "resize", "/usr/src/x.cpp", 1)));
  EXPECT_EQ(cv.err, "splkit sim: internal error (please report it): OpenCV failed in resize\n");

  const CliResult yaml = failureOf(std::make_exception_ptr(YAML::BadFile("x")));
  EXPECT_EQ(yaml.err.rfind("splkit sim: internal error (please report it): yaml-cpp: ", 0), 0u) << yaml.err;

  const CliResult thread = failureOf(std::make_exception_ptr(
      std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again))));
  EXPECT_EQ(thread.code, 1);
  EXPECT_EQ(
      thread.err.rfind("splkit sim: the system refused a thread or a resource while running splkit sim: ", 0),
      0u)
      << thread.err;

  const CliResult unknown = failureOf(std::make_exception_ptr(42));
  EXPECT_EQ(unknown.err, "splkit sim: internal error (please report it): an exception of unknown type\n");

  const CliResult usage =
      failureOf(std::make_exception_ptr(CommandLineError("--out x: exists and is not a folder")));
  EXPECT_EQ(usage.code, 2);
  EXPECT_EQ(usage.err, "splkit sim: --out x: exists and is not a folder\n");
}

}  // namespace
}  // namespace splkit
