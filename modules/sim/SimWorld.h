#pragma once

// The simulated world: a Bullet Featherstone world (btMultiBodyDynamicsWorld, so the articulated NAO bodies
// join it as btMultiBody trees) holding the SPL field's ground, the goals (posts, crossbar and net
// colliders) and the ball. It steps at a fixed rate with no interpolation, so a run is reproducible.
//
// The ball rolls with Bullet's rolling friction, set from the field's rolling deceleration a: a solid
// sphere rolling without slip under a resisting torque mu * N decelerates at 5 mu g / (7 r), so
// mu = 7 r a / (5 g). The ball odometer and every state here are ground truth.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "field/FieldDescription.h"
#include "framework/Time.h"

class btMultiBodyDynamicsWorld;

namespace splkit {
class SimSolver;
}
class btRigidBody;
class btCollisionObject;

namespace splkit {

struct BallState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // field frame, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();

  template <class V>
  void visit(V&& v) const {
    v("position", position), v("velocity", velocity), v("angularVelocity", angularVelocity);
  }
};

struct SimWorldOptions {
  double stepHz = 500.0;
  double gravity = 9.81;
  // Threads a step's per-robot work runs on (mass matrices and servos, free motion, each constraint
  // island's solve), the caller's included. Results are bit-identical for any number.
  int threads = 1;
};

class SimWorld {
 public:
  SimWorld(const FieldDescription& field, const SimWorldOptions& options = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  void step();             // one physics step
  void advanceTo(Time t);  // steps while the next step ends at or before t
  Time time() const { return time_; }
  Time stepTime() const { return stepTime_; }

  BallState ball() const;
  // Puts the ball on the carpet at (x, y), rolling without slip at (vx, vy).
  void rollBall(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity);
  void placeBall(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                 const Eigen::Vector3d& angularVelocity = Eigen::Vector3d::Zero());
  double ballDistanceTravelled() const { return ballDistance_; }
  double ballRollingFriction() const { return rollingFriction_; }

  const FieldDescription& field() const { return field_; }
  double gravity() const { return options_.gravity; }
  btMultiBodyDynamicsWorld& bullet();
  // Its constraint solver, where robots register their mass matrices.
  SimSolver& solver();
  const btCollisionObject* ground() const { return ground_; }
  // Distance from `from` along the unit direction to the first thing hit, at most maxRange.
  double rayCast(const Eigen::Vector3d& from, const Eigen::Vector3d& direction, double maxRange) const;
  // Called with the step length before every physics step (robots drive their servos here). An
  // independent callback touches only its own robot, so that it may run on any of the step's threads,
  // at the same time as other independent ones.
  using PreStep = std::function<void(double)>;
  std::size_t addPreStep(PreStep callback, bool independent = false);
  void removePreStep(std::size_t id);

 private:
  struct Bullet;
  void resistRolling(double dt);
  FieldDescription field_;
  SimWorldOptions options_;
  std::unique_ptr<Bullet> bullet_;
  btRigidBody* ball_ = nullptr;
  const btCollisionObject* ground_ = nullptr;
  Time time_ = 0;
  Time stepTime_;
  double rollingFriction_ = 0.0;
  double ballDistance_ = 0.0;
  struct PreStepEntry {
    std::size_t id;
    PreStep callback;
    bool independent;
  };
  std::vector<PreStepEntry> preSteps_;
  std::size_t nextPreStep_ = 1;
};

}  // namespace splkit
