#include "framework/Config.h"
#include "framework/InputLimits.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace {

struct Point {
  double x = 0;
  double y = 0;
};

}  // namespace

// Exercises the documented extension point; if the primary template or the dispatch in as<T>() changes in
// a way that breaks user specializations, this file stops compiling.
template <>
struct splkit::ConfigConverter<Point> {
  static Point convert(const ConfigNode& node) {
    node.checkKeys({"x", "y"});
    return Point{node.required<double>("x"), node.required<double>("y")};
  }
};

namespace splkit {

// Readable gtest failure output instead of a byte dump.
static void PrintTo(const SourceLocation& location, std::ostream* out) {
  *out << "{" << location.str() << "}";
}

namespace {

// The error of `f`, or nullopt if it did not throw. Other exception types escape and fail the test.
std::optional<ConfigError> errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  return std::nullopt;
}

std::string whatOf(const std::function<void()>& f) {
  const std::optional<ConfigError> error = errorOf(f);
  return error ? std::string(error->what()) : std::string("<no error>");
}

// Parses "value: <text>" and converts the value.
template <class T>
T convertValue(const std::string& text) {
  return Config::fromString("value: " + text + "\n", "t.yaml").root()["value"].as<T>();
}

template <class T>
std::string conversionError(const std::string& text) {
  return whatOf([&] { convertValue<T>(text); });
}

// A scratch directory under the system temp directory, removed again at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device random;
    dir_ = std::filesystem::temp_directory_path() / ("splkit-config-test-" + std::to_string(random()));
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string write(const std::string& name, const std::string& content) const {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << content;
    return file.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

// --- SourceLocation / ConfigError ------------------------------------------------------------------------

TEST(ConfigErrorTest, LocationFormats) {
  EXPECT_EQ((SourceLocation{"a.yaml", 7, 16}).str(), "a.yaml:7:16");
  EXPECT_EQ((SourceLocation{"a.yaml", 7, 0}).str(), "a.yaml:7");
  EXPECT_EQ((SourceLocation{"a.yaml", 0, 0}).str(), "a.yaml");
}

TEST(ConfigErrorTest, WhatCombinesLocationAndMessage) {
  const ConfigError error(SourceLocation{"config/threads.yaml", 7, 16}, "threads[1].period_ms: bad");
  EXPECT_STREQ(error.what(), "config/threads.yaml:7:16: threads[1].period_ms: bad");
  EXPECT_EQ(error.message(), "threads[1].period_ms: bad");
  EXPECT_EQ(error.where(), (SourceLocation{"config/threads.yaml", 7, 16}));
}

TEST(ConfigErrorTest, UnknownLocationGivesBareMessage) {
  EXPECT_STREQ(ConfigError(SourceLocation{}, "oops").what(), "oops");
}

// --- Scalars -----------------------------------------------------------------------------------------------

TEST(ConfigScalarTest, BoolAcceptsOnlyTrueAndFalse) {
  EXPECT_TRUE(convertValue<bool>("true"));
  EXPECT_FALSE(convertValue<bool>("false"));
  EXPECT_EQ(conversionError<bool>("yes"), "t.yaml:1:8: value: expected true or false, got 'yes'");
  for (const char* ambiguous : {"no", "on", "off", "y", "True", "1"}) {
    EXPECT_NE(conversionError<bool>(ambiguous), "<no error>") << ambiguous;
  }
}

TEST(ConfigScalarTest, IntegersParseDecimal) {
  EXPECT_EQ(convertValue<int>("42"), 42);
  EXPECT_EQ(convertValue<int>("-17"), -17);
  EXPECT_EQ(convertValue<int>("+5"), 5);
  EXPECT_EQ(convertValue<int>("0"), 0);
  EXPECT_EQ(convertValue<unsigned>("-0"), 0u);
  EXPECT_EQ(convertValue<std::int8_t>("-128"), -128);
  EXPECT_EQ(convertValue<std::uint8_t>("255"), 255);
  EXPECT_EQ(convertValue<std::int64_t>("-9223372036854775808"), INT64_MIN);
  EXPECT_EQ(convertValue<std::uint64_t>("18446744073709551615"), UINT64_MAX);
}

TEST(ConfigScalarTest, IntegersRejectNonIntegers) {
  EXPECT_EQ(conversionError<int>("3.5"), "t.yaml:1:8: value: expected an integer, got '3.5'");
  EXPECT_EQ(conversionError<int>("1e3"), "t.yaml:1:8: value: expected an integer, got '1e3'");
  EXPECT_EQ(conversionError<int>("fast"), "t.yaml:1:8: value: expected a number, got 'fast'");
  EXPECT_EQ(conversionError<int>("[1]"), "t.yaml:1:8: value: expected an integer, got a sequence");
  EXPECT_EQ(conversionError<int>("~"), "t.yaml:1:8: value: expected an integer, got null");
  for (const char* bad : {"0x10", "1_000", "12abc", "- 1", "+-1", "''", "' 5'"}) {
    EXPECT_NE(conversionError<int>(bad), "<no error>") << bad;
  }
  EXPECT_NE(conversionError<int>("010").find("leading zeros"), std::string::npos);
}

TEST(ConfigScalarTest, IntegersAreRangeChecked) {
  EXPECT_EQ(conversionError<std::int8_t>("128"), "t.yaml:1:8: value: 128 is out of range for int8");
  EXPECT_EQ(conversionError<std::int8_t>("-129"), "t.yaml:1:8: value: -129 is out of range for int8");
  EXPECT_EQ(conversionError<std::int32_t>("2147483648"),
            "t.yaml:1:8: value: 2147483648 is out of range for int32");
  EXPECT_EQ(conversionError<std::uint8_t>("-1"), "t.yaml:1:8: value: -1 is out of range for uint8");
  EXPECT_EQ(conversionError<std::uint64_t>("18446744073709551616"),
            "t.yaml:1:8: value: 18446744073709551616 is out of range for uint64");
  EXPECT_EQ(conversionError<std::int64_t>("99999999999999999999999"),
            "t.yaml:1:8: value: 99999999999999999999999 is out of range for int64");
}

TEST(ConfigScalarTest, FloatingPoint) {
  EXPECT_DOUBLE_EQ(convertValue<double>("1.5"), 1.5);
  EXPECT_DOUBLE_EQ(convertValue<double>("-2"), -2.0);
  EXPECT_DOUBLE_EQ(convertValue<double>("1e3"), 1000.0);
  EXPECT_DOUBLE_EQ(convertValue<double>(".5"), 0.5);
  EXPECT_DOUBLE_EQ(convertValue<double>("+0.25"), 0.25);
  EXPECT_FLOAT_EQ(convertValue<float>("0.1"), 0.1f);
  EXPECT_EQ(conversionError<double>("1.0abc"), "t.yaml:1:8: value: expected a number, got '1.0abc'");
  EXPECT_EQ(conversionError<double>("nan"), "t.yaml:1:8: value: expected a finite number, got 'nan'");
  EXPECT_EQ(conversionError<double>("-.inf"), "t.yaml:1:8: value: expected a finite number, got '-.inf'");
  for (const char* bad : {".nan", "inf", "-.inf", "+.Inf", "infinity", "''", "+-1", "0x1p3", "1,5"}) {
    EXPECT_NE(conversionError<double>(bad), "<no error>") << bad;
  }
  EXPECT_EQ(conversionError<double>("1e400"), "t.yaml:1:8: value: 1e400 is out of range for double");
  EXPECT_EQ(conversionError<float>("1e39"), "t.yaml:1:8: value: 1e39 is out of range for float");
}

TEST(ConfigScalarTest, Strings) {
  EXPECT_EQ(convertValue<std::string>("hello world"), "hello world");
  EXPECT_EQ(convertValue<std::string>("\"true\""), "true");
  EXPECT_EQ(convertValue<std::string>("42"), "42");
  EXPECT_EQ(convertValue<std::string>("''"), "");
  EXPECT_EQ(conversionError<std::string>("~"), "t.yaml:1:8: value: expected a string, got null");
  EXPECT_EQ(conversionError<std::string>("{a: 1}"), "t.yaml:1:8: value: expected a string, got a map");
}

TEST(ConfigScalarTest, RawScalarTextAndKinds) {
  const Config config = Config::fromString("s: 007\nm: {}\nq: [1]\nn: ~\n", "t.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root["s"].scalar(), "007");
  EXPECT_EQ(root["s"].kind(), ConfigNode::Kind::Scalar);
  EXPECT_TRUE(root["m"].isMap());
  EXPECT_TRUE(root["q"].isSequence());
  EXPECT_TRUE(root["n"].isNull());
  EXPECT_FALSE(root["missing"].isNull());
  EXPECT_EQ(whatOf([&] { root["m"].scalar(); }), "t.yaml:2:4: m: expected a scalar, got a map");
}

TEST(ConfigScalarTest, LongScalarsAreShortenedInMessages) {
  const std::string error = conversionError<int>(std::string(200, 'x'));
  EXPECT_NE(error.find("...'"), std::string::npos);
  EXPECT_LT(error.size(), 120u);
}

// --- Error locations ---------------------------------------------------------------------------------------

TEST(ConfigLocationTest, NestedBadValueReportsOneBasedLineAndColumn) {
  const Config config = Config::fromString(
      "# thread layout\n"
      "threads:\n"
      "  - name: perception\n"
      "    period_ms: 16\n"
      "  - name: motion\n"
      "    period_ms: fast\n",
      "config/threads.yaml");
  const ConfigNode period = config.root()["threads"][1]["period_ms"];
  EXPECT_EQ(period.path(), "threads[1].period_ms");
  EXPECT_EQ(period.location(), (SourceLocation{"config/threads.yaml", 6, 16}));
  EXPECT_EQ(period.keyLocation(), (SourceLocation{"config/threads.yaml", 6, 5}));
  EXPECT_EQ(whatOf([&] { period.as<int>(); }),
            "config/threads.yaml:6:16: threads[1].period_ms: expected a number, got 'fast'");
  const std::optional<ConfigError> error = errorOf([&] { period.as<double>(); });
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->where().line, 6);
  EXPECT_EQ(error->where().column, 16);
  EXPECT_EQ(error->message(), "threads[1].period_ms: expected a number, got 'fast'");
}

TEST(ConfigLocationTest, EmptyValueIsReportedAtItsKey) {
  // yaml-cpp places the empty value at the next token ("b" on line 2); that would point at the wrong key.
  const Config config = Config::fromString("a:\nb: 1\nc:\n", "t.yaml");
  EXPECT_TRUE(config.root()["a"].isNull());
  EXPECT_EQ(config.root()["a"].location(), (SourceLocation{"t.yaml", 1, 1}));
  EXPECT_EQ(config.root()["c"].location().line, 3);
}

TEST(ConfigLocationTest, FailUsesPathAndLocation) {
  const Config config = Config::fromString("motion:\n  walk:\n    speed: 3\n", "m.yaml");
  const ConfigNode speed = config.root()["motion"]["walk"]["speed"];
  EXPECT_EQ(whatOf([&] { speed.fail("too fast"); }), "m.yaml:3:12: motion.walk.speed: too fast");
  EXPECT_EQ(whatOf([&] { config.root().fail("broken"); }), "m.yaml:1:1: broken");
}

// --- Paths -------------------------------------------------------------------------------------------------

TEST(ConfigPathTest, PathsIncludeIndicesAndQuoteOddKeys) {
  const Config config = Config::fromString(
      "- a: [x, {b: 1}]\n"
      "- \"dotted.key\": 1\n"
      "  \"with space\": 2\n",
      "p.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root.path(), "");
  EXPECT_EQ(root[0].path(), "[0]");
  EXPECT_EQ(root[0]["a"][1]["b"].path(), "[0].a[1].b");
  EXPECT_EQ(root[1]["dotted.key"].path(), "[1][\"dotted.key\"]");
  EXPECT_EQ(root[1]["with space"].path(), "[1][\"with space\"]");
}

TEST(ConfigPathTest, AbsentNodesKeepPathAndParentLocation) {
  const Config config = Config::fromString("top:\n  list: [1, 2]\n", "p.yaml");
  const ConfigNode list = config.root()["top"]["list"];
  const ConfigNode pastEnd = list[5];
  EXPECT_FALSE(pastEnd.isDefined());
  EXPECT_EQ(pastEnd.path(), "top.list[5]");
  EXPECT_EQ(pastEnd.location(), list.location());
  const ConfigNode deep = config.root()["nothing"]["here"][0];
  EXPECT_FALSE(deep.isDefined());
  EXPECT_EQ(deep.path(), "nothing.here[0]");
  EXPECT_EQ(whatOf([&] { pastEnd.as<int>(); }), "p.yaml:2:9: top.list[5]: missing (expected an integer)");
  // Indexing a map by number or a sequence by key yields absent nodes instead of throwing.
  EXPECT_FALSE(config.root()[0].isDefined());
  EXPECT_FALSE(list["x"].isDefined());
}

TEST(ConfigPathTest, DefaultNodeIsAbsent) {
  const ConfigNode node;
  EXPECT_FALSE(node.isDefined());
  EXPECT_EQ(node.kind(), ConfigNode::Kind::Null);
  EXPECT_EQ(node.size(), 0u);
  EXPECT_FALSE(node["a"]["b"].isDefined());
  EXPECT_EQ(node["a"]["b"].path(), "a.b");
  EXPECT_EQ(node.get("a", 3), 3);
  EXPECT_NE(whatOf([&] { node.as<int>(); }), "<no error>");
}

// --- Maps, get(), required(), checkKeys() ------------------------------------------------------------------

TEST(ConfigMapTest, KeysInFileOrderAndLookup) {
  const Config config = Config::fromString("zeta: 1\nalpha: 2\nmid: 3\n", "m.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root.keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
  EXPECT_EQ(root.size(), 3u);
  EXPECT_TRUE(root.has("alpha"));
  EXPECT_FALSE(root.has("beta"));
  const std::vector<ConfigNode> values = root.elements();
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0].as<int>(), 1);
  EXPECT_EQ(values[2].as<int>(), 3);
  const auto asMap = root.as<std::map<std::string, int>>();
  EXPECT_EQ(asMap, (std::map<std::string, int>{{"zeta", 1}, {"alpha", 2}, {"mid", 3}}));
}

TEST(ConfigMapTest, GetUsesFallbackOnlyForAbsentOrNull) {
  const Config config = Config::fromString("a: 5\nb: ~\nc: text\nname: robo\n", "g.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root.get("a", 1), 5);
  EXPECT_EQ(root.get("b", 1), 1);
  EXPECT_EQ(root.get("missing", 1), 1);
  EXPECT_EQ(root.get("name", "nobody"), "robo");
  EXPECT_EQ(root.get("nick", "nobody"), "nobody");
  EXPECT_EQ(whatOf([&] { root.get("c", 1); }), "g.yaml:3:4: c: expected a number, got 'text'");
  // An absent section gives fallbacks, a section of the wrong kind is an error.
  EXPECT_EQ(root["no_section"].get("x", 2.5), 2.5);
  EXPECT_EQ(whatOf([&] { root["a"].get("x", 1); }), "g.yaml:1:4: a: expected a map, got '5'");
}

TEST(ConfigMapTest, RequiredKeyMissingIsReportedAtTheMap) {
  const Config config = Config::fromString("robot:\n  motors:\n    count: 25\n", "r.yaml");
  const ConfigNode motors = config.root()["robot"]["motors"];
  EXPECT_EQ(motors.required<int>("count"), 25);
  EXPECT_EQ(whatOf([&] { motors.required<int>("gain"); }),
            "r.yaml:3:5: robot.motors: missing required key 'gain'");
  EXPECT_EQ(whatOf([&] { config.root().required<int>("team"); }), "r.yaml:1:1: missing required key 'team'");
  EXPECT_EQ(config.root().required<ConfigNode>("robot").path(), "robot");
}

TEST(ConfigMapTest, UnknownKeyWithSuggestion) {
  const Config config = Config::fromString(
      "threads:\n"
      "  - name: cognition\n"
      "    perod_ms: 16\n",
      "config/threads.yaml");
  const ConfigNode thread = config.root()["threads"][0];
  EXPECT_EQ(whatOf([&] {
              thread.checkKeys({"name", "period_ms", "modules"});
            }),
            "config/threads.yaml:3:5: unknown key 'perod_ms' in 'threads[0]' (did you mean 'period_ms'?; "
            "allowed: name, period_ms, modules)");
  // A swap of two neighbouring letters counts as a single edit, so two swaps are still suggested.
  const Config swapped = Config::fromString("peroid_sm: 1\n", "s.yaml");
  EXPECT_NE(whatOf([&] { swapped.root().checkKeys({"period_ms"}); }).find("did you mean 'period_ms'?"),
            std::string::npos);
}

TEST(ConfigMapTest, UnknownKeyWithoutSuggestion) {
  const Config config = Config::fromString("name: x\nfrobnicate: 1\n", "k.yaml");
  const std::vector<std::string> allowed{"name", "period_ms"};
  EXPECT_EQ(whatOf([&] { config.root().checkKeys(allowed); }),
            "k.yaml:2:1: unknown key 'frobnicate' at top level (allowed: name, period_ms)");
  EXPECT_NO_THROW(config.root().checkKeys({"name", "frobnicate"}));
  EXPECT_EQ(whatOf([&] { config.root().checkKeys({}); }),
            "k.yaml:1:1: unknown key 'name' at top level (no keys allowed)");
}

TEST(ConfigMapTest, CheckKeysNeedsAMap) {
  const Config config = Config::fromString("list: [1, 2]\nempty:\n", "k.yaml");
  EXPECT_EQ(whatOf([&] { config.root()["list"].checkKeys({"a"}); }),
            "k.yaml:1:7: list: expected a map, got a sequence");
  EXPECT_NO_THROW(config.root()["empty"].checkKeys({"a"}));
  EXPECT_NO_THROW(config.root()["absent"].checkKeys({"a"}));
}

TEST(ConfigMapTest, DuplicateKeyIsReportedAtSecondOccurrence) {
  EXPECT_EQ(whatOf([] { Config::fromString("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3:1: duplicate key 'a' (first defined at line 1)");
  EXPECT_EQ(whatOf([] { Config::fromString("outer:\n  inner: {x: 1, x: 2}\n", "d.yaml"); }),
            "d.yaml:2:17: duplicate key 'x' in 'outer.inner' (first defined at line 2)");
}

TEST(ConfigMapTest, NonScalarAndNullKeysAreRejected) {
  EXPECT_EQ(whatOf([] { Config::fromString("? [a, b]\n: 1\n", "k.yaml"); }),
            "k.yaml:1:3: map keys must be scalars");
  EXPECT_NE(whatOf([] { Config::fromString("~: 1\n", "k.yaml"); }).find("must not be null"),
            std::string::npos);
}

// --- Range checks ------------------------------------------------------------------------------------------

TEST(ConfigRangeTest, AsInRange) {
  const Config config = Config::fromString(
      "threads:\n"
      "  - period_ms: 0\n"
      "  - period_ms: 16\n"
      "gain: 1.5\n",
      "r.yaml");
  const ConfigNode threads = config.root()["threads"];
  EXPECT_EQ(threads[1]["period_ms"].asInRange(1, 1000), 16);
  EXPECT_EQ(whatOf([&] { threads[0]["period_ms"].asInRange(1, 1000); }),
            "r.yaml:2:16: threads[0].period_ms: 0 is out of range [1, 1000]");
  EXPECT_EQ(whatOf([&] { threads[1]["period_ms"].asInRange(1, 10); }),
            "r.yaml:3:16: threads[1].period_ms: 16 is out of range [1, 10]");
  EXPECT_DOUBLE_EQ(config.root()["gain"].asInRange(0.0, 2.0), 1.5);
  EXPECT_EQ(whatOf([&] { config.root()["gain"].asInRange(0.0, 0.5); }),
            "r.yaml:4:7: gain: 1.5 is out of range [0, 0.5]");
  // Bounds are inclusive.
  EXPECT_EQ(threads[1]["period_ms"].asInRange(16, 16), 16);
}

// --- Sequences ---------------------------------------------------------------------------------------------

TEST(ConfigSequenceTest, VectorsArraysAndNesting) {
  const Config config = Config::fromString(
      "gains: [1, 2, 3]\n"
      "matrix:\n"
      "  - [1, 2]\n"
      "  - [3]\n"
      "names: [a, b]\n"
      "empty: []\n",
      "s.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root["gains"].as<std::vector<int>>(), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ((root["gains"].as<std::array<double, 3>>()), (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(root["matrix"].as<std::vector<std::vector<int>>>(), (std::vector<std::vector<int>>{{1, 2}, {3}}));
  EXPECT_EQ(root["names"].as<std::vector<std::string>>(), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(root["empty"].as<std::vector<int>>().empty());
  EXPECT_EQ(root["gains"].size(), 3u);
  EXPECT_EQ(root["gains"].elements().size(), 3u);
  EXPECT_EQ(root["gains"][2].as<int>(), 3);
}

TEST(ConfigSequenceTest, Errors) {
  const Config config = Config::fromString("gains: [1, 2, x]\npair: [1, 2]\nscalar: 5\n", "s.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(whatOf([&] { root["gains"].as<std::vector<int>>(); }),
            "s.yaml:1:15: gains[2]: expected a number, got 'x'");
  EXPECT_EQ(whatOf([&] { (root["pair"].as<std::array<int, 3>>()); }),
            "s.yaml:2:7: pair: expected a sequence of 3 elements, got 2");
  EXPECT_EQ(whatOf([&] { root["scalar"].as<std::vector<int>>(); }),
            "s.yaml:3:9: scalar: expected a sequence, got '5'");
  EXPECT_EQ(whatOf([&] { (root["scalar"].as<std::map<std::string, int>>()); }),
            "s.yaml:3:9: scalar: expected a map, got '5'");
  EXPECT_EQ(whatOf([&] { root["missing"].as<std::vector<int>>(); }),
            "s.yaml:1:1: missing: missing (expected a sequence)");
}

// --- Other conversions -------------------------------------------------------------------------------------

TEST(ConfigConversionTest, OptionalAndCustomConverters) {
  const Config config =
      Config::fromString("a: 3\nb: ~\nstart: {x: 1.5, y: -2}\nbad: {x: 1, z: 2}\n", "o.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root["a"].as<std::optional<int>>(), 3);
  EXPECT_EQ(root["b"].as<std::optional<int>>(), std::nullopt);
  EXPECT_EQ(root["c"].as<std::optional<int>>(), std::nullopt);
  const Point start = root["start"].as<Point>();
  EXPECT_DOUBLE_EQ(start.x, 1.5);
  EXPECT_DOUBLE_EQ(start.y, -2.0);
  EXPECT_EQ(whatOf([&] { root["bad"].as<Point>(); }),
            "o.yaml:4:13: unknown key 'z' in 'bad' (did you mean 'x'?; allowed: x, y)");
}

// --- Documents ---------------------------------------------------------------------------------------------

TEST(ConfigDocumentTest, EmptyAndCommentOnlyDocumentsAreEmptyMaps) {
  for (const char* text : {"", "# nothing here\n\n", "~\n"}) {
    const Config config = Config::fromString(text, "e.yaml");
    EXPECT_TRUE(config.root().isMap()) << text;
    EXPECT_EQ(config.root().size(), 0u) << text;
    EXPECT_EQ(config.root().location().file, "e.yaml");
    EXPECT_EQ(config.sources(), (std::vector<std::string>{"e.yaml"}));
  }
  const Config empty;
  EXPECT_TRUE(empty.root().isMap());
  EXPECT_TRUE(empty.sources().empty());
}

TEST(ConfigDocumentTest, NonMapRootIsAllowed) {
  const Config config = Config::fromString("- 1\n- 2\n", "l.yaml");
  EXPECT_EQ(config.root().as<std::vector<int>>(), (std::vector<int>{1, 2}));
  EXPECT_EQ(whatOf([&] { config.root().checkKeys({"a"}); }), "l.yaml:1:1: expected a map, got a sequence");
}

TEST(ConfigDocumentTest, MultipleDocumentsAreRejected) {
  const std::optional<ConfigError> error = errorOf([] { Config::fromString("a: 1\n---\nb: 2\n", "m.yaml"); });
  ASSERT_TRUE(error.has_value());
  // The second document starts at its "---" marker.
  EXPECT_EQ(error->where(), (SourceLocation{"m.yaml", 2, 1}));
}

TEST(ConfigDocumentTest, InputThatMakesYamlCppLoopIsRejected) {
  // yaml-cpp 0.7 reports endless empty documents for these; YAML::LoadAll() would never return.
  for (const char* text : {",\n", "k: \"}: \"s~r#\n"}) {
    EXPECT_NE(whatOf([&] { Config::fromString(text, "l.yaml"); }), "<no error>") << text;
  }
}

TEST(ConfigDocumentTest, MalformedYamlReportsYamlCppPosition) {
  const std::optional<ConfigError> bracket =
      errorOf([] { Config::fromString("a: [1, 2\nb: 3\n", "b.yaml"); });
  ASSERT_TRUE(bracket.has_value());
  EXPECT_EQ(bracket->where().file, "b.yaml");
  EXPECT_EQ(bracket->where().line, 2);
  EXPECT_EQ(bracket->message(), "end of sequence flow not found");
  EXPECT_EQ(std::string(bracket->what()).rfind("b.yaml:2:", 0), 0u) << bracket->what();

  const std::optional<ConfigError> indent =
      errorOf([] { Config::fromString("a:\n  b: 1\n c: 2\n", "i.yaml"); });
  ASSERT_TRUE(indent.has_value());
  EXPECT_EQ(indent->where().line, 3);
  EXPECT_GT(indent->where().column, 0);
}

TEST(ConfigDocumentTest, AnchorsAndAliases) {
  const Config config = Config::fromString(
      "defaults: &defaults\n"
      "  period_ms: 10\n"
      "  priority: 5\n"
      "fast:\n"
      "  <<: *defaults\n"
      "  period_ms: 2\n"
      "copy: *defaults\n"
      "'<<': literal\n",
      "a.yaml");
  const ConfigNode fast = config.root()["fast"];
  EXPECT_EQ(fast.keys(), (std::vector<std::string>{"priority", "period_ms"}));
  EXPECT_EQ(fast["period_ms"].as<int>(), 2);
  EXPECT_EQ(fast["priority"].as<int>(), 5);
  EXPECT_NO_THROW(fast.checkKeys({"period_ms", "priority"}));
  // Merged values keep their path under the merging map and the location of the anchored original.
  EXPECT_EQ(fast["priority"].path(), "fast.priority");
  EXPECT_EQ(fast["priority"].location().line, 3);
  EXPECT_EQ(config.root()["copy"]["priority"].path(), "copy.priority");
  // Quoted, '<<' is an ordinary key.
  EXPECT_EQ(config.root()["<<"].as<std::string>(), "literal");
}

TEST(ConfigDocumentTest, MergeKeyErrors) {
  EXPECT_NE(whatOf([] { Config::fromString("a:\n  <<: 5\n", "m.yaml"); }).find("merge key"),
            std::string::npos);
  EXPECT_NE(whatOf([] {
              Config::fromString("x: &x {a: 1}\ny: {<<: *x, <<: *x}\n", "m.yaml");
            }).find("duplicate key '<<'"),
            std::string::npos);
}

TEST(ConfigDocumentTest, RecursiveAliasIsRejected) {
  // yaml-cpp builds a cyclic graph for this; converting it must not recurse forever.
  const std::optional<ConfigError> error = errorOf([] { Config::fromString("x: &a [1, *a]\n", "r.yaml"); });
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->message().find("nested deeper"), std::string::npos);
}

TEST(ConfigDocumentTest, ExponentialAliasExpansionIsBounded) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) {
      text += (j > 0 ? ", *a" : "*a") + std::to_string(i - 1);
    }
    text += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const std::optional<ConfigError> error = errorOf([&] { Config::fromString(text, "b.yaml"); });
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->message().find("nodes"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

// --- Files -------------------------------------------------------------------------------------------------

TEST(ConfigFileTest, LoadsFileAndUsesItsPathInLocations) {
  const ScratchDir dir;
  const std::string path = dir.write("robot.yaml", "name: nao\nbody:\n  joints: 25\n  mass: heavy\n");
  const Config config = Config::loadFile(path);
  EXPECT_EQ(config.sources(), (std::vector<std::string>{path}));
  EXPECT_EQ(config.root()["name"].as<std::string>(), "nao");
  EXPECT_EQ(config.root()["body"]["joints"].location(), (SourceLocation{path, 3, 11}));
  EXPECT_EQ(whatOf([&] { config.root()["body"]["mass"].as<double>(); }),
            path + ":4:9: body.mass: expected a number, got 'heavy'");
}

TEST(ConfigFileTest, EmptyFileIsAnEmptyMap) {
  const ScratchDir dir;
  const Config config = Config::loadFile(dir.write("empty.yaml", ""));
  EXPECT_TRUE(config.root().isMap());
  EXPECT_EQ(config.root().size(), 0u);
}

TEST(ConfigFileTest, MissingFileOrDirectory) {
  const ScratchDir dir;
  const std::string missing = dir.path("does-not-exist.yaml");
  const std::optional<ConfigError> error = errorOf([&] { Config::loadFile(missing); });
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(std::string(error->what()), missing + ": no such file");
  EXPECT_EQ(error->where(), (SourceLocation{missing, 0, 0}));
  EXPECT_EQ(whatOf([&] { Config::loadFile(dir.path("")); }), dir.path("") + ": is a folder, not a file");
}

TEST(ConfigFileTest, DevicesAndOversizedFilesAreRefusedBeforeReading) {
  EXPECT_EQ(whatOf([] { Config::loadFile("/dev/zero"); }),
            "/dev/zero: is a character device, not a regular file");
  const ScratchDir dir;
  const std::string big = dir.write("big.yaml", "x: [" + std::string(limits::kYamlFileBytes, ' ') + "1]\n");
  EXPECT_EQ(whatOf([&] { Config::loadFile(big); }),
            big + ": 262151 bytes is over the 262144-byte limit for a YAML file (docs/limits.md)");
}

TEST(ConfigFileTest, ANodeLimitBlamesAliasesOnlyWhenThereAreSome) {
  std::string flat = "x: [";
  for (std::size_t i = 0; i <= limits::kYamlNodes; ++i)
    flat += "1,";
  const std::string plain = whatOf([&] { Config::fromString(flat + "1]", "flat.yaml"); });
  EXPECT_NE(plain.find("the limit for a YAML file"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("alias"), std::string::npos) << plain;
  const std::string laughs =
      "a: &a [1, 1, 1, 1, 1, 1, 1, 1]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\n"
      "c: &c [*b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c]\n"
      "e: [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n";
  EXPECT_NE(whatOf([&] { Config::fromString(laughs, "laughs.yaml"); }).find("alias expansion"),
            std::string::npos);
}

TEST(ConfigFileTest, DeepNestingIsAnErrorWithItsPlace) {
  const std::string deep(5000, '[');
  EXPECT_NE(whatOf([&] { Config::fromString(deep, "deep.yaml"); }).find("deep.yaml:"), std::string::npos);
}

TEST(ConfigFileTest, MalformedFileNamesTheFile) {
  const ScratchDir dir;
  const std::string path = dir.write("bad.yaml", "ok: 1\nlist: [1, 2\nnext: 3\n");
  const std::optional<ConfigError> error = errorOf([&] { Config::loadFile(path); });
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->where().file, path);
  EXPECT_EQ(error->where().line, 3);
}

// --- Overlay -----------------------------------------------------------------------------------------------

class ConfigOverlayTest : public ::testing::Test {
 protected:
  const Config defaults_ = Config::fromString(
      "motion:\n"
      "  walk:\n"
      "    speed: 0.2\n"
      "    step_height: 0.02\n"
      "  kicks: [left, right]\n"
      "team: 1\n",
      "defaults.yaml");
  const Config robot_ = Config::fromString(
      "motion:\n"
      "  walk:\n"
      "    speed: 0.3\n"
      "    gait: fast\n"
      "  kicks: [left]\n",
      "robot.yaml");
};

TEST_F(ConfigOverlayTest, MapsMergeRecursivelyUpperWins) {
  const ConfigNode walk = defaults_.overlay(robot_).root()["motion"]["walk"];
  EXPECT_DOUBLE_EQ(walk["speed"].as<double>(), 0.3);
  EXPECT_DOUBLE_EQ(walk["step_height"].as<double>(), 0.02);
  EXPECT_EQ(walk["gait"].as<std::string>(), "fast");
  EXPECT_EQ(walk.keys(), (std::vector<std::string>{"speed", "step_height", "gait"}));
}

TEST_F(ConfigOverlayTest, SequencesAndScalarsAreReplacedWhole) {
  const Config merged = defaults_.overlay(robot_);
  EXPECT_EQ(merged.root()["motion"]["kicks"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"left"}));
  EXPECT_EQ(merged.root()["team"].as<int>(), 1);

  const Config scalarOverMap = merged.overlay(Config::fromString("motion: off\n", "s.yaml"));
  EXPECT_EQ(scalarOverMap.root()["motion"].scalar(), "off");
  const Config mapOverScalar = merged.overlay(Config::fromString("team: {id: 3}\n", "m.yaml"));
  EXPECT_EQ(mapOverScalar.root()["team"].keys(), (std::vector<std::string>{"id"}));
  // An explicit null in an upper layer unsets the value, so get() falls back again.
  const Config unset = merged.overlay(Config::fromString("team: ~\n", "u.yaml"));
  EXPECT_EQ(unset.root().get("team", 7), 7);
}

TEST_F(ConfigOverlayTest, LocationsPointToTheLayerTheValueCameFrom) {
  const Config merged = defaults_.overlay(robot_);
  const ConfigNode walk = merged.root()["motion"]["walk"];
  EXPECT_EQ(walk["speed"].location(), (SourceLocation{"robot.yaml", 3, 12}));
  EXPECT_EQ(walk["step_height"].location(), (SourceLocation{"defaults.yaml", 4, 18}));
  EXPECT_EQ(merged.root()["motion"]["kicks"].location().file, "robot.yaml");
  EXPECT_EQ(merged.root()["team"].location().file, "defaults.yaml");
  EXPECT_EQ(whatOf([&] { walk["gait"].as<double>(); }),
            "robot.yaml:4:11: motion.walk.gait: expected a number, got 'fast'");
  EXPECT_EQ(walk["step_height"].path(), "motion.walk.step_height");
}

TEST_F(ConfigOverlayTest, SourcesAndImmutability) {
  const Config scenario = Config::fromString("team: 5\n", "scenario.yaml");
  const Config merged = defaults_.overlay(robot_).overlay(scenario);
  EXPECT_EQ(merged.sources(), (std::vector<std::string>{"defaults.yaml", "robot.yaml", "scenario.yaml"}));
  EXPECT_EQ(merged.root()["team"].as<int>(), 5);
  // Layers are values: overlaying does not change them.
  EXPECT_EQ(defaults_.root()["team"].as<int>(), 1);
  EXPECT_DOUBLE_EQ(defaults_.root()["motion"]["walk"]["speed"].as<double>(), 0.2);
  EXPECT_EQ(defaults_.root()["motion"]["walk"].size(), 2u);
}

TEST_F(ConfigOverlayTest, EmptyLayersChangeNothing) {
  const Config merged = Config().overlay(defaults_).overlay(Config::fromString("", "empty.yaml"));
  EXPECT_EQ(merged.sources(), (std::vector<std::string>{"defaults.yaml", "empty.yaml"}));
  EXPECT_EQ(merged.root().location(), defaults_.root().location());
  EXPECT_EQ(merged.root()["motion"]["kicks"].size(), 2u);
}

}  // namespace
}  // namespace splkit
