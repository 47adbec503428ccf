#pragma once

// Parameter structs declare each tunable field once, in their visit(): the name configuration spells it
// with, the field, and what it is (its range for numbers, and a line on what it does):
//
//   struct StepParameters {
//     double duration = 0.23;
//     bool adapt = true;
//     template <class V> void visit(V&& v) const {
//       v("duration", duration, within(0.1, 1.0, "s, nominal single-support time"));
//       v("adapt", adapt, described("end the step early when the swing foot lands"));
//     }
//   };
//
// The library that owns the struct checks its ranges with outOfRange() (no other list of ranges exists);
// framework's Parameter<StepParameters> reads it from configuration field by field, with the same ranges
// and the file and line of a bad value. A field that is itself such a struct is a nested section. Memory's
// hashing and JSON accept the same visit() and ignore the spec. Header-only and standard library only, so
// pure libraries may include it (toolchain/check-layers.sh allows it like framework/Random.h).

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

namespace splkit {

// A number's closed range and what it does; integers are held exactly as doubles here.
struct Within {
  double lo;
  double hi;
  const char* doc;
};
constexpr Within within(double lo, double hi, const char* doc) {
  return {lo, hi, doc};
}

// What a field does, for fields without a range (flags, sizes checked elsewhere, nested structs).
struct Described {
  const char* doc;
};
constexpr Described described(const char* doc) {
  return {doc};
}

namespace fields {

struct SpecProbe {
  template <class F, class S>
  void operator()(const char*, const F&, const S&) const {}
};

}  // namespace fields

// A struct whose visit() gives every field a spec (a Within or a Described).
template <class T>
concept ParameterStruct = std::is_class_v<T> && requires(const T& t, fields::SpecProbe& p) {
  t.visit(p);
};

namespace fields {

inline std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

template <class F>
bool inRange(const F& value, const Within& w) {
  const auto v = static_cast<double>(value);
  return std::isfinite(v) && v >= w.lo && v <= w.hi;
}

// "name = value is outside [lo, hi]"
inline std::string rangeError(const std::string& name, double value, const Within& w) {
  return name + " = " + number(value) + " is outside [" + number(w.lo) + ", " + number(w.hi) + "]";
}

}  // namespace fields

// The first field (depth first, nested names joined by '.') outside its range or not finite, as
// "name = value is outside [lo, hi]"; empty when every field is in range.
template <ParameterStruct S>
std::string outOfRange(const S& s, const std::string& prefix = "") {
  std::string error;
  s.visit([&](const char* name, const auto& field, const auto& spec) {
    if (!error.empty()) return;
    using F = std::decay_t<decltype(field)>;
    using Spec = std::decay_t<decltype(spec)>;
    const std::string path = prefix + name;
    if constexpr (ParameterStruct<F>) {
      error = outOfRange(field, path + ".");
    } else if constexpr (std::is_same_v<Spec, Within>) {
      static_assert(std::is_arithmetic_v<F>, "within() is for numbers");
      if (!fields::inRange(field, spec)) error = fields::rangeError(path, static_cast<double>(field), spec);
    }
  });
  return error;
}

}  // namespace splkit
