#include "modules/app/tools/AhpTool.h"

#include "modules/behaviour/AhpConfig.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <new>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <stdexcept>
#include <vector>

#include "behaviour/allocation/Ahp.h"
#include "framework/Config.h"
#include "framework/InputLimits.h"
#include "modules/app/OutputFile.h"

namespace splkit {

namespace {

struct AhpFile {
  std::string task;
  std::vector<std::string> criteria;
  std::vector<std::string> options;
  Eigen::MatrixXd criteriaMatrix;
  ConfigNode criteriaNode;
  bool fromCosts = true;
  Eigen::MatrixXd costs;  // options x criteria, NaN = missing
  std::vector<Eigen::MatrixXd> optionMatrices;
  ahp::Settings settings;
};

// `limit` is checked before anything is read from the list: the work grows with options^2 per criterion,
// so a list far beyond any team is refused at once rather than worked through for minutes.
std::vector<std::string> names(const ConfigNode& node, const char* what, std::size_t limit) {
  if (!node.isSequence() || node.size() == 0) node.failExpected(std::string("a non-empty list of ") + what);
  if (node.size() > limit) {
    node.fail(std::to_string(node.size()) + " " + what + " is over the limit of " + std::to_string(limit) +
              " (docs/limits.md)");
  }
  std::vector<std::string> result;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < node.size(); ++i) {
    std::string n = node[i].as<std::string>();
    if (n.empty()) node[i].fail("a name must not be empty");
    if (!seen.insert(n).second) node[i].fail("'" + n + "' appears twice");
    result.push_back(std::move(n));
  }
  return result;
}

Eigen::MatrixXd readCosts(const ConfigNode& node, const AhpFile& f) {
  if (!node.isMap()) node.failExpected("a map from option to its costs");
  node.checkKeys(f.options);
  const std::size_t m = f.criteria.size();
  std::string criteriaList;
  for (const auto& c : f.criteria)
    criteriaList += (criteriaList.empty() ? "" : ", ") + c;
  Eigen::MatrixXd costs(static_cast<Eigen::Index>(f.options.size()), static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < f.options.size(); ++i) {
    if (!node.has(f.options[i])) node.fail("no costs for option '" + f.options[i] + "'");
    const ConfigNode row = node[f.options[i]];
    if (!row.isSequence() || row.size() != m) {
      const std::string expected = "a list of " + std::to_string(m) + " costs (" + criteriaList + ")";
      if (!row.isSequence()) row.failExpected(expected);
      row.fail("expected " + expected + ", got " + std::to_string(row.size()));
    }
    for (std::size_t j = 0; j < m; ++j) {
      const ConfigNode c = row[j];
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!c.isNull() && !(c.isScalar() && c.scalar() == "missing")) {
        v = c.as<double>();
        if (v < 0) c.fail("cost " + c.scalar() + " is negative (lower is better, 0 is the best)");
      }
      costs(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
    }
  }
  return costs;
}

template <class T>
T choice(const ConfigNode& node, T fallback, std::optional<T> (*parse)(std::string_view),
         const char* allowed) {
  if (!node.isDefined() || node.isNull()) return fallback;
  const auto s = node.as<std::string>();
  const auto v = parse(s);
  if (!v) node.fail(std::string("expected ") + allowed + ", got '" + s + "'");
  return *v;
}

AhpFile load(const std::string& file) {
  const Config config = Config::loadFile(file);
  const ConfigNode root = config.root();
  if (!root.isMap()) root.failExpected("a map with criteria, criteria_matrix, options and costs");
  root.checkKeys({"task", "criteria", "criteria_matrix", "options", "costs", "option_matrices", "ratio_mode",
                  "weights", "max_cr"});
  AhpFile f;
  f.task = root.get("task", std::filesystem::path(file).stem().string().c_str());
  f.criteria = names(root["criteria"], "criteria", limits::kAhpCriteria);
  f.options = names(root["options"], "options", limits::kAhpOptions);
  f.settings.ratios =
      choice(root["ratio_mode"], ahp::RatioMode::Lookup, &ahp::parseRatioMode, "lookup or exact");
  f.settings.weights = choice(root["weights"], ahp::WeightMethod::ColumnMean, &ahp::parseWeightMethod,
                              "column-mean or eigenvector");
  if (root.has("max_cr")) f.settings.maxCr = root["max_cr"].asInRange(0.0, 1e6);

  f.criteriaNode = root["criteria_matrix"];
  f.criteriaMatrix =
      readPairwiseMatrix(f.criteriaNode, f.criteria.size(), "task '" + f.task + "': criteria matrix");

  const bool hasCosts = root.has("costs");
  const bool hasMatrices = root.has("option_matrices");
  if (hasCosts && hasMatrices) {
    throw ConfigError(
        root["option_matrices"].keyLocation(),
        "give either costs or option_matrices, not both (costs are turned into option matrices)");
  }
  if (!hasCosts && !hasMatrices) root.fail("missing key 'costs' (or 'option_matrices')");
  f.fromCosts = hasCosts;
  if (hasCosts) {
    f.costs = readCosts(root["costs"], f);
  } else {
    const ConfigNode node = root["option_matrices"];
    if (!node.isMap()) node.failExpected("a map from criterion to its option matrix");
    node.checkKeys(f.criteria);
    for (const auto& c : f.criteria) {
      if (!node.has(c)) node.fail("no option matrix for criterion '" + c + "'");
      f.optionMatrices.push_back(readPairwiseMatrix(node[c], f.options.size(), "option matrix '" + c + "'"));
    }
  }
  return f;
}

// Judgements read best the way they were written: 5, 1/5, or a decimal when neither fits.
std::string judgementText(double v) {
  char buf[32];
  const double r = std::round(v);
  const double inv = std::round(1.0 / v);
  if (v >= 1 && std::abs(v - r) <= 1e-9 * r) {
    std::snprintf(buf, sizeof(buf), "%.0f", r);
  } else if (v < 1 && std::abs(1.0 / v - inv) <= 1e-9 * inv) {
    std::snprintf(buf, sizeof(buf), "1/%.0f", inv);
  } else {
    std::snprintf(buf, sizeof(buf), "%.4g", v);
  }
  return buf;
}

std::string fixed(double v, int decimals = 4) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string costText(double v) {
  if (std::isnan(v)) return "missing";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

std::string pad(const std::string& s, std::size_t width, bool right = true) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

std::size_t longest(const std::vector<std::string>& v, std::size_t atLeast) {
  std::size_t w = atLeast;
  for (const auto& s : v)
    w = std::max(w, s.size());
  return w;
}

void printMatrix(std::ostream& out, const Eigen::MatrixXd& a, const std::vector<std::string>& labels,
                 const std::string& indent) {
  const std::size_t rowWidth = longest(labels, 1);
  const std::size_t colWidth = std::max<std::size_t>(longest(labels, 1), 7) + 1;
  out << indent << std::string(rowWidth, ' ');
  for (const auto& l : labels)
    out << pad(l, colWidth);
  out << "\n";
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    out << indent << pad(labels[static_cast<std::size_t>(i)], rowWidth, false);
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      out << pad(judgementText(a(i, j)), colWidth);
    out << "\n";
  }
}

std::string weightsText(const std::vector<std::string>& labels, const Eigen::VectorXd& w) {
  std::string s;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    s += (i ? ", " : "") + labels[i] + " " + fixed(w(static_cast<Eigen::Index>(i)));
  }
  return s;
}

std::string consistencyText(const ahp::Priorities& p) {
  return "lambda " + fixed(p.lambdaMax) + ", CI " + fixed(p.ci) + ", CR " + fixed(p.cr);
}

void report(std::ostream& out, const std::string& file, const AhpFile& f, const ahp::Nature& nature,
            const ahp::Evaluation& e) {
  out << "splkit ahp " << file << ": task '" << f.task << "', " << f.criteria.size() << " criteria, "
      << f.options.size() << " options\n";
  out << "weights: " << ahp::name(f.settings.weights) << "; option matrices: "
      << (f.fromCosts ? std::string("from costs, ratio mode ") + ahp::name(f.settings.ratios) : "given")
      << "; max CR " << costText(f.settings.maxCr) << "\n\n";

  out << "criteria matrix:\n";
  printMatrix(out, f.criteriaMatrix, f.criteria, "  ");
  out << "criteria weights: " << weightsText(f.criteria, nature.priorities.weights) << "\n";
  out << "  (" << consistencyText(nature.priorities) << ")\n";

  for (std::size_t j = 0; j < f.criteria.size(); ++j) {
    const auto col = static_cast<Eigen::Index>(j);
    const ahp::Priorities& p = e.options[j];
    out << "\n" << f.criteria[j];
    if (f.fromCosts) {
      out << ": costs ";
      for (std::size_t i = 0; i < f.options.size(); ++i) {
        out << (i ? ", " : "") << f.options[i] << " " << costText(f.costs(static_cast<Eigen::Index>(i), col));
      }
      if (e.missing[j] > 0) out << " (missing: least preferred)";
    }
    out << "\n";
    const Eigen::MatrixXd b =
        f.fromCosts ? ahp::optionMatrix(f.costs.col(col), f.settings.ratios) : f.optionMatrices[j];
    printMatrix(out, b, f.options, "  ");
    out << "  option weights: " << weightsText(f.options, p.weights) << "\n";
    out << "  (" << consistencyText(p) << ")";
    if (p.cr > f.settings.maxCr) out << " above max CR: these judgements are inconsistent (reported only)";
    out << "\n";
  }

  const std::size_t rowWidth = longest(f.options, 6);
  const std::size_t colWidth = std::max<std::size_t>(longest(f.criteria, 7), 7) + 2;
  out << "\nscores and fitness (fitness = scores x criteria weights):\n  " << std::string(rowWidth, ' ');
  for (const auto& c : f.criteria)
    out << pad(c, colWidth);
  out << pad("fitness", colWidth) << "\n";
  for (std::size_t i = 0; i < f.options.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    out << "  " << pad(f.options[i], rowWidth, false);
    for (Eigen::Index j = 0; j < e.scores.cols(); ++j)
      out << pad(fixed(e.scores(row, j)), colWidth);
    out << pad(fixed(e.fitness(row)), colWidth) << "\n";
  }
  const auto w = static_cast<std::size_t>(e.winner);
  out << "winner: " << f.options[w] << " (fitness " << fixed(e.fitness(e.winner)) << ")\n";
}

nlohmann::ordered_json toJson(const AhpFile& f, const ahp::Nature& nature, const ahp::Evaluation& e) {
  auto list = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  nlohmann::ordered_json j;
  j["task"] = f.task;
  j["weights_method"] = ahp::name(f.settings.weights);
  j["ratio_mode"] = ahp::name(f.settings.ratios);
  j["option_source"] = f.fromCosts ? "costs" : "option_matrices";
  j["criteria"] = f.criteria;
  j["options"] = f.options;
  j["criteria_weights"] = list(nature.priorities.weights);
  j["criteria_cr"] = nature.priorities.cr;
  j["option_weights"] = nlohmann::ordered_json::object();
  j["option_cr"] = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < f.criteria.size(); ++c) {
    j["option_weights"][f.criteria[c]] = list(e.options[c].weights);
    j["option_cr"][f.criteria[c]] = e.options[c].cr;
  }
  j["fitness"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < f.options.size(); ++i) {
    j["fitness"][f.options[i]] = e.fitness(static_cast<Eigen::Index>(i));
  }
  j["winner"] = f.options[static_cast<std::size_t>(e.winner)];
  return j;
}

}  // namespace

int runAhp(const std::string& file, const std::string& jsonOut, std::ostream& out, std::ostream& err) {
  try {
    const AhpFile f = load(file);
    ahp::Nature nature;
    try {
      nature = ahp::makeNature(f.task, f.criteria, f.criteriaMatrix, f.settings);
    } catch (const ahp::AhpError& e) {
      // The entries were checked while loading, so what is left is the matrix as a whole.
      throw ConfigError(f.criteriaNode.location(), e.what());
    }
    const ahp::Evaluation e =
        f.fromCosts ? ahp::evaluate(nature.priorities.weights, f.costs, f.settings)
                    : ahp::evaluateMatrices(nature.priorities.weights, f.optionMatrices, f.settings.weights);
    report(out, file, f, nature, e);
    if (!jsonOut.empty()) {
      std::string text;
      try {
        text = toJson(f, nature, e).dump(2) + "\n";
      } catch (const nlohmann::json::exception&) {
        throw OutputFileError(jsonOut + ": not written: the output holds text that is not valid UTF-8");
      }
      // Ordered keys, so not writeJsonFile (which takes a plain, sorted json); all or nothing all the same.
      writeFileAtomically(jsonOut, text);
      out << "wrote " << jsonOut << "\n";
    }
    return 0;
  } catch (const ConfigError& e) {
    err << "splkit ahp: " << e.what() << "\n";
  } catch (const OutputFileError& e) {
    err << "splkit ahp: " << e.what() << "\n";
  } catch (const std::bad_alloc&) {
    err << "splkit ahp " << file << ": out of memory\n";
  } catch (const std::exception& e) {
    err << "splkit ahp " << file << ": " << e.what() << "\n";
  }
  return 1;
}

}  // namespace splkit
