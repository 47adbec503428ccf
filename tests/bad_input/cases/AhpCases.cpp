// AHP problems (`splkit ahp`): sizes that would take minutes and gigabytes, matrices no pairwise
// comparison gives, costs that are not costs.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

std::string problem(const std::string& criteria, const std::string& matrix, const std::string& options,
                    const std::string& costs, const std::string& extra = "") {
  return "task: reach\ncriteria: " + criteria + "\ncriteria_matrix:\n" + matrix + "options: " + options +
         "\ncosts:\n" + costs + extra;
}

const std::string kCriteria = "[time, energy, distance]";
const std::string kMatrix = "  - [1, 5, 9]\n  - [1/5, 1, 3]\n  - [1/9, 1/3, 1]\n";
const std::string kOptions = "[A, B, C]";
const std::string kCosts = "  A: [12, 3, 1]\n  B: [6, 2, 4]\n  C: [1, 12, 8]\n";

// `count` options named O1..On, each with the same costs.
std::string manyOptions(std::size_t count) {
  std::string names = "[", costs;
  for (std::size_t i = 1; i <= count; ++i) {
    names += (i > 1 ? ", O" : "O") + std::to_string(i);
    costs += "  O" + std::to_string(i) + ": [" + std::to_string(i % 7 + 1) + ", 2, 3]\n";
  }
  return problem(kCriteria, kMatrix, names + "]", costs);
}

// `count` criteria c1..cn with an all-ones matrix.
std::string manyCriteria(std::size_t count) {
  std::string names = "[", row = "[", matrix, costs;
  for (std::size_t i = 1; i <= count; ++i) {
    names += (i > 1 ? ", c" : "c") + std::to_string(i);
    row += i > 1 ? ", 1" : "1";
  }
  for (std::size_t i = 0; i < count; ++i)
    matrix += "  - " + row + "]\n";
  for (const char* o : {"A", "B"})
    costs += std::string("  ") + o + ": " + row + "]\n";
  return problem(names + "]", matrix, "[A, B]", costs);
}

BadInput ahpCase(std::string name, std::string text, std::vector<std::string> mentions) {
  BadInput c = refused(std::move(name), "ahp", {"ahp", "{dir}/p.yaml"}, std::move(mentions));
  c.files = {{"p.yaml", std::move(text)}};
  return c;
}

}  // namespace

Cases ahpCases() {
  const std::string m = kMatrix;
  return {
      ahpCase("options_300", manyOptions(300), {"p.yaml", "256"}),
      ahpCase("options_20000", manyOptions(20000), {"p.yaml", "limit"}),
      ahpCase("criteria_40", manyCriteria(40), {"p.yaml", "16"}),
      ahpCase("no_options", problem(kCriteria, m, "[]", "  {}\n"), {"p.yaml:"}),
      ahpCase("no_criteria", problem("[]", "  []\n", kOptions, kCosts), {"p.yaml:"}),
      ahpCase("matrix_zero",
              problem(kCriteria, "  - [1, 0, 9]\n  - [1/5, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase("matrix_negative",
              problem(kCriteria, "  - [1, -5, 9]\n  - [1/5, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase("matrix_nan",
              problem(kCriteria, "  - [1, .nan, 9]\n  - [1/5, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase("matrix_divide_by_zero",
              problem(kCriteria, "  - [1, 1/0, 9]\n  - [1/5, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase("matrix_not_reciprocal",
              problem(kCriteria, "  - [1, 5, 9]\n  - [5, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase("matrix_not_square",
              problem(kCriteria, "  - [1, 5]\n  - [1/5, 1]\n  - [1/9, 1/3]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase("matrix_too_few_rows", problem(kCriteria, "  - [1, 5, 9]\n", kOptions, kCosts), {"p.yaml:"}),
      ahpCase("matrix_text",
              problem(kCriteria, "  - [1, much, 9]\n  - [1/5, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
      ahpCase(
          "matrix_huge_ratio",
          problem(kCriteria, "  - [1, 1e300, 9]\n  - [1e-300, 1, 3]\n  - [1/9, 1/3, 1]\n", kOptions, kCosts),
          {"p.yaml:"}),
      ahpCase("cost_missing_option", problem(kCriteria, m, kOptions, "  A: [12, 3, 1]\n  B: [6, 2, 4]\n"),
              {"p.yaml:"}),
      ahpCase("cost_unknown_option", problem(kCriteria, m, kOptions, kCosts + "  D: [1, 1, 1]\n"),
              {"p.yaml:"}),
      ahpCase("cost_nan",
              problem(kCriteria, m, kOptions, "  A: [.nan, 3, 1]\n  B: [6, 2, 4]\n  C: [1, 12, 8]\n"),
              {"p.yaml:"}),
      ahpCase("cost_inf",
              problem(kCriteria, m, kOptions, "  A: [.inf, 3, 1]\n  B: [6, 2, 4]\n  C: [1, 12, 8]\n"),
              {"p.yaml:"}),
      ahpCase("cost_negative",
              problem(kCriteria, m, kOptions, "  A: [-12, 3, 1]\n  B: [6, 2, 4]\n  C: [1, 12, 8]\n"),
              {"p.yaml:"}),
      ahpCase("cost_too_short",
              problem(kCriteria, m, kOptions, "  A: [12, 3]\n  B: [6, 2, 4]\n  C: [1, 12, 8]\n"),
              {"p.yaml:"}),
      ahpCase("options_twice", problem(kCriteria, m, "[A, A, C]", kCosts), {"p.yaml:"}),
      ahpCase("criteria_twice", problem("[time, time, distance]", m, kOptions, kCosts), {"p.yaml:"}),
      ahpCase("unknown_key", problem(kCriteria, m, kOptions, kCosts, "frob: 1\n"), {"p.yaml:", "frob"}),
      ahpCase("ratio_mode_unknown", problem(kCriteria, m, kOptions, kCosts, "ratio_mode: guess\n"),
              {"p.yaml:", "guess"}),
      ahpCase("inconsistent",
              problem(kCriteria, "  - [1, 9, 1/9]\n  - [1/9, 1, 9]\n  - [9, 1/9, 1]\n", kOptions, kCosts),
              {"p.yaml:"}),
  };
}

}  // namespace splkit::badinput
