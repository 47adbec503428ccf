// `splkit vision DIR --annotations FILE` (VisionTool.h): the ball detector on a folder of images against
// COCO ball boxes.

#include <filesystem>
#include <memory>
#include <set>

#include "modules/app/OutputFile.h"
#include "modules/app/Paths.h"
#include "modules/app/tools/BallEvaluationReport.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/app/tools/VisionTool.h"
#include "modules/assembly/RobotModels.h"
#include "perception/vision/FieldBoundary.h"
#include "perception/vision/VisionPipeline.h"
#include "perception/vision/Yuyv.h"

namespace splkit {

std::string ballModelPath(const VisionToolOptions& options) {
  return options.model.empty() ? (findConfigDir("") / "vision" / "ball_classifier.txt").string()
                               : options.model;
}

BallFinder defaultBallFinder(const VisionToolOptions& options) {
  const std::string model = ballModelPath(options);
  return options.posed ? posedBallFinder(options, model) : poseFreeBallFinder(model);
}

BallFinder posedBallFinder(const VisionToolOptions& options, const std::string& model) {
  posedCamera(options, 640, 480, "the camera");  // bad pose flags fail now, not at the first image
  vision::VisionParameters params;
  params.trackBall = false;  // every picture on its own: a full detection
  auto pipeline = std::make_shared<vision::VisionPipeline>(
      params, std::make_shared<vision::BallClassifier>(loadBallClassifier(model)));
  return [pipeline, options](const cv::Mat& bgr) {
    const vision::CameraModel camera = posedCamera(options, bgr.cols, bgr.rows, "the picture");
    const std::vector<std::uint8_t> yuyv = vision::yuyvFromBgr(bgr);
    pipeline->reset();  // the field colour estimate would carry over from the previous picture
    const vision::CameraPercepts percepts =
        pipeline->process(vision::YuyvView(yuyv.data(), bgr.cols, bgr.rows), camera);
    std::vector<BallDetection> balls;
    for (const auto& b : percepts.balls)
      balls.push_back({b.pixel.x(), b.pixel.y(), b.radiusPx, b.confidence});
    return balls;
  };
}

BallFinder poseFreeBallFinder(const std::string& model) {
  // Real pictures come without the camera's pose: the field boundary and the ball are found without one
  // (BallDetector::detectInImage), the ball classifier judging candidates of every size.
  auto detector = std::make_shared<vision::BallDetector>(
      vision::BallParameters{}, std::make_shared<vision::BallClassifier>(loadBallClassifier(model)));
  return [detector](const cv::Mat& bgr) {
    const std::vector<std::uint8_t> yuyv = vision::yuyvFromBgr(bgr);
    const vision::YuyvView view(yuyv.data(), bgr.cols, bgr.rows);
    std::vector<BallDetection> balls;
    for (const auto& b : detector->detectInImage(view, vision::fieldBoundaryWithoutPose(view)))
      balls.push_back({b.pixel.x(), b.pixel.y(), b.radiusPx, b.confidence});
    return balls;
  };
}

namespace {

void checkFolderFlags(const VisionToolOptions& o) {
  if (!o.size.empty()) throw ToolUsageError("--size: raw YUYV images cannot be evaluated with --annotations");
  if (!o.annotate.empty()) {
    throw ToolUsageError("--annotate: one image's picture; with --annotations use --annotate-dir FOLDER");
  }
  if (o.only != "all" && o.only != "held_back" && o.only != "training") {
    throw ToolUsageError("--only: '" + o.only + "' is not one of all, held_back, training");
  }
  if (o.only != "all" && o.split.empty()) throw ToolUsageError("--only " + o.only + ": needs --split FILE");
  std::error_code ec;
  if (!std::filesystem::is_directory(o.image, ec)) {
    throw ToolUsageError(o.image + ": with --annotations, a folder of images expected");
  }
}

// The --annotate-dir folder, made if missing; refused at once (before the run) if it cannot be.
void prepareAnnotateDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir, ec)) {
    throw OutputFileError("--annotate-dir " + dir + ": not a folder and cannot be made one");
  }
}

void writeAnnotated(const VisionToolOptions& o, const BallEvaluation& e, std::ostream& out) {
  std::set<std::string> names;
  bool clash = false;
  for (const ImageEvaluation& img : e.images)
    clash = clash || !names.insert(annotatedName(img.image.fileName, false)).second;
  for (const ImageEvaluation& img : e.images) {
    const std::string source = (std::filesystem::path(o.image) / img.image.fileName).string();
    const std::string target =
        (std::filesystem::path(o.annotateDir) / annotatedName(img.image.fileName, clash)).string();
    writeImageFile(target, annotateBallEvaluation(loadVisionImage(source, "").bgr, img));
  }
  out << "wrote " << e.images.size() << " annotated images to " << o.annotateDir << "\n";
}

}  // namespace

void evaluateVisionFolder(const VisionToolOptions& o, std::ostream& out) {
  checkFolderFlags(o);
  const BallFinder finder = defaultBallFinder(o);
  const CocoSet set = readCocoBalls(o.annotations);
  BallEvaluationOptions options;
  if (o.only != "all") {
    const std::vector<std::string> heldBack = readHeldBackList(o.split);
    selectImages(set, heldBack, true, o.split + ": held_back");  // every name must be in the set
    (o.only == "held_back" ? options.only : options.except) = heldBack;
    // An empty `only` means every image: an empty held-back list selects none instead.
    if (o.only == "held_back" && heldBack.empty())
      throw ToolUsageError("--only held_back: " + o.split + " lists none");
  }
  if (!o.annotateDir.empty()) prepareAnnotateDir(o.annotateDir);
  const BallEvaluation e = evaluateBalls(set, o.image, finder, options);
  printBallEvaluation(out, e,
                      std::to_string(e.images.size()) + " images of " + o.annotations + " (" + o.only + ")");
  if (!o.json.empty()) {
    writeJsonFile(o.json, ballEvaluationJson(e));
    out << "wrote " << o.json << "\n";
  }
  if (!o.annotateDir.empty()) writeAnnotated(o, e, out);
}

}  // namespace splkit
