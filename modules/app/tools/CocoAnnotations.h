#pragma once

// Ball boxes in a COCO-style annotations file (the format of ../shared/data/real-nao/annotations.json):
// `images` (id, file_name, width, height; other keys such as camera or licence are kept or ignored),
// `annotations` (id, image_id, category_id, bbox [x, y, w, h] in pixels, optional iscrowd and difficult)
// and `categories` (id, name), of which the one named "ball" is taken. The file comes from outside
// (a team's labelling tool, a download), so everything is checked and every mistake is a CocoError that
// names the file and the element: "annotations.json: annotations[3].bbox: 4 numbers expected".

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit {

// what() is "<file>: <element>: <reason>".
class CocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CocoBox {
  long long id = 0;
  double x = 0, y = 0, width = 0, height = 0;  // px, top-left corner and size
  bool difficult = false;  // labelled as hard (cut off, blurred): neither required nor wrong to find
  bool crowd = false;      // COCO's iscrowd: treated like difficult
  bool ignored() const { return difficult || crowd; }
  double centreX() const { return x + width / 2; }
  double centreY() const { return y + height / 2; }
  // The centre lies inside, edges included.
  bool contains(double u, double v) const { return u >= x && u <= x + width && v >= y && v <= y + height; }
};

struct CocoImage {
  long long id = 0;
  std::string fileName;  // relative to the images' folder, as written ("images/hulks_seg_00096.png")
  int width = 0, height = 0;
  std::string camera;          // "top", "bottom", "unknown" or "" when the file does not say
  std::vector<CocoBox> balls;  // the ball category's boxes, in file order
};

struct CocoSet {
  std::string file;  // where it was read from, for messages
  long long ballCategory = 0;
  std::vector<CocoImage> images;  // in file order
};

// Reads `path` (bounded by limits::kCocoFileBytes). Refused: unreadable files, invalid JSON, missing or
// mistyped keys, duplicate image, annotation or category ids, duplicate file names, file names that are
// absolute or climb out of the folder (".."), sizes that are not positive, boxes with no area or outside
// their image, annotations of unknown images or categories, no category named "ball". Annotations of other
// categories are skipped.
CocoSet readCocoBalls(const std::string& path);
// The same on text already read; `file` names it in messages.
CocoSet parseCocoBalls(const std::string& text, const std::string& file);

// The `held_back` list of a split file (config/vision/real_nao_split.yaml): file names as in the COCO
// file. ConfigError (file:line) when it is missing, not a list of strings, or names one twice.
std::vector<std::string> readHeldBackList(const std::string& path);

// Keeps the images named in `names` (keep = true) or all the others (keep = false). A name the set does
// not have is a CocoError naming `listName` (where the names came from).
CocoSet selectImages(const CocoSet& set, const std::vector<std::string>& names, bool keep,
                     const std::string& listName);

}  // namespace splkit
