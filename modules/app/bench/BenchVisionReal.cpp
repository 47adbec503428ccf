// `splkit bench vision`, real part (issue 21): the pose-free ball detector on the real NAO images of
// ../shared/data/real-nao, all of them and the held-back part of config/vision/real_nao_split.yaml (never
// used in training), when the set is there. Figures as the issue names them.

#include <cstdio>
#include <filesystem>

#include "modules/app/bench/Benchmarks.h"
#include "modules/app/tools/BallEvaluation.h"
#include "modules/app/tools/CocoAnnotations.h"
#include "modules/app/tools/RealNaoSet.h"
#include "modules/app/tools/VisionTool.h"

namespace splkit {

namespace {

void realFigures(const BallEvaluation& e, const std::string& prefix, nlohmann::json& out) {
  out[prefix + "ball_recall"] = e.recall;
  out[prefix + "ball_precision"] = e.precision;
  out[prefix + "false_positives_per_image"] = e.falsePositivesPerImage;
  out[prefix + "ms_per_image"] = e.msPerImage;
  out[prefix + "centre_error_px"] = e.meanCentreErrorPx;
  out[prefix + "images"] = e.images.size();
  out[prefix + "balls"] = e.balls;
  std::printf(
      "  %-16s %3zu images, %2d balls: recall %.3f, precision %.3f, false positives/image %.3f, "
      "centre error %.1f px, %.2f ms/image\n",
      prefix.c_str(), e.images.size(), e.balls, e.recall, e.precision, e.falsePositivesPerImage,
      e.meanCentreErrorPx, e.msPerImage);
}

}  // namespace

void benchVisionReal(const std::filesystem::path& configDir, nlohmann::json& out) {
  const std::filesystem::path dir = defaultRealNaoDir(configDir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "annotations.json", ec)) {
    std::printf("  real images: %s not found, real_* figures not measured\n", dir.string().c_str());
    out["real_images"] = "not found: " + dir.string();
    return;
  }
  const CocoSet set = readCocoBalls((dir / "annotations.json").string());
  const std::vector<std::string> heldBack =
      readHeldBackList((configDir / "vision" / "real_nao_split.yaml").string());
  const BallFinder finder = poseFreeBallFinder((configDir / "vision" / "ball_classifier.txt").string());
  std::printf("  real NAO images (%s), pose unknown:\n", dir.string().c_str());
  realFigures(evaluateBalls(set, dir.string(), finder), "real_", out);
  BallEvaluationOptions held;
  held.only = heldBack;
  realFigures(evaluateBalls(set, dir.string(), finder, held), "real_held_back_", out);
  BallEvaluationOptions training;
  training.except = heldBack;
  realFigures(evaluateBalls(set, dir.string(), finder, training), "real_training_", out);
}

}  // namespace splkit
