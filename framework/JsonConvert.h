#pragma once

// Strict conversion of JSON values to C++ argument types for methods called by name. Strict means no
// silent coercion: a string is never a number, 3.5 is never an int, and an int out of the type's range
// is an error. Errors say what was expected and what arrived.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/MemoryTypes.h"

namespace splkit {

class ConversionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

std::string describeJson(const nlohmann::json& j);  // "string \"abc\"", "number 3.5", ...

template <class T>
struct JsonConvert;

template <class T>
T fromJson(const nlohmann::json& j) {
  return JsonConvert<std::remove_cvref_t<T>>::from(j);
}
template <class T>
std::string jsonTypeName() {
  return JsonConvert<std::remove_cvref_t<T>>::name();
}

template <>
struct JsonConvert<nlohmann::json> {
  static nlohmann::json from(const nlohmann::json& j) { return j; }
  static std::string name() { return "any"; }
};

template <>
struct JsonConvert<bool> {
  static bool from(const nlohmann::json& j) {
    if (!j.is_boolean()) throw ConversionError("expected a boolean, got " + describeJson(j));
    return j.get<bool>();
  }
  static std::string name() { return "bool"; }
};

template <class T>
requires(std::is_integral_v<T> && !std::is_same_v<T, bool>) struct JsonConvert<T> {
  static T from(const nlohmann::json& j) {
    if (!j.is_number_integer()) throw ConversionError("expected an integer, got " + describeJson(j));
    if (j.is_number_unsigned()) {
      const auto v = j.get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
        throw ConversionError("integer " + j.dump() + " is out of range for " + name());
      }
      return static_cast<T>(v);
    }
    const auto v = j.get<std::int64_t>();
    if constexpr (std::is_unsigned_v<T>) {
      if (v < 0) throw ConversionError("integer " + j.dump() + " is out of range for " + name());
      if (static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
        throw ConversionError("integer " + j.dump() + " is out of range for " + name());
      }
    } else {
      if (v < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
          v > static_cast<std::int64_t>(std::numeric_limits<T>::max())) {
        throw ConversionError("integer " + j.dump() + " is out of range for " + name());
      }
    }
    return static_cast<T>(v);
  }
  static std::string name() { return typeName<T>(); }
};

template <class T>
requires std::is_floating_point_v<T>
struct JsonConvert<T> {
  static T from(const nlohmann::json& j) {
    if (!j.is_number()) throw ConversionError("expected a number, got " + describeJson(j));
    return j.get<T>();
  }
  static std::string name() { return typeName<T>(); }
};

template <>
struct JsonConvert<std::string> {
  static std::string from(const nlohmann::json& j) {
    if (!j.is_string()) throw ConversionError("expected a string, got " + describeJson(j));
    return j.get<std::string>();
  }
  static std::string name() { return "string"; }
};

template <class T>
struct JsonConvert<std::vector<T>> {
  static std::vector<T> from(const nlohmann::json& j) {
    if (!j.is_array())
      throw ConversionError("expected an array of " + jsonTypeName<T>() + ", got " + describeJson(j));
    std::vector<T> out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
      try {
        out.push_back(fromJson<T>(j[i]));
      } catch (const ConversionError& e) {
        throw ConversionError("element " + std::to_string(i) + ": " + e.what());
      }
    }
    return out;
  }
  static std::string name() { return "array of " + jsonTypeName<T>(); }
};

template <class T, std::size_t N>
struct JsonConvert<std::array<T, N>> {
  static std::array<T, N> from(const nlohmann::json& j) {
    if (!j.is_array() || j.size() != N) {
      throw ConversionError("expected an array of " + std::to_string(N) + " " + jsonTypeName<T>() + ", got " +
                            describeJson(j));
    }
    std::array<T, N> out{};
    for (std::size_t i = 0; i < N; ++i)
      out[i] = fromJson<T>(j[i]);
    return out;
  }
  static std::string name() { return "array of " + std::to_string(N) + " " + jsonTypeName<T>(); }
};

template <class S, int R>
requires(R > 0) struct JsonConvert<Eigen::Matrix<S, R, 1>> {
  static Eigen::Matrix<S, R, 1> from(const nlohmann::json& j) {
    const auto a = JsonConvert<std::array<S, static_cast<std::size_t>(R)>>::from(j);
    Eigen::Matrix<S, R, 1> out;
    for (int i = 0; i < R; ++i)
      out(i) = a[static_cast<std::size_t>(i)];
    return out;
  }
  static std::string name() { return "vector of " + std::to_string(R) + " " + jsonTypeName<S>(); }
};

// Results go back as JSON through ValueTraits (the same view introspection gives).
template <class T>
nlohmann::json resultToJson(const T& v) {
  if constexpr (std::is_same_v<T, nlohmann::json>) {
    return v;
  } else {
    return valueToJson(v);
  }
}

}  // namespace splkit
