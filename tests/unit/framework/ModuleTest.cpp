#include "framework/Module.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "framework/Broker.h"

using namespace splkit;

namespace {

class Tuner final : public Module {
 public:
  Tuner() : Module("Tuner", "Holds a gain") {
    bindMethod("setGain", "Sets the gain", {{"gain", "new gain"}}, &Tuner::setGain);
    bindMethod("gain", "Current gain", {}, &Tuner::currentGain);
    bindMethod("scale", "Scales values", {{"values", "numbers"}, {"factor", "multiplier"}}, &Tuner::scale);
    bindMethod("label", "Names a joint", {{"index", "joint index"}, {"name", "label"}}, &Tuner::label);
  }
  void cycle() override {}
  void setGain(double g) { gain_ = g; }
  double currentGain() const { return gain_; }
  std::vector<double> scale(std::vector<double> v, double f) {
    for (auto& x : v)
      x *= f;
    return v;
  }
  std::string label(int index, std::string name) { return name + "#" + std::to_string(index); }

  Parameter<double> weight{this, "weight", 0.5, "A weight", 0.0, 1.0};
  Parameter<std::string> mode{this, "mode", "fast", "A mode"};
  Parameter<std::vector<int>> ids{this, "ids", {1, 2}, "Some ids"};

 private:
  double gain_ = 1.0;
};

}  // namespace

TEST(Module, BoundMethodsAreCallableByNameWithTypeChecks) {
  Tuner t;
  EXPECT_TRUE(t.callMethod("setGain", {2.5}).is_null());
  EXPECT_EQ(t.callMethod("gain", nlohmann::json::array()), 2.5);
  EXPECT_EQ(t.callMethod("scale", {{1.0, 2.0}, 3.0}), nlohmann::json({3.0, 6.0}));
  EXPECT_EQ(t.callMethod("label", {3, "knee"}), "knee#3");
}

TEST(Module, WrongArgumentsAreClearErrors) {
  Tuner t;
  auto message = [&](const char* method, const nlohmann::json& args) {
    try {
      t.callMethod(method, args);
    } catch (const CallError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("setGain", {"abc"}).find("argument 1 'gain': expected a number, got string"),
            std::string::npos);
  EXPECT_NE(message("setGain", nlohmann::json::array()).find("takes 1 argument (gain), got 0"),
            std::string::npos);
  EXPECT_NE(message("label", {3.5, "x"}).find("expected an integer"), std::string::npos);
  EXPECT_NE(message("label", {5000000000LL, "x"}).find("out of range"), std::string::npos);
  EXPECT_NE(message("scale", {{1, "x"}, 2}).find("element 1"), std::string::npos);
  EXPECT_NE(
      message("nothing", nlohmann::json::array()).find("has no method 'nothing' (methods: setGain, gain"),
      std::string::npos);
  EXPECT_NE(message("setGain", 2.0).find("must be a JSON array"), std::string::npos);
}

TEST(Module, DescribeListsMethodsSignaturesAndParameters) {
  Tuner t;
  const auto d = t.describe();
  EXPECT_EQ(d["name"], "Tuner");
  EXPECT_EQ(d["methods"][0]["signature"], "setGain(gain: double) -> void");
  EXPECT_EQ(d["methods"][2]["signature"].get<std::string>().rfind(
                "scale(values: array of double, factor: double) -> std::vector<double", 0),
            0u);
  EXPECT_EQ(d["parameters"][0]["name"], "weight");
  EXPECT_EQ(d["parameters"][0]["range"], "[0, 1]");
}

TEST(Module, ParametersComeFromConfigurationAndAreValidated) {
  Tuner t;
  const Config c =
      Config::fromString("Tuner:\n  weight: 0.75\n  mode: slow\n  ids: [4, 5, 6]\n", "params.yaml");
  t.configure(c.root()["Tuner"]);
  EXPECT_DOUBLE_EQ(t.weight(), 0.75);
  EXPECT_EQ(t.mode(), "slow");
  EXPECT_EQ(t.ids(), (std::vector<int>{4, 5, 6}));
}

TEST(Module, OutOfRangeWrongTypeAndUnknownParametersNameFileAndLine) {
  auto error = [](const std::string& yaml) {
    Tuner t;
    try {
      t.configure(Config::fromString(yaml, "p.yaml").root());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("weight: 2.0\n").find("p.yaml:1:"), std::string::npos);
  EXPECT_NE(error("mode: x\nweight: abc\n").find("p.yaml:2:"), std::string::npos);
  const std::string unknown = error("wieght: 0.3\n");
  EXPECT_NE(unknown.find("p.yaml:1:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("weight"), std::string::npos) << unknown;
}

TEST(Broker, CallsByNameBlockingAndAsynchronous) {
  Broker broker;
  broker.registerModule(std::make_shared<Tuner>());
  Proxy tuner(broker, "Tuner");
  tuner.call<void>("setGain", 4.0);
  EXPECT_DOUBLE_EQ(tuner.call<double>("gain"), 4.0);
  auto f = tuner.post("scale", std::vector<double>{1.0, 2.0}, 0.5);
  EXPECT_EQ(f.get(), nlohmann::json({0.5, 1.0}));
  auto bad = tuner.post("setGain", "oops");
  EXPECT_THROW(bad.get(), CallError);
}

TEST(Broker, UnknownModulesAndDuplicatesAreErrors) {
  Broker broker;
  broker.registerModule(std::make_shared<Tuner>());
  EXPECT_THROW(broker.registerModule(std::make_shared<Tuner>()), CallError);
  try {
    Proxy p(broker, "Tunr");
    FAIL();
  } catch (const CallError& e) {
    EXPECT_NE(std::string(e.what()).find("modules: Tuner"), std::string::npos);
  }
  auto f = broker.post("Nobody", "x", nlohmann::json::array());
  EXPECT_THROW(f.get(), CallError);
  Proxy tuner(broker, "Tuner");
  EXPECT_THROW(tuner.call<std::string>("gain"), CallError);  // returns a number, not a string
}

TEST(Broker, ManyAsynchronousCallsFromSeveralThreadsAllComplete) {
  Broker broker;
  broker.registerModule(std::make_shared<Tuner>());
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      Proxy p(broker, "Tuner");
      for (int i = 0; i < 200; ++i) {
        if (p.post("label", i, "j").get() == "j#" + std::to_string(i)) ++ok;
      }
    });
  }
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(ok.load(), 800);
}
