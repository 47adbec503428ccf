#include "perception/vision/VisionPipeline.h"

#include <stdexcept>
#include <string>

namespace splkit::vision {

namespace {
const VisionParameters& checkedVisionParameters(const VisionParameters& params) {
  if (const std::string problem = outOfRange(params); !problem.empty())
    throw std::invalid_argument("VisionParameters: " + problem);
  return params;
}
}  // namespace

VisionPipeline::VisionPipeline(const VisionParameters& params,
                               std::shared_ptr<const BallClassifier> ballClassifier)
    : params_(checkedVisionParameters(params)),
      features_(params.features),
      ballDetector_(params.ball, std::move(ballClassifier)),
      ballTracker_(params.ball),
      robotDetector_(params.robots) {}

void VisionPipeline::reset() {
  colour_.reset();
  ballTracker_.reset();
}

CameraPercepts VisionPipeline::process(const YuyvView& image, const CameraModel& camera, VisionDebug* debug,
                                       const BodyMask* bodyMask) {
  checkImageMatchesCamera(image, camera, "vision");
  if (bodyMask && (bodyMask->width() != image.width || bodyMask->height() != image.height)) {
    throw ImageError("vision: the body mask is " + std::to_string(bodyMask->width()) + "x" +
                     std::to_string(bodyMask->height()) + ", the image " + std::to_string(image.width) + "x" +
                     std::to_string(image.height));
  }
  if (debug) debug->bodyMask = bodyMask ? *bodyMask : BodyMask();
  CameraPercepts out;
  recordView(out, camera);
  const FieldColour colour =
      estimateFieldColour(image, camera, params_.colour, colour_ ? &*colour_ : nullptr);
  colour_ = colour;
  if (debug) debug->colour = colour;
  if (!colour.valid) return out;  // no field in sight: nothing on it can be found
  out.fieldBoundary = features_.detectBoundary(image, camera, colour, bodyMask);
  if (params_.detectLines) {
    features_.detect(image, camera, colour, out.fieldBoundary, out, debug ? &debug->birdsEye : nullptr,
                     bodyMask);
  }
  if (params_.detectRobots)
    out.robots = robotDetector_.detect(image, camera, colour, out.fieldBoundary, bodyMask);
  out.balls = params_.trackBall
                  ? ballTracker_.update(image, camera, colour, out.fieldBoundary, ballDetector_, bodyMask)
                  : ballDetector_.detect(image, camera, colour, out.fieldBoundary, bodyMask);
  return out;
}

}  // namespace splkit::vision
