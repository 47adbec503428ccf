#include "modules/sim/SimWorld.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "modules/sim/MassMatrix.h"
#include "modules/sim/SimSolver.h"
#include "modules/sim/StepWorkers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace splkit {

#ifndef BT_USE_VIRTUAL_CLEARFORCES_AND_GRAVITY
#error "DynamicsWorld expects Bullet to apply gravity in applyGravity() and clear forces in clearForces()"
#endif

namespace {

// Bullet's multibody world, except that a robot with a mass matrix that touches nothing but static
// bodies this step gets its free motion (gravity, pushes, velocity-product terms) from the matrix and a
// Newton-Euler pass instead of Bullet's articulated-body pass (the same velocities to rounding, a test
// checks; about a sixth of a step). A robot touching the ball or another robot keeps Bullet's pass,
// whose caches Bullet's own contact rows need.
class DynamicsWorld final : public btMultiBodyDynamicsWorld {
 public:
  DynamicsWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, SimSolver* solver,
                btCollisionConfiguration* configuration, StepWorkers* workers)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, configuration),
        solver_(solver),
        workers_(workers) {
    for (int w = 1; w < workers_->threads(); ++w)
      helperSolvers_.push_back(std::make_unique<SimSolver>());
    perThread_.resize(static_cast<std::size_t>(workers_->threads()));
  }

  void solveExternalForces(btContactSolverInfo& info) override {
    own_.clear();
    for (const auto& [body, mass] : solver_->massMatrices()) {
      auto* mb = const_cast<btMultiBody*>(body);
      if (mb->getLinearDamping() == 0 && mb->getAngularDamping() == 0 && mb->getUseGyroTerm() &&
          mb->getBaseCollider() != nullptr && !touchesMovable(mb)) {
        own_.push_back({mb, mass});
      }
    }
    // Bullet's solveExternalForces, except that the robots on our free motion skip its forward
    // kinematics (link world transforms, which nothing on their path reads; code that needs them runs
    // it itself) and its articulated-body pass, and that its island callback is not set up (the
    // islands are solveConstraints's below).
    isOwn_.assign(static_cast<std::size_t>(m_multiBodies.size()), 0);
    for (const Own& o : own_)
      isOwn_[static_cast<std::size_t>(o.body->getUserIndex2())] = 1;
    for (int i = 0; i < m_multiBodies.size(); ++i) {
      if (isOwn_[static_cast<std::size_t>(i)] == 0)
        m_multiBodies[i]->forwardKinematics(m_scratch_world_to_local, m_scratch_local_origin);
    }
    clearMultiBodyConstraintForces();
    m_sortedConstraints.resize(m_constraints.size());
    for (int i = 0; i < m_constraints.size(); ++i)
      m_sortedConstraints[i] = m_constraints[i];
    m_sortedConstraints.quickSort([](const btTypedConstraint* a, const btTypedConstraint* b) {
      return constraintIsland(a) < constraintIsland(b);
    });
    m_sortedMultiBodyConstraints.resize(m_multiBodyConstraints.size());
    for (int i = 0; i < m_multiBodyConstraints.size(); ++i)
      m_sortedMultiBodyConstraints[i] = m_multiBodyConstraints[i];
    m_sortedMultiBodyConstraints.quickSort(
        [](const btMultiBodyConstraint* a, const btMultiBodyConstraint* b) {
          return multiBodyConstraintIsland(a) < multiBodyConstraintIsland(b);
        });
    m_constraintSolver->prepareSolve(getNumCollisionObjects(), getDispatcher()->getNumManifolds());
    for (int i = 0; i < m_multiBodies.size(); ++i) {
      btMultiBody& mb = *m_multiBodies[i];
      if (isOwn_[static_cast<std::size_t>(i)] != 0 || asleep(mb)) continue;
      if (mb.isUsingRK4Integration())
        throw std::logic_error("SimWorld: RK4 integration of multibodies is not supported");
      articulatedPass(mb, info.m_timeStep, false);
    }
    const double dt = info.m_timeStep;
    lanes_.clear();
    for (const Own& o : own_)
      lanes_.push_back(o.body->getUserIndex2());
    run(
        static_cast<int>(own_.size()),
        [this, dt](int i, int worker) {
          // Gravity is already among the body's forces (applyGravity, at the start of the step), and Bullet
          // clears them at its end.
          const Own& o = own_[static_cast<std::size_t>(i)];
          std::vector<double>& du = perThread_[static_cast<std::size_t>(worker)].du;
          du.resize(static_cast<std::size_t>(6 + o.body->getNumDofs()));
          o.mass->freeMotion(dt, du.data());
          o.body->applyDeltaVeeMultiDof(du.data(), 1.0);
        },
        lanes_.data());
  }

  // Bullet's, except that each island is solved on its own (Bullet batches small islands into one
  // solver call; their rows are independent, so only the grouping differs) and the islands are shared
  // among the step's threads, each with a solver of its own.
  void solveConstraints(btContactSolverInfo& info) override {
    solveExternalForces(info);
    collectIslands();
    for (auto& helper : helperSolvers_)
      helper->setMassMatrices(solver_->massMatrices());
    lanes_.clear();
    for (const Island& island : islands_)
      lanes_.push_back(island.lane);
    run(
        static_cast<int>(islands_.size()),
        [this, &info](int i, int worker) {
          Island& island = islands_[static_cast<std::size_t>(i)];
          SimSolver& solver = worker == 0 ? *solver_ : *helperSolvers_[static_cast<std::size_t>(worker - 1)];
          solver.solveMultiBodyGroup(
              island.bodies.data(), static_cast<int>(island.bodies.size()), island.manifolds.data(),
              static_cast<int>(island.manifolds.size()), island.constraints.data(),
              static_cast<int>(island.constraints.size()), island.multiBodyConstraints.data(),
              static_cast<int>(island.multiBodyConstraints.size()), info, m_debugDrawer, getDispatcher());
        },
        lanes_.data());
    // Bullet's solveInternalConstraints without its island callback: the solver's end, the joint
    // feedback pass where a body asks for it, and each body's pending velocity change applied.
    m_constraintSolver->allSolved(info, m_debugDrawer);
    for (int i = 0; i < m_multiBodies.size(); ++i) {
      btMultiBody& mb = *m_multiBodies[i];
      if (asleep(mb) || !mb.internalNeedsJointFeedback() || mb.isUsingRK4Integration()) continue;
      articulatedPass(mb, info.m_timeStep, true);
    }
    run(m_multiBodies.size(), [this](int i, int) { m_multiBodies[i]->processDeltaVeeMultiDof2(); });
  }

  // Bullet's, the multibodies one per job: these passes write every link of a robot, and on the calling
  // thread they would pull a helper's robots over to its core each step.
  void applyGravity() override {
    btDiscreteDynamicsWorld::applyGravity();
    run(m_multiBodies.size(), [this](int i, int) {
      btMultiBody& mb = *m_multiBodies[i];
      if (asleep(mb)) return;
      mb.addBaseForce(m_gravity * mb.getBaseMass());
      for (int l = 0; l < mb.getNumLinks(); ++l)
        mb.addLinkForce(l, m_gravity * mb.getLinkMass(l));
    });
  }
  void clearMultiBodyConstraintForces() override {
    run(m_multiBodies.size(), [this](int i, int) { m_multiBodies[i]->clearConstraintForces(); });
  }
  void clearMultiBodyForces() override {
    run(m_multiBodies.size(), [this](int i, int) {
      btMultiBody& mb = *m_multiBodies[i];
      if (!asleep(mb)) mb.clearForcesAndTorques();
    });
  }

  // Bullet's, the multibodies one per job (each touches only its own links and colliders). The rigid
  // bodies come first, as in Bullet: the ball's swept test sees the robots where they were.
  void predictUnconstraintMotion(btScalar dt) override {
    // The step's first per-body pass: each multibody's lane, the thread that prefers its jobs.
    for (int i = 0; i < m_multiBodies.size(); ++i)
      m_multiBodies[i]->setUserIndex2(i);
    btDiscreteDynamicsWorld::predictUnconstraintMotion(dt);
    forEachAwakeMultiBody([dt](btMultiBody& mb, Scratch& s) {
      mb.predictPositionsMultiDof(dt);
      mb.updateCollisionObjectInterpolationWorldTransforms(s.rotations, s.origins);
    });
  }
  void integrateTransforms(btScalar dt) override {
    btDiscreteDynamicsWorld::integrateTransforms(dt);
    forEachAwakeMultiBody([dt](btMultiBody& mb, Scratch& s) {
      if (mb.isPosUpdated()) {
        // A body whose solver already integrated its positions (Bullet's RK4 path) left the change
        // behind its velocity, mass-matrix and delta-velocity blocks.
        btScalar* change = const_cast<btScalar*>(mb.getVelocityVector()) + 6 + mb.getNumDofs() +
                           mb.getNumDofs() * mb.getNumDofs();
        mb.stepPositionsMultiDof(1, nullptr, change);
        mb.setPosUpdated(false);
      } else {
        mb.stepPositionsMultiDof(dt);
      }
      mb.updateCollisionObjectWorldTransforms(s.rotations, s.origins);
    });
  }

 private:
  struct Own {
    btMultiBody* body;
    const MassMatrix* mass;
  };
  struct Island {
    int id = -1;
    int lane = 0;
    std::vector<btCollisionObject*> bodies;
    std::vector<btPersistentManifold*> manifolds;
    std::vector<btTypedConstraint*> constraints;
    std::vector<btMultiBodyConstraint*> multiBodyConstraints;
  };
  // Bullet's islands that are awake, in its order, each with its constraints in the order Bullet's
  // island callback would give them (the island-sorted lists of solveExternalForces).
  class Collector final : public btSimulationIslandManager::IslandCallback {
   public:
    explicit Collector(DynamicsWorld& world) : world_(world) {}
    void processIsland(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                       int numManifolds, int islandId) override {
      // islandId < 0: Bullet is not splitting islands, and this is everything, in one call.
      auto& list = world_.islands_;
      if (world_.used_ == list.size()) list.emplace_back();
      Island& island = list[world_.used_++];
      island.id = islandId;
      island.bodies.assign(bodies, bodies + numBodies);
      island.manifolds.assign(manifolds, manifolds + numManifolds);
      island.constraints.clear();
      island.multiBodyConstraints.clear();
      island.lane = 0;  // no multibody (the ball alone): any thread
      for (int b = 0; b < numBodies; ++b) {
        if (const auto* link = btMultiBodyLinkCollider::upcast(bodies[b])) {
          island.lane = link->m_multiBody->getUserIndex2();
          break;
        }
      }
    }

   private:
    DynamicsWorld& world_;
  };
  void collectIslands() {
    used_ = 0;
    Collector collector(*this);
    m_islandManager->buildAndProcessIslands(getDispatcher(), this, &collector);
    islands_.resize(used_);
    auto islandOf = [this](int id) -> Island* {
      if (islands_.size() == 1 && islands_[0].id < 0) return &islands_[0];  // not split: all of them
      // Islands come in increasing id order.
      auto it = std::lower_bound(islands_.begin(), islands_.end(), id,
                                 [](const Island& a, int b) { return a.id < b; });
      return it != islands_.end() && it->id == id ? &*it : nullptr;
    };
    for (int i = 0; i < m_sortedConstraints.size(); ++i) {
      if (Island* island = islandOf(constraintIsland(m_sortedConstraints[i])))
        island->constraints.push_back(m_sortedConstraints[i]);
    }
    for (int i = 0; i < m_sortedMultiBodyConstraints.size(); ++i) {
      if (Island* island = islandOf(multiBodyConstraintIsland(m_sortedMultiBodyConstraints[i])))
        island->multiBodyConstraints.push_back(m_sortedMultiBodyConstraints[i]);
    }
  }
  // A step's per-robot jobs on the step's threads, once there are two robots to share; with one, the
  // helpers would only pull its data from core to core.
  void run(int count, const std::function<void(int, int)>& job, const int* lanes = nullptr) {
    if (m_multiBodies.size() >= 2) {
      workers_->run(count, job, lanes);
    } else {
      for (int i = 0; i < count; ++i)
        job(i, 0);
    }
  }
  // Bullet's articulated-body pass: the free motion (constraintPass false) or, after the solve, the
  // joint feedback (true).
  void articulatedPass(btMultiBody& mb, double dt, bool constraintPass) {
    m_scratch_r.resize(mb.getNumLinks() + 1);
    m_scratch_v.resize(mb.getNumLinks() + 1);
    m_scratch_m.resize(mb.getNumLinks() + 1);
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(
        dt, m_scratch_r, m_scratch_v, m_scratch_m, constraintPass,
        getSolverInfo().m_jointFeedbackInWorldSpace, getSolverInfo().m_jointFeedbackInJointFrame);
  }
  // Bullet's island of a constraint, as its island callback sorts them.
  static int constraintIsland(const btTypedConstraint* c) {
    const int a = c->getRigidBodyA().getIslandTag();
    return a >= 0 ? a : c->getRigidBodyB().getIslandTag();
  }
  static int multiBodyConstraintIsland(const btMultiBodyConstraint* c) {
    const int a = c->getIslandIdA();
    return a >= 0 ? a : c->getIslandIdB();
  }
  struct Scratch {
    btAlignedObjectArray<btQuaternion> rotations;
    btAlignedObjectArray<btVector3> origins;
  };
  // Bullet clears a sleeping body's velocities instead (serially: it is rare and cheap).
  template <class F>
  void forEachAwakeMultiBody(F&& f) {
    run(m_multiBodies.size(), [this, &f](int i, int worker) {
      btMultiBody& mb = *m_multiBodies[i];
      if (asleep(mb)) return;
      Scratch& s = perThread_[static_cast<std::size_t>(worker)].scratch;
      s.rotations.resize(mb.getNumLinks() + 1);
      s.origins.resize(mb.getNumLinks() + 1);
      f(mb, s);
    });
    for (int i = 0; i < m_multiBodies.size(); ++i) {
      if (asleep(*m_multiBodies[i])) m_multiBodies[i]->clearVelocities();
    }
  }
  static bool asleep(const btMultiBody& mb) {
    if (mb.getBaseCollider() && mb.getBaseCollider()->getActivationState() == ISLAND_SLEEPING) return true;
    for (int l = 0; l < mb.getNumLinks(); ++l) {
      const btMultiBodyLinkCollider* c = mb.getLink(l).m_collider;
      if (c && c->getActivationState() == ISLAND_SLEEPING) return true;
    }
    return false;
  }
  bool touchesMovable(const btMultiBody* mb) {
    btDispatcher* d = getDispatcher();
    for (int m = 0; m < d->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
      if (manifold->getNumContacts() == 0) continue;
      const auto* a = btMultiBodyLinkCollider::upcast(manifold->getBody0());
      const auto* b = btMultiBodyLinkCollider::upcast(manifold->getBody1());
      const bool onA = a != nullptr && a->m_multiBody == mb, onB = b != nullptr && b->m_multiBody == mb;
      if (!onA && !onB) continue;
      const btCollisionObject* other = onA ? manifold->getBody1() : manifold->getBody0();
      if (!other->isStaticObject() || btMultiBodyLinkCollider::upcast(other) != nullptr) return true;
    }
    return false;
  }

  SimSolver* solver_;
  StepWorkers* workers_;
  std::vector<std::unique_ptr<SimSolver>> helperSolvers_;
  std::vector<Own> own_;
  // Each thread's scratch, on cache lines of its own (resizing writes the containers' sizes).
  struct alignas(64) PerThread {
    std::vector<double> du;
    Scratch scratch;
  };
  std::vector<PerThread> perThread_;
  std::vector<Island> islands_;  // reused from step to step
  std::vector<int> lanes_;       // the current parallel section's
  std::vector<char> isOwn_;      // per multibody: on our free motion this step
  std::size_t used_ = 0;
};

// A robot's soles carry friction anchors (static friction, SimRobot) for the carpet and other static
// bodies only: against the ball or another robot their contacts take ordinary friction (a point kept where
// it first touched a rolling ball would be wrong). Bullet takes the anchor from either object's flags as
// it adds each point, so they are lifted for such a pair while it is collided (the dispatcher runs the
// pairs one after another).
void collideWithAnchorsOnStatic(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                                const btDispatcherInfo& info) {
  constexpr int kAnchor = btCollisionObject::CF_HAS_FRICTION_ANCHOR;
  auto* a = static_cast<btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  auto* b = static_cast<btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  const int fa = a->getCollisionFlags(), fb = b->getCollisionFlags();
  const bool lift = ((fa | fb) & kAnchor) != 0 && !a->isStaticObject() && !b->isStaticObject();
  if (lift) {
    a->setCollisionFlags(fa & ~kAnchor);
    b->setCollisionFlags(fb & ~kAnchor);
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
  if (lift) {
    a->setCollisionFlags(fa);
    b->setCollisionFlags(fb);
  }
}

// The narrow phase, except that a robot link whose bounding box is well clear of the ground plane skips
// its test against the plane (a standing robot has some 25 links up in the air, each paired with the
// plane's infinite box). Its contact points are dropped instead, as the test would have dropped them.
void nearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
  constexpr double kClearance = 0.05;  // m between the box (margins included) and the plane: no contact
  const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  const bool aPlane = a->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE;
  const bool bPlane = b->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE;
  if (aPlane != bPlane) {
    const btCollisionObject* other = aPlane ? b : a;
    const btCollisionObject* plane = aPlane ? a : b;
    const auto* shape = static_cast<const btStaticPlaneShape*>(plane->getCollisionShape());
    if (btMultiBodyLinkCollider::upcast(other) != nullptr && shape->getPlaneNormal() == btVector3(0, 0, 1) &&
        plane->getWorldTransform().getBasis() == btMatrix3x3::getIdentity() &&
        other->getBroadphaseHandle()->m_aabbMin.z() -
                (plane->getWorldTransform().getOrigin().z() + shape->getPlaneConstant()) >
            kClearance) {
      if (pair.m_algorithm != nullptr) {
        thread_local btManifoldArray
            manifolds;  // kept: an allocation per pair and step showed in the profile
        manifolds.resize(0);
        pair.m_algorithm->getAllContactManifolds(manifolds);
        for (int i = 0; i < manifolds.size(); ++i)
          manifolds[i]->clearManifold();
      }
      return;
    }
  }
  collideWithAnchorsOnStatic(pair, dispatcher, info);
}

}  // namespace

struct SimWorld::Bullet {
  StepWorkers workers;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  SimSolver solver;
  DynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration, &workers};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> motionStates;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  explicit Bullet(int threads) : workers(threads) { dispatcher.setNearCallback(nearCallback); }

  btRigidBody* addStatic(std::unique_ptr<btCollisionShape> shape, const btVector3& origin, double friction,
                         double restitution = 0.3) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(origin);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = t;
    info.m_friction = friction;
    info.m_restitution = restitution;
    auto body = std::make_unique<btRigidBody>(info);
    world.addRigidBody(body.get());
    shapes.push_back(std::move(shape));
    bodies.push_back(std::move(body));
    return bodies.back().get();
  }

  ~Bullet() {
    for (auto& b : bodies)
      world.removeRigidBody(b.get());
  }
};

namespace {

int checkedThreads(const SimWorldOptions& options) {
  if (!(options.stepHz >= 100.0 && options.stepHz <= 100000.0))
    throw std::invalid_argument("SimWorld: step rate must be within 100..100000 Hz");
  if (options.threads < 1 || options.threads > 64)
    throw std::invalid_argument("SimWorld: threads must be within 1..64");
  return options.threads;
}

}  // namespace

SimWorld::SimWorld(const FieldDescription& field, const SimWorldOptions& options)
    : field_(field), options_(options), bullet_(std::make_unique<Bullet>(checkedThreads(options))) {
  stepTime_ = fromSeconds(1.0 / options_.stepHz);
  btMultiBodyDynamicsWorld& w = bullet_->world;
  w.setGravity(btVector3(0, 0, -options_.gravity));

  // Ground: the carpet's surface is z = 0; beyond the carpet the same plane stands in for the floor.
  ground_ = bullet_->addStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                               btVector3(0, 0, 0), field_.carpetFriction, 0.2);

  // Goals behind each goal line: posts whose field-side faces meet the goal line's inner edge, a crossbar,
  // and the net as thin boxes (back, sides, top) that stop the ball.
  const GoalDescription& g = field_.goal;
  const double r = g.postDiameter / 2;
  const double netThickness = 0.02;
  for (int side : {-1, 1}) {
    const double postX = side * (field_.length / 2 - field_.lineWidth / 2 + r);
    for (int lr : {-1, 1}) {
      const double postY = lr * (g.innerWidth / 2 + r);
      bullet_->addStatic(std::make_unique<btCylinderShapeZ>(btVector3(r, r, g.height / 2)),
                         btVector3(postX, postY, g.height / 2), 0.5, 0.5);
      // side net, from the post back to the back net
      bullet_->addStatic(std::make_unique<btBoxShape>(btVector3(g.depth / 2, netThickness / 2, g.height / 2)),
                         btVector3(postX + side * g.depth / 2, postY, g.height / 2), 0.8, 0.1);
    }
    // crossbar along y (btCylinderShape's axis)
    bullet_->addStatic(std::make_unique<btCylinderShape>(btVector3(r, g.innerWidth / 2 + 2 * r, r)),
                       btVector3(postX, 0, g.height - r), 0.5, 0.5);
    bullet_->addStatic(
        std::make_unique<btBoxShape>(btVector3(netThickness / 2, g.innerWidth / 2 + 2 * r, g.height / 2)),
        btVector3(postX + side * g.depth, 0, g.height / 2), 0.8, 0.1);
    bullet_->addStatic(
        std::make_unique<btBoxShape>(btVector3(g.depth / 2, g.innerWidth / 2 + 2 * r, netThickness / 2)),
        btVector3(postX + side * g.depth / 2, 0, g.height + netThickness / 2), 0.8, 0.1);
  }

  // Ball.
  const BallDescription& b = field_.ball;
  auto shape = std::make_unique<btSphereShape>(b.radius);
  const double inertia = 0.4 * b.mass * b.radius * b.radius;  // solid sphere (foam)
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(0, 0, b.radius));
  auto motion = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(b.mass, motion.get(), shape.get(),
                                                btVector3(inertia, inertia, inertia));
  info.m_friction = b.friction;
  info.m_restitution = b.restitution;
  // The carpet's resistance to rolling and spinning is applied in resistRolling(), not by Bullet's
  // rolling friction (see there). Its coefficient: mu_r = tau / (m g) for tau = 1.4 m r a.
  rollingFriction_ = 7.0 * b.radius * b.rollingDeceleration / (5.0 * options_.gravity);
  info.m_rollingFriction = 0.0;
  info.m_spinningFriction = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  // A slowly rolling ball must not be put to sleep: its last centimetres count.
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setCcdMotionThreshold(b.radius);
  body->setCcdSweptSphereRadius(b.radius * 0.9);
  w.addRigidBody(body.get());
  ball_ = body.get();
  bullet_->shapes.push_back(std::move(shape));
  bullet_->motionStates.push_back(std::move(motion));
  bullet_->bodies.push_back(std::move(body));
}

SimWorld::~SimWorld() = default;

btMultiBodyDynamicsWorld& SimWorld::bullet() {
  return bullet_->world;
}

SimSolver& SimWorld::solver() {
  return bullet_->solver;
}

std::size_t SimWorld::addPreStep(PreStep callback, bool independent) {
  preSteps_.push_back({nextPreStep_, std::move(callback), independent});
  return nextPreStep_++;
}

void SimWorld::removePreStep(std::size_t id) {
  std::erase_if(preSteps_, [id](const PreStepEntry& p) { return p.id == id; });
}

void SimWorld::step() {
  const double dt = toSeconds(stepTime_);
  // In registration order, each run of independent callbacks shared among the step's threads.
  for (std::size_t i = 0; i < preSteps_.size();) {
    std::size_t end = i + 1;
    if (preSteps_[i].independent) {
      while (end < preSteps_.size() && preSteps_[end].independent)
        ++end;
    }
    bullet_->workers.run(static_cast<int>(end - i), [this, i, dt](int k, int) {
      preSteps_[i + static_cast<std::size_t>(k)].callback(dt);
    });
    i = end;
  }
  resistRolling(dt);
  const btVector3 before = ball_->getWorldTransform().getOrigin();
  bullet_->world.stepSimulation(toSeconds(stepTime_), 0, toSeconds(stepTime_));
  const btVector3 after = ball_->getWorldTransform().getOrigin();
  ballDistance_ += std::hypot(after.x() - before.x(), after.y() - before.y());
  time_ += stepTime_;
}

// The carpet slows a ball that rolls on it at the field's rolling deceleration a, whatever the direction:
// one torque against the ball's rolling, tau = 1.4 m r a (a solid sphere: a = tau / (r (m + I / r^2))),
// and one against its spin about the vertical at the same coefficient. Bullet's own rolling friction
// acts on two fixed axes of the contact plane, each limited on its own, so a ball rolling diagonally
// slowed up to sqrt(2) times faster and curved toward an axis: kicked to stop 2.5 m away toward (2, -1.5)
// it stopped after 1.86 m, 8 degrees off its line. A ball the resistance would stop within the step is
// stopped, and the spin's torque is capped likewise, so a ball comes to rest instead of rocking.
void SimWorld::resistRolling(double dt) {
  const BallDescription& b = field_.ball;
  constexpr double kOnCarpet = 0.002;  // m above resting height still counts as touching the carpet
  if (ball_->getWorldTransform().getOrigin().z() > b.radius + kOnCarpet || !(dt > 0)) return;
  const btVector3 w = ball_->getAngularVelocity();
  const btVector3 rolling(w.x(), w.y(), 0.0);
  const double rollRate = rolling.length(), spinRate = std::abs(w.z());
  btVector3 torque(0, 0, 0);
  if (rollRate > 1e-12) {
    const double aboutContact = 1.4 * b.mass * b.radius * b.radius;  // I + m r^2
    const double resist = 1.4 * b.mass * b.radius * b.rollingDeceleration;
    const btVector3 v = ball_->getLinearVelocity();
    const double speed = std::hypot(v.x(), v.y());
    constexpr double kCreep = 0.005;  // m/s: slower than this with its spin all but gone, a ball rests
    if (rollRate * aboutContact <= resist * dt && speed <= kCreep) {
      // The carpet stops its rolling within this step (a dt of spin, 0.7 mm/s at 500 Hz): it rests, as a
      // static friction holds it, instead of creeping on what the contact solver leaves. A ball that
      // slides faster without spin is not resting: the carpet's friction spins it up first.
      ball_->setLinearVelocity(btVector3(0, 0, v.z()));
      ball_->setAngularVelocity(btVector3(0, 0, w.z()));
    } else {
      torque -= rolling / rollRate * resist;
    }
  }
  if (spinRate > 1e-12) {
    const double inertia = 0.4 * b.mass * b.radius * b.radius;
    const double resist = std::min(rollingFriction_ * b.mass * options_.gravity, spinRate * inertia / dt);
    torque.setZ(torque.z() - std::copysign(resist, w.z()));
  }
  ball_->applyTorque(torque);
}

void SimWorld::advanceTo(Time t) {
  while (time_ + stepTime_ <= t)
    step();
}

double SimWorld::rayCast(const Eigen::Vector3d& from, const Eigen::Vector3d& direction,
                         double maxRange) const {
  const Eigen::Vector3d to = from + direction * maxRange;
  const btVector3 a(from.x(), from.y(), from.z()), b(to.x(), to.y(), to.z());
  btCollisionWorld::ClosestRayResultCallback hit(a, b);
  bullet_->world.rayTest(a, b, hit);
  return hit.hasHit() ? hit.m_closestHitFraction * maxRange : maxRange;
}

BallState SimWorld::ball() const {
  BallState s;
  const btVector3& p = ball_->getWorldTransform().getOrigin();
  const btVector3& v = ball_->getLinearVelocity();
  const btVector3& w = ball_->getAngularVelocity();
  s.position = {p.x(), p.y(), p.z()};
  s.velocity = {v.x(), v.y(), v.z()};
  s.angularVelocity = {w.x(), w.y(), w.z()};
  return s;
}

void SimWorld::placeBall(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                         const Eigen::Vector3d& angularVelocity) {
  if (!position.allFinite() || !velocity.allFinite() || !angularVelocity.allFinite()) {
    throw std::invalid_argument("SimWorld::placeBall: non-finite ball state");
  }
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(position.x(), position.y(), position.z()));
  ball_->setWorldTransform(t);
  ball_->getMotionState()->setWorldTransform(t);
  ball_->setLinearVelocity(btVector3(velocity.x(), velocity.y(), velocity.z()));
  ball_->setAngularVelocity(btVector3(angularVelocity.x(), angularVelocity.y(), angularVelocity.z()));
  ball_->clearForces();
}

void SimWorld::rollBall(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) {
  const double r = field_.ball.radius;
  // Rolling without slip on the ground: omega = z x v / r.
  placeBall({position.x(), position.y(), r}, {velocity.x(), velocity.y(), 0.0},
            {-velocity.y() / r, velocity.x() / r, 0.0});
}

}  // namespace splkit
