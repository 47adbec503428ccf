#include "modules/app/OutputFolder.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "modules/app/CliChecks.h"

namespace splkit {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("splkit-outfolder-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static void put(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  static std::string contents(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // The names in a folder, hidden ones included.
  static std::set<std::string> names(const fs::path& dir) {
    std::set<std::string> n;
    for (const auto& e : fs::directory_iterator(dir))
      n.insert(e.path().filename().string());
    return n;
  }
  // A summary as the run returns it: its pictures drawn into the staging folder.
  static nlohmann::json runInto(const OutputFolder& out, const std::string& scenario = "stand") {
    put(out.staging() / "allocation_progress.png", "new picture");
    return {{"scenario", scenario},
            {"log_digest", "abc"},
            {"pictures", {(out.staging() / "allocation_progress.png").string()}}};
  }

  fs::path root_;
};

TEST_F(OutputFolderTest, CommitMovesThePicturesInAndListsTheFiles) {
  const fs::path dir = root_ / "a" / "b";
  OutputFolder out(dir);
  nlohmann::json summary = runInto(out);
  EXPECT_EQ(out.commit(summary), 0u);
  EXPECT_EQ(names(dir), (std::set<std::string>{"allocation_progress.png", "summary.json"}));
  EXPECT_EQ(contents(dir / "allocation_progress.png"), "new picture");
  const nlohmann::json written = nlohmann::json::parse(contents(dir / "summary.json"));
  EXPECT_EQ(written["files"], nlohmann::json({"allocation_progress.png", "summary.json"}));
  EXPECT_EQ(written["pictures"], nlohmann::json({(dir / "allocation_progress.png").string()}));
}

TEST_F(OutputFolderTest, ARunThatDoesNotCommitLeavesNothing) {
  {
    OutputFolder out(root_ / "new" / "deeper");
    put(out.staging() / "allocation_progress.png", "half a run");
  }
  EXPECT_FALSE(fs::exists(root_ / "new"));
  const fs::path existing = root_ / "existing";
  fs::create_directories(existing);
  put(existing / "notes.txt", "mine");
  { OutputFolder out(existing); }
  EXPECT_EQ(names(existing), std::set<std::string>{"notes.txt"});
}

TEST_F(OutputFolderTest, AnEarlierRunsListedFilesAreReplacedAndNothingElse) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  put(root_ / "outside.txt", "not the run's");
  put(dir / "notes.txt", "not the run's");
  put(dir / "allocation_fitness.png", "old plot");
  put(dir / "allocation_progress.png", "old plot");
  put(dir / "summary.json",
      R"({"log_digest": "old", "files": ["allocation_fitness.png", "allocation_progress.png", "summary.json",
          "../outside.txt", "/etc/hostname", "..", "", 7, "gone.png"]})");
  OutputFolder out(dir);
  EXPECT_EQ(out.earlierFiles(), (std::vector<std::string>{"allocation_fitness.png", "allocation_progress.png",
                                                          "summary.json", "gone.png"}));
  nlohmann::json summary = runInto(out);
  EXPECT_EQ(out.commit(summary), 3u);  // gone.png was not there
  EXPECT_EQ(names(dir), (std::set<std::string>{"allocation_progress.png", "notes.txt", "summary.json"}));
  EXPECT_EQ(contents(dir / "allocation_progress.png"), "new picture");
  EXPECT_TRUE(fs::exists(root_ / "outside.txt"));
  EXPECT_TRUE(out.warning().empty());
}

TEST_F(OutputFolderTest, ASummaryThatIsNotSplkitsReplacesOnlyItself) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  put(dir / "summary.json", "{\"files\": [\"data.csv\"]}");
  put(dir / "data.csv", "1,2");
  OutputFolder out(dir);
  EXPECT_NE(out.warning().find("not a splkit run's"), std::string::npos) << out.warning();
  nlohmann::json summary = runInto(out);
  EXPECT_EQ(out.commit(summary), 1u);
  EXPECT_TRUE(fs::exists(dir / "data.csv"));
}

TEST_F(OutputFolderTest, InvalidUtf8WritesNothingAndKeepsTheEarlierRun) {
  const fs::path dir = root_ / "out";
  fs::create_directories(dir);
  put(dir / "summary.json", R"({"log_digest": "old", "files": ["summary.json"]})");
  {
    OutputFolder out(dir);
    nlohmann::json summary = runInto(out, "bad\xff name");
    try {
      out.commit(summary);
      FAIL() << "an invalid scenario name was written";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "--out " + dir.string() +
                                           ": summary.json not written: the summary's /scenario is not valid "
                                           "UTF-8 (JSON needs UTF-8 text)");
    }
  }
  EXPECT_EQ(names(dir), std::set<std::string>{"summary.json"});
  EXPECT_EQ(contents(dir / "summary.json"), R"({"log_digest": "old", "files": ["summary.json"]})");
}

TEST_F(OutputFolderTest, AFileOrAFileAboveIsRefusedBeforeTheRun) {
  put(root_ / "file", "x");
  EXPECT_THROW(OutputFolder(root_ / "file"), CommandLineError);
  try {
    OutputFolder out(root_ / "file" / "sub");
    FAIL();
  } catch (const CommandLineError& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + (root_ / "file" / "sub").string() + ": cannot create it: " +
                                         (root_ / "file").string() + " is not a folder");
  }
  fs::create_directories(root_ / "out" / "summary.json");
  EXPECT_THROW(OutputFolder(root_ / "out"), std::runtime_error);
}

TEST_F(OutputFolderTest, OutputFileProblemIsSaidBeforeALongRun) {
  EXPECT_EQ(outputFileProblem(root_ / "x.json"), "");
  EXPECT_EQ(outputFileProblem(root_), "is a folder; cannot write a file there");
  EXPECT_EQ(outputFileProblem(root_ / "missing" / "x.json"),
            "no folder " + (root_ / "missing").string() + " to write it in");
  put(root_ / "file", "x");
  EXPECT_EQ(outputFileProblem(root_ / "file" / "x.json"), (root_ / "file").string() + " is not a folder");
}

TEST(OutputFolderNames, PlainNamesOnly) {
  EXPECT_TRUE(isPlainFileName("summary.json"));
  EXPECT_TRUE(isPlainFileName(".hidden"));
  EXPECT_FALSE(isPlainFileName(""));
  EXPECT_FALSE(isPlainFileName("."));
  EXPECT_FALSE(isPlainFileName(".."));
  EXPECT_FALSE(isPlainFileName("../x"));
  EXPECT_FALSE(isPlainFileName("/etc/passwd"));
  EXPECT_FALSE(isPlainFileName("a/b"));
}

TEST(OutputFolderNames, ASummaryFromBeforeFilesNamesOnlyItsKnownPictures) {
  const nlohmann::json old = {
      {"log_digest", "x"},
      {"pictures", {"runs/a/allocation_progress.png", "../../etc/allocation_fitness.png", "/etc/passwd", 3}}};
  EXPECT_EQ(earlierRunFiles(old),
            (std::vector<std::string>{"allocation_progress.png", "allocation_fitness.png", "summary.json"}));
  EXPECT_EQ(earlierRunFiles({{"log_digest", "x"}}), std::vector<std::string>{"summary.json"});
}

TEST(OutputFolderNames, FirstInvalidUtf8) {
  EXPECT_EQ(firstInvalidUtf8({{"a", "ok"}, {"b", {1, "ok"}}}), "");
  EXPECT_EQ(firstInvalidUtf8({{"robots", {{{"name", "ok"}}, {{"name", "\xc3"}}}}}), "/robots/1/name");
  EXPECT_EQ(firstInvalidUtf8(nlohmann::json("\xff")), "/");
}

}  // namespace
}  // namespace splkit
