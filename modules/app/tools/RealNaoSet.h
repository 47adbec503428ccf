#pragma once

// The real NAO images (../shared/data/real-nao: annotations.json, COCO boxes) split into the part used
// for training and the held-back part that is only ever measured (config/vision/real_nao_split.yaml).

#include <filesystem>
#include <string>
#include <vector>

#include "modules/app/tools/BallTraining.h"

namespace splkit {

enum class RealNaoPart { Training, HeldBack, All };

struct RealNaoSet {
  std::vector<LabelledImage> images;  // paths are full paths
  std::vector<bool> heldBack;         // per image

  std::vector<LabelledImage> part(RealNaoPart which) const;
};

// Reads `dir`/annotations.json and the split file; throws std::runtime_error "file: where: what" on
// anything malformed, and when the split names an image the set does not have.
RealNaoSet loadRealNaoSet(const std::string& dir, const std::string& splitFile);

// ../shared/data/real-nao beside the repository whose config folder is `configDir`.
std::filesystem::path defaultRealNaoDir(const std::filesystem::path& configDir);

}  // namespace splkit
