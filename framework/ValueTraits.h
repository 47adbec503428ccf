#pragma once

// How memory values are hashed (for the run digest) and shown as JSON (for introspection).
// Supported out of the box: arithmetic types, enums, std::string, std::vector, std::array, std::optional,
// std::pair, Eigen matrices, std::shared_ptr<const T> (the pointee), and any struct that lists its fields
// with a visit() member:
//
//   struct Pose2 {
//     double x = 0, y = 0, theta = 0;
//     template <class V> void visit(V&& v) const { v("x", x); v("y", y); v("theta", theta); }
//   };
//
// Parameter structs (framework/Fields.h) pass a third argument, the field's spec, which is ignored here.
// Anything else is a compile error at the memory key that uses it, rather than a digest that silently
// skips bytes or hashes struct padding (which would break bit-identical determinism).

#include <Eigen/Core>
#include <array>
#include <concepts>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "framework/Hash.h"

namespace splkit {

template <class T>
struct ValueTraits;

template <class T>
concept HasValueTraits = requires(Hasher& h, const T& v) {
  ValueTraits<T>::hash(h, v);
  { ValueTraits<T>::json(v) } -> std::convertible_to<nlohmann::json>;
};

namespace detail {
struct FieldProbe {
  template <class F, class... Spec>
  void operator()(const char*, const F&, const Spec&...) const {}
};
template <class E>
struct IsEigenMatrix : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct IsEigenMatrix<Eigen::Matrix<S, R, C, O, MR, MC>> : std::true_type {};
}  // namespace detail

template <class T>
concept Visitable = requires(const T& t, detail::FieldProbe& p) {
  t.visit(p);
};

template <class T>
void hashValue(Hasher& h, const T& v) {
  ValueTraits<T>::hash(h, v);
}
template <class T>
nlohmann::json valueToJson(const T& v) {
  return ValueTraits<T>::json(v);
}

template <class T>
requires std::is_arithmetic_v<T>
struct ValueTraits<T> {
  static void hash(Hasher& h, const T& v) {
    std::uint64_t bits = 0;
    static_assert(sizeof(T) <= 8);
    std::memcpy(&bits, &v, sizeof(T));
    h.u64(bits);
  }
  static nlohmann::json json(const T& v) { return v; }
};

template <class T>
requires std::is_enum_v<T>
struct ValueTraits<T> {
  using U = std::underlying_type_t<T>;
  static void hash(Hasher& h, const T& v) { ValueTraits<U>::hash(h, static_cast<U>(v)); }
  static nlohmann::json json(const T& v) { return static_cast<U>(v); }
};

template <>
struct ValueTraits<std::string> {
  static void hash(Hasher& h, const std::string& v) { h.string(v); }
  static nlohmann::json json(const std::string& v) { return v; }
};

namespace detail {
template <class Range>
nlohmann::json rangeToJson(const Range& r) {
  auto out = nlohmann::json::array();
  for (const auto& e : r)
    out.push_back(valueToJson(e));
  return out;
}
}  // namespace detail

template <class T, class A>
struct ValueTraits<std::vector<T, A>> {
  static void hash(Hasher& h, const std::vector<T, A>& v) {
    h.u64(v.size());
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {  // vector<bool> has no data()
      h.bytes(v.data(), v.size() * sizeof(T));
    } else {
      for (const auto& e : v)
        hashValue(h, e);
    }
  }
  static nlohmann::json json(const std::vector<T, A>& v) { return detail::rangeToJson(v); }
};

template <class T, std::size_t N>
struct ValueTraits<std::array<T, N>> {
  static void hash(Hasher& h, const std::array<T, N>& v) {
    for (const auto& e : v)
      hashValue(h, e);
  }
  static nlohmann::json json(const std::array<T, N>& v) { return detail::rangeToJson(v); }
};

template <class T>
struct ValueTraits<std::optional<T>> {
  static void hash(Hasher& h, const std::optional<T>& v) {
    h.u64(v.has_value());
    if (v) hashValue(h, *v);
  }
  static nlohmann::json json(const std::optional<T>& v) { return v ? valueToJson(*v) : nlohmann::json(); }
};

template <class A, class B>
struct ValueTraits<std::pair<A, B>> {
  static void hash(Hasher& h, const std::pair<A, B>& v) {
    hashValue(h, v.first);
    hashValue(h, v.second);
  }
  static nlohmann::json json(const std::pair<A, B>& v) {
    return nlohmann::json::array({valueToJson(v.first), valueToJson(v.second)});
  }
};

// One of several kinds (a message): the index, then the value; as JSON, {"kind": index, "value": ...}.
template <class... Ts>
struct ValueTraits<std::variant<Ts...>> {
  static void hash(Hasher& h, const std::variant<Ts...>& v) {
    h.u64(v.index());
    std::visit([&h](const auto& x) { hashValue(h, x); }, v);
  }
  static nlohmann::json json(const std::variant<Ts...>& v) {
    return std::visit(
        [&v](const auto& x) {
          return nlohmann::json{{"kind", v.index()}, {"value", valueToJson(x)}};
        },
        v);
  }
};

// Shared immutable buffers (camera images): hashed and shown by content, passed by reference count.
template <class T>
struct ValueTraits<std::shared_ptr<const T>> {
  static void hash(Hasher& h, const std::shared_ptr<const T>& v) {
    h.u64(v != nullptr);
    if (v) hashValue(h, *v);
  }
  static nlohmann::json json(const std::shared_ptr<const T>& v) {
    return v ? valueToJson(*v) : nlohmann::json();
  }
};

template <class T>
requires detail::IsEigenMatrix<T>::value struct ValueTraits<T> {
  static void hash(Hasher& h, const T& m) {
    h.u64(static_cast<std::uint64_t>(m.rows()) << 32 | static_cast<std::uint64_t>(m.cols()));
    for (Eigen::Index i = 0; i < m.size(); ++i)
      hashValue(h, m.data()[i]);
  }
  // Vectors as flat arrays, matrices as arrays of rows.
  static nlohmann::json json(const T& m) {
    auto out = nlohmann::json::array();
    if (m.cols() == 1 || m.rows() == 1) {
      for (Eigen::Index i = 0; i < m.size(); ++i)
        out.push_back(m(i));
      return out;
    }
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      auto row = nlohmann::json::array();
      for (Eigen::Index c = 0; c < m.cols(); ++c)
        row.push_back(m(r, c));
      out.push_back(std::move(row));
    }
    return out;
  }
};

template <class T>
requires Visitable<T> &&(!std::is_arithmetic_v<T>)&&(!std::is_enum_v<T>)&&(
    !detail::IsEigenMatrix<T>::value) struct ValueTraits<T> {
  static void hash(Hasher& h, const T& v) {
    v.visit([&h](const char*, const auto& field, const auto&...) { hashValue(h, field); });
  }
  static nlohmann::json json(const T& v) {
    auto out = nlohmann::json::object();
    v.visit([&out](const char* name, const auto& field, const auto&...) { out[name] = valueToJson(field); });
    return out;
  }
};

}  // namespace splkit
