#include "modules/behaviour/AhpConfig.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "behaviour/allocation/Ahp.h"

namespace splkit {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ')
    s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ')
    s.remove_suffix(1);
  return s;
}

std::optional<double> parseDouble(std::string_view s) {
  s = trim(s);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

// People write judgements as fractions ("1/9"); YAML reads those as plain strings, so they are parsed
// here rather than through ConfigNode::as<double>().
double readJudgement(const ConfigNode& node) {
  if (!node.isScalar()) node.failExpected("a number or a fraction such as 1/9");
  const std::string& text = node.scalar();
  const auto slash = text.find('/');
  std::optional<double> v;
  if (slash == std::string::npos) {
    v = parseDouble(text);
  } else {
    const auto num = parseDouble(std::string_view(text).substr(0, slash));
    const auto den = parseDouble(std::string_view(text).substr(slash + 1));
    if (num && den && *den != 0) v = *num / *den;
  }
  if (!v || !std::isfinite(*v)) node.fail("expected a number or a fraction such as 1/9, got '" + text + "'");
  return *v;
}

// An n x n matrix of judgements, checked with ahp::checkPairwise so a bad entry is reported where it
// was written. `label` names the matrix in messages.
Eigen::MatrixXd readPairwiseMatrix(const ConfigNode& node, std::size_t n, const std::string& label) {
  const std::string shape = std::to_string(n) + " x " + std::to_string(n);
  if (!node.isSequence()) node.failExpected("a " + shape + " matrix (a list of rows)");
  if (node.size() != n) {
    node.fail("expected " + std::to_string(n) + " rows (" + shape + "), got " + std::to_string(node.size()));
  }
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const ConfigNode row = node[i];
    if (!row.isSequence()) row.failExpected("a row of " + std::to_string(n) + " numbers");
    if (row.size() != n) {
      row.fail("expected a row of " + std::to_string(n) + " numbers, got " + std::to_string(row.size()));
    }
    for (std::size_t j = 0; j < n; ++j) {
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = readJudgement(row[j]);
    }
  }
  try {
    ahp::checkPairwise(a, label);
  } catch (const ahp::AhpError& e) {
    if (e.row() < 0) throw ConfigError(node.location(), e.what());
    throw ConfigError(node[static_cast<std::size_t>(e.row())][static_cast<std::size_t>(e.col())].location(),
                      e.what());
  }
  return a;
}

}  // namespace splkit
