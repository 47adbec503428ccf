#include "perception/vision/BallClassifier.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace splkit::vision {

namespace {

constexpr const char* kHeader = "splkit-ball-classifier 2";

// Reads whitespace-separated tokens and keeps the line number for messages.
struct Tokens {
  const std::string& text;
  const std::string& origin;
  std::size_t pos = 0;
  int line = 1;

  [[noreturn]] void fail(const std::string& what) const {
    throw ModelError(origin + ":" + std::to_string(line) + ": " + what);
  }
  std::string next(const char* expected) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) {
      if (text[pos++] == '\n') ++line;
    }
    if (pos >= text.size()) fail(std::string("ends where ") + expected + " was expected");
    const std::size_t start = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos])))
      ++pos;
    return text.substr(start, pos - start);
  }
  void keyword(const char* word) {
    if (next(word) != word) fail(std::string("'") + word + "' expected");
  }
  float number(const char* what) {
    const std::string t = next(what);
    char* end = nullptr;
    errno = 0;
    const float v = std::strtof(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) {
      fail(std::string(what) + ": '" + t + "' is not a finite number");
    }
    return v;
  }
  int count(const char* what, int lo, int hi) {
    const float v = number(what);
    if (v != std::floor(v) || v < lo || v > hi) {
      fail(std::string(what) + " must be a whole number in " + std::to_string(lo) + ".." +
           std::to_string(hi));
    }
    return static_cast<int>(v);
  }
  void numbers(std::vector<float>& out, std::size_t n, const char* what) {
    out.resize(n);
    for (float& v : out)
      v = number(what);
  }
  void end() {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) {
      if (text[pos++] == '\n') ++line;
    }
    if (pos < text.size()) fail("unexpected data after the model");
  }
};

void writeRow(std::ostringstream& out, const float* v, int n) {
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v[i]));  // 9 digits: floats round-trip
    out << (i ? " " : "") << buf;
  }
  out << "\n";
}

}  // namespace

double Mlp::probability(const float* x) const {
  double z = b2;
  for (int h = 0; h < hidden; ++h) {
    const float* w = w1.data() + static_cast<std::size_t>(h) * inputs;
    float a = b1[h];
    for (int i = 0; i < inputs; ++i)
      a += w[i] * x[i];
    z += w2[h] * std::tanh(a);
  }
  return 1.0 / (1.0 + std::exp(-z));
}

BallClassifier::BallClassifier(Mlp net) : members_{std::move(net)} {}
BallClassifier::BallClassifier(std::vector<Mlp> members) : members_(std::move(members)) {}

double BallClassifier::probability(const PatchFeatures& features) const {
  if (members_.empty()) return 0.0;
  double sum = 0;
  for (const Mlp& m : members_)
    sum += m.probability(features.data());
  return sum / static_cast<double>(members_.size());
}

namespace {

Mlp parseMember(Tokens& t) {
  Mlp net;
  t.keyword("features");
  net.inputs = t.count("features", 1, 100000);
  if (net.inputs != kPatchFeatures) {
    t.fail("the model takes " + std::to_string(net.inputs) + " features, this build's patches have " +
           std::to_string(kPatchFeatures));
  }
  t.keyword("hidden");
  net.hidden = t.count("hidden", 1, 1024);
  t.keyword("w1");
  t.numbers(net.w1, static_cast<std::size_t>(net.hidden) * net.inputs, "a w1 weight");
  t.keyword("b1");
  t.numbers(net.b1, net.hidden, "a b1 bias");
  t.keyword("w2");
  t.numbers(net.w2, net.hidden, "a w2 weight");
  t.keyword("b2");
  net.b2 = t.number("the b2 bias");
  return net;
}

}  // namespace

BallClassifier BallClassifier::parse(const std::string& text, const std::string& origin) {
  Tokens t{text, origin};
  const std::string first = text.substr(0, text.find('\n'));
  if (first != kHeader)
    t.fail(std::string("not a ball classifier (the first line must be '") + kHeader + "')");
  t.pos = first.size();
  t.keyword("members");
  const int n = t.count("members", 1, 64);
  std::vector<Mlp> members;
  for (int i = 0; i < n; ++i)
    members.push_back(parseMember(t));
  t.end();
  return BallClassifier(std::move(members));
}

std::string BallClassifier::serialize() const {
  std::ostringstream out;
  out << kHeader << "\nmembers " << members_.size() << "\n";
  for (const Mlp& m : members_) {
    out << "features " << m.inputs << "\nhidden " << m.hidden << "\nw1\n";
    for (int h = 0; h < m.hidden; ++h)
      writeRow(out, m.w1.data() + static_cast<std::size_t>(h) * m.inputs, m.inputs);
    out << "b1\n";
    writeRow(out, m.b1.data(), m.hidden);
    out << "w2\n";
    writeRow(out, m.w2.data(), m.hidden);
    out << "b2\n";
    writeRow(out, &m.b2, 1);
  }
  return out.str();
}

}  // namespace splkit::vision
