#include "modules/sim/KinematicRobot.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit {

namespace {

// The body as one box: a standing NAO's footprint and height, or lying along the fall direction.
constexpr double kHalfLength = 0.075, kHalfWidth = 0.11, kHalfHeight = 0.28;

}  // namespace

struct KinematicRobot::Parts {
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
};

KinematicRobot::KinematicRobot(SimWorld& world, const RobotDescription& robot,
                               const SimRobotPlacement& placement, const KinematicOptions& options)
    : world_(world),
      robot_(robot),
      options_(options),
      random_(options.seed),
      parts_(std::make_unique<Parts>()),
      position_(placement.position),
      yaw_(placement.yaw) {
  if (robot_.links.empty())
    throw std::invalid_argument("robot '" + robot_.name + "' has no link tree to pose");
  if (!(options_.velocityNoise >= 0.0 && options_.slip >= 0.0 && options_.slip < 1.0 &&
        options_.radius > 0.0 && (options_.maxVelocity.array() > 0.0).all()))
    throw std::invalid_argument("KinematicRobot: noise >= 0, slip in [0, 1), radius and speeds > 0");
  joints_ = placement.pose.empty() ? JointArray<float>{} : robot_.pose(placement.pose);
  command_.position = joints_;
  command_.stiffness.fill(std::clamp(placement.stiffness, 0.0f, 1.0f));
  Parts& P = *parts_;
  P.shape = std::make_unique<btBoxShape>(btVector3(kHalfLength, kHalfWidth, kHalfHeight));
  P.motion = std::make_unique<btDefaultMotionState>();
  btRigidBody::btRigidBodyConstructionInfo info(0.0, P.motion.get(), P.shape.get());
  info.m_friction = 0.5;
  info.m_restitution = 0.2;
  P.body = std::make_unique<btRigidBody>(info);
  P.body->setCollisionFlags(P.body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  P.body->setActivationState(DISABLE_DEACTIVATION);
  update(0.0);
  world_.bullet().addRigidBody(P.body.get());
  preStep_ = world_.addPreStep([this](double dt) { update(dt); });
}

KinematicRobot::~KinematicRobot() {
  world_.removePreStep(preStep_);
  world_.bullet().removeRigidBody(parts_->body.get());
}

void KinematicRobot::command(const ActuatorFrame& command) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (std::isfinite(command.position[j])) command_.position[j] = command.position[j];
    if (std::isfinite(command.stiffness[j]))
      command_.stiffness[j] = std::clamp(command.stiffness[j], 0.0f, 1.0f);
  }
}

void KinematicRobot::walk(const Eigen::Vector3d& velocity) {
  if (!velocity.allFinite()) return;
  walk_ = velocity.cwiseMax(-options_.maxVelocity).cwiseMin(options_.maxVelocity);
}

void KinematicRobot::update(double dt) {
  // Joints: toward the command at up to no-load speed x stiffness, within limits.
  bool moved = dt == 0.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const JointDescription& jd = robot_.joints[j];
    const double target = std::clamp(double{command_.position[j]}, double{jd.lower}, double{jd.upper});
    const double step = jd.maxSpeed * command_.stiffness[j] * dt;
    const float before = joints_[j];
    joints_[j] += static_cast<float>(std::clamp(target - joints_[j], -step, step));
    moved = moved || joints_[j] != before;
  }
  if (moved) updateHeight();
  move(dt);
  placeCollider();
}

void KinematicRobot::updateHeight() {
  // Standing height: the torso above the lowest sole point in the current leg pose.
  const auto poses = robot_.linkPoses(joints_);
  double lowest = 0.0;
  for (std::size_t i = 0; i < robot_.links.size(); ++i) {
    const ShapeDescription& s = robot_.links[i].shape;
    if (s.kind != ShapeDescription::Kind::Box) continue;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner =
          s.at + Eigen::Vector3d((c & 1 ? 1 : -1) * s.size.x(), (c & 2 ? 1 : -1) * s.size.y(),
                                 (c & 4 ? 1 : -1) * s.size.z());
      lowest = std::min(lowest, (poses[i] * corner).z());
    }
  }
  standingHeight_ = -lowest;
}

void KinematicRobot::move(double dt) {
  if (lyingFor_ > 0.0) {
    lyingFor_ = std::max(0.0, lyingFor_ - dt);
    velocity_.setZero();
  } else if (dt > 0.0) {
    // Speed error: a new multiplicative factor every body cycle; slip loses a fixed share.
    sinceNoise_ += dt;
    if (sinceNoise_ >= toSeconds(robot_.cycleTime)) {
      sinceNoise_ = 0.0;
      noiseScale_ = std::max(0.0, 1.0 + random_.normal(0.0, options_.velocityNoise));
    }
    velocity_ = walk_ * (noiseScale_ * (1.0 - options_.slip));
    const double c = std::cos(yaw_), s = std::sin(yaw_);
    position_ +=
        dt * Eigen::Vector2d(c * velocity_.x() - s * velocity_.y(), s * velocity_.x() + c * velocity_.y());
    yaw_ = std::remainder(yaw_ + dt * velocity_.z(), 2.0 * M_PI);
  }
}

void KinematicRobot::placeCollider() {
  btTransform t;
  t.setIdentity();
  if (lyingFor_ > 0.0) {
    // Lying along the fall direction: the box's long axis horizontal, its middle half a body away.
    const double c = std::cos(fallDirection_), s = std::sin(fallDirection_);
    t.setRotation(btQuaternion(btVector3(0, 0, 1), fallDirection_) *
                  btQuaternion(btVector3(0, 1, 0), M_PI / 2));
    t.setOrigin(btVector3(position_.x() + c * kHalfHeight, position_.y() + s * kHalfHeight, kHalfLength));
  } else {
    t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw_));
    t.setOrigin(btVector3(position_.x(), position_.y(), kHalfHeight));
  }
  parts_->motion->setWorldTransform(t);
  parts_->body->setWorldTransform(t);
}

Eigen::Isometry3d KinematicRobot::torsoPose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (lyingFor_ > 0.0) {
    // On the ground, tipped over toward the fall direction.
    pose.linear() = (Eigen::AngleAxisd(fallDirection_, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3d(position_.x() + std::cos(fallDirection_) * standingHeight_,
                                         position_.y() + std::sin(fallDirection_) * standingHeight_, 0.05);
    return pose;
  }
  pose.linear() = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(position_.x(), position_.y(), standingHeight_);
  return pose;
}

Eigen::Vector3d KinematicRobot::torsoVelocity() const {
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  return {c * velocity_.x() - s * velocity_.y(), s * velocity_.x() + c * velocity_.y(), 0.0};
}

Eigen::Vector3d KinematicRobot::torsoAngularVelocity() const {
  return {0.0, 0.0, velocity_.z()};
}

Eigen::Isometry3d KinematicRobot::linkPose(const std::string& link) const {
  const int i = robot_.linkIndex(link);
  if (i < 0) throw std::out_of_range("robot '" + robot_.name + "' has no link '" + link + "'");
  return torsoPose() * robot_.linkPose(i, joints_);
}

ContactSense KinematicRobot::contacts() const {
  ContactSense sense;
  if (lyingFor_ > 0.0) return sense;
  // Standing on both feet, weight spread evenly: there is no balance to sense here.
  sense.fsr.fill(static_cast<float>(robot_.totalMass() / (2 * kFsrPerFoot)));
  return sense;
}

void KinematicRobot::teleport(const Eigen::Vector2d& position, double yaw) {
  if (!position.allFinite() || !std::isfinite(yaw)) return;
  position_ = position;
  yaw_ = yaw;
  lyingFor_ = 0.0;
  velocity_.setZero();
  placeCollider();
}

void KinematicRobot::push(const Eigen::Vector3d& impulse) {
  if (!impulse.allFinite() || impulse.head<2>().norm() <= 0.0) return;
  fallDirection_ = std::atan2(impulse.y(), impulse.x());
  lyingFor_ = options_.getUpSeconds;
  velocity_.setZero();
  placeCollider();
}

void KinematicRobot::separate(const std::vector<KinematicRobot*>& robots, const FieldDescription& field) {
  for (std::size_t a = 0; a < robots.size(); ++a) {
    for (std::size_t b = a + 1; b < robots.size(); ++b) {
      KinematicRobot& A = *robots[a];
      KinematicRobot& B = *robots[b];
      const Eigen::Vector2d d = B.position_ - A.position_;
      const double overlap = A.radius() + B.radius() - d.norm();
      if (overlap <= 0.0) continue;
      const Eigen::Vector2d n = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
      A.position_ -= 0.5 * overlap * n;
      B.position_ += 0.5 * overlap * n;
      A.placeCollider();
      B.placeCollider();
    }
  }
  // The goals as segments with a thickness: the posts (points of the posts' radius) and the nets.
  struct Segment {
    Eigen::Vector2d from, to;
    double radius;
  };
  std::vector<Segment> goals;
  const GoalDescription& g = field.goal;
  const double r = g.postDiameter / 2;
  for (int side : {-1, 1}) {
    const double postX = side * (field.length / 2 - field.lineWidth / 2 + r);
    const double backX = postX + side * g.depth;
    const double y = g.innerWidth / 2 + r;
    goals.push_back({{postX, y}, {postX, y}, r});
    goals.push_back({{postX, -y}, {postX, -y}, r});
    goals.push_back({{postX, y}, {backX, y}, 0.01});  // side nets
    goals.push_back({{postX, -y}, {backX, -y}, 0.01});
    goals.push_back({{backX, -y}, {backX, y}, 0.01});  // back net
  }
  for (KinematicRobot* robot : robots) {
    for (const Segment& s : goals) {
      const Eigen::Vector2d ab = s.to - s.from;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((robot->position_ - s.from).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d nearest = s.from + t * ab;
      const Eigen::Vector2d d = robot->position_ - nearest;
      const double overlap = robot->radius() + s.radius - d.norm();
      if (overlap <= 0.0) continue;
      const Eigen::Vector2d n = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
      robot->position_ += overlap * n;
      robot->placeCollider();
    }
  }
}

}  // namespace splkit
