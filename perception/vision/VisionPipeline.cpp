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

VisionPipeline::VisionPipeline(const VisionParameters& params)
    : params_(checkedVisionParameters(params)),
      features_(params.features),
      ballDetector_(params.ball),
      ballTracker_(params.ball),
      robotDetector_(params.robots) {}

void VisionPipeline::reset() {
  colour_.reset();
  ballTracker_.reset();
}

CameraPercepts VisionPipeline::process(const YuyvView& image, const CameraModel& camera, VisionDebug* debug) {
  checkImageMatchesCamera(image, camera, "vision");
  CameraPercepts out;
  out.width = image.width;
  out.height = image.height;
  const FieldColour colour =
      estimateFieldColour(image, camera, params_.colour, colour_ ? &*colour_ : nullptr);
  colour_ = colour;
  if (debug) debug->colour = colour;
  if (!colour.valid) return out;  // no field in sight: nothing on it can be found
  out.fieldBoundary = features_.detectBoundary(image, camera, colour);
  if (params_.detectLines) {
    features_.detect(image, camera, colour, out.fieldBoundary, out, debug ? &debug->birdsEye : nullptr);
  }
  if (params_.detectRobots) out.robots = robotDetector_.detect(image, camera, colour, out.fieldBoundary);
  out.balls = params_.trackBall ? ballTracker_.update(image, camera, colour, out.fieldBoundary, ballDetector_)
                                : ballDetector_.detect(image, camera, colour, out.fieldBoundary);
  return out;
}

}  // namespace splkit::vision
