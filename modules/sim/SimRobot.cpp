#include "modules/sim/SimRobot.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "modules/sim/JointRows.h"
#include "modules/sim/MassMatrix.h"
#include "modules/sim/SimSolver.h"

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

// The lowest point of a collider in the world: the support point of each convex child downwards (a
// bounding box would overestimate tilted capsules and boxes, and the robot would drop into place).
double lowestPoint(const btCollisionShape* shape, const btTransform& world) {
  if (const auto* compound = dynamic_cast<const btCompoundShape*>(shape)) {
    double lowest = 1e9;
    for (int i = 0; i < compound->getNumChildShapes(); ++i)
      lowest =
          std::min(lowest, lowestPoint(compound->getChildShape(i), world * compound->getChildTransform(i)));
    return lowest;
  }
  if (const auto* convex = dynamic_cast<const btConvexShape*>(shape)) {
    const btVector3 down = world.getBasis().transpose() * btVector3(0, 0, -1);
    return (world * convex->localGetSupportingVertex(down)).z();
  }
  btVector3 lo, hi;
  shape->getAabb(world, lo, hi);
  return lo.z();
}

}  // namespace

struct SimRobot::Parts {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  JointRows* joints = nullptr;
  std::array<int, kJointCount> servo{};   // index in joints per LoLA joint, -1: no link
  std::unique_ptr<MassMatrix> mass;       // null: the servo rows use Bullet's articulated-body pass
  std::array<int, kJointCount> linkOf{};  // multibody link index per LoLA joint, -1: no link
  std::array<const btCollisionObject*, 2> footCollider{};  // left, right (links named LAnkleRoll, RAnkleRoll)
  btAlignedObjectArray<btQuaternion> scratchQ;
  btAlignedObjectArray<btVector3> scratchM;
  std::size_t preStep = 0;

  // The constructor's stages: the links' collision shapes (each primitive in a compound placing it
  // relative to the link's centre of mass), the multibody, and its colliders.
  struct LinkShapes {
    std::vector<btCollisionShape*> primitive;  // by link, null: none
    std::vector<std::unique_ptr<btCompoundShape>> compound;
  };
  LinkShapes makeShapes(const std::vector<LinkDescription>& links);
  void makeBody(const std::vector<LinkDescription>& links, const LinkShapes& linkShapes);
  void makeColliders(const std::vector<LinkDescription>& links, LinkShapes& linkShapes, bool anchors);
};

void SimRobot::placeOnGround(const Eigen::Vector2d& position, double yaw, SimLying lying) {
  // Upright (or lying: pitched a quarter turn forward or back, or rolled a quarter turn onto a side) at
  // (x, y, yaw) in its current joint angles,
  // lowered until the lowest point is half a millimetre above z = 0 (so the first contact is gentle), at
  // rest.
  btMultiBody& mb = *parts_->body;
  btTransform base;
  base.setIdentity();
  const double pitch = lying == SimLying::Front ? M_PI / 2 : lying == SimLying::Back ? -M_PI / 2 : 0.0;
  const double roll = lying == SimLying::Right ? M_PI / 2 : lying == SimLying::Left ? -M_PI / 2 : 0.0;
  base.setRotation(btQuaternion(btVector3(0, 0, 1), yaw) * btQuaternion(btVector3(0, 1, 0), pitch) *
                   btQuaternion(btVector3(1, 0, 0), roll));
  base.setOrigin(btVector3(position.x(), position.y(), 1.0));
  mb.setBaseWorldTransform(base);
  mb.forwardKinematics(parts_->scratchQ, parts_->scratchM);
  mb.updateCollisionObjectWorldTransforms(parts_->scratchQ, parts_->scratchM);
  double lowest = 1e9;
  for (const auto& c : parts_->colliders) {
    if (lying != SimLying::None) {
      lowest = std::min(lowest, lowestPoint(c->getCollisionShape(), c->getWorldTransform()));
    } else {
      // Upright the lowest colliders are the feet's axis-aligned boxes, for which the bounding box is
      // exact (and keeps standing starts as they always were).
      btVector3 lo, hi;
      c->getCollisionShape()->getAabb(c->getWorldTransform(), lo, hi);
      lowest = std::min(lowest, static_cast<double>(lo.z()));
    }
  }
  base.setOrigin(base.getOrigin() - btVector3(0, 0, lowest - 0.0005));
  mb.setBaseWorldTransform(base);
  mb.setBaseVel(btVector3(0, 0, 0));
  mb.setBaseOmega(btVector3(0, 0, 0));
  for (int i = 0; i < mb.getNumLinks(); ++i)
    mb.setJointVel(i, 0.0);
  mb.forwardKinematics(parts_->scratchQ, parts_->scratchM);
  mb.updateCollisionObjectWorldTransforms(parts_->scratchQ, parts_->scratchM);
}

SimRobot::SimRobot(SimWorld& world, const RobotDescription& robot, const SimRobotPlacement& placement)
    : world_(world), robot_(robot), parts_(std::make_unique<Parts>()) {
  if (robot_.links.empty())
    throw std::invalid_argument("robot '" + robot_.name + "' has no link tree to simulate");
  Parts& P = *parts_;
  P.linkOf.fill(-1);
  P.servo.fill(-1);
  Parts::LinkShapes shapes = P.makeShapes(robot_.links);
  P.makeBody(robot_.links, shapes);
  setStartPose(placement);
  P.makeColliders(robot_.links, shapes, placement.frictionAnchors);
  placeOnGround(placement.position, placement.yaw, placement.lying);

  btMultiBodyDynamicsWorld& w = world_.bullet();
  w.addMultiBody(P.body.get());
  for (auto& c : P.colliders)
    w.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);

  if (!placement.bulletRowResponse) P.mass = std::make_unique<MassMatrix>(*P.body);
  addJointRows();
  for (auto& c : P.constraints)
    w.addMultiBodyConstraint(c.get());
  if (P.mass) world_.solver().addMassMatrix(P.body.get(), P.mass.get());
  P.preStep = world_.addPreStep([this](double dt) { applyServos(dt); }, true);
}

SimRobot::Parts::LinkShapes SimRobot::Parts::makeShapes(const std::vector<LinkDescription>& links) {
  LinkShapes out;
  out.primitive.assign(links.size(), nullptr);
  out.compound.resize(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    auto shape = makeShape(links[i].shape);
    if (!shape) continue;
    out.primitive[i] = shape.get();
    // Bullet's link frames sit at the centre of mass: place the primitive relative to it.
    auto compound = std::make_unique<btCompoundShape>();
    btTransform t;
    t.setIdentity();
    t.setOrigin(bt(links[i].shape.at - links[i].com));
    compound->addChildShape(t, shape.get());
    shapes.push_back(std::move(shape));
    out.compound[i] = std::move(compound);
  }
  return out;
}

void SimRobot::Parts::makeBody(const std::vector<LinkDescription>& links, const LinkShapes& linkShapes) {
  const int n = static_cast<int>(links.size()) - 1;
  body = std::make_unique<btMultiBody>(n, links[0].mass, inertiaOf(links[0], linkShapes.primitive[0]), false,
                                       false);
  btMultiBody& mb = *body;
  for (int i = 1; i <= n; ++i) {
    const LinkDescription& l = links[static_cast<std::size_t>(i)];
    const LinkDescription& parent = links[static_cast<std::size_t>(l.parent)];
    mb.setupRevolute(i - 1, l.mass, inertiaOf(l, linkShapes.primitive[static_cast<std::size_t>(i)]),
                     l.parent - 1, btQuaternion::getIdentity(), bt(l.axis), bt(l.origin - parent.com),
                     bt(l.com), true);
    if (l.joint) linkOf[static_cast<std::size_t>(*l.joint)] = i - 1;
  }
  mb.finalizeMultiDof();
  mb.setHasSelfCollision(false);
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setCanSleep(false);
}

void SimRobot::Parts::makeColliders(const std::vector<LinkDescription>& links, LinkShapes& linkShapes,
                                    bool anchors) {
  btMultiBody& mb = *body;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!linkShapes.compound[i]) continue;
    const int link = static_cast<int>(i) - 1;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
    collider->setCollisionShape(linkShapes.compound[i].get());
    collider->setFriction(1.0);
    collider->setRestitution(0.0);
    if (i == 0) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(link).m_collider = collider.get();
    }
    const std::string& name = links[i].name;
    if (name == "LAnkleRoll") footCollider[0] = collider.get();
    if (name == "RAnkleRoll") footCollider[1] = collider.get();
    if (anchors && (name == "LAnkleRoll" || name == "RAnkleRoll"))
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    colliders.push_back(std::move(collider));
    shapes.push_back(std::move(linkShapes.compound[i]));
  }
}

void SimRobot::setStartPose(const SimRobotPlacement& placement) {
  // Start: placed on the field, in the requested pose, then lowered until the lowest point touches z = 0.
  Parts& P = *parts_;
  btMultiBody& mb = *P.body;
  const JointArray<float> start = placement.pose.empty() ? JointArray<float>{} : robot_.pose(placement.pose);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (P.linkOf[j] >= 0) mb.setJointPos(P.linkOf[j], start[j]);
    virtualJoints_[j] = start[j];
    command_.position[j] = start[j];
    command_.stiffness[j] = std::clamp(placement.stiffness, 0.0f, 1.0f);
  }
  for (std::size_t i = 1; i < robot_.links.size(); ++i) {
    const LinkDescription& l = robot_.links[i];
    if (l.gearedTo > 0) mb.setJointPos(static_cast<int>(i) - 1, mb.getJointPos(l.gearedTo - 1));
  }
}

void SimRobot::addJointRows() {
  Parts& P = *parts_;
  const auto& links = robot_.links;
  auto joints = std::make_unique<JointRows>(P.body.get(), P.mass.get());
  for (std::size_t li = 1; li < links.size(); ++li) {
    const int i = static_cast<int>(li);
    const LinkDescription& l = links[li];
    const int source = l.gearedTo > 0 ? l.gearedTo : i;
    const auto joint = links[static_cast<std::size_t>(source)].joint;
    if (!joint) continue;
    const JointDescription& jd = robot_.joints[static_cast<std::size_t>(*joint)];
    if (l.gearedTo > 0) {
      // The robot drives both hip yaw-pitch joints with one motor: the geared joint is held to its
      // source by a stiff coupling row (position-corrected, so the pair cannot drift apart the way it
      // did with Bullet's velocity-only gear constraint), and only the source has a servo.
      joints->addCoupling(i - 1, source - 1, jd.lower, jd.upper);
    } else {
      P.servo[static_cast<std::size_t>(*joint)] = joints->addServo(i - 1, jd.lower, jd.upper);
    }
  }
  P.joints = joints.get();
  P.constraints.push_back(std::move(joints));
}

SimRobot::~SimRobot() {
  world_.removePreStep(parts_->preStep);
  world_.solver().removeMassMatrix(parts_->body.get());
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
  // The configuration the coming step's rows see (positions change only after its solve).
  if (parts_->mass) parts_->mass->update();
  if (!pendingImpulse_.isZero()) {
    parts_->body->addBaseForce(bt(pendingImpulse_ / dt));
    pendingImpulse_.setZero();
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const JointDescription& jd = robot_.joints[j];
    const double target =
        std::clamp(static_cast<double>(command_.position[j]), double{jd.lower}, double{jd.upper});
    const double stiffness = command_.stiffness[j];
    if (const int servo = parts_->servo[j]; servo >= 0) {
      // Drive toward the target (a fifth of the error per step), at most at no-load speed, with at most
      // stiffness x the joint's maximum torque.
      parts_->joints->setServo(servo, target, jd.maxSpeed, stiffness * jd.maxTorque * dt, 0.2);
    } else if (stiffness > 0.0) {
      const double step = jd.maxSpeed * stiffness * dt;
      virtualJoints_[j] += static_cast<float>(std::clamp(target - virtualJoints_[j], -step, step));
    }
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

Eigen::Vector3d SimRobot::torsoAngularVelocity() const {  // Bullet: world frame
  const btVector3 w = parts_->body->getBaseOmega();
  return {w.x(), w.y(), w.z()};
}

Eigen::Isometry3d SimRobot::linkPose(const std::string& link) const {
  const int i = robot_.linkIndex(link);
  if (i < 0) throw std::out_of_range("robot '" + robot_.name + "' has no link '" + link + "'");
  if (i == 0) return torsoPose();
  parts_->body->forwardKinematics(parts_->scratchQ, parts_->scratchM);         // refreshes the link cache
  const btTransform& t = parts_->body->getLink(i - 1).m_cachedWorldTransform;  // at the link's CoM
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  const btVector3& o = t.getOrigin();
  pose.translation() =
      Eigen::Vector3d(o.x(), o.y(), o.z()) - pose.linear() * robot_.links[static_cast<std::size_t>(i)].com;
  return pose;
}

ContactSense SimRobot::contacts() const {
  ContactSense sense;
  const btCollisionObject* ground = world_.ground();
  btDispatcher* dispatcher = const_cast<SimWorld&>(world_).bullet().getDispatcher();
  const double dt = toSeconds(world_.stepTime());
  // FACTS.md 1: sensor x positions (front, rear) and y positions (left, right) in the left ankle frame;
  // the right foot mirrors y.
  constexpr double kFront = 0.070, kRear = -0.030, kLeft = 0.030, kRight = -0.021;
  for (int foot = 0; foot < 2; ++foot) {
    const btCollisionObject* collider = parts_->footCollider[static_cast<std::size_t>(foot)];
    if (collider == nullptr) continue;
    const Eigen::Isometry3d ankle = linkPose(foot == 0 ? "LAnkleRoll" : "RAnkleRoll");
    const Eigen::Isometry3d toAnkle = ankle.inverse();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const btCollisionObject* other = nullptr;
      if (manifold->getBody0() == collider) other = manifold->getBody1();
      if (manifold->getBody1() == collider) other = manifold->getBody0();
      if (other == nullptr) continue;
      const bool onBody0 = manifold->getBody0() == collider;
      for (int k = 0; k < manifold->getNumContacts(); ++k) {
        const btManifoldPoint& pt = manifold->getContactPoint(k);
        if (pt.getDistance() > 0.002) continue;
        const btVector3 w = onBody0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
        const Eigen::Vector3d local = toAnkle * Eigen::Vector3d(w.x(), w.y(), w.z());
        if (other != ground) {
          // Bumpers sit at the toe: anything but the ground touching the front of the foot.
          if (local.x() > 0.05) {
            const bool leftSide = local.y() > 0.0;
            sense.bumpers[static_cast<std::size_t>(2 * foot + (leftSide ? 0 : 1))] = true;
          }
          continue;
        }
        const double kg = pt.getAppliedImpulse() / dt / 9.81;
        if (!(kg > 0.0)) continue;
        // Spread bilinearly over the four sensors by where the contact sits (clamped to the sensor box).
        const double yl = foot == 0 ? kLeft : -kRight, yr = foot == 0 ? kRight : -kLeft;
        const double fx = std::clamp((local.x() - kRear) / (kFront - kRear), 0.0, 1.0);
        const double fy = std::clamp((local.y() - yr) / (yl - yr), 0.0, 1.0);
        auto* fsr = &sense.fsr[static_cast<std::size_t>(foot) * kFsrPerFoot];
        fsr[0] += static_cast<float>(kg * fx * fy);              // front left
        fsr[1] += static_cast<float>(kg * fx * (1 - fy));        // front right
        fsr[2] += static_cast<float>(kg * (1 - fx) * fy);        // rear left
        fsr[3] += static_cast<float>(kg * (1 - fx) * (1 - fy));  // rear right
      }
    }
  }
  return sense;
}

void SimRobot::teleport(const Eigen::Vector2d& position, double yaw) {
  btMultiBody& mb = *parts_->body;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (parts_->linkOf[j] >= 0) mb.setJointPos(parts_->linkOf[j], command_.position[j]);
  }
  for (int i = 1; i < static_cast<int>(robot_.links.size()); ++i) {
    const LinkDescription& l = robot_.links[static_cast<std::size_t>(i)];
    if (l.gearedTo > 0) mb.setJointPos(i - 1, mb.getJointPos(l.gearedTo - 1));
  }
  placeOnGround(position, yaw);
  // Its contact points belong to where it was: an anchored one left behind (a move shorter than the
  // manifold's breaking distance) would pull the sole back there.
  btDispatcher* dispatcher = world_.bullet().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (const auto& c : parts_->colliders) {
      if (manifold->getBody0() == c.get() || manifold->getBody1() == c.get()) manifold->clearManifold();
    }
  }
}

void SimRobot::push(const Eigen::Vector3d& impulse) {
  if (impulse.allFinite()) pendingImpulse_ += impulse;
}

btMultiBody& SimRobot::bullet() {
  return *parts_->body;
}

bool SimRobot::fallen() const {
  const Eigen::Vector3d up = torsoPose().linear().col(2);
  return up.z() < std::cos(60.0 * M_PI / 180.0);
}

}  // namespace splkit
