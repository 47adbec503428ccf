#include "modules/app/tools/RealNaoSet.h"

#include <algorithm>
#include <set>

#include "modules/app/tools/CocoAnnotations.h"

namespace splkit {

std::vector<LabelledImage> RealNaoSet::part(RealNaoPart which) const {
  std::vector<LabelledImage> out;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (which == RealNaoPart::All || heldBack[i] == (which == RealNaoPart::HeldBack))
      out.push_back(images[i]);
  }
  return out;
}

RealNaoSet loadRealNaoSet(const std::string& dir, const std::string& splitFile) {
  const std::filesystem::path root(dir);
  const CocoSet coco = readCocoBalls((root / "annotations.json").string());
  const std::vector<std::string> held = readHeldBackList(splitFile);
  std::set<std::string> names;
  for (const CocoImage& im : coco.images)
    names.insert(im.fileName);
  for (const std::string& h : held) {
    if (!names.count(h)) throw CocoError(splitFile + ": held_back: " + h + " is not in " + coco.file);
  }
  RealNaoSet set;
  for (const CocoImage& im : coco.images) {
    LabelledImage l;
    l.path = (root / im.fileName).string();
    for (const CocoBox& b : im.balls)
      (b.ignored() ? l.ignore : l.balls).emplace_back(b.x, b.y, b.width, b.height);
    set.images.push_back(std::move(l));
    set.heldBack.push_back(std::find(held.begin(), held.end(), im.fileName) != held.end());
  }
  return set;
}

std::filesystem::path defaultRealNaoDir(const std::filesystem::path& configDir) {
  const std::filesystem::path config =
      std::filesystem::weakly_canonical(std::filesystem::absolute(configDir));
  return config.parent_path().parent_path() / "shared" / "data" / "real-nao";
}

}  // namespace splkit
