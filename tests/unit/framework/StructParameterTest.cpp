// Parameter<S> over a parameter struct (framework/Fields.h): read field by field with the struct's own
// names and ranges, nested structs as nested maps, bad entries reported at their file and line.
#include <gtest/gtest.h>

#include "framework/Config.h"
#include "framework/Fields.h"
#include "framework/Hash.h"
#include "framework/Module.h"

using namespace splkit;

namespace {

struct Swing {
  double height = 0.015;
  int steps = 3;
  template <class V>
  void visit(V&& v) const {
    v("height", height, within(0.0, 0.08, "m, foot lift"));
    v("steps", steps, within(1, 10, "steps per cycle"));
  }
};

struct Gait {
  double period = 0.25;
  bool adapt = true;
  Swing swing;
  template <class V>
  void visit(V&& v) const {
    v("period", period, within(0.1, 1.0, "s"));
    v("adapt", adapt, described("end steps early"));
    v("swing", swing, described("the swing foot"));
  }
};

class Walker final : public Module {
 public:
  Walker() : Module("Walker", "test") {}
  void cycle() override {}
  Parameter<Gait> gait{this, "gait", {}, "The gait"};
  Parameter<double> gain{this, "gain", 0.5, "A plain one", 0.0, 1.0};
};

struct OutOfItsRange {
  double x = 2.0;
  template <class V>
  void visit(V&& v) const {
    v("x", x, within(0.0, 1.0, "x"));
  }
};

class BadDefault final : public Module {
 public:
  BadDefault() : Module("Bad", "test") {}
  void cycle() override {}
  Parameter<OutOfItsRange> p{this, "p", {}, "bad default"};
};

std::string configureError(const std::string& yaml) {
  Walker w;
  try {
    w.configure(Config::fromString(yaml, "w.yaml").root());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(StructParameter, FieldsComeFromTheirSectionAndTheRestKeepDefaults) {
  Walker w;
  w.configure(Config::fromString("gait:\n  period: 0.3\n  swing: {steps: 4}\ngain: 0.25\n", "w.yaml").root());
  EXPECT_DOUBLE_EQ(w.gait().period, 0.3);
  EXPECT_TRUE(w.gait().adapt);
  EXPECT_DOUBLE_EQ(w.gait().swing.height, 0.015);
  EXPECT_EQ(w.gait().swing.steps, 4);
  EXPECT_DOUBLE_EQ(w.gain(), 0.25);
}

TEST(StructParameter, BadEntriesNameTheFieldFileAndLine) {
  const std::string range = configureError("gait:\n  swing:\n    height: 0.2\n");
  EXPECT_NE(range.find("w.yaml:3:"), std::string::npos) << range;
  EXPECT_NE(range.find("height = 0.2 is outside [0, 0.08]"), std::string::npos) << range;
  const std::string unknown = configureError("gait:\n  perod: 0.3\n");
  EXPECT_NE(unknown.find("w.yaml:2:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("period"), std::string::npos) << unknown;  // the known names are listed
  const std::string type = configureError("gait:\n  adapt: maybe\n");
  EXPECT_NE(type.find("w.yaml:2:"), std::string::npos) << type;
  const std::string notMap = configureError("gait: 3\n");
  EXPECT_NE(notMap.find("w.yaml:1:"), std::string::npos) << notMap;
}

TEST(StructParameter, ARejectedValueIsNotStored) {
  Walker w;
  EXPECT_THROW(w.configure(Config::fromString("gait: {period: 5.0}\n", "w.yaml").root()), ConfigError);
  EXPECT_DOUBLE_EQ(w.gait().period, 0.25);
}

TEST(StructParameter, DescribeListsEveryFieldWithRangeAndWhatItDoes) {
  Walker w;
  const nlohmann::json rows = w.describe()["parameters"];
  ASSERT_EQ(rows.size(), 5u);  // period, adapt, swing.height, swing.steps, gain
  EXPECT_EQ(rows[0]["name"], "gait.period");
  EXPECT_EQ(rows[0]["range"], "[0.1, 1]");
  EXPECT_EQ(rows[1]["name"], "gait.adapt");
  EXPECT_EQ(rows[1]["range"], "");
  EXPECT_EQ(rows[1]["description"], "end steps early");
  EXPECT_EQ(rows[2]["name"], "gait.swing.height");
  EXPECT_EQ(rows[3]["name"], "gait.swing.steps");
  EXPECT_EQ(rows[3]["value"], 3);
  EXPECT_EQ(rows[4]["name"], "gain");
}

TEST(StructParameter, ADefaultOutsideItsRangeIsAProgrammingError) {
  EXPECT_THROW(BadDefault(), std::logic_error);
}

TEST(Fields, OutOfRangeFindsTheFirstBadFieldDepthFirstAndNonFiniteValues) {
  Gait g;
  EXPECT_EQ(outOfRange(g), "");
  g.swing.steps = 11;
  EXPECT_EQ(outOfRange(g), "swing.steps = 11 is outside [1, 10]");
  g = Gait();
  g.period = std::nan("");
  EXPECT_NE(outOfRange(g).find("period"), std::string::npos);
}

TEST(Fields, MemoryHashesAndShowsAParameterStructLikeAnyValue) {
  Gait a;
  Gait b;
  b.swing.height = 0.02;
  Hasher ha;
  Hasher hb;
  hashValue(ha, a);
  hashValue(hb, b);
  EXPECT_NE(ha.digest(), hb.digest());
  EXPECT_EQ(valueToJson(a)["swing"]["steps"], 3);
}
