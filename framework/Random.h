#pragma once

#include <cmath>
#include <cstdint>

namespace splkit {

// splitmix64 (Steele, Lea and Flood 2014) is the project's one source of seeded randomness: integer-only, so
// a seed gives the same bits on every platform and standard library, which <random>'s distributions do not
// promise. Header-only and standard-library-only, so the plain libraries (teamcomm, behaviour) share it
// with the framework and the simulator (the one framework header they may include).
inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;  // 2^64 / golden ratio, odd

// splitmix64's output function: a bijection that scatters every input bit over the whole word.
constexpr std::uint64_t splitmixFinalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
// One splitmix64 step from x: a well-mixed hash of an integer.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  return splitmixFinalise(x + kGoldenGamma);
}
// The seed of stream `stream` of a run seeded with `seed` (the robots' noise, the radio, a trial): distinct
// seeds and streams give far-apart starting points of the generator.
constexpr std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  return seed * kGoldenGamma + stream;
}
// Two values hashed into one (a frame's noise from the run's seed and the robot's, for instance).
constexpr std::uint64_t mixSeeds(std::uint64_t a, std::uint64_t b) {
  return splitmixFinalise(a ^ (b + kGoldenGamma + (a << 6) + (a >> 2)));
}

// A seeded generator whose sequence is fixed by this code alone (std::normal_distribution differs between
// standard libraries), so a seed reproduces a run bit for bit on any platform.
class Random {
 public:
  explicit Random(std::uint64_t seed = 0) : state_(seed) {}
  std::uint64_t next() { return splitmixFinalise(state_ += kGoldenGamma); }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal (Box-Muller). Each pair of uniforms gives two independent values; the second is
  // kept for the next call (the logarithm and the cosine were about a tenth of a kinematic run).
  double normal() {
    if (spare_) {
      spare_ = false;
      return spareValue_;
    }
    double u1 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double angle = 6.283185307179586 * u2;
    spareValue_ = r * std::sin(angle);
    spare_ = true;
    return r * std::cos(angle);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::uint64_t state_;
  bool spare_ = false;
  double spareValue_ = 0.0;
};

}  // namespace splkit
