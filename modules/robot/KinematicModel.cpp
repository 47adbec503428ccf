#include "modules/robot/KinematicModel.h"

#include <stdexcept>

#include "motion/kinematics/Joints.h"

namespace splkit {

namespace {

constexpr int index(Joint j) {
  return static_cast<int>(j);
}

// motion/ cannot see framework's Joint enum and keeps its own indices: they must never drift apart.
static_assert(kJointCount == static_cast<std::size_t>(motion::joint::Count));
static_assert(index(Joint::HeadYaw) == motion::joint::HeadYaw);
static_assert(index(Joint::HeadPitch) == motion::joint::HeadPitch);
static_assert(index(Joint::LShoulderPitch) == motion::joint::LShoulderPitch);
static_assert(index(Joint::LShoulderRoll) == motion::joint::LShoulderRoll);
static_assert(index(Joint::LElbowYaw) == motion::joint::LElbowYaw);
static_assert(index(Joint::LElbowRoll) == motion::joint::LElbowRoll);
static_assert(index(Joint::LWristYaw) == motion::joint::LWristYaw);
static_assert(index(Joint::LHipYawPitch) == motion::joint::LHipYawPitch);
static_assert(index(Joint::LHipRoll) == motion::joint::LHipRoll);
static_assert(index(Joint::LHipPitch) == motion::joint::LHipPitch);
static_assert(index(Joint::LKneePitch) == motion::joint::LKneePitch);
static_assert(index(Joint::LAnklePitch) == motion::joint::LAnklePitch);
static_assert(index(Joint::LAnkleRoll) == motion::joint::LAnkleRoll);
static_assert(index(Joint::RHipRoll) == motion::joint::RHipRoll);
static_assert(index(Joint::RHipPitch) == motion::joint::RHipPitch);
static_assert(index(Joint::RKneePitch) == motion::joint::RKneePitch);
static_assert(index(Joint::RAnklePitch) == motion::joint::RAnklePitch);
static_assert(index(Joint::RAnkleRoll) == motion::joint::RAnkleRoll);
static_assert(index(Joint::RShoulderPitch) == motion::joint::RShoulderPitch);
static_assert(index(Joint::RShoulderRoll) == motion::joint::RShoulderRoll);
static_assert(index(Joint::RElbowYaw) == motion::joint::RElbowYaw);
static_assert(index(Joint::RElbowRoll) == motion::joint::RElbowRoll);
static_assert(index(Joint::RWristYaw) == motion::joint::RWristYaw);
static_assert(index(Joint::LHand) == motion::joint::LHand);
static_assert(index(Joint::RHand) == motion::joint::RHand);

}  // namespace

motion::BodyModel kinematicModel(const RobotDescription& robot) {
  if (robot.links.empty()) {
    throw std::invalid_argument("kinematicModel: robot '" + robot.name + "' describes no links");
  }
  motion::BodyModel m;
  m.links.reserve(robot.links.size());
  for (const LinkDescription& l : robot.links) {
    motion::BodyLink b;
    b.name = l.name;
    b.parent = l.parent;
    b.joint = l.joint ? index(*l.joint) : -1;
    b.gearedTo = l.gearedTo;
    b.origin = l.origin;
    b.axis = l.axis;
    b.com = l.com;
    b.mass = l.mass;
    b.inertia = principalInertia(l);
    m.links.push_back(std::move(b));
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    m.lower[j] = robot.joints[j].lower;
    m.upper[j] = robot.joints[j].upper;
    m.maxSpeed[j] = robot.joints[j].maxSpeed;
  }
  const int foot = robot.linkIndex("LAnkleRoll");
  if (foot < 0) throw std::invalid_argument("kinematicModel: missing leg link 'LAnkleRoll'");
  const ShapeDescription& sole = robot.links[static_cast<std::size_t>(foot)].shape;
  if (sole.kind != ShapeDescription::Kind::Box) {
    throw std::invalid_argument(
        "kinematicModel: 'LAnkleRoll' needs a box shape (its bottom face is the sole)");
  }
  m.soleInFoot = sole.at - Eigen::Vector3d(0.0, 0.0, sole.size.z());
  m.soleHalfSize = sole.size.head<2>();
  m.finalize();
  return m;
}

}  // namespace splkit
