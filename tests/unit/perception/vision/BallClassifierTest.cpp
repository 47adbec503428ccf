#include "perception/vision/BallClassifier.h"

#include <gtest/gtest.h>

#include "framework/Random.h"

namespace splkit::vision {
namespace {

Mlp tinyNet() {
  Mlp net;
  net.inputs = kPatchFeatures;
  net.hidden = 2;
  net.w1.assign(2 * kPatchFeatures, 0.0f);
  net.w1[0] = 1.5f;                   // hidden 0 sees feature 0
  net.w1[kPatchFeatures + 1] = -2.f;  // hidden 1 sees feature 1
  net.b1 = {0.25f, -0.5f};
  net.w2 = {1.0f, 0.75f};
  net.b2 = -0.125f;
  return net;
}

TEST(BallClassifier, ProbabilityIsTheLogisticOfTheHiddenLayer) {
  const BallClassifier c(tinyNet());
  PatchFeatures f{};
  f[0] = 0.5f, f[1] = 0.25f;
  const double z = -0.125 + std::tanh(1.5 * 0.5 + 0.25) + 0.75 * std::tanh(-2.0 * 0.25 - 0.5);
  EXPECT_NEAR(c.probability(f), 1.0 / (1.0 + std::exp(-z)), 1e-6);
}

TEST(BallClassifier, SerializeParsesBackToTheSameBytesAndScores) {
  const BallClassifier c(tinyNet());
  const std::string text = c.serialize();
  const BallClassifier back = BallClassifier::parse(text, "model.txt");
  EXPECT_EQ(back.serialize(), text);
  PatchFeatures f{};
  f[0] = -0.3f, f[1] = 0.9f;
  EXPECT_EQ(back.probability(f), c.probability(f));
}

std::string parseError(const std::string& text) {
  try {
    BallClassifier::parse(text, "m.txt");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(BallClassifier, MalformedFilesAreRefusedWithTheirLine) {
  const std::string good = BallClassifier(tinyNet()).serialize();
  EXPECT_NE(parseError("hello\n").find("m.txt:1: not a ball classifier"), std::string::npos);
  std::string wrongFeatures = good;
  wrongFeatures.replace(wrongFeatures.find("features ") + 9, std::to_string(kPatchFeatures).size(), "7");
  EXPECT_NE(parseError(wrongFeatures).find("m.txt:3: the model takes 7 features"), std::string::npos);
  std::string nan = good;
  nan.replace(nan.find("b1\n") + 3, 1, "nan ");
  EXPECT_NE(parseError(nan).find("is not a finite number"), std::string::npos);
  EXPECT_NE(parseError(good.substr(0, good.size() / 2)).find("m.txt:"), std::string::npos);
  EXPECT_NE(parseError(good + "1\n").find("unexpected data after the model"), std::string::npos);
  EXPECT_NE(parseError(good.substr(0, good.find("hidden"))).find("ends where"), std::string::npos);
}

// Two classes no line separates (XOR of two features, among eight noise ones): the perceptron learns
// them, bit for bit the same from the same seed.
TEST(BallClassifier, TrainingLearnsXorDeterministically) {
  Random r(5);
  const int n = 3000, d = 10;
  std::vector<float> x;
  std::vector<std::uint8_t> y;
  for (int i = 0; i < n; ++i) {
    const double a = r.uniform(-1, 1), b = r.uniform(-1, 1);
    for (int k = 0; k < d; ++k)
      x.push_back(static_cast<float>(k == 0 ? a : k == 1 ? b : r.uniform(-1, 1)));
    y.push_back(a * b > 0 ? 1 : 0);
  }
  const std::vector<float> w(n, 1.0f);
  MlpTrainingOptions o;
  o.hidden = 8;
  const Mlp m = trainMlp(x, y, w, d, o);
  int right = 0;
  for (int i = 0; i < n; ++i)
    right += (m.probability(&x[i * d]) > 0.5) == (y[i] == 1);
  EXPECT_GT(right, 0.93 * n);
  const Mlp again = trainMlp(x, y, w, d, o);
  EXPECT_EQ(again.w1, m.w1);
  EXPECT_EQ(again.b2, m.b2);
  o.seed = 2;
  EXPECT_NE(trainMlp(x, y, w, d, o).w1, m.w1);
  EXPECT_THROW(trainMlp(x, y, std::vector<float>(n - 1, 1.0f), d, o), std::invalid_argument);
}

}  // namespace
}  // namespace splkit::vision
