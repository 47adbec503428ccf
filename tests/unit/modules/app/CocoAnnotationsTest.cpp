#include "modules/app/tools/CocoAnnotations.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "framework/Config.h"
#include "tests/support/RealNao.h"

namespace splkit {
namespace {

using Json = nlohmann::json;

// Two images, two ball boxes (one difficult), one box of another category.
Json cocoBase() {
  return Json::parse(R"({
    "images": [{"id": 1, "file_name": "images/a.png", "width": 640, "height": 480, "camera": "top"},
               {"id": 2, "file_name": "b.png", "width": 320, "height": 240}],
    "annotations": [{"id": 10, "image_id": 1, "category_id": 1, "bbox": [100, 50, 20, 22], "iscrowd": 0},
                    {"id": 11, "image_id": 2, "category_id": 1, "bbox": [0, 0, 320, 240], "difficult": true},
                    {"id": 12, "image_id": 1, "category_id": 2, "bbox": [5, 5, 10, 10]}],
    "categories": [{"id": 1, "name": "ball"}, {"id": 2, "name": "robot"}]
  })");
}

std::string cocoError(const std::string& text) {
  try {
    parseCocoBalls(text, "x.json");
  } catch (const CocoError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string cocoErrorAfter(const std::function<void(Json&)>& change) {
  Json j = cocoBase();
  change(j);
  return cocoError(j.dump());
}

TEST(CocoAnnotations, ReadsImagesAndTheBallCategorysBoxes) {
  const CocoSet set = parseCocoBalls(cocoBase().dump(), "x.json");
  EXPECT_EQ(set.file, "x.json");
  EXPECT_EQ(set.ballCategory, 1);
  ASSERT_EQ(set.images.size(), 2u);
  EXPECT_EQ(set.images[0].fileName, "images/a.png");
  EXPECT_EQ(set.images[0].width, 640);
  EXPECT_EQ(set.images[0].camera, "top");
  EXPECT_EQ(set.images[1].camera, "");
  ASSERT_EQ(set.images[0].balls.size(), 1u);  // the robot box is not a ball
  const CocoBox& box = set.images[0].balls[0];
  EXPECT_EQ(box.id, 10);
  EXPECT_DOUBLE_EQ(box.centreX(), 110);
  EXPECT_DOUBLE_EQ(box.centreY(), 61);
  EXPECT_FALSE(box.ignored());
  EXPECT_TRUE(box.contains(100, 72));
  EXPECT_FALSE(box.contains(99.9, 60));
  ASSERT_EQ(set.images[1].balls.size(), 1u);
  EXPECT_TRUE(set.images[1].balls[0].difficult);
  EXPECT_TRUE(set.images[1].balls[0].ignored());
}

TEST(CocoAnnotations, CrowdBoxesAreIgnoredAndFlagsMayBeZeroOrOne) {
  Json j = cocoBase();
  j["annotations"][0]["iscrowd"] = 1;
  j["annotations"][1]["difficult"] = 0;
  const CocoSet set = parseCocoBalls(j.dump(), "x.json");
  EXPECT_TRUE(set.images[0].balls[0].crowd);
  EXPECT_TRUE(set.images[0].balls[0].ignored());
  EXPECT_FALSE(set.images[1].balls[0].ignored());
}

TEST(CocoAnnotations, MalformedJsonNamesTheFileNotTheParser) {
  EXPECT_EQ(cocoError("{\"images\": [1,"), "x.json: not valid JSON (at byte 15)");
  EXPECT_EQ(cocoError(""), "x.json: not valid JSON (at byte 1)");
  EXPECT_EQ(cocoError("{\"images\": [1e400]}"),
            "x.json: not valid JSON (a number too large for a double, such as 1e400)");
  EXPECT_EQ(cocoError("[]"), "x.json: a JSON object with images, annotations and categories expected");
  EXPECT_EQ(cocoError(std::string(100, '[') + std::string(100, ']')),
            "x.json: nested more than 32 levels deep");
}

TEST(CocoAnnotations, EveryMistakeNamesItsElement) {
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j.erase("images"); }), "x.json: missing key 'images'");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"] = 3; }), "x.json: .annotations: a list expected");
  EXPECT_EQ(cocoErrorAfter([](Json& j) {
              j["annotations"][2]["bbox"] = {1, 2, 3};
            }),
            "x.json: annotations[2].bbox: 4 numbers expected ([x, y, width, height] in pixels)");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"][0]["bbox"][1] = "a"; }),
            "x.json: annotations[0].bbox: element 1 is \"a\", not a finite number");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"][0]["image_id"] = 9; }),
            "x.json: annotations[0].image_id: no image has id 9");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"][0]["category_id"] = 7; }),
            "x.json: annotations[0].category_id: no category has id 7");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][0]["width"] = -640; }),
            "x.json: images[0].width: -640 is out of range 1..4096");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][1]["height"] = 0; }),
            "x.json: images[1].height: 0 is out of range 1..4096");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][0]["id"] = 1.5; }),
            "x.json: images[0].id: a whole number expected, got 1.5");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][0].erase("file_name"); }),
            "x.json: images[0]: missing key 'file_name'");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][1] = "b.png"; }),
            "x.json: images[1]: an object expected, got \"b.png\"");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"][0]["difficult"] = "yes"; }),
            "x.json: annotations[0].difficult: true, false, 0 or 1 expected, got \"yes\"");
}

TEST(CocoAnnotations, BoxesMustHaveAnAreaInsideTheirImage) {
  EXPECT_EQ(cocoErrorAfter([](Json& j) {
              j["annotations"][0]["bbox"] = {630, 10, 20, 20};
            }),
            "x.json: annotations[0].bbox: [630, 10, 20, 20] is not inside image 1 (640x480)");
  EXPECT_EQ(cocoErrorAfter([](Json& j) {
              j["annotations"][0]["bbox"] = {-1, 10, 20, 20};
            }),
            "x.json: annotations[0].bbox: [-1, 10, 20, 20] is not inside image 1 (640x480)");
  EXPECT_EQ(cocoErrorAfter([](Json& j) {
              j["annotations"][0]["bbox"] = {10, 10, 0, 20};
            }),
            "x.json: annotations[0].bbox: width 0 and height 20 must both be positive");
  // Edges included: a box to the image's last pixel is inside.
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"][0]["bbox"] = {620, 460, 20, 20}; }), "(accepted)");
}

TEST(CocoAnnotations, DuplicatesAndUnsafeNamesAreRefused) {
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][1]["id"] = 1; }),
            "x.json: images[1].id: 1 is used twice");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][1]["file_name"] = "images/a.png"; }),
            "x.json: images[1].file_name: 'images/a.png' is listed twice");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["annotations"][1]["id"] = 10; }),
            "x.json: annotations[1].id: 10 is used twice");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["categories"][1]["id"] = 1; }),
            "x.json: categories[1].id: 1 is used twice");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["images"][0]["file_name"] = "/etc/passwd"; }),
            "x.json: images[0].file_name: '/etc/passwd' is not a relative path inside the images' folder");
  EXPECT_EQ(
      cocoErrorAfter([](Json& j) { j["images"][0]["file_name"] = "images/../../x.png"; }),
      "x.json: images[0].file_name: 'images/../../x.png' is not a relative path inside the images' folder");
  EXPECT_EQ(cocoErrorAfter([](Json& j) { j["categories"][0]["name"] = "Ball"; }),
            "x.json: categories: no category named 'ball'");
}

TEST(CocoAnnotations, UnreadableFilesAreCocoErrors) {
  try {
    readCocoBalls("/nonexistent/annotations.json");
    FAIL() << "accepted";
  } catch (const CocoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/annotations.json: ", 0), 0u) << e.what();
  }
}

class SplitFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) / "splkit_split_test.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
};

TEST_F(SplitFiles, HeldBackListAndItsMistakes) {
  EXPECT_EQ(readHeldBackList(write("held_back:\n  - a.png\n  - b.png\n")),
            (std::vector<std::string>{"a.png", "b.png"}));
  EXPECT_THROW(readHeldBackList(write("others: []\n")), ConfigError);
  try {
    readHeldBackList(write("held_back:\n  - a.png\n  - a.png\n"));
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'a.png' is listed twice"), std::string::npos) << e.what();
  }
}

TEST(CocoAnnotations, SelectKeepsOrLeavesOutNamedImages) {
  const CocoSet set = parseCocoBalls(cocoBase().dump(), "x.json");
  const CocoSet kept = selectImages(set, {"b.png"}, true, "list.yaml");
  ASSERT_EQ(kept.images.size(), 1u);
  EXPECT_EQ(kept.images[0].fileName, "b.png");
  const CocoSet others = selectImages(set, {"b.png"}, false, "list.yaml");
  ASSERT_EQ(others.images.size(), 1u);
  EXPECT_EQ(others.images[0].fileName, "images/a.png");
  try {
    selectImages(set, {"c.png"}, true, "list.yaml");
    FAIL() << "accepted";
  } catch (const CocoError& e) {
    EXPECT_STREQ(e.what(), "list.yaml: lists 'c.png', which x.json does not have");
  }
}

TEST(CocoAnnotations, ReadsTheRealNaoSetAndItsSplit) {
  SPLKIT_REQUIRE_REAL_NAO(dir);
  const CocoSet set = readCocoBalls((dir / "annotations.json").string());
  EXPECT_EQ(set.images.size(), 34u);
  std::size_t boxes = 0, difficult = 0;
  for (const CocoImage& img : set.images) {
    boxes += img.balls.size();
    for (const CocoBox& b : img.balls)
      difficult += b.difficult ? 1 : 0;
  }
  EXPECT_EQ(boxes, 16u);
  EXPECT_EQ(difficult, 1u);
  const std::vector<std::string> heldBack = readHeldBackList(SPLKIT_CONFIG_DIR "/vision/real_nao_split.yaml");
  EXPECT_EQ(selectImages(set, heldBack, true, "split").images.size(), heldBack.size());
}

}  // namespace
}  // namespace splkit
