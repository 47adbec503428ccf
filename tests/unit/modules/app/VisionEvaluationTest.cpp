// `splkit vision DIR --annotations FILE` end to end: today's pipeline on rendered pictures with boxes,
// the command line's flags, bad annotation files, and (where present) the real NAO images.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "modules/app/CommandLine.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/app/tools/VisionTool.h"
#include "tests/support/RealNao.h"

namespace splkit {
namespace {

namespace fs = std::filesystem;

struct FolderRun {
  int code = -1;
  std::string out, err;
};

class VisionFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("splkit_folder_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "images");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  // Two rendered 640x480 frames, one with a ball and one without, and a COCO file whose box is drawn
  // around the ball where today's pipeline finds it (so the plumbing, not the detector, is under test).
  void makeRenderedSet() {
    RenderToolOptions with;
    with.out = path("images/ball.png");
    RenderToolOptions without = with;
    without.out = path("images/empty.png");
    without.ball.clear();
    std::ostringstream sink;
    ASSERT_EQ(runRender(with, SPLKIT_CONFIG_DIR, sink, sink), 0) << sink.str();
    ASSERT_EQ(runRender(without, SPLKIT_CONFIG_DIR, sink, sink), 0) << sink.str();
    VisionToolOptions posed;
    posed.posed = true;
    const auto balls = defaultBallFinder(posed)(loadVisionImage(with.out, "").bgr);
    ASSERT_EQ(balls.size(), 1u);
    const double r = balls[0].radius;
    nlohmann::json coco = {
        {"images",
         {{{"id", 1}, {"file_name", "images/ball.png"}, {"width", 640}, {"height", 480}},
          {{"id", 2}, {"file_name", "images/empty.png"}, {"width", 640}, {"height", 480}}}},
        {"annotations",
         {{{"id", 1},
           {"image_id", 1},
           {"category_id", 1},
           {"bbox", {balls[0].u - r, balls[0].v - r, 2 * r, 2 * r}}}}},
        {"categories", {{{"id", 1}, {"name", "ball"}}}}};
    writeText("annotations.json", coco.dump());
  }

  FolderRun vision(const VisionToolOptions& o) const {
    std::ostringstream out, err;
    FolderRun r;
    r.code = runVision(o, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
  }
  // The whole command line, its standard output captured (the commands print to std::cout).
  FolderRun command(std::vector<std::string> args) const {
    args.insert(args.begin(), "splkit");
    std::vector<const char*> argv;
    for (const auto& a : args)
      argv.push_back(a.c_str());
    std::ostringstream out, err;
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    FolderRun r;
    r.code = runCommandLine(static_cast<int>(argv.size()), argv.data(), out, err, "1.2.3");
    r.out = out.str() + ::testing::internal::GetCapturedStdout();
    r.err = err.str() + ::testing::internal::GetCapturedStderr();
    return r;
  }
  VisionToolOptions folderOptions() const {
    VisionToolOptions o;
    o.image = dir_.string();
    o.annotations = path("annotations.json");
    o.posed = true;  // the rendered frames' camera is the flags' default pose
    return o;
  }

  fs::path dir_;
};

TEST_F(VisionFolder, EvaluatesRenderedFramesAndWritesWhatItIsAskedFor) {
  makeRenderedSet();
  VisionToolOptions o = folderOptions();
  o.json = path("figures.json");
  o.annotateDir = path("annotated");
  const FolderRun r = vision(o);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 images of " + o.annotations + " (all): 1 balls"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("recall                 1.000  (1 of 1 balls)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("centre error (px)      0.0 mean, 0.0 max"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("false positives/image"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("detector (ms/image)"), std::string::npos) << r.out;
  std::ifstream file(o.json);
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_EQ(j["images"], 2);
  EXPECT_EQ(j["found"], 1);
  EXPECT_TRUE(fs::is_regular_file(path("annotated/ball.png")));
  EXPECT_TRUE(fs::is_regular_file(path("annotated/empty.png")));
}

TEST_F(VisionFolder, TheCommandLineTakesTheFolderFlagsAndTheSplit) {
  makeRenderedSet();
  writeText("split.yaml", "held_back:\n  - images/empty.png\n");
  const FolderRun held = command({"vision", dir_.string(), "--annotations", path("annotations.json"),
                                  "--only", "held_back", "--split", path("split.yaml")});
  ASSERT_EQ(held.code, 0) << held.err;
  EXPECT_NE(held.out.find("1 images of " + path("annotations.json") + " (held_back): 0 balls"),
            std::string::npos)
      << held.out;
  const FolderRun training = command({"vision", dir_.string(), "--annotations", path("annotations.json"),
                                      "--only", "training", "--split", path("split.yaml")});
  ASSERT_EQ(training.code, 0) << training.err;
  EXPECT_NE(training.out.find("(training): 1 balls"), std::string::npos) << training.out;
  const FolderRun bogus =
      command({"vision", dir_.string(), "--annotations", path("annotations.json"), "--only", "some"});
  EXPECT_EQ(bogus.code, 2);
  EXPECT_NE(bogus.err.find("--only"), std::string::npos) << bogus.err;
  writeText("split.yaml", "held_back:\n  - images/none.png\n");
  const FolderRun unknown = command({"vision", dir_.string(), "--annotations", path("annotations.json"),
                                     "--only", "held_back", "--split", path("split.yaml")});
  EXPECT_EQ(unknown.code, 1);
  EXPECT_EQ(unknown.err, "splkit vision: " + path("split.yaml") +
                             ": held_back: lists 'images/none.png', which " + path("annotations.json") +
                             " does not have\n");
}

TEST_F(VisionFolder, BadAnnotationsAndFlagsThatDoNotFitAreRefused) {
  writeText("annotations.json",
            R"({"images": [{"id": 1, "file_name": "a.png", "width": 640, "height": 480}],
                "annotations": [{"id": 1, "image_id": 1, "category_id": 1, "bbox": [1, 2, 3]}],
                "categories": [{"id": 1, "name": "ball"}]})");
  const FolderRun bad = vision(folderOptions());
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(bad.err, "splkit vision: " + path("annotations.json") +
                         ": annotations[0].bbox: 4 numbers expected ([x, y, width, height] in pixels)\n");
  VisionToolOptions file = folderOptions();
  file.image = path("annotations.json");
  EXPECT_EQ(vision(file).code, 2);
  VisionToolOptions annotate = folderOptions();
  annotate.annotate = path("x.png");
  EXPECT_NE(vision(annotate).err.find("--annotate-dir"), std::string::npos);
  VisionToolOptions noSplit = folderOptions();
  noSplit.only = "held_back";
  EXPECT_EQ(vision(noSplit).code, 2);
  // A folder without --annotations says what would make it work; the --annotations flags need it.
  VisionToolOptions folder;
  folder.image = dir_.string();
  const FolderRun f = vision(folder);
  EXPECT_EQ(f.code, 1);
  EXPECT_NE(f.err.find("is a folder, not a file (to evaluate the images in it, give --annotations FILE)"),
            std::string::npos)
      << f.err;
  VisionToolOptions stray;
  stray.image = path("annotations.json");
  stray.annotateDir = path("out");
  EXPECT_EQ(vision(stray).err,
            "splkit vision: --annotate-dir: only with --annotations (a folder of images with ball "
            "boxes)\n");
}

TEST_F(VisionFolder, RunsOverTheRealNaoImages) {
  SPLKIT_REQUIRE_REAL_NAO(real);
  VisionToolOptions o;
  o.image = real.string();
  o.annotations = (real / "annotations.json").string();
  o.json = path("real.json");
  const FolderRun r = vision(o);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream file(o.json);
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_EQ(j["images"], 34);
  EXPECT_EQ(j["balls"], 15);  // 16 boxes, one difficult
  EXPECT_EQ(j["ignored_balls"], 1);
}

}  // namespace
}  // namespace splkit
