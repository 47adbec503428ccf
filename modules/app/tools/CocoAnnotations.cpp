#include "modules/app/tools/CocoAnnotations.h"

#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <unordered_map>

#include "framework/BoundedFile.h"
#include "framework/Config.h"
#include "framework/InputLimits.h"

namespace splkit {

namespace {

using Json = nlohmann::json;

// Thrown from the parser's callback when the nesting passes limits::kCocoDepth.
struct CocoTooDeep {};

// Errors name the file and the element ("annotations[3].bbox").
class CocoReader {
 public:
  explicit CocoReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& why) const {
    throw CocoError(where.empty() ? fmt::format("{}: {}", file_, why)
                                  : fmt::format("{}: {}: {}", file_, where, why));
  }
  const Json& member(const Json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, fmt::format("missing key '{}'", key));
    return *it;
  }
  const Json& array(const Json& object, const std::string& where, const char* key) const {
    const Json& a = member(object, where, key);
    if (!a.is_array()) fail(join(where, key), "a list expected");
    return a;
  }
  long long integer(const Json& object, const std::string& where, const char* key) const {
    const Json& v = member(object, where, key);
    if (!v.is_number_integer()) fail(join(where, key), "a whole number expected, got " + shown(v));
    if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(kMaxId)) {
      fail(join(where, key), shown(v) + " is out of range");
    }
    const long long n = v.get<long long>();
    if (n < -kMaxId || n > kMaxId) fail(join(where, key), shown(v) + " is out of range");
    return n;
  }
  // A flag written as true/false or 0/1 (COCO's own iscrowd is 0/1); absent: false.
  bool flag(const Json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end() || it->is_null()) return false;
    if (it->is_boolean()) return it->get<bool>();
    if (it->is_number_integer() && (*it == 0 || *it == 1)) return *it == 1;
    fail(join(where, key), "true, false, 0 or 1 expected, got " + shown(*it));
  }
  std::string text(const Json& object, const std::string& where, const char* key) const {
    const Json& v = member(object, where, key);
    if (!v.is_string()) fail(join(where, key), "a string expected, got " + shown(v));
    return v.get<std::string>();
  }
  static std::string join(const std::string& where, const char* key) { return where + "." + key; }
  static std::string item(const char* list, std::size_t i) { return fmt::format("{}[{}]", list, i); }

  // Short, and never the whole (possibly huge) value.
  static std::string shown(const Json& v) {
    if (v.is_object()) return "an object";
    if (v.is_array()) return "a list";
    std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    return s.size() > 40 ? s.substr(0, 40) + "..." : s;
  }

  static constexpr long long kMaxId = 1LL << 53;  // exact in a double, as JSON readers elsewhere hold ids

 private:
  std::string file_;
};

Json parseJson(const std::string& text, const CocoReader& reader) {
  const Json::parser_callback_t depthGuard = [](int depth, Json::parse_event_t, Json&) {
    if (depth > limits::kCocoDepth) throw CocoTooDeep{};
    return true;
  };
  try {
    return Json::parse(text, depthGuard);
  } catch (const CocoTooDeep&) {
    reader.fail("", fmt::format("nested more than {} levels deep", limits::kCocoDepth));
  } catch (const Json::parse_error& e) {
    // nlohmann's own text names its internals; the byte offset is what a user can look up.
    reader.fail("", fmt::format("not valid JSON (at byte {})", e.byte));
  } catch (const Json::out_of_range&) {
    reader.fail("", "not valid JSON (a number too large for a double, such as 1e400)");
  }
}

// A relative path that stays inside the images' folder.
bool safeFileName(const std::string& name) {
  const std::filesystem::path p(name);
  if (name.empty() || p.is_absolute()) return false;
  for (const auto& part : p) {
    if (part == "..") return false;
  }
  return true;
}

CocoImage readImage(const CocoReader& r, const Json& j, const std::string& where) {
  if (!j.is_object()) r.fail(where, "an object expected, got " + CocoReader::shown(j));
  CocoImage img;
  img.id = r.integer(j, where, "id");
  img.fileName = r.text(j, where, "file_name");
  if (!safeFileName(img.fileName)) {
    r.fail(where + ".file_name", "'" + img.fileName + "' is not a relative path inside the images' folder");
  }
  // The largest side splkit reads an image of (limits::kImageSide in InputLimits.h).
  constexpr long long kSide = 4096;
  const long long w = r.integer(j, where, "width"), h = r.integer(j, where, "height");
  if (w <= 0 || w > kSide) r.fail(where + ".width", fmt::format("{} is out of range 1..{}", w, kSide));
  if (h <= 0 || h > kSide) r.fail(where + ".height", fmt::format("{} is out of range 1..{}", h, kSide));
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  if (const auto cam = j.find("camera"); cam != j.end() && !cam->is_null())
    img.camera = r.text(j, where, "camera");
  return img;
}

CocoBox readBox(const CocoReader& r, const Json& j, const std::string& where, const CocoImage& img) {
  CocoBox box;
  box.id = r.integer(j, where, "id");
  const Json& b = r.member(j, where, "bbox");
  const std::string at = where + ".bbox";
  if (!b.is_array() || b.size() != 4) r.fail(at, "4 numbers expected ([x, y, width, height] in pixels)");
  double v[4];
  for (std::size_t i = 0; i < 4; ++i) {
    if (!b[i].is_number() || !std::isfinite(b[i].get<double>())) {
      r.fail(at, fmt::format("element {} is {}, not a finite number", i, CocoReader::shown(b[i])));
    }
    v[i] = b[i].get<double>();
  }
  box = {box.id, v[0], v[1], v[2], v[3], r.flag(j, where, "difficult"), r.flag(j, where, "iscrowd")};
  if (!(box.width > 0 && box.height > 0)) {
    r.fail(at, fmt::format("width {} and height {} must both be positive", box.width, box.height));
  }
  if (box.x < 0 || box.y < 0 || box.x + box.width > img.width || box.y + box.height > img.height) {
    r.fail(at, fmt::format("[{}, {}, {}, {}] is not inside image {} ({}x{})", box.x, box.y, box.width,
                           box.height, img.id, img.width, img.height));
  }
  return box;
}

long long ballCategory(const CocoReader& r, const Json& root, std::set<long long>& categoryIds) {
  const Json& cats = r.array(root, "", "categories");
  long long ball = -1;
  bool found = false;
  for (std::size_t i = 0; i < cats.size(); ++i) {
    const std::string where = CocoReader::item("categories", i);
    if (!cats[i].is_object()) r.fail(where, "an object expected, got " + CocoReader::shown(cats[i]));
    const long long id = r.integer(cats[i], where, "id");
    if (!categoryIds.insert(id).second) r.fail(where + ".id", fmt::format("{} is used twice", id));
    if (r.text(cats[i], where, "name") != "ball") continue;
    if (found) r.fail(where + ".name", "a second category named 'ball'");
    ball = id;
    found = true;
  }
  if (!found) r.fail("categories", "no category named 'ball'");
  return ball;
}

void readImages(const CocoReader& r, const Json& root, CocoSet& set,
                std::unordered_map<long long, std::size_t>& byId) {
  const Json& images = r.array(root, "", "images");
  std::set<std::string> names;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::string where = CocoReader::item("images", i);
    CocoImage img = readImage(r, images[i], where);
    if (!byId.emplace(img.id, set.images.size()).second) {
      r.fail(where + ".id", fmt::format("{} is used twice", img.id));
    }
    if (!names.insert(img.fileName).second)
      r.fail(where + ".file_name", "'" + img.fileName + "' is listed twice");
    set.images.push_back(std::move(img));
  }
}

void readAnnotations(const CocoReader& r, const Json& root, CocoSet& set,
                     const std::unordered_map<long long, std::size_t>& byId,
                     const std::set<long long>& categories) {
  const Json& annotations = r.array(root, "", "annotations");
  std::set<long long> ids;
  for (std::size_t i = 0; i < annotations.size(); ++i) {
    const std::string where = CocoReader::item("annotations", i);
    const Json& a = annotations[i];
    if (!a.is_object()) r.fail(where, "an object expected, got " + CocoReader::shown(a));
    const long long imageId = r.integer(a, where, "image_id");
    const auto image = byId.find(imageId);
    if (image == byId.end()) r.fail(where + ".image_id", fmt::format("no image has id {}", imageId));
    const long long category = r.integer(a, where, "category_id");
    if (!categories.contains(category)) {
      r.fail(where + ".category_id", fmt::format("no category has id {}", category));
    }
    CocoImage& img = set.images[image->second];
    const CocoBox box = readBox(r, a, where, img);
    if (!ids.insert(box.id).second) r.fail(where + ".id", fmt::format("{} is used twice", box.id));
    if (category == set.ballCategory) img.balls.push_back(box);
  }
}

}  // namespace

CocoSet parseCocoBalls(const std::string& text, const std::string& file) {
  const CocoReader reader(file);
  const Json root = parseJson(text, reader);
  if (!root.is_object()) reader.fail("", "a JSON object with images, annotations and categories expected");
  CocoSet set;
  set.file = file;
  std::set<long long> categories;
  set.ballCategory = ballCategory(reader, root, categories);
  std::unordered_map<long long, std::size_t> byId;
  readImages(reader, root, set, byId);
  readAnnotations(reader, root, set, byId, categories);
  return set;
}

CocoSet readCocoBalls(const std::string& path) {
  std::string text;
  try {
    text = readBoundedFile(path, limits::kCocoFileBytes, "a COCO annotations file");
  } catch (const InputFileError& e) {
    throw CocoError(e.what());
  }
  return parseCocoBalls(text, path);
}

std::vector<std::string> readHeldBackList(const std::string& path) {
  const Config config = Config::loadFile(path);
  const ConfigNode list = config.root()["held_back"];
  if (!list.isSequence()) list.failExpected("a list of image file names");
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const ConfigNode& item : list.elements()) {
    std::string name = item.as<std::string>();
    if (!seen.insert(name).second) item.fail("'" + name + "' is listed twice");
    names.push_back(std::move(name));
  }
  return names;
}

CocoSet selectImages(const CocoSet& set, const std::vector<std::string>& names, bool keep,
                     const std::string& listName) {
  std::set<std::string> wanted;
  for (const CocoImage& img : set.images)
    wanted.insert(img.fileName);
  for (const std::string& name : names) {
    if (!wanted.contains(name)) {
      throw CocoError(fmt::format("{}: lists '{}', which {} does not have", listName, name, set.file));
    }
  }
  const std::set<std::string> listed(names.begin(), names.end());
  CocoSet out;
  out.file = set.file;
  out.ballCategory = set.ballCategory;
  for (const CocoImage& img : set.images) {
    if (listed.contains(img.fileName) == keep) out.images.push_back(img);
  }
  return out;
}

}  // namespace splkit
