#include "framework/Config.h"

#include "framework/BoundedFile.h"
#include "framework/InputLimits.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

namespace splkit {

struct ConfigNode::Data {
  bool defined = true;
  Kind kind = Kind::Null;
  SourceLocation location;
  SourceLocation keyLocation;
  std::string path;
  std::string scalar;
  std::vector<std::string> keys;     // map keys, parallel to children
  std::vector<ConfigNode> children;  // map values or sequence elements
};

namespace detail {

// Lets the loader in this file build and inspect nodes without making ConfigNode's internals public.
struct ConfigNodeFactory {
  using Data = ConfigNode::Data;
  static ConfigNode make(std::shared_ptr<const ConfigNode::Data> data) { return ConfigNode(std::move(data)); }
  static const ConfigNode::Data* data(const ConfigNode& node) { return node.data_.get(); }
};

}  // namespace detail

namespace {

using Data = detail::ConfigNodeFactory::Data;
using Factory = detail::ConfigNodeFactory;

// Function-local so that configs loaded during static initialization of other files are safe.
const SourceLocation& noLocation() {
  static const SourceLocation empty;
  return empty;
}

const std::string& emptyString() {
  static const std::string empty;
  return empty;
}

// Alias expansion can turn a few lines into billions of nodes ("billion laughs"), and yaml-cpp even
// builds cyclic graphs for "&a [*a]". Both limits (InputLimits.h) are far beyond any sensible config file.
constexpr std::size_t kMaxNodes = limits::kYamlNodes;
constexpr int kMaxDepth = limits::kYamlDepth;

// Error messages quote user text; keep a single line and a bounded length.
std::string quoteForMessage(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const char c = text[i];
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      out += c;
    }
  }
  if (text.size() > kMaxShown) out += "...";
  out += "'";
  return out;
}

std::string childPath(const std::string& parent, std::string_view key) {
  const bool plain = !key.empty() && key.find_first_of(".[]\"' \t\r\n\\") == std::string_view::npos;
  std::string out = parent;
  if (plain) {
    if (!out.empty()) out += '.';
    out += key;
    return out;
  }
  out += "[\"";
  for (char c : key) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += "\"]";
  return out;
}

std::string indexPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

// Optimal string alignment distance: like Levenshtein, but a swap of two neighbours counts as one edit,
// which is the most common typo ("peroid").
std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) {
    d[i][0] = i;
  }
  for (std::size_t j = 0; j <= m; ++j) {
    d[0][j] = j;
  }
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// Spellings of infinity/NaN in YAML and in C; used to say "finite" instead of a generic "not a number".
bool isNonFiniteSpelling(std::string_view text) {
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  const std::string lower = lowercase(text);
  return lower == "nan" || lower == ".nan" || lower == "inf" || lower == ".inf" || lower == "infinity";
}

// std::from_chars rejects a leading '+', which YAML allows. "+-1" must stay invalid.
std::string_view stripPlus(std::string_view text) {
  if (text.size() >= 2 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

bool parsesAsNumber(std::string_view text) {
  text = stripPlus(text);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return (ec == std::errc() || ec == std::errc::result_out_of_range) && end == text.data() + text.size();
}

// The text of a scalar that should be an integer, validated as [+-]digits, with a '+' removed.
std::string_view integerText(const ConfigNode& node) {
  if (!node.isScalar()) node.failExpected("an integer");
  const std::string& text = node.scalar();
  std::string_view digits = text;
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) digits.remove_prefix(1);
  const bool allDigits = !digits.empty() && std::all_of(digits.begin(), digits.end(),
                                                        [](char c) { return c >= '0' && c <= '9'; });
  if (!allDigits) {
    if (parsesAsNumber(text) || isNonFiniteSpelling(text)) {
      node.fail("expected an integer, got " + quoteForMessage(text));
    }
    node.fail("expected a number, got " + quoteForMessage(text));
  }
  if (digits.size() > 1 && digits[0] == '0') {
    node.fail("expected a decimal integer, got " + quoteForMessage(text) +
              " (leading zeros are ambiguous: YAML 1.1 reads them as octal)");
  }
  return text[0] == '+' ? std::string_view(text).substr(1) : std::string_view(text);
}

[[noreturn]] void failIntegerRange(const ConfigNode& node, bool isSigned, int bits) {
  node.fail(fmt::format("{} is out of range for {}int{}", node.scalar(), isSigned ? "" : "u", bits));
}

template <class F>
F parseFloating(const ConfigNode& node, const char* typeName) {
  if (!node.isScalar()) node.failExpected("a number");
  const std::string& text = node.scalar();
  if (isNonFiniteSpelling(text)) node.fail("expected a finite number, got " + quoteForMessage(text));
  const std::string_view view = stripPlus(text);
  F value = 0;
  const auto [end, ec] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (end != view.data() + view.size() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    node.fail("expected a number, got " + quoteForMessage(text));
  }
  if (ec == std::errc::result_out_of_range) {
    node.fail(fmt::format("{} is out of range for {}", text, typeName));
  }
  if (!std::isfinite(value)) node.fail("expected a finite number, got " + quoteForMessage(text));
  return value;
}

// Builds the ConfigNode tree from a yaml-cpp document.
class YamlConverter {
 public:
  // `mayHaveAliases`: the text has a '*', so a node limit may come from alias expansion (the message says
  // so only then).
  YamlConverter(const std::string& file, bool mayHaveAliases) : file_(file), sawAlias_(mayHaveAliases) {}

  SourceLocation location(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return SourceLocation{file_};
    return SourceLocation{file_, mark.line + 1, mark.column + 1};
  }

  // yaml-cpp has no mark for some empty values; `fallback` is the best nearby location then.
  SourceLocation locationOr(const YAML::Node& node, const SourceLocation& fallback) const {
    return node.Mark().is_null() ? fallback : location(node.Mark());
  }

  // `where` is the location to record for `node`, `keyLocation` that of its key (line 0 if it has none).
  ConfigNode convert(const YAML::Node& node, const std::string& path, SourceLocation where,
                     const SourceLocation& keyLocation, int depth) {
    if (++nodeCount_ > kMaxNodes) {
      throw ConfigError(where, fmt::format("more than {} nodes, the limit for a YAML file{} (docs/limits.md)",
                                           kMaxNodes, sawAlias_ ? ", counting each alias expansion" : ""));
    }
    if (depth > kMaxDepth) {
      throw ConfigError(where, fmt::format("nested deeper than {} levels, the limit for a YAML file{}",
                                           kMaxDepth, sawAlias_ ? " (a recursive alias?)" : ""));
    }
    auto data = std::make_shared<Data>();
    data->location = std::move(where);
    data->keyLocation = keyLocation.line > 0 ? keyLocation : data->location;
    data->path = path;
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        data->kind = ConfigNode::Kind::Null;
        break;
      case YAML::NodeType::Scalar:
        data->kind = ConfigNode::Kind::Scalar;
        data->scalar = node.Scalar();
        break;
      case YAML::NodeType::Sequence: {
        data->kind = ConfigNode::Kind::Sequence;
        std::size_t index = 0;
        for (const YAML::Node& element : node) {
          data->children.push_back(convert(element, indexPath(path, index),
                                           locationOr(element, data->location), SourceLocation{}, depth + 1));
          ++index;
        }
        break;
      }
      case YAML::NodeType::Map:
        data->kind = ConfigNode::Kind::Map;
        convertMap(node, *data, depth);
        break;
    }
    return Factory::make(std::move(data));
  }

 private:
  struct Entry {
    std::string key;
    SourceLocation keyLocation;
    YAML::Node value;
    bool isMerge = false;
  };

  // "<<: *anchor" (YAML 1.1 merge key) is not resolved by yaml-cpp 0.7; doing it here keeps anchored
  // defaults usable with checkKeys(). A quoted '<<' stays an ordinary key.
  static bool isMergeKey(const YAML::Node& key) {
    return key.IsScalar() && key.Scalar() == "<<" && key.Tag() == "?";
  }

  // An empty value ("key:" and a line break) gets the mark of the next token, usually the next key; the
  // key itself is the honest location then. A null written further right ("key:\n    ~") keeps its mark.
  SourceLocation valueLocation(const YAML::Node& value, const SourceLocation& keyLocation) const {
    SourceLocation where = locationOr(value, keyLocation);
    if (!value.IsNull()) return where;
    const bool plausible = where.line == keyLocation.line ||
                           (where.line > keyLocation.line && where.column > keyLocation.column);
    return plausible ? where : keyLocation;
  }

  void convertMap(const YAML::Node& node, Data& data, int depth) {
    // First pass: validate keys and find duplicates (yaml-cpp keeps both entries silently).
    std::vector<Entry> entries;
    std::unordered_map<std::string, SourceLocation> explicitKeys;
    std::optional<SourceLocation> mergeKey;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node keyNode = it->first;
      Entry entry;
      entry.value = it->second;
      entry.keyLocation = locationOr(keyNode, data.location);
      if (keyNode.IsNull()) throw ConfigError(entry.keyLocation, "map keys must not be null");
      if (!keyNode.IsScalar()) throw ConfigError(entry.keyLocation, "map keys must be scalars");
      entry.key = keyNode.Scalar();
      entry.isMerge = isMergeKey(keyNode);
      // Several merge sources belong into one "<<: [*a, *b]"; a second "<<" is a duplicate like any other.
      std::optional<SourceLocation> previous;
      if (entry.isMerge) {
        previous = mergeKey;
        mergeKey = entry.keyLocation;
      } else {
        const auto [found, inserted] = explicitKeys.emplace(entry.key, entry.keyLocation);
        if (!inserted) previous = found->second;
      }
      if (previous) {
        std::string message = "duplicate key " + quoteForMessage(entry.key);
        if (!data.path.empty()) message += " in '" + data.path + "'";
        if (previous->line > 0) message += fmt::format(" (first defined at line {})", previous->line);
        throw ConfigError(entry.keyLocation, message);
      }
      entries.push_back(std::move(entry));
    }

    // Second pass: convert values. Merged keys take the position of the "<<" entry; explicit keys (before
    // or after it) win over merged ones, and earlier merge sources win over later ones.
    std::unordered_map<std::string, std::size_t> index;
    const auto append = [&](const std::string& key, ConfigNode child) {
      index.emplace(key, data.keys.size());
      data.keys.push_back(key);
      data.children.push_back(std::move(child));
    };
    for (const Entry& entry : entries) {
      if (!entry.isMerge) {
        append(entry.key,
               convert(entry.value, childPath(data.path, entry.key),
                       valueLocation(entry.value, entry.keyLocation), entry.keyLocation, depth + 1));
        continue;
      }
      for (const ConfigNode& source : mergeSources(entry, data, depth)) {
        const Data* sourceData = Factory::data(source);
        for (std::size_t i = 0; i < sourceData->keys.size(); ++i) {
          const std::string& key = sourceData->keys[i];
          if (explicitKeys.count(key) == 0 && index.count(key) == 0) append(key, sourceData->children[i]);
        }
      }
    }
  }

  std::vector<ConfigNode> mergeSources(const Entry& entry, const Data& data, int depth) {
    const auto convertSource = [&](const YAML::Node& source) {
      const SourceLocation where = locationOr(source, entry.keyLocation);
      if (!source.IsMap()) throw ConfigError(where, "merge key '<<' expects a map or a sequence of maps");
      // Converted with this map's path so the merged entries get the paths they appear under.
      return convert(source, data.path, where, SourceLocation{}, depth + 1);
    };
    std::vector<ConfigNode> sources;
    if (entry.value.IsSequence()) {
      for (const YAML::Node& source : entry.value) {
        sources.push_back(convertSource(source));
      }
    } else {
      sources.push_back(convertSource(entry.value));
    }
    return sources;
  }

  const std::string& file_;
  std::size_t nodeCount_ = 0;
  bool sawAlias_ = false;
};

// Where a second document starts, if there is one. YAML::LoadAll() is avoided on purpose: for some
// malformed input yaml-cpp 0.7 keeps reporting empty documents, and LoadAll() then never returns
// (jbeder/yaml-cpp#1319). Asking for at most two documents turns that into an error instead of a hang.
std::optional<YAML::Mark> secondDocument(const std::string& text) {
  class DocumentStarts : public YAML::EventHandler {
   public:
    void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
    YAML::Mark last = YAML::Mark::null_mark();
  };
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStarts handler;
  if (!parser.HandleNextDocument(handler) || !parser.HandleNextDocument(handler)) return std::nullopt;
  return handler.last;
}

ConfigNode makeEmptyMap(SourceLocation where) {
  auto data = std::make_shared<Data>();
  data->kind = ConfigNode::Kind::Map;
  data->location = where;
  data->keyLocation = std::move(where);
  return Factory::make(std::move(data));
}

ConfigNode mergeNodes(const ConfigNode& lower, const ConfigNode& upper) {
  if (!lower.isMap() || !upper.isMap()) return upper;
  // Keeps the real location of the lower map instead of e.g. an empty file's line-less one.
  if (upper.size() == 0) return lower;
  if (lower.size() == 0) return upper;
  const Data* lowerData = Factory::data(lower);
  const Data* upperData = Factory::data(upper);
  auto data = std::make_shared<Data>();
  data->kind = ConfigNode::Kind::Map;
  data->location = upperData->location;
  data->keyLocation = upperData->keyLocation;
  data->path = upperData->path;
  data->keys = lowerData->keys;
  data->children = lowerData->children;
  std::unordered_map<std::string_view, std::size_t> index;
  for (std::size_t i = 0; i < lowerData->keys.size(); ++i) {
    index.emplace(lowerData->keys[i], i);
  }
  for (std::size_t i = 0; i < upperData->keys.size(); ++i) {
    const std::string& key = upperData->keys[i];
    const auto found = index.find(key);
    if (found != index.end()) {
      data->children[found->second] = mergeNodes(data->children[found->second], upperData->children[i]);
    } else {
      data->keys.push_back(key);
      data->children.push_back(upperData->children[i]);
    }
  }
  return Factory::make(std::move(data));
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  if (column <= 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, column);
}

ConfigError::ConfigError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.str().empty() ? message : where.str() + ": " + message),
      where_(std::move(where)),
      message_(message) {}

// ---------------------------------------------------------------------------------------------------------

bool ConfigNode::isDefined() const {
  return data_ != nullptr && data_->defined;
}

ConfigNode::Kind ConfigNode::kind() const {
  return isDefined() ? data_->kind : Kind::Null;
}

const SourceLocation& ConfigNode::location() const {
  return data_ ? data_->location : noLocation();
}

const SourceLocation& ConfigNode::keyLocation() const {
  return data_ ? data_->keyLocation : noLocation();
}

const std::string& ConfigNode::path() const {
  return data_ ? data_->path : emptyString();
}

bool ConfigNode::has(std::string_view key) const {
  if (!isMap()) return false;
  return std::find(data_->keys.begin(), data_->keys.end(), key) != data_->keys.end();
}

ConfigNode ConfigNode::operator[](std::string_view key) const {
  if (isMap()) {
    const auto found = std::find(data_->keys.begin(), data_->keys.end(), key);
    if (found != data_->keys.end()) return data_->children[found - data_->keys.begin()];
  }
  return absentChild(childPath(path(), key));
}

ConfigNode ConfigNode::operator[](std::size_t index) const {
  if (isSequence() && index < data_->children.size()) return data_->children[index];
  return absentChild(indexPath(path(), index));
}

std::size_t ConfigNode::size() const {
  return isMap() || isSequence() ? data_->children.size() : 0;
}

std::vector<std::string> ConfigNode::keys() const {
  return isMap() ? data_->keys : std::vector<std::string>{};
}

std::vector<ConfigNode> ConfigNode::elements() const {
  return isMap() || isSequence() ? data_->children : std::vector<ConfigNode>{};
}

const std::string& ConfigNode::scalar() const {
  if (!isScalar()) failExpected("a scalar");
  return data_->scalar;
}

ConfigNode ConfigNode::absentChild(std::string childPathText) const {
  auto data = std::make_shared<Data>();
  data->defined = false;
  data->location = location();
  data->keyLocation = location();
  data->path = std::move(childPathText);
  return ConfigNode(std::move(data));
}

void ConfigNode::requireMapOrNothing() const {
  if (isDefined() && !isNull() && !isMap()) failExpected("a map");
}

ConfigNode ConfigNode::requiredChild(std::string_view key) const {
  requireMapOrNothing();
  ConfigNode child = (*this)[key];
  if (!child.isDefined()) fail("missing required key " + quoteForMessage(key));
  return child;
}

void ConfigNode::checkKeys(std::initializer_list<std::string_view> allowed) const {
  checkKeysImpl(std::vector<std::string_view>(allowed));
}

void ConfigNode::checkKeys(const std::vector<std::string>& allowed) const {
  checkKeysImpl(std::vector<std::string_view>(allowed.begin(), allowed.end()));
}

void ConfigNode::checkKeysImpl(const std::vector<std::string_view>& allowed) const {
  if (!isDefined() || isNull()) return;
  if (!isMap()) failExpected("a map");
  for (std::size_t i = 0; i < data_->keys.size(); ++i) {
    const std::string& key = data_->keys[i];
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;

    std::string message = "unknown key " + quoteForMessage(key);
    message += path().empty() ? std::string(" at top level") : " in '" + path() + "'";
    std::string_view suggestion;
    std::size_t best = 3;  // only suggest for distances <= 2; further away it is rather a guess
    for (std::string_view candidate : allowed) {
      const std::size_t distance = editDistance(key, candidate);
      if (distance < best) {
        best = distance;
        suggestion = candidate;
      }
    }
    message += " (";
    if (!suggestion.empty()) message += "did you mean '" + std::string(suggestion) + "'?; ";
    if (allowed.empty()) {
      message += "no keys allowed";
    } else {
      message += "allowed: ";
      for (std::size_t j = 0; j < allowed.size(); ++j) {
        if (j > 0) message += ", ";
        message += allowed[j];
      }
    }
    message += ")";
    throw ConfigError(data_->children[i].keyLocation(), message);
  }
}

void ConfigNode::fail(const std::string& message) const {
  throw ConfigError(location(), path().empty() ? message : path() + ": " + message);
}

void ConfigNode::failExpected(std::string_view what) const {
  if (!isDefined()) fail("missing (expected " + std::string(what) + ")");
  fail("expected " + std::string(what) + ", got " + describe());
}

std::string ConfigNode::describe() const {
  switch (kind()) {
    case Kind::Null:
      return isDefined() ? "null" : "nothing";
    case Kind::Scalar:
      return quoteForMessage(data_->scalar);
    case Kind::Map:
      return "a map";
    case Kind::Sequence:
      return "a sequence";
  }
  return "nothing";
}

// ---------------------------------------------------------------------------------------------------------

bool ConfigConverter<bool>::convert(const ConfigNode& node) {
  // yaml-cpp would also take yes/no/on/off/y/n; "country: no" style surprises are not worth it.
  if (node.isScalar()) {
    if (node.scalar() == "true") return true;
    if (node.scalar() == "false") return false;
  }
  node.failExpected("true or false");
}

std::string ConfigConverter<std::string>::convert(const ConfigNode& node) {
  if (!node.isScalar()) node.failExpected("a string");
  return node.scalar();
}

float ConfigConverter<float>::convert(const ConfigNode& node) {
  return parseFloating<float>(node, "float");
}

double ConfigConverter<double>::convert(const ConfigNode& node) {
  return parseFloating<double>(node, "double");
}

ConfigNode ConfigConverter<ConfigNode>::convert(const ConfigNode& node) {
  if (!node.isDefined()) node.failExpected("a value");
  return node;
}

namespace detail {

std::int64_t parseSignedInteger(const ConfigNode& node, std::int64_t min, std::int64_t max, int bits) {
  // Parsed with the sign so that the most negative value does not overflow on the way.
  const std::string_view text = integerText(node);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) {
    failIntegerRange(node, true, bits);
  }
  return value;
}

std::uint64_t parseUnsignedInteger(const ConfigNode& node, std::uint64_t max, int bits) {
  std::string_view text = integerText(node);
  const bool negative = text[0] == '-';
  if (negative) text.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  // "-0" is zero; any other negative number is out of range, not malformed.
  if (ec != std::errc() || end != text.data() + text.size() || value > max || (negative && value != 0)) {
    failIntegerRange(node, false, bits);
  }
  return value;
}

std::string formatNumber(long long value) {
  return fmt::format("{}", value);
}
std::string formatNumber(unsigned long long value) {
  return fmt::format("{}", value);
}
std::string formatNumber(double value) {
  return fmt::format("{}", value);
}
std::string formatNumber(float value) {
  return fmt::format("{}", value);
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------------------

Config::Config() : root_(makeEmptyMap(SourceLocation{})) {}

Config Config::loadFile(const std::string& path) {
  // A folder or a device must not pass as an empty layer, nor /dev/zero grow without bound.
  std::string text;
  try {
    text = readBoundedFile(path, limits::kYamlFileBytes, "a YAML file");
  } catch (const InputFileError& e) {
    const std::string what = e.what();
    throw ConfigError(SourceLocation{path}, what.substr(std::min(what.size(), path.size() + 2)));
  }
  return fromString(text, path);
}

Config Config::fromString(const std::string& text, const std::string& name) {
  Config config;
  config.sources_ = {name};
  try {
    YamlConverter converter(name, text.find('*') != std::string::npos);
    if (const std::optional<YAML::Mark> second = secondDocument(text)) {
      throw ConfigError(converter.location(*second),
                        "content after the first YAML document (one document per file is supported)");
    }
    const YAML::Node document = YAML::Load(text);
    if (document.IsNull()) {
      // Empty (or comment-only) files are legitimate layers that change nothing.
      config.root_ = makeEmptyMap(converter.locationOr(document, SourceLocation{name}));
    } else {
      config.root_ = converter.convert(document, "", converter.locationOr(document, SourceLocation{name}),
                                       SourceLocation{}, 0);
    }
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own text for this is "bad file".
    throw ConfigError(SourceLocation{name, e.mark.line + 1, e.mark.column + 1},
                      fmt::format("nested deeper than {} levels, the limit of the YAML parser", e.depth()));
  } catch (const YAML::Exception& e) {
    const SourceLocation where =
        e.mark.is_null() ? SourceLocation{name} : SourceLocation{name, e.mark.line + 1, e.mark.column + 1};
    throw ConfigError(where, e.msg);
  }
  return config;
}

Config Config::overlay(const Config& upper) const {
  Config result;
  result.root_ = mergeNodes(root_, upper.root_);
  result.sources_ = sources_;
  result.sources_.insert(result.sources_.end(), upper.sources_.begin(), upper.sources_.end());
  return result;
}

}  // namespace splkit
