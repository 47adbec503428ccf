#pragma once

// The learned ball verifier (issue 21): a small multilayer perceptron over a candidate's patch
// (BallPatch), one hidden layer of tanh units and a logistic output, the probability that the patch is
// a ball. Trained by `splkit train-ball` (docs/vision-real.md) from real labelled patches plus rendered
// ones; the model is a text file (config/vision/ball_classifier.txt) written with round-trip precision,
// so that the same training gives the same bytes and CI can compare them.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/vision/BallPatch.h"

namespace splkit::vision {

// A model file that cannot be used: says where (origin:line) and what.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Mlp {
  int inputs = 0, hidden = 0;
  std::vector<float> w1;  // hidden x inputs, row-major
  std::vector<float> b1;  // hidden
  std::vector<float> w2;  // hidden
  float b2 = 0;

  bool empty() const { return hidden == 0; }
  // The logistic output in 0..1; `x` holds `inputs` values.
  double probability(const float* x) const;
};

// An ensemble of perceptrons trained from different seeds on the same patches; its probability is their
// mean. Each alone varies much with its seed on so few real balls (the simulated false-positive rate
// of one ranged 0.002-0.016 over seeds), and the mean varies less.
class BallClassifier {
 public:
  BallClassifier() = default;
  explicit BallClassifier(Mlp net);
  explicit BallClassifier(std::vector<Mlp> members);

  // Parses the text format; ModelError "origin:line: what" on anything malformed (wrong header or
  // feature count, a non-finite or missing number, trailing data).
  static BallClassifier parse(const std::string& text, const std::string& origin);
  std::string serialize() const;

  bool loaded() const { return !members_.empty(); }
  double probability(const PatchFeatures& features) const;
  const std::vector<Mlp>& members() const { return members_; }

 private:
  std::vector<Mlp> members_;
};

struct MlpTrainingOptions {
  int hidden = 32;
  int epochs = 30;
  int batch = 64;
  double learningRate = 0.003;  // Adam
  double weightDecay = 1e-3;    // L2 on the weights
  std::uint64_t seed = 1;
};

// Trains a perceptron on samples (row-major, `inputs` per sample) with labels 0/1 and per-sample
// weights, by Adam on the weighted cross-entropy; single-threaded and seeded, so the same data give the
// same bits. Throws std::invalid_argument on inconsistent sizes.
Mlp trainMlp(const std::vector<float>& samples, const std::vector<std::uint8_t>& labels,
             const std::vector<float>& weights, int inputs, const MlpTrainingOptions& options);

}  // namespace splkit::vision
