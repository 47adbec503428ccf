#include "modules/perception/VisionModule.h"

#include <stdexcept>

#include "field/FieldDescription.h"
#include "framework/Logging.h"
#include "framework/Services.h"
#include "modules/robot/KinematicModel.h"
#include "modules/robot/RobotDescription.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {

namespace {
const char* cameraName(CameraId id) {
  return id == CameraId::Top ? "top" : "bottom";
}
}  // namespace

VisionModule::VisionModule() : Module(kName, kDescription) {}

void VisionModule::init() {
  std::optional<motion::BodyModel> model;
  const Services* services = environment().services;
  vision::VisionParameters p = pipeline_();
  // Without the robot or field model (a run that provides neither) the defaults stand.
  if (const auto* robot = services ? services->find<const RobotDescription>() : nullptr)
    if (!robot->links.empty()) {
      model = kinematicModel(*robot);
      if (bodyMask_()) bodyParts_.emplace(*robot, *model, bodyMaskMargin_());
    }
  if (const auto* field = services ? services->find<const FieldDescription>() : nullptr) {
    // The markings' sizes from the field the run plays on, rather than the defaults.
    p.features.lineWidth = field->lineWidth;
    p.features.centreCircleRadius = field->centreCircleRadius();
    p.features.penaltyMarkSize = field->penaltyMarkSize;
    p.features.goalPostDiameter = field->goal.postDiameter;
    p.features.goalHeight = field->goal.height;
    p.ball.radius = field->ball.radius;
  }
  torso_.emplace(std::move(model), standingHeight_());
  for (const auto& size : {topSize_(), bottomSize_()})
    if (size[0] <= 0 || size[1] <= 0 || size[0] % 2 != 0)
      throw std::invalid_argument("VisionModule: image size " + std::to_string(size[0]) + "x" +
                                  std::to_string(size[1]) + " is not a YUYV size (positive, even width)");
  // The ball classifier the run's models hold (RobotModels); without one, balls are found by colour.
  std::shared_ptr<const vision::BallClassifier> classifier;
  if (const auto* c = services ? services->find<const vision::BallClassifier>() : nullptr)
    classifier = std::shared_ptr<const vision::BallClassifier>(std::shared_ptr<void>(), c);  // not owned
  for (auto& pipeline : pipelines_)
    pipeline.emplace(p, classifier);
}

void VisionModule::cycle() {
  const SensorFrame* sensors = sensors_().get();
  for (CameraId id : {CameraId::Top, CameraId::Bottom}) {
    // Nothing until BodyCameras wrote a frame (and never in a run without a body, which has none).
    const CameraFrame* frame = (id == CameraId::Top ? topCamera_ : bottomCamera_)().get();
    const auto c = static_cast<std::size_t>(id);
    if (frame == nullptr || frame->sequence == lastSequence_[c]) continue;
    lastSequence_[c] = frame->sequence;
    process(id, *frame, sensors);
  }
}

void VisionModule::process(CameraId id, const CameraFrame& frame, const SensorFrame* sensors) {
  const auto c = static_cast<std::size_t>(id);
  const std::array<int, 2> expected = id == CameraId::Top ? topSize_() : bottomSize_();
  auto bad = [&](const std::string& why) {
    if (bad_[c]++ % 100 == 0)
      log().error("VisionModule: {} camera frame {} ({} bad so far): {}", cameraName(id), frame.sequence,
                  bad_[c], why);
  };
  if (frame.format != PixelFormat::YUYV) return bad("not YUYV");
  if (frame.width != expected[0] || frame.height != expected[1])
    return bad("size " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", expected " +
               std::to_string(expected[0]) + "x" + std::to_string(expected[1]));
  if (!frame.pixels || frame.pixels->empty()) return bad("no pixels");
  try {
    const vision::YuyvView image = vision::YuyvView::of(*frame.pixels, frame.width, frame.height);
    const Eigen::Isometry3d torsoToRobot = torso_->torsoToRobot(sensors);
    const vision::CameraModel camera(vision::cameraIntrinsics(frame.width, frame.height),
                                     torsoToRobot * frame.cameraToTorso);
    const vision::BodyMask* mask = updateBodyMask(c, camera, torsoToRobot, sensors);
    vision::CameraPercepts percepts = pipelines_[c]->process(image, camera, nullptr, mask);
    percepts.camera = static_cast<std::uint8_t>(c);
    percepts.time = frame.time;
    percepts.sequence = frame.sequence;
    percepts.width = frame.width;
    percepts.height = frame.height;
    ++processed_[c];
    (id == CameraId::Top ? top_ : bottom_).set(std::move(percepts));
  } catch (const vision::ImageError& e) {
    // A bad frame (size, empty, format): this frame is lost, the next one may be fine.
    bad(e.what());
  }
}

const vision::BodyMask* VisionModule::updateBodyMask(std::size_t c, const vision::CameraModel& camera,
                                                     const Eigen::Isometry3d& torsoToRobot,
                                                     const SensorFrame* sensors) {
  vision::BodyMask& mask = masks_[c];
  mask.reset(camera);
  // Without joint angles (no body yet) or a model there is nothing to place the parts by.
  if (!bodyParts_ || sensors == nullptr) return nullptr;
  motion::JointAngles q{};
  for (std::size_t j = 0; j < q.size(); ++j)
    q[j] = sensors->position[j];
  bodyParts_->build(q, torsoToRobot, partBoxes_);
  // A part refused (a non-finite joint angle) is left out; the others still mask.
  for (const vision::BodyBox& box : partBoxes_)
    mask.addBox(box);
  return &mask;
}

}  // namespace splkit
