#include "modules/app/tools/AhpTool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace splkit {
namespace {

namespace fs = std::filesystem;

constexpr double kFourDecimals = 5e-5;

// The lines every test file starts from; errors are placed relative to these line numbers.
const std::string kHeader =
    "criteria: [time, energy, distance]\n"  // 1
    "criteria_matrix:\n"                    // 2
    "  - [1, 5, 9]\n"                       // 3
    "  - [1/5, 1, 3]\n"                     // 4
    "  - [1/9, 1/3, 1]\n"                   // 5
    "options: [A, B, C]\n";                 // 6
const std::string kCosts =
    "costs:\n"            // 7
    "  A: [12, 3, 1]\n"   // 8
    "  B: [6, 2, 4]\n"    // 9
    "  C: [1, 12, 8]\n";  // 10

struct RunResult {
  int code = -1;
  std::string out, err;
};

class AhpTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("splkit_ahp_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text, const std::string& name = "task.yaml") {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string jsonPath() const { return (dir_ / "out.json").string(); }
  RunResult run(const std::string& file, const std::string& json = "") {
    std::ostringstream out, err;
    RunResult r;
    r.code = runAhp(file, json, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
  }
  nlohmann::json readJson() const {
    std::ifstream in(jsonPath());
    return nlohmann::json::parse(in);
  }
  // The error of a file made of `text`, which must fail.
  std::string errorOf(const std::string& text, std::string* path = nullptr) {
    const std::string file = write(text);
    if (path) *path = file;
    const RunResult r = run(file, jsonPath());
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_FALSE(fs::exists(jsonPath()));
    return r.err;
  }

  fs::path dir_;
};

void expectList(const nlohmann::json& j, std::vector<double> expected, double tolerance) {
  ASSERT_TRUE(j.is_array()) << j;
  ASSERT_EQ(j.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(j[i].get<double>(), expected[i], tolerance);
}

TEST_F(AhpTool, WorkedExampleJson) {
  const RunResult r = run(SPLKIT_CONFIG_DIR "/ahp/worked_example.yaml", jsonPath());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = readJson();
  EXPECT_EQ(j["weights_method"], "column-mean");
  EXPECT_EQ(j["ratio_mode"], "lookup");
  expectList(j["criteria_weights"], {0.7482, 0.1804, 0.0714}, kFourDecimals);
  EXPECT_LT(j["criteria_cr"].get<double>(), 0.1);
  EXPECT_GT(j["criteria_cr"].get<double>(), 0.0);
  expectList(j["option_weights"]["time"], {0.0685, 0.1549, 0.7766}, kFourDecimals);
  expectList(j["option_weights"]["energy"], {0.2828, 0.6434, 0.0738}, kFourDecimals);
  expectList(j["option_weights"]["distance"], {0.7482, 0.1804, 0.0714}, kFourDecimals);
  for (const char* c : {"time", "energy", "distance"})
    EXPECT_TRUE(j["option_cr"][c].is_number()) << c;
  // SPEC.md's (0.1557, 0.2448, 0.5995) comes from rounded intermediates; 1e-4 covers that.
  EXPECT_NEAR(j["fitness"]["A"].get<double>(), 0.1557, 1e-4);
  EXPECT_NEAR(j["fitness"]["B"].get<double>(), 0.2448, 1e-4);
  EXPECT_NEAR(j["fitness"]["C"].get<double>(), 0.5995, 1e-4);
  EXPECT_EQ(j["winner"], "C");

  EXPECT_NE(r.out.find("weights: column-mean"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ratio mode lookup"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("criteria weights: time 0.7482, energy 0.1804, distance 0.0714"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("option weights: A 0.0685, B 0.1549, C 0.7766"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("winner: C (fitness 0.5994)"), std::string::npos) << r.out;
  // The time matrix as SPEC.md writes it: 1/3, 1/9 in A's row.
  EXPECT_NE(r.out.find("1/3     1/9"), std::string::npos) << r.out;
}

TEST_F(AhpTool, EnergyFirstMakesRobotBWin) {
  const RunResult r = run(SPLKIT_CONFIG_DIR "/ahp/energy_first.yaml", jsonPath());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = readJson();
  EXPECT_EQ(j["winner"], "B");
  EXPECT_GT(j["criteria_weights"][1].get<double>(), j["criteria_weights"][0].get<double>());
  EXPECT_NE(r.out.find("winner: B"), std::string::npos);
}

TEST_F(AhpTool, OptionMatricesGivenDirectlyGiveTheSameDecision) {
  const RunResult r = run(write(kHeader + "option_matrices:\n"
                                          "  time: [[1, 1/3, 1/9], [3, 1, 1/7], [9, 7, 1]]\n"
                                          "  energy: [[1, 1/3, 5], [3, 1, 7], ['1/5', '1/7', 1]]\n"
                                          "  distance: [[1, 5, 9], [0.2, 1, 3], [1/9, 1/3, 1]]\n"
                                          "weights: eigenvector\n"),
                          jsonPath());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = readJson();
  EXPECT_EQ(j["weights_method"], "eigenvector");
  EXPECT_EQ(j["option_source"], "option_matrices");
  expectList(j["criteria_weights"], {0.7514, 0.1782, 0.0704}, kFourDecimals);
  EXPECT_EQ(j["winner"], "C");
  EXPECT_NE(r.out.find("option matrices: given"), std::string::npos) << r.out;
}

TEST_F(AhpTool, MissingCostsAndExactMode) {
  const RunResult r = run(write(kHeader + "costs:\n"
                                          "  A: [12, missing, 1]\n"
                                          "  B: [6, ~, 4]\n"
                                          "  C: [1, 12, 8]\n"
                                          "ratio_mode: exact\n"),
                          jsonPath());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = readJson();
  EXPECT_EQ(j["ratio_mode"], "exact");
  // Only C has an energy cost: it leads that criterion, A and B tie behind it.
  const auto energy = j["option_weights"]["energy"];
  EXPECT_GT(energy[2].get<double>(), energy[0].get<double>());
  EXPECT_DOUBLE_EQ(energy[0].get<double>(), energy[1].get<double>());
  // Exact ratios on time: weights proportional to 1 / cost.
  expectList(j["option_weights"]["time"], {0.5 / 7.5, 1.0 / 7.5, 6.0 / 7.5}, 1e-12);
  EXPECT_NE(r.out.find("energy: costs A missing, B missing, C 12 (missing: least preferred)"),
            std::string::npos)
      << r.out;
}

TEST_F(AhpTool, InconsistentCriteriaMatrixIsRejected) {
  std::string path;
  const std::string err = errorOf(
      "task: reach\n"
      "criteria: [time, energy, distance]\n"
      "criteria_matrix:\n"
      "  - [1, 5, 1/5]\n"
      "  - [1/5, 1, 5]\n"
      "  - [5, 1/5, 1]\n"
      "options: [A, B, C]\n"
      "costs: {A: [1, 2, 3], B: [2, 3, 1], C: [3, 1, 2]}\n",
      &path);
  EXPECT_NE(err.find(path + ":4:3: task 'reach': criteria matrix is inconsistent: CR = "), std::string::npos)
      << err;
  EXPECT_NE(err.find(" > 0.1"), std::string::npos) << err;
}

TEST_F(AhpTool, MaxCrIsTheFilesLimit) {
  const std::string file = write(kHeader + kCosts + "max_cr: 0.01\n");
  const RunResult strict = run(file);
  EXPECT_EQ(strict.code, 1);
  EXPECT_NE(strict.err.find("inconsistent: CR = 0.04"), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("> 0.01"), std::string::npos) << strict.err;
}

TEST_F(AhpTool, ErrorsSayFileLineAndColumn) {
  struct Case {
    std::string text;
    std::string where;    // line:column
    std::string message;  // part of the message
  };
  const Case cases[] = {
      {kHeader.substr(0, kHeader.find("  - [1/5")) + "  - [1/x, 1, 3]\n" +
           kHeader.substr(kHeader.find("  - [1/9")) + kCosts,
       "4:6", "expected a number or a fraction such as 1/9, got '1/x'"},
      {kHeader.substr(0, kHeader.find("  - [1/5")) + "  - [1/5, 1]\n" +
           kHeader.substr(kHeader.find("  - [1/9")) + kCosts,
       "4:5", "expected a row of 3 numbers, got 2"},
      {kHeader.substr(0, kHeader.find("  - [1/5")) + "  - [1/4, 1, 3]\n" +
           kHeader.substr(kHeader.find("  - [1/9")) + kCosts,
       "4:6", "criteria matrix: a(1,2) = 5 but a(2,1) = 0.25, expected 0.2 (reciprocal)"},
      {kHeader + kCosts + "ratio_mod: exact\n", "11:1", "unknown key 'ratio_mod'"},
      {kHeader + kCosts + "ratio_mode: ratio\n", "11:13", "expected lookup or exact, got 'ratio'"},
      {kHeader + kCosts + "weights: average\n", "11:10",
       "expected column-mean or eigenvector, got 'average'"},
      {kHeader + "costs:\n  A: [12, 3, 1]\n  B: [6, 2, 4]\n", "8:3", "no costs for option 'C'"},
      {kHeader + kCosts + "  D: [1, 1, 1]\n", "11:3", "unknown key 'D'"},
      {kHeader + "costs:\n  A: [12, 3, 1]\n  B: [6, 2]\n  C: [1, 12, 8]\n", "9:6",
       "expected a list of 3 costs"},
      {kHeader + "costs:\n  A: [12, 3, 1]\n  B: [6, -2, 4]\n  C: [1, 12, 8]\n", "9:10",
       "cost -2 is negative"},
      {kHeader + "costs:\n  A: [12, 3, 1]\n  B: [6, lots, 4]\n  C: [1, 12, 8]\n", "9:10",
       "expected a number"},
      {kHeader + kCosts + "option_matrices: {}\n", "11:1", "either costs or option_matrices, not both"},
      {kHeader, "1:1", "missing key 'costs' (or 'option_matrices')"},
      {kHeader + "option_matrices:\n"
                 "  time: [[1, 3], [1/3, 1]]\n"
                 "  energy: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n"
                 "  distance: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n",
       "8:9", "expected 3 rows (3 x 3), got 2"},
      {kHeader + "option_matrices:\n"
                 "  time: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n"
                 "  energy: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n",
       "8:3", "no option matrix for criterion 'distance'"},
      {kHeader + "option_matrices:\n"
                 "  time: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n"
                 "  energy: [[1, 1, 1], [1, 2, 1], [1, 1, 1]]\n"
                 "  distance: [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n",
       "9:27", "option matrix 'energy': a(2,2) = 2, expected 1 on the diagonal"},
      {"criteria: [time, time]\n", "1:18", "'time' appears twice"},
      {kHeader + kCosts + "max_cr: -1\n", "11:9", "out of range"},
  };
  for (const Case& c : cases) {
    std::string path;
    const std::string err = errorOf(c.text, &path);
    EXPECT_NE(err.find(path + ":" + c.where + ": "), std::string::npos)
        << "want " << c.where << ", got " << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << "want '" << c.message << "', got " << err;
  }
}

TEST_F(AhpTool, UnreadableFileAndUnwritableJson) {
  const RunResult missing = run((dir_ / "nope.yaml").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  const RunResult r = run(write(kHeader + kCosts), (dir_ / "no_such_folder" / "out.json").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("out.json: cannot write"), std::string::npos) << r.err;
}

// The work grows with options^2 per criterion: a list beyond the limit is refused where it is written,
// before any matrix is built.
TEST_F(AhpTool, TooManyOptionsOrCriteriaAreRefusedAtOnce) {
  std::string options = "options: [";
  std::string costs = "costs:\n";
  for (int i = 0; i < 257; ++i) {
    options += (i ? ", o" : "o") + std::to_string(i);
    costs += "  o" + std::to_string(i) + ": [1, 2, 3]\n";
  }
  const std::string criteria =
      "criteria: [time, energy, distance]\ncriteria_matrix:\n  - [1, 5, 9]\n  - [1/5, 1, 3]\n"
      "  - [1/9, 1/3, 1]\n";
  std::string path;
  std::string err = errorOf(criteria + options + "]\n" + costs, &path);
  EXPECT_EQ(
      err, "splkit ahp: " + path + ":6:10: options: 257 options is over the limit of 256 (docs/limits.md)\n");

  std::string names = "criteria: [";
  for (int i = 0; i < 17; ++i)
    names += (i ? ", c" : "c") + std::to_string(i);
  err = errorOf(names + "]\ncriteria_matrix: []\noptions: [A]\ncosts: {}\n", &path);
  EXPECT_EQ(
      err, "splkit ahp: " + path + ":1:11: criteria: 17 criteria is over the limit of 16 (docs/limits.md)\n");
}

TEST_F(AhpTool, NonFiniteCostsAndJudgementsAreRefused) {
  std::string err = errorOf(kHeader + "costs:\n  A: [.inf, 3, 1]\n  B: [6, 2, 4]\n  C: [1, 12, 8]\n");
  EXPECT_NE(err.find(":8:7: costs.A[0]: expected a finite number, got '.inf'"), std::string::npos) << err;
  err = errorOf(kHeader + "costs:\n  A: [12, 3, 1]\n  B: [6, .nan, 4]\n  C: [1, 12, 8]\n");
  EXPECT_NE(err.find(":9:10: "), std::string::npos) << err;
  err = errorOf(
      "criteria: [time, energy]\ncriteria_matrix:\n  - [1, 1e400]\n  - [1, 1]\noptions: [A]\ncosts: {A: [1, "
      "1]}\n");
  EXPECT_NE(err.find(":3:9: criteria_matrix[0][1]: expected a number"), std::string::npos) << err;
}

TEST_F(AhpTool, AFullDiskIsAnError) {
  const RunResult r = run(write(kHeader + kCosts), "/dev/full");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "splkit ahp: /dev/full: write failed: No space left on device\n");
}

}  // namespace
}  // namespace splkit
