#include "modules/app/tools/GcTool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace splkit {
namespace {

namespace fs = std::filesystem;

struct GcRun {
  int code = -1;
  std::string out, err;
};

GcRun decodeFile(const std::string& file) {
  std::ostringstream out, err;
  GcRun r;
  r.code = runGcDecode(file, "spl", 18, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// Standard input, replaced by `bytes` for one decode.
GcRun decodeStdin(const std::string& bytes) {
  std::istringstream in(bytes);
  std::streambuf* saved = std::cin.rdbuf(in.rdbuf());
  const GcRun r = decodeFile("-");
  std::cin.rdbuf(saved);
  std::cin.clear();
  return r;
}

std::string packetWithTeams(std::uint8_t a, std::uint8_t b) {
  GameControlData d;
  d.teams[0].teamNumber = a;
  d.teams[1].teamNumber = b;
  const auto bytes = encodeGameControlData(d);
  return std::string(bytes.begin(), bytes.end());
}

class GcToolFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("splkit_gc_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path dir_;
};

TEST_F(GcToolFiles, ReadsOnlyRegularFilesWithinTheLimit) {
  GcRun r = decodeFile(dir_.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "splkit gc decode " + dir_.string() + ": is a folder, not a file\n");
  r = decodeFile("/dev/zero");
  EXPECT_EQ(r.err, "splkit gc decode /dev/zero: is a character device, not a regular file\n");
  const std::string big = write("big.bin", std::string(100000, '\0'));
  r = decodeFile(big);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "splkit gc decode " + big +
                       ": 97.66 KiB is over the 64 KiB limit for a GameController packet (docs/limits.md)\n");
  const std::string good = write("good.bin", packetWithTeams(5, 12));
  r = decodeFile(good);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"teamNumber\": 12"), std::string::npos) << r.out;
}

TEST(GcTool, StandardInputIsReadUpToTheLimitOnly) {
  GcRun r = decodeStdin(std::string(64 * 1024 + 1, '\0'));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(
      r.err,
      "splkit gc decode stdin: more than 64 KiB, the limit for a GameController packet (docs/limits.md)\n");
  r = decodeStdin(std::string(64 * 1024, '\0'));
  EXPECT_EQ(r.err,
            "splkit gc decode stdin: length 65536 bytes, expected 118 (header '\\x00\\x00\\x00\\x00')\n");
  r = decodeStdin(packetWithTeams(5, 12));
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(GcTool, TwoTeamsWithOneNumberAreMalformed) {
  const GcRun r = decodeStdin(packetWithTeams(5, 5));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "splkit gc decode stdin: teams[1].teamNumber = 5 is also teams[0].teamNumber; the two teams need "
            "different numbers, byte 68\n");
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace splkit
