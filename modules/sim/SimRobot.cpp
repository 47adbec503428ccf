#include "modules/sim/SimRobot.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splkit {

namespace {

btVector3 bt(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

std::unique_ptr<btCollisionShape> makeShape(const ShapeDescription& s) {
  switch (s.kind) {
    case ShapeDescription::Kind::Box:
      return std::make_unique<btBoxShape>(bt(s.size));
    case ShapeDescription::Kind::Sphere:
      return std::make_unique<btSphereShape>(s.size.x());
    case ShapeDescription::Kind::CapsuleX:
      return std::make_unique<btCapsuleShapeX>(s.size.x(), 2 * s.size.y());
    case ShapeDescription::Kind::CapsuleZ:
      return std::make_unique<btCapsuleShapeZ>(s.size.x(), 2 * s.size.y());
    case ShapeDescription::Kind::None:
      break;
  }
  return nullptr;
}

// Principal moments of a link: from its shape with the link's mass (taken about the shape's centre, an
// approximation where the centre of mass sits elsewhere), or a 2 cm sphere for links without one.
btVector3 inertiaOf(const LinkDescription& l, const btCollisionShape* shape) {
  btVector3 inertia(0, 0, 0);
  if (shape != nullptr) {
    shape->calculateLocalInertia(l.mass, inertia);
  } else {
    const double i = 0.4 * l.mass * 0.02 * 0.02;
    inertia = btVector3(i, i, i);
  }
  return inertia;
}

}  // namespace

struct SimRobot::Parts {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::array<btMultiBodyJointMotor*, kJointCount> motors{};
  std::array<int, kJointCount> linkOf{};  // multibody link index per LoLA joint, -1: no link
  struct Follower {
    btMultiBodyJointMotor* motor;
    int sourceLink;
    Joint joint;  // whose command (stiffness, torque, speed) it shares
  };
  std::vector<Follower> followers;
  std::size_t preStep = 0;
};

SimRobot::SimRobot(SimWorld& world, const RobotDescription& robot, const SimRobotPlacement& placement)
    : world_(world), robot_(robot), parts_(std::make_unique<Parts>()) {
  if (robot_.links.empty())
    throw std::invalid_argument("robot '" + robot_.name + "' has no link tree to simulate");
  const auto& links = robot_.links;
  const int n = static_cast<int>(links.size()) - 1;
  Parts& P = *parts_;
  P.linkOf.fill(-1);

  std::vector<btCollisionShape*> shapeOf(links.size(), nullptr);
  std::vector<std::unique_ptr<btCompoundShape>> compounds(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    auto shape = makeShape(links[i].shape);
    if (!shape) continue;
    shapeOf[i] = shape.get();
    // Bullet's link frames sit at the centre of mass: place the primitive relative to it.
    auto compound = std::make_unique<btCompoundShape>();
    btTransform t;
    t.setIdentity();
    t.setOrigin(bt(links[i].shape.at - links[i].com));
    compound->addChildShape(t, shape.get());
    P.shapes.push_back(std::move(shape));
    compounds[i] = std::move(compound);
  }

  P.body = std::make_unique<btMultiBody>(n, links[0].mass, inertiaOf(links[0], shapeOf[0]), false, false);
  btMultiBody& mb = *P.body;
  for (int i = 1; i <= n; ++i) {
    const LinkDescription& l = links[static_cast<std::size_t>(i)];
    const LinkDescription& parent = links[static_cast<std::size_t>(l.parent)];
    mb.setupRevolute(i - 1, l.mass, inertiaOf(l, shapeOf[static_cast<std::size_t>(i)]), l.parent - 1,
                     btQuaternion::getIdentity(), bt(l.axis), bt(l.origin - parent.com), bt(l.com), true);
    if (l.joint) P.linkOf[static_cast<std::size_t>(*l.joint)] = i - 1;
  }
  mb.finalizeMultiDof();
  mb.setHasSelfCollision(false);
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setCanSleep(false);

  // Start: placed on the field, in the requested pose, then lowered until the lowest point touches z = 0.
  const JointArray<float> start = placement.pose.empty() ? JointArray<float>{} : robot_.pose(placement.pose);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (P.linkOf[j] >= 0) mb.setJointPos(P.linkOf[j], start[j]);
    virtualJoints_[j] = start[j];
    command_.position[j] = start[j];
  }
  for (int i = 1; i <= n; ++i) {
    const LinkDescription& l = links[static_cast<std::size_t>(i)];
    if (l.gearedTo > 0) mb.setJointPos(i - 1, mb.getJointPos(l.gearedTo - 1));
  }
  btTransform base;
  base.setIdentity();
  base.setRotation(btQuaternion(btVector3(0, 0, 1), placement.yaw));
  base.setOrigin(btVector3(placement.position.x(), placement.position.y(), 1.0));
  mb.setBaseWorldTransform(base);

  btMultiBodyDynamicsWorld& w = world_.bullet();
  for (int i = 0; i <= n; ++i) {
    if (!compounds[static_cast<std::size_t>(i)]) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, i - 1);
    collider->setCollisionShape(compounds[static_cast<std::size_t>(i)].get());
    collider->setFriction(1.0);
    collider->setRestitution(0.0);
    if (i == 0) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(i - 1).m_collider = collider.get();
    }
    P.colliders.push_back(std::move(collider));
    P.shapes.push_back(std::move(compounds[static_cast<std::size_t>(i)]));
  }
  btAlignedObjectArray<btQuaternion> scratchQ;
  btAlignedObjectArray<btVector3> scratchM;
  mb.forwardKinematics(scratchQ, scratchM);
  mb.updateCollisionObjectWorldTransforms(scratchQ, scratchM);
  double lowest = 1e9;
  for (const auto& c : P.colliders) {
    btVector3 lo, hi;
    c->getCollisionShape()->getAabb(c->getWorldTransform(), lo, hi);
    lowest = std::min(lowest, static_cast<double>(lo.z()));
  }
  base.setOrigin(base.getOrigin() - btVector3(0, 0, lowest - 0.0005));
  mb.setBaseWorldTransform(base);
  mb.forwardKinematics(scratchQ, scratchM);
  mb.updateCollisionObjectWorldTransforms(scratchQ, scratchM);

  w.addMultiBody(&mb);
  for (auto& c : P.colliders)
    w.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);

  for (int i = 1; i <= n; ++i) {
    const LinkDescription& l = links[static_cast<std::size_t>(i)];
    const int source = l.gearedTo > 0 ? l.gearedTo : i;
    const auto joint = links[static_cast<std::size_t>(source)].joint;
    if (!joint) continue;
    const JointDescription& jd = robot_.joints[static_cast<std::size_t>(*joint)];
    P.constraints.push_back(
        std::make_unique<btMultiBodyJointLimitConstraint>(&mb, i - 1, jd.lower, jd.upper));
    auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, i - 1, 0.0, 0.0);
    motor->setRhsClamp(jd.maxSpeed);
    if (l.gearedTo > 0) {
      // The robot drives both hip yaw-pitch joints with one motor. Here the second joint is servoed to
      // the first one's measured angle every step: with Bullet's gear constraint instead, the two angles
      // drifted 0.03 rad apart under the standing robot's load.
      P.followers.push_back({motor.get(), source - 1, *joint});
    } else {
      P.motors[static_cast<std::size_t>(*joint)] = motor.get();
    }
    P.constraints.push_back(std::move(motor));
  }
  for (auto& c : P.constraints)
    w.addMultiBodyConstraint(c.get());
  P.preStep = world_.addPreStep([this](double dt) { applyServos(dt); });
}

SimRobot::~SimRobot() {
  world_.removePreStep(parts_->preStep);
  btMultiBodyDynamicsWorld& w = world_.bullet();
  for (auto& c : parts_->constraints)
    w.removeMultiBodyConstraint(c.get());
  for (auto& c : parts_->colliders)
    w.removeCollisionObject(c.get());
  w.removeMultiBody(parts_->body.get());
}

void SimRobot::command(const ActuatorFrame& command) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (std::isfinite(command.position[j])) command_.position[j] = command.position[j];
    if (std::isfinite(command.stiffness[j]))
      command_.stiffness[j] = std::clamp(command.stiffness[j], 0.0f, 1.0f);
  }
  command_.leds = command.leds;
}

void SimRobot::applyServos(double dt) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const JointDescription& jd = robot_.joints[j];
    const double target =
        std::clamp(static_cast<double>(command_.position[j]), double{jd.lower}, double{jd.upper});
    const double stiffness = command_.stiffness[j];
    if (btMultiBodyJointMotor* motor = parts_->motors[j]) {
      // Drive toward the target (a fifth of the error per step), at most at no-load speed, with at most
      // stiffness x the joint's maximum torque.
      motor->setPositionTarget(target, 1.0);
      motor->setVelocityTarget(0.0, 1.0);
      motor->setErp(0.2);
      motor->setMaxAppliedImpulse(stiffness * jd.maxTorque * dt);
    } else if (stiffness > 0.0) {
      const double step = jd.maxSpeed * stiffness * dt;
      virtualJoints_[j] += static_cast<float>(std::clamp(target - virtualJoints_[j], -step, step));
    }
  }
  for (const auto& f : parts_->followers) {
    const auto j = static_cast<std::size_t>(f.joint);
    f.motor->setPositionTarget(parts_->body->getJointPos(f.sourceLink), 1.0);
    f.motor->setVelocityTarget(0.0, 1.0);
    f.motor->setErp(0.2);
    f.motor->setMaxAppliedImpulse(command_.stiffness[j] * robot_.joints[j].maxTorque * dt);
  }
}

JointArray<float> SimRobot::jointPositions() const {
  JointArray<float> q = virtualJoints_;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (parts_->linkOf[j] >= 0) q[j] = static_cast<float>(parts_->body->getJointPos(parts_->linkOf[j]));
  }
  return q;
}

double SimRobot::linkJointPosition(const std::string& link) const {
  const int i = robot_.linkIndex(link);
  if (i <= 0) throw std::out_of_range("robot '" + robot_.name + "' has no jointed link '" + link + "'");
  return parts_->body->getJointPos(i - 1);
}

Eigen::Isometry3d SimRobot::torsoPose() const {
  // The base frame sits at the torso's centre of mass; the torso frame is that minus the CoM offset.
  const btTransform t = parts_->body->getBaseWorldTransform();
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  const btVector3& o = t.getOrigin();
  pose.translation() = Eigen::Vector3d(o.x(), o.y(), o.z()) - pose.linear() * robot_.links[0].com;
  return pose;
}

Eigen::Vector3d SimRobot::torsoVelocity() const {
  const btVector3 v = parts_->body->getBaseVel();
  return {v.x(), v.y(), v.z()};
}

Eigen::Vector3d SimRobot::torsoAngularVelocity() const {
  const btVector3 w = parts_->body->getBaseOmega();
  return {w.x(), w.y(), w.z()};
}

bool SimRobot::fallen() const {
  const Eigen::Vector3d up = torsoPose().linear().col(2);
  return up.z() < std::cos(60.0 * M_PI / 180.0);
}

}  // namespace splkit
