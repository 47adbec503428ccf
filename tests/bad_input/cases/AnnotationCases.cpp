// COCO ball boxes for `splkit vision DIR --annotations FILE`: files that parse as JSON but say what no
// labelled set can (a box outside its image, an image that is not there, ids twice), the --only split
// naming images the set does not have, and the good set they all start from. The unreadable-file kinds
// (missing, folder, device, oversized) are FileCases' `vision_annotations`.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

// The scratch folder's camera image (kCameraImage, 640x480) with one ball box, and `extra` appended to
// the list of images and `box` as the box.
std::string cocoText(const std::string& box = "[100, 100, 20, 20]", const std::string& extraImage = "",
                     const std::string& image =
                         "{\"id\": 1, \"file_name\": \"camera.png\", \"width\": 640, "
                         "\"height\": 480}") {
  return "{\"images\": [" + image + extraImage +
         "],\n \"annotations\": [{\"id\": 1, \"image_id\": 1, \"category_id\": 1, \"bbox\": " + box +
         "}],\n \"categories\": [{\"id\": 1, \"name\": \"ball\"}]}\n";
}

BadInput cocoCase(std::string name, std::string text, std::vector<std::string> mentions,
                  std::vector<std::string> extraArgs = {}) {
  std::vector<std::string> args = {"vision", "{dir}", "--annotations", "{dir}/a.json"};
  args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  BadInput c = refused(std::move(name), "image", std::move(args), std::move(mentions));
  c.files = {{"a.json", std::move(text)}};
  return c;
}

}  // namespace

Cases annotationCases() {
  Cases out = {
      cocoCase("coco_bbox_three_numbers", cocoText("[1, 2, 3]"),
               {"a.json", "annotations[0].bbox", "4 numbers"}),
      cocoCase("coco_bbox_outside", cocoText("[630, 10, 20, 20]"),
               {"a.json", "annotations[0].bbox", "not inside"}),
      cocoCase("coco_bbox_nan_text", cocoText("[1, \"NaN\", 3, 4]"), {"annotations[0].bbox", "finite"}),
      cocoCase("coco_bbox_huge", cocoText("[1e400, 1, 3, 4]"), {"a.json", "not valid JSON"}),
      cocoCase("coco_negative_width",
               cocoText("[1, 1, 3, 3]", "",
                        "{\"id\": 1, \"file_name\": \"camera.png\", \"width\": -640, \"height\": 480}"),
               {"images[0].width", "-640"}),
      cocoCase("coco_duplicate_image_id",
               cocoText("[1, 1, 3, 3]",
                        ", {\"id\": 1, \"file_name\": \"b.png\", \"width\": 640, \"height\": 480}"),
               {"images[1].id", "twice"}),
      cocoCase(
          "coco_unknown_image_id",
          "{\"images\": [], \"annotations\": [{\"id\": 1, \"image_id\": 7, \"category_id\": 1, \"bbox\": "
          "[1, 1, 2, 2]}], \"categories\": [{\"id\": 1, \"name\": \"ball\"}]}",
          {"annotations[0].image_id", "no image has id 7"}),
      cocoCase("coco_missing_image_file",
               cocoText("[1, 1, 3, 3]",
                        ", {\"id\": 2, \"file_name\": \"gone.png\", \"width\": 640, \"height\": 480}"),
               {"gone.png", "no such file"}),
      cocoCase("coco_image_size_differs",
               cocoText("[1, 1, 3, 3]", "",
                        "{\"id\": 1, \"file_name\": \"camera.png\", \"width\": 320, \"height\": 240}"),
               {"camera.png", "640x480", "320x240"}),
      cocoCase("coco_path_climbs_out",
               cocoText("[1, 1, 3, 3]", "",
                        "{\"id\": 1, \"file_name\": \"../camera.png\", \"width\": 640, \"height\": 480}"),
               {"images[0].file_name", "../camera.png"}),
      cocoCase("coco_no_ball_category", "{\"images\": [], \"annotations\": [], \"categories\": []}",
               {"a.json", "no category named 'ball'"}),
      cocoCase("coco_nested_deep", std::string(5000, '[') + std::string(5000, ']'), {"a.json", "nested"}),
      cocoCase("coco_top_level_list", "[1, 2, 3]", {"a.json", "JSON object"}),
      cocoCase("coco_only_unknown", cocoText(), {"--only", "nothing"}, {"--only", "nothing"}),
      cocoCase("coco_size_flag", cocoText(), {"--size"}, {"--size", "640x480"}),
  };
  BadInput split =
      cocoCase("coco_split_names_unknown_image", cocoText(), {"split.yaml", "gone.png", "a.json"},
               {"--only", "held_back", "--split", "{dir}/split.yaml"});
  split.files.push_back({"split.yaml", "held_back:\n  - gone.png\n"});
  out.push_back(split);
  BadInput notFolder = cocoCase("coco_image_not_a_folder", cocoText(), {"camera.png", "folder"});
  notFolder.args[1] = "{dir}/camera.png";
  out.push_back(notFolder);
  // The set every case above mutates must be accepted, with what it writes (a control).
  BadInput good = cocoCase("annotations", cocoText(), {"recall", "1 balls"},
                           {"--json", "{dir}/e.json", "--annotate-dir", "{dir}/drawn"});
  good.name = "control_annotations";
  good.klass = "control";
  good.expect = Expect::Accepted;
  good.present = {"e.json", "drawn/camera.png"};
  out.push_back(good);
  return out;
}

}  // namespace splkit::badinput
