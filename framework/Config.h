// Layered YAML configuration with error messages that point at the offending file, line and column.
//
// yaml-cpp nodes are only used while loading: they do not know their file name and merging them loses
// their marks. Every file is therefore converted into an immutable ConfigNode tree that keeps a
// SourceLocation per node, and layers (defaults, robot, scenario, ...) are combined with Config::overlay().
//
// Typed access is strict on purpose: a config typo on a robot should stop the start-up with a precise
// message instead of silently turning into a default value. Known limits:
//   * Tags (!!str, !custom) are ignored; quoted and plain scalars are treated alike, so "42" converts to
//     an integer just like 42 does.
//   * Nodes reached through an alias report the location of the anchored original, not of the alias.
//   * yaml-cpp places an empty value ("key:" or "-" followed by a newline) at the next token. Empty map
//     values are reported at their key instead; empty sequence items still point at the next token.
//   * Only one YAML document per file; "---" separated multi-document files are rejected.
//   * Integers must be plain decimal (no 0x, 0o, 1_000, leading zeros); floating point values may not
//     underflow to zero or overflow (both are reported as out of range).
//   * "<<" merge keys are resolved here (yaml-cpp 0.7 does not); explicit keys win over merged ones.
//   * At most 200000 nodes after alias expansion and 256 levels of nesting; more is rejected as an error
//     (this also catches "billion laughs" documents and recursive aliases).
//   * Lookups in maps are linear; config maps are small, and this keeps file order for free.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace splkit {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 means "the file as a whole"
  int column = 0;  // 1-based; 0 means "the whole line"

  // "file:line:col", "file:line" without a column, just "file" without a line.
  std::string str() const;
  bool operator==(const SourceLocation&) const = default;
};

class ConfigError : public std::runtime_error {
 public:
  // what() is "<where.str()>: <message>", or only the message if the location is completely unknown.
  ConfigError(SourceLocation where, const std::string& message);

  const SourceLocation& where() const { return where_; }
  // The message without the location prefix (but including the key path, if any).
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

class ConfigNode;

// Converts a ConfigNode to T for ConfigNode::as<T>(). Specialize it to make your own types loadable:
//   template <> struct splkit::ConfigConverter<Vector2f> {
//     static Vector2f convert(const ConfigNode& node) { auto a = node.as<std::array<float, 2>>(); ... }
//   };
// Converters report problems through node.fail() / node.failExpected() so errors carry location and path.
template <class T>
struct ConfigConverter;

namespace detail {
struct ConfigNodeFactory;
}

class ConfigNode {
 public:
  enum class Kind { Null, Scalar, Map, Sequence };

  // An absent node: isDefined() is false, lookups on it yield further absent nodes.
  ConfigNode() = default;

  bool isDefined() const;
  // Absent nodes report Kind::Null, but isNull() is only true for an explicit null ("~", "null", "key:").
  Kind kind() const;
  bool isMap() const { return isDefined() && kind() == Kind::Map; }
  bool isSequence() const { return isDefined() && kind() == Kind::Sequence; }
  bool isScalar() const { return isDefined() && kind() == Kind::Scalar; }
  bool isNull() const { return isDefined() && kind() == Kind::Null; }

  // Where this node was written. An absent child reports its parent's location, because that is where the
  // missing entry would have to be added.
  const SourceLocation& location() const;
  // For a value inside a map: the location of its key (better for "unknown key" style errors).
  // Otherwise the same as location().
  const SourceLocation& keyLocation() const;
  // Key path from the root, e.g. "threads[1].period_ms"; "" for the root. Keys that contain separators
  // or whitespace are written as ["odd.key"] so paths stay unambiguous.
  const std::string& path() const;

  bool has(std::string_view key) const;
  // Never throws: a missing key, a non-map node or an out-of-range index give an absent node whose path
  // and location still allow a precise error later on.
  ConfigNode operator[](std::string_view key) const;
  ConfigNode operator[](std::size_t index) const;

  // Number of entries of a map or sequence, 0 for everything else.
  std::size_t size() const;
  // Map keys in file order (after overlay: lower layer's keys first, new keys of upper layers appended).
  std::vector<std::string> keys() const;
  // Sequence elements; for maps the values in key order.
  std::vector<ConfigNode> elements() const;
  // The raw scalar text; throws ConfigError for anything but a scalar.
  const std::string& scalar() const;

  // Strict typed conversion, throws ConfigError with location and path on mismatch. Supported out of the
  // box: bool (true/false only), integral types (decimal, range checked), float/double (finite),
  // std::string, std::vector<T>, std::array<T, N>, std::map<std::string, T>, std::optional<T> (absent or
  // null -> nullopt) and ConfigNode itself. See ConfigConverter for adding types.
  template <class T>
  T as() const {
    return ConfigConverter<T>::convert(*this);
  }
  // The fallback is used if the key is absent or its value is null; a present value must convert.
  // Also returns the fallback if this node itself is absent or null, so optional sections need no checks.
  template <class T>
  T get(std::string_view key, const T& fallback) const {
    requireMapOrNothing();
    ConfigNode child = (*this)[key];
    if (!child.isDefined() || child.isNull()) return fallback;
    return child.as<T>();
  }
  // Lets get("name", "literal") work without spelling out std::string.
  std::string get(std::string_view key, const char* fallback) const {
    return get<std::string>(key, std::string(fallback));
  }
  // Throws "missing required key 'x'" at this map's location if the key is absent.
  template <class T>
  T required(std::string_view key) const {
    return requiredChild(key).as<T>();
  }
  // as<T>() plus lo <= value <= hi, otherwise "path: 0 is out of range [1, 1000]".
  template <class T>
  T asInRange(const T& lo, const T& hi) const;

  // Every key of this map must be in `allowed`; otherwise throws at the first unknown key:
  // "unknown key 'perod_ms' in 'threads[0]' (did you mean 'period_ms'?; allowed: name, period_ms)".
  // Absent and null nodes pass (they have no keys); scalars and sequences fail with "expected a map".
  void checkKeys(std::initializer_list<std::string_view> allowed) const;
  void checkKeys(const std::vector<std::string>& allowed) const;

  // Throws ConfigError at this node's location with "path: message" (just the message for the root).
  [[noreturn]] void fail(const std::string& message) const;
  // fail("expected <what>, got <describe()>"), or "missing (expected <what>)" for an absent node.
  [[noreturn]] void failExpected(std::string_view what) const;
  // Short description for error messages: "'text'", "null", "a map", "a sequence" or "nothing".
  std::string describe() const;

 private:
  friend class Config;
  friend struct detail::ConfigNodeFactory;
  struct Data;

  explicit ConfigNode(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  ConfigNode absentChild(std::string path) const;
  ConfigNode requiredChild(std::string_view key) const;
  void requireMapOrNothing() const;
  void checkKeysImpl(const std::vector<std::string_view>& allowed) const;

  std::shared_ptr<const Data> data_;
};

class Config {
 public:
  // Missing or unreadable file: ConfigError at {path} "cannot read file". Malformed YAML: ConfigError at
  // the (1-based) line and column yaml-cpp reports, with yaml-cpp's message.
  static Config loadFile(const std::string& path);
  // `name` is used as the file in all locations.
  static Config fromString(const std::string& text, const std::string& name);

  // Empty configuration: the root is an empty map, there are no sources.
  Config();

  ConfigNode root() const { return root_; }

  // A new Config with `upper` laid over this one. Maps merge recursively key by key (upper wins, new keys
  // are appended); scalars, sequences and nulls replace the lower value whole, so "key: ~" in an upper
  // layer resets a value to "unset". Every node keeps the location of the layer it came from; a merged
  // map reports the upper layer's location.
  Config overlay(const Config& upper) const;

  // Files of the layers, bottom first.
  std::vector<std::string> sources() const { return sources_; }

 private:
  ConfigNode root_;
  std::vector<std::string> sources_;
};

// ---------------------------------------------------------------------------------------------------------
// Implementation details of the typed conversions. Parsing lives in Config.cpp; only the type plumbing that
// has to be a template is here.

namespace detail {

template <class T>
inline constexpr bool kAlwaysFalse = false;

// Character types are excluded: whether 'a' or 97 is meant would be a guess.
template <class T>
concept ConfigInteger =
    std::integral<T> && !std::same_as<T, bool> && !std::same_as<T, char> && !std::same_as<T, wchar_t> &&
    !std::same_as<T, char8_t> && !std::same_as<T, char16_t> && !std::same_as<T, char32_t>;

std::int64_t parseSignedInteger(const ConfigNode& node, std::int64_t min, std::int64_t max, int bits);
std::uint64_t parseUnsignedInteger(const ConfigNode& node, std::uint64_t max, int bits);

std::string formatNumber(long long value);
std::string formatNumber(unsigned long long value);
std::string formatNumber(double value);
std::string formatNumber(float value);

template <class T>
std::string formatArithmetic(T value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    return formatNumber(value);
  } else if constexpr (std::is_signed_v<T>) {
    return formatNumber(static_cast<long long>(value));
  } else {
    return formatNumber(static_cast<unsigned long long>(value));
  }
}

}  // namespace detail

template <class T>
struct ConfigConverter {
  static_assert(detail::kAlwaysFalse<T>,
                "ConfigNode::as<T>(): unsupported type; specialize splkit::ConfigConverter<T> for it");
};

template <>
struct ConfigConverter<bool> {
  static bool convert(const ConfigNode& node);
};

template <>
struct ConfigConverter<std::string> {
  static std::string convert(const ConfigNode& node);
};

template <>
struct ConfigConverter<float> {
  static float convert(const ConfigNode& node);
};

template <>
struct ConfigConverter<double> {
  static double convert(const ConfigNode& node);
};

template <>
struct ConfigConverter<ConfigNode> {
  static ConfigNode convert(const ConfigNode& node);
};

template <detail::ConfigInteger T>
struct ConfigConverter<T> {
  static T convert(const ConfigNode& node) {
    constexpr int kBits = std::numeric_limits<T>::digits + (std::is_signed_v<T> ? 1 : 0);
    if constexpr (std::is_signed_v<T>) {
      return static_cast<T>(detail::parseSignedInteger(node, std::numeric_limits<T>::min(),
                                                       std::numeric_limits<T>::max(), kBits));
    } else {
      return static_cast<T>(detail::parseUnsignedInteger(node, std::numeric_limits<T>::max(), kBits));
    }
  }
};

template <class T, class Allocator>
struct ConfigConverter<std::vector<T, Allocator>> {
  static std::vector<T, Allocator> convert(const ConfigNode& node) {
    if (!node.isSequence()) node.failExpected("a sequence");
    std::vector<T, Allocator> result;
    result.reserve(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) {
      result.push_back(node[i].as<T>());
    }
    return result;
  }
};

template <class T, std::size_t N>
struct ConfigConverter<std::array<T, N>> {
  static std::array<T, N> convert(const ConfigNode& node) {
    const std::string expected = "a sequence of " + std::to_string(N) + (N == 1 ? " element" : " elements");
    if (!node.isSequence()) node.failExpected(expected);
    if (node.size() != N) {
      node.fail("expected " + expected + ", got " + std::to_string(node.size()));
    }
    std::array<T, N> result{};
    for (std::size_t i = 0; i < N; ++i) {
      result[i] = node[i].as<T>();
    }
    return result;
  }
};

template <class T, class Compare, class Allocator>
struct ConfigConverter<std::map<std::string, T, Compare, Allocator>> {
  static std::map<std::string, T, Compare, Allocator> convert(const ConfigNode& node) {
    if (!node.isMap()) node.failExpected("a map");
    std::map<std::string, T, Compare, Allocator> result;
    const std::vector<std::string> keys = node.keys();
    const std::vector<ConfigNode> values = node.elements();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      result.emplace(keys[i], values[i].as<T>());
    }
    return result;
  }
};

template <class T>
struct ConfigConverter<std::optional<T>> {
  static std::optional<T> convert(const ConfigNode& node) {
    if (!node.isDefined() || node.isNull()) return std::nullopt;
    return node.as<T>();
  }
};

template <class T>
T ConfigNode::asInRange(const T& lo, const T& hi) const {
  static_assert(std::is_arithmetic_v<T>, "asInRange() needs an arithmetic type");
  const T value = as<T>();
  if (value < lo || hi < value) {
    fail(detail::formatArithmetic(value) + " is out of range [" + detail::formatArithmetic(lo) + ", " +
         detail::formatArithmetic(hi) + "]");
  }
  return value;
}

}  // namespace splkit
