// trainMlp (BallClassifier.h): Adam on the weighted cross-entropy of a one-hidden-layer perceptron.
// Everything runs in one thread in a fixed order, so the same samples and seed give the same bits.

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "framework/Random.h"
#include "perception/vision/BallClassifier.h"

namespace splkit::vision {

namespace {

// The parameters as one vector (w1, b1, w2, b2), with Adam's moments beside them.
struct Params {
  int in = 0, hid = 0;
  std::vector<double> p, m, v, g;
  std::size_t w1() const { return 0; }
  std::size_t b1() const { return static_cast<std::size_t>(in) * hid; }
  std::size_t w2() const { return b1() + hid; }
  std::size_t b2() const { return w2() + hid; }
  std::size_t size() const { return b2() + 1; }
};

Params initialParams(int in, int hid, Random& rng) {
  Params P;
  P.in = in, P.hid = hid;
  P.p.assign(P.size(), 0.0);
  P.m = P.v = P.g = P.p;
  const double a1 = std::sqrt(6.0 / (in + hid)), a2 = std::sqrt(6.0 / (hid + 1));  // Glorot
  for (std::size_t i = P.w1(); i < P.b1(); ++i)
    P.p[i] = rng.uniform(-a1, a1);
  for (std::size_t i = P.w2(); i < P.b2(); ++i)
    P.p[i] = rng.uniform(-a2, a2);
  return P;
}

// The first layer's weights input-major (wT[i * hid + j] = w1[j][i]), refreshed after each step: the
// hidden sums then run side by side, each still adding its terms in input order, so the bits are those
// of one dot product at a time (which waits on every add: 3-4 times slower on 210 inputs).
void transposeFirstLayer(const Params& P, std::vector<double>& wT) {
  wT.resize(static_cast<std::size_t>(P.in) * P.hid);
  for (int j = 0; j < P.hid; ++j)
    for (int i = 0; i < P.in; ++i)
      wT[static_cast<std::size_t>(i) * P.hid + j] = P.p[P.w1() + static_cast<std::size_t>(j) * P.in + i];
}

// Adds one sample's gradient to P.g; returns its loss. h holds the hidden sums, then their activations.
double accumulate(Params& P, const std::vector<double>& wT, const float* x, double y, double weight,
                  std::vector<double>& h) {
  for (int j = 0; j < P.hid; ++j)
    h[j] = P.p[P.b1() + j];
  for (int i = 0; i < P.in; ++i) {
    const double xi = x[i];
    const double* w = &wT[static_cast<std::size_t>(i) * P.hid];
    for (int j = 0; j < P.hid; ++j)
      h[j] += w[j] * xi;
  }
  double z = P.p[P.b2()];
  for (int j = 0; j < P.hid; ++j) {
    h[j] = std::tanh(h[j]);
    z += P.p[P.w2() + j] * h[j];
  }
  const double prob = 1.0 / (1.0 + std::exp(-z));
  const double gz = weight * (prob - y);
  P.g[P.b2()] += gz;
  for (int j = 0; j < P.hid; ++j) {
    P.g[P.w2() + j] += gz * h[j];
    const double gh = gz * P.p[P.w2() + j] * (1.0 - h[j] * h[j]);
    P.g[P.b1() + j] += gh;
    double* gw = &P.g[P.w1() + static_cast<std::size_t>(j) * P.in];
    for (int i = 0; i < P.in; ++i)
      gw[i] += gh * x[i];
  }
  const double eps = 1e-12;
  return -weight * (y * std::log(prob + eps) + (1 - y) * std::log(1 - prob + eps));
}

void adamStep(Params& P, double lr, double decay, double scale, long t) {
  constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  const double c1 = 1 - std::pow(b1, static_cast<double>(t)), c2 = 1 - std::pow(b2, static_cast<double>(t));
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool weight = i < P.b1() || (i >= P.w2() && i < P.b2());
    const double g = P.g[i] * scale + (weight ? decay * P.p[i] : 0.0);
    P.m[i] = b1 * P.m[i] + (1 - b1) * g;
    P.v[i] = b2 * P.v[i] + (1 - b2) * g * g;
    P.p[i] -= lr * (P.m[i] / c1) / (std::sqrt(P.v[i] / c2) + eps);
    P.g[i] = 0;
  }
}

Mlp toMlp(const Params& P) {
  Mlp net;
  net.inputs = P.in, net.hidden = P.hid;
  const auto f = [](double v) { return static_cast<float>(v); };
  for (std::size_t i = P.w1(); i < P.b1(); ++i)
    net.w1.push_back(f(P.p[i]));
  for (std::size_t i = P.b1(); i < P.w2(); ++i)
    net.b1.push_back(f(P.p[i]));
  for (std::size_t i = P.w2(); i < P.b2(); ++i)
    net.w2.push_back(f(P.p[i]));
  net.b2 = f(P.p[P.b2()]);
  return net;
}

}  // namespace

Mlp trainMlp(const std::vector<float>& samples, const std::vector<std::uint8_t>& labels,
             const std::vector<float>& weights, int inputs, const MlpTrainingOptions& o) {
  const std::size_t n = labels.size();
  if (inputs <= 0 || n == 0 || samples.size() != n * static_cast<std::size_t>(inputs) ||
      weights.size() != n || o.hidden <= 0 || o.epochs <= 0 || o.batch <= 0) {
    throw std::invalid_argument("trainMlp: samples, labels and weights disagree in size, or empty options");
  }
  Random rng(o.seed);
  Params P = initialParams(inputs, o.hidden, rng);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> h(o.hidden), wT;
  long t = 0;
  for (int e = 0; e < o.epochs; ++e) {
    for (std::size_t i = n - 1; i > 0; --i)
      std::swap(order[i], order[rng.next() % (i + 1)]);  // Fisher-Yates
    for (std::size_t s = 0; s < n; s += o.batch) {
      const std::size_t end = std::min(n, s + o.batch);
      transposeFirstLayer(P, wT);
      for (std::size_t k = s; k < end; ++k) {
        const std::size_t i = order[k];
        accumulate(P, wT, &samples[i * inputs], labels[i], weights[i], h);
      }
      adamStep(P, o.learningRate, o.weightDecay, 1.0 / static_cast<double>(end - s), ++t);
    }
  }
  return toMlp(P);
}

}  // namespace splkit::vision
