// Replays every generated bad input (cases/) against the splkit program and checks it is handled: refused
// with a clear message that names its place, or, where legal but unusual, run with a warning; never a
// crash, a hang, a library's raw text or a partial output file. Run the binary by itself to get the
// figures: how many cases, how many refused, the slowest and the largest refusal.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "tests/bad_input/BadInput.h"
#include "tests/bad_input/ChildProcess.h"
#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Text that must never reach a user: a library's or the runtime's own words.
const std::vector<std::string>& rawText() {
  static const std::vector<std::string> text = {"bad_alloc",
                                                "OpenCV(",
                                                "cv::",
                                                "terminate called",
                                                "what():",
                                                "Assertion",
                                                "basic_string",
                                                "std::",
                                                "YAML::",
                                                "bad file",
                                                "Could not convert",
                                                "A subcommand is required",
                                                "The following argument was not expected",
                                                "not in range",
                                                "Segmentation",
                                                "AddressSanitizer",
                                                "runtime error:",
                                                "Run with --help",
                                                "stoi",
                                                "stod",
                                                "nlohmann",
                                                "[json.exception"};
  return text;
}

std::string substitute(std::string text, const std::string& dir) {
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"{dir}", dir}, {"{config}", SPLKIT_CONFIG_DIR}}) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return text;
}

// A scratch folder per case, removed afterwards.
struct Scratch {
  std::string path;
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "splkit-bad-input-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

struct Figures {
  int cases = 0, refused = 0, warned = 0, accepted = 0, failed = 0;
  std::map<std::string, int> perClass;
  double slowest = 0.0;
  std::string slowestCase;
  std::size_t largest = 0;
  std::string largestCase;
};

Figures& figures() {
  static Figures f;
  return f;
}

void record(const BadInput& c, const ChildResult& r, bool passed) {
  Figures& f = figures();
  ++f.cases;
  ++f.perClass[c.klass];
  if (!passed) ++f.failed;
  if (c.expect == Expect::Refused && passed) ++f.refused;
  if (c.expect == Expect::Warned && passed) ++f.warned;
  if (c.expect == Expect::Accepted && passed) ++f.accepted;
  if (c.expect != Expect::Refused) return;  // the figures are those of refusals
  if (r.wallSeconds > f.slowest) f.slowest = r.wallSeconds, f.slowestCase = c.name;
  if (r.peakRssBytes > f.largest) f.largest = r.peakRssBytes, f.largestCase = c.name;
}

class FiguresReport : public ::testing::Environment {
 public:
  void TearDown() override {
    const Figures& f = figures();
    if (f.cases == 0) return;
    std::printf("\nbad input: %d cases (", f.cases);
    bool first = true;
    for (const auto& [klass, n] : f.perClass) {
      std::printf("%s%s %d", first ? "" : ", ", klass.c_str(), n);
      first = false;
    }
    std::printf("); %d refused with a clear error, %d warned, %d accepted, %d not handled as expected\n",
                f.refused, f.warned, f.accepted, f.failed);
    std::printf("slowest refusal %.3f s (%s); largest peak memory of a refusal %.1f MB (%s)%s\n", f.slowest,
                f.slowestCase.c_str(), static_cast<double>(f.largest) / 1e6, f.largestCase.c_str(),
                kSanitized ? " [sanitizer build: figures not representative]" : "");
  }
};

const auto* const kReport = ::testing::AddGlobalTestEnvironment(new FiguresReport);

void setUp(const BadInput& c, const std::string& dir) {
  writeBytes(dir + "/" + kCameraImage, cameraPng());
  for (const auto& [name, bytes] : c.files) {
    const std::filesystem::path file = std::filesystem::path(dir) / name;
    std::filesystem::create_directories(file.parent_path());
    writeBytes(file.string(), bytes);
  }
  if (c.prepare) c.prepare(dir);
}

std::vector<std::string> commandLine(const BadInput& c, const std::string& dir) {
  std::vector<std::string> argv = {SPLKIT_EXE};
  if (!c.ownConfig) argv.insert(argv.end(), {"--config", SPLKIT_CONFIG_DIR});
  for (const std::string& a : c.args)
    argv.push_back(substitute(a, dir));
  return argv;
}

std::size_t lineCount(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

// SPLKIT_BAD_INPUT_SAMPLE=N runs every N-th case only (`make asan`: each run of the instrumented program
// is several times slower). Every class keeps cases, as the generators interleave nothing.
bool sampledOut(const BadInput& c) {
  const char* sample = std::getenv("SPLKIT_BAD_INPUT_SAMPLE");
  const long n = sample != nullptr ? std::strtol(sample, nullptr, 10) : 1;
  if (n <= 1) return false;
  const Cases& all = allCases();
  const auto at = std::find_if(all.begin(), all.end(), [&](const BadInput& b) { return b.name == c.name; });
  return (at - all.begin()) % n != 0;
}

TEST_P(BadInputTest, IsHandled) {
  const BadInput& c = GetParam();
  if (sampledOut(c)) GTEST_SKIP() << "SPLKIT_BAD_INPUT_SAMPLE leaves this case out";
  const Scratch scratch;
  setUp(c, scratch.path);
  ChildLimits limits;
  limits.addressSpaceBytes = kSanitized ? 0 : std::size_t{2} << 30;
  const ChildResult r =
      runChild(commandLine(c, scratch.path), scratch.path, {"SPLKIT_LOG_LEVEL=warn"}, limits);
  const std::string shown = "stderr:\n" + r.err + "stdout:\n" + r.out.substr(0, 2000);
  EXPECT_FALSE(r.killedByGuard) << "still running after the hang guard's " << limits.killAfterSeconds << " s";
  EXPECT_EQ(r.signal, 0) << shown;
  if (c.expect == Expect::Refused) {
    EXPECT_NE(r.exitCode, 0) << shown;
    EXPECT_NE(r.err.find("splkit"), std::string::npos) << "the message does not say who speaks\n" << shown;
    EXPECT_LE(lineCount(r.err), 12u) << "a refusal is a message, not a flood\n" << shown;
  } else {
    EXPECT_EQ(r.exitCode, 0) << shown;
  }
  if (c.expect == Expect::Warned) {
    EXPECT_NE(r.err.find("warn"), std::string::npos) << shown;
  }
  const std::string said = c.expect == Expect::Accepted ? r.err + r.out : r.err;
  for (const std::string& m : c.mentions)
    EXPECT_NE(said.find(substitute(m, scratch.path)), std::string::npos) << "does not mention '" << m << "'\n"
                                                                         << shown;
  for (const std::string& raw : rawText())
    EXPECT_EQ(r.err.find(raw), std::string::npos) << "raw text '" << raw << "' reached the user\n" << shown;
  for (const std::string& a : c.absent)
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(scratch.path) / a)) << a << " was left behind";
  for (const std::string& p : c.present)
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(scratch.path) / p)) << p << " is missing";
  record(c, r, !::testing::Test::HasFailure());
}

INSTANTIATE_TEST_SUITE_P(Generated, BadInputTest, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<BadInput>& param) { return param.param.name; });

// CTest runs the cases a group at a time by name (tests/CMakeLists.txt, SPLKIT_BAD_INPUT_GROUPS): a case
// whose name no group's filter matches would never run there.
TEST(BadInputCases, BelongToAGroupCTestRuns) {
  const std::vector<std::string> groups = {"files_",
                                           "numbers_sim_",
                                           "numbers_vision_",
                                           "numbers_render_",
                                           "numbers_gc_",
                                           "numbers_bench_",
                                           "cli_",
                                           "scenario_",
                                           "model_",
                                           "ahp_",
                                           "gc_",
                                           "image_",
                                           "output_",
                                           "control_"};
  for (const BadInput& c : allCases()) {
    const bool grouped = std::any_of(groups.begin(), groups.end(),
                                     [&](const std::string& g) { return c.name.rfind(g, 0) == 0; });
    EXPECT_TRUE(grouped) << c.name << " is in no group of tests/CMakeLists.txt";
    EXPECT_EQ(c.name.rfind(c.klass + "_", 0), 0u) << c.name << " does not start with its class";
  }
}

TEST(BadInputCases, HaveUniqueNamesAndSayWhatTheyExpect) {
  std::set<std::string> names;
  for (const BadInput& c : allCases()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
    EXPECT_FALSE(c.mentions.empty()) << c.name << " checks no message";
  }
}

}  // namespace

const Cases& allCases() {
  static const Cases cases = [] {
    Cases all;
    for (Cases (*generate)() : {fileCases, flagCases, commandLineCases, scenarioCases, modelCases, ahpCases,
                                gcCases, imageCases, annotationCases, outputCases, controlCases}) {
      Cases more = generate();
      all.insert(all.end(), more.begin(), more.end());
    }
    return all;
  }();
  return cases;
}

}  // namespace splkit::badinput
