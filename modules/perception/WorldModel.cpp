#include "modules/perception/WorldModel.h"

#include <algorithm>

#include "field/FieldDescription.h"
#include "motion/fall/FallDetector.h"

namespace splkit {

WorldModel::WorldModel() : Module(kName, kDescription) {}

void WorldModel::init() {
  const Services* services = environment().services;
  worldmodel::BallFilterParameters ball = ballParameters_();
  // The ball's rolling deceleration is the field's (config/fields/*.yaml), not a tunable of the filter.
  if (const auto* field = services ? services->find<const FieldDescription>() : nullptr) {
    ball.rollingDeceleration = field->ball.rollingDeceleration;
    ballRadius_ = field->ball.radius;
  }
  filter_.emplace(ball);
  obstacles_.emplace(robotParameters_());
  if (const auto* id = services ? services->find<const RobotIdentity>() : nullptr) identity_ = *id;
}

// The step between successive cumulative odometry values, in the robot frame of the earlier one. A
// non-finite value is refused and counted; a reset (the step counter going back) starts again from it.
void WorldModel::takeOdometry() {
  const Ref<motion::Odometry> o = odometry_();
  if (!o.written() || o.sequence() == odometrySequence_) return;
  odometrySequence_ = o.sequence();
  const Eigen::Vector3d now = o->pose.cast<double>();
  if (!now.allFinite()) {
    ++odometryRejected_;
    return;
  }
  if (lastOdometry_ && o->steps >= lastOdometrySteps_) {
    const localisation::Pose2 step =
        localisation::Pose2::from(*lastOdometry_).inverse() * localisation::Pose2::from(now);
    pendingStep_ = pendingStep_ * step;
  }
  lastOdometry_ = now;
  lastOdometrySteps_ = o->steps;
}

void WorldModel::takePose() {
  const localisation::PoseEstimate* p = pose_().get();
  if (p == nullptr || !p->valid || !p->pose.allFinite()) return;
  lastPose_ = localisation::Pose2::from(p->pose);
}

bool WorldModel::camerasUsable() const {
  const motion::MotionStatus* s = status_().get();
  if (s == nullptr) return true;
  return s->fallState != motion::fallStateName(motion::FallState::Falling) &&
         s->fallState != motion::fallStateName(motion::FallState::Lying);
}

std::array<vision::JerseyColour, 2> WorldModel::ownColours() const {
  std::array<vision::JerseyColour, 2> colours{vision::JerseyColour::Unknown, vision::JerseyColour::Unknown};
  const GameControlData* gc = game_().get();
  if (gc == nullptr || !identity_) return colours;
  // GameControlData's team colours are vision's JerseyColour values (0 blue .. 9 grey).
  const auto colour = [](std::uint8_t c) {
    return c <= 9 ? static_cast<vision::JerseyColour>(c) : vision::JerseyColour::Unknown;
  };
  for (const TeamInfo& t : gc->teams)
    if (t.teamNumber == identity_->teamNumber)
      colours = {colour(t.fieldPlayerColour), colour(t.goalkeeperColour)};
  return colours;
}

// The ball filter moved on to `t` (s) and by the odometry gathered so far.
void WorldModel::advanceTo(double t) {
  if (!filterTime_) filterTime_ = t;
  filter_->predict(std::max(0.0, t - *filterTime_), pendingStep_);
  pendingStep_ = {};
  filterTime_ = std::max(*filterTime_, t);
}

void WorldModel::takeFrame(const vision::CameraPercepts& frame, bool usable) {
  ++framesTaken_;
  const double t = toSeconds(frame.time);
  advanceTo(t);
  if (!usable) return;
  // The best ball the filter takes (best first); the others are refused and counted by it.
  bool taken = false;
  for (const vision::BallPercept& b : frame.balls)
    if (filter_->update(b, t)) {
      taken = true;
      break;
    }
  if (!taken && ballExpected(frame, t)) filter_->missed(t);
  if (!lastPose_) return;
  for (const vision::RobotPercept& r : frame.robots)
    obstacles_->seen(r, *lastPose_, ownColours(), t);
}

// Whether this frame should have shown the known ball (see the header): a ball near the image's border,
// far away or uncertain may be missed by a detector that works.
bool WorldModel::ballExpected(const vision::CameraPercepts& frame, double t) const {
  constexpr double kCertainVariance = 0.05;  // m^2 over both axes: about 0.15 m per axis
  constexpr double kBorderPixels = 4;
  if (!filter_->confirmed()) return false;
  const std::optional<vision::CameraModel> view = vision::viewOf(frame);
  if (!view) return false;
  const worldmodel::BallEstimate b = filter_->estimate(localisation::Pose2{}, t);
  if (!b.known || b.positionInRobot.norm() > ballParameters_().expectWithin ||
      !(b.positionCovariance.trace() <= kCertainVariance))
    return false;
  const auto pixel = view->pointToPixel({b.positionInRobot.x(), b.positionInRobot.y(), ballRadius_});
  if (!pixel ||
      !view->inImage(*pixel, view->sphereRadiusPixels(b.positionInRobot, ballRadius_) + kBorderPixels))
    return false;
  return !hiddenByRobot(b.positionInRobot, t);
}

// A robot the model knows nearer than the ball and within a body's half width of the line of sight.
bool WorldModel::hiddenByRobot(const Eigen::Vector2d& ball, double t) const {
  constexpr double kHalfWidth = 0.3;  // m: a NAO's shoulders, with the model's slack
  if (!lastPose_) return false;
  const double range = ball.norm();
  if (range < 1e-6) return false;
  const Eigen::Vector2d along = ball / range;
  for (const worldmodel::Obstacle& o : obstacles_->list(t).obstacles) {
    const Eigen::Vector2d r = lastPose_->toLocal(o.positionOnField);
    const double ahead = r.dot(along);
    if (ahead > 0 && ahead < range && std::abs(along.x() * r.y() - along.y() * r.x()) < kHalfWidth)
      return true;
  }
  return false;
}

void WorldModel::cycle() {
  takeOdometry();
  takePose();
  const bool usable = camerasUsable();
  const std::array<const Input<vision::CameraPercepts>*, 2> cameras{&top_, &bottom_};
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const Ref<vision::CameraPercepts> frame = (*cameras[c])();
    if (!frame.written() || frame->sequence == lastFrame_[c]) continue;
    lastFrame_[c] = frame->sequence;
    takeFrame(*frame, usable);
  }
  const double t = toSeconds(now());
  advanceTo(t);
  worldmodel::BallEstimate e = filter_->estimate(lastPose_.value_or(localisation::Pose2{}), t);
  e.time = now();
  ball_.set(std::move(e));
  robotsSeen_.set(obstacles_->list(t));
}

}  // namespace splkit
