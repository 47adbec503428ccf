// The kick's dynamics and planning on the NAO model: virtual mass against a numerical estimate, joint
// velocities, the retraction circle, the plans for several directions and feet, refusals, and the
// engine's balance over a whole kick.

#include <gtest/gtest.h>

#include <cmath>

#include "motion/kick/KickEngine.h"
#include "motion/kinematics/ForwardKinematics.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit;
using namespace splkit::motion;

namespace {

// The NAO model with made-up but plausible link inertias, so the rotational terms count.
BodyModel modelWithInertia() {
  BodyModel m = test::naoModel();
  for (BodyLink& l : m.links)
    l.inertia = l.mass * Eigen::Vector3d(4e-4, 5e-4, 2e-4);
  return m;
}

// Kinetic energy of the leg's links for joint velocity qd, from finite differences of the link frames
// alone (no Jacobian): the numerical check of the mass matrix.
double kineticEnergy(const BodyModel& m, const JointAngles& q, Side side, const LegVector& qd) {
  const double h = 1e-6;
  JointAngles q2 = q;
  setLegVector(m, side, legVector(m, side, q) + h * qd, q2);
  double e = 0.0;
  for (int k = 1; k < 6; ++k) {
    const int link = m.leg(side).links[static_cast<std::size_t>(k)];
    const BodyLink& l = m.links[static_cast<std::size_t>(link)];
    const Eigen::Isometry3d a = linkPose(m, q, link), b = linkPose(m, q2, link);
    const Eigen::Vector3d v = (b * l.com - a * l.com) / h;
    const Eigen::AngleAxisd turn(a.linear().transpose() * b.linear());
    const Eigen::Vector3d w = turn.axis() * turn.angle() / h;  // body frame
    e += 0.5 * l.mass * v.squaredNorm() + 0.5 * w.dot(l.inertia.asDiagonal() * w);
  }
  return e;
}

struct Kick {
  BodyModel model = modelWithInertia();
  KickParameters params;
  KickPlanner planner{model, params, test::naoStandPose()};
};

// Where the contact knot's joint angles put the outline's contact point: forward kinematics of both legs
// from the standing foot, which stays where it stood.
Eigen::Vector3d reachedContact(const Kick& k, const KickPlan& p) {
  const Side support = other(p.foot);
  const Eigen::Isometry3d torsoInGround =
      k.planner.stance().ankleAtStand(support) *
      linkPose(k.model, p.atContact, k.model.leg(support).links[5]).inverse();
  const Eigen::Vector3d inFoot(p.contact.point.x(), p.contact.point.y(),
                               k.model.soleInFoot.z() + k.params.faceHeight);
  return torsoInGround * linkPose(k.model, p.atContact, k.model.leg(p.foot).links[5]) * inFoot;
}

// The point of the ball's surface the foot must touch: on the line of centres, at the centre's height.
Eigen::Vector3d surfacePoint(const Kick& k, const Eigen::Vector2d& ball, const Eigen::Vector2d& d) {
  const Eigen::Vector2d s = ball - k.params.ballRadius * d;
  return {s.x(), s.y(), k.params.ballRadius};
}

}  // namespace

TEST(KickDynamics, TheMassMatrixIsTheKineticEnergysNumerically) {
  const BodyModel m = modelWithInertia();
  JointAngles q = test::naoStandPose();
  q[joint::LHipRoll] = 0.1, q[joint::LHipPitch] = -0.7, q[joint::LKneePitch] = 1.1;
  const LegMatrix analytic = legMassMatrix(m, q, Side::Left);
  LegMatrix numeric;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const LegVector ei = LegVector::Unit(i), ej = LegVector::Unit(j);
      // Polarisation: T(ei + ej) - T(ei) - T(ej) = ei^T M ej.
      numeric(i, j) = kineticEnergy(m, q, Side::Left, ei + ej) - kineticEnergy(m, q, Side::Left, ei) -
                      kineticEnergy(m, q, Side::Left, ej);
    }
  }
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-5 + 1e-3 * analytic.cwiseAbs().maxCoeff())
      << analytic << "\n\n"
      << numeric;
}

TEST(KickDynamics, VirtualMassAgreesWithANumericalImpulse) {
  const BodyModel m = modelWithInertia();
  const JointAngles q = test::naoStandPose();
  const Eigen::Vector3d point(0.10, 0.0, -0.035);
  for (const Eigen::Vector3d& u :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, -1, 0).normalized()}) {
    const double mv = virtualMass(m, q, Side::Left, point, u);
    // Numerically: the joint velocity with the least kinetic energy that moves the point at 1 m/s
    // along u has energy m_v / 2 (the impulse's work). Minimise over the null space by sampling.
    const Eigen::Matrix<double, 3, 5> jc = legPointJacobian(m, q, Side::Left, point).topRows<3>();
    const LegMatrix M = legMassMatrix(m, q, Side::Left);
    // The constrained minimum: qd = M^-1 Jc^T lambda with Jc qd = (u, free across u): a 1-D constraint.
    const Eigen::Matrix<double, 1, 5> row = u.transpose() * jc;
    const LegVector qd = M.inverse() * row.transpose() / (row * M.inverse() * row.transpose())(0, 0);
    const double energy = kineticEnergy(m, q, Side::Left, qd);
    EXPECT_NEAR(2.0 * energy, mv, 1e-3 * mv) << u.transpose();
    EXPECT_GT(mv, 0.1);  // a foot on a leg: more than the foot alone
    EXPECT_LT(mv, 1.5);  // far less than the leg's 1.2 kg plus a torso
  }
}

TEST(KickDynamics, JointVelocitiesMoveThePointAsAskedSharedByTheSpeedLimits) {
  const BodyModel m = modelWithInertia();
  JointAngles q = test::naoStandPose();
  q[joint::LHipPitch] = -0.6, q[joint::LKneePitch] = 0.9, q[joint::LAnklePitch] = -0.3;
  const Eigen::Vector3d point(0.10, 0.0, -0.035), v(1.2, -0.3, 0.0);
  const LegVector qd = legJointVelocities(m, q, Side::Left, point, v, 1.0);
  const Eigen::Matrix<double, 3, 5> jv = legPointJacobian(m, q, Side::Left, point).topRows<3>();
  // The horizontal velocity exactly.
  EXPECT_TRUE((jv.topRows<2>() * qd).isApprox(v.head<2>(), 1e-6));
  // The least of effort (joint speeds over their limits, squared) plus the vertical deviation squared:
  // any move that keeps the horizontal velocity costs more.
  const LegVector limit(4.16, 6.40, 6.40, 6.40, 4.16);
  const auto cost = [&](const LegVector& x) {
    return x.cwiseQuotient(limit).squaredNorm() + std::pow((jv.row(2) * x)(0, 0) - v.z(), 2);
  };
  const Eigen::FullPivLU<Eigen::Matrix<double, 2, 5>> lu(jv.topRows<2>());
  const Eigen::MatrixXd null = lu.kernel();
  ASSERT_EQ(null.cols(), 3);
  for (int c = 0; c < null.cols(); ++c) {
    for (const double s : {-0.05, 0.05}) {
      const LegVector other = qd + s * null.col(c);
      EXPECT_GT(cost(other), cost(qd));
    }
  }
}

TEST(KickPlanner, ForwardKickFromTheNominalSpotIsPlannedAlongTheDirection) {
  Kick k;
  const Eigen::Vector2d ball = k.planner.nominalBall(Side::Left, {1, 0});
  const KickPlan p = k.planner.plan({ball, ball + Eigen::Vector2d(1.0, 0.0), KickFoot::Auto});
  ASSERT_TRUE(p.ok) << p.refusal;
  EXPECT_EQ(p.foot, Side::Left);
  EXPECT_NEAR(p.distance, 1.0, 1e-12);
  EXPECT_NEAR(p.ballSpeed, launchSpeed(k.params.launch, 1.0), 1e-12);
  EXPECT_FALSE(p.clipped);
  // Retraction on the circle round the contact, behind it along the direction, radius growing with speed.
  const Eigen::Vector3d back = p.contactAnkle - p.retractionAnkle;
  EXPECT_NEAR(back.norm(), k.params.retractionBase + k.params.retractionPerSpeed * p.footSpeed, 1e-12);
  EXPECT_NEAR(back.normalized().x(), 1.0, 1e-12);
  // The contact knot's joint angles put the outline's contact point on the ball's surface.
  EXPECT_LT((reachedContact(k, p) - surfacePoint(k, ball, p.direction)).norm(), 1e-3);
  // The collision model's foot speed gives the launch speed back with the virtual mass.
  EXPECT_NEAR(ballSpeedAfter(p.footSpeed, p.footMass, k.params.ballMass, k.params.restitution), p.ballSpeed,
              1e-9);
}

TEST(KickPlanner, RetractionRadiusGrowsWithTheDistance) {
  Kick k;
  const Eigen::Vector2d ball = k.planner.nominalBall(Side::Right, {1, 0});
  double last = 0.0;
  for (const double d : {0.4, 0.7, 1.0}) {
    const KickPlan p = k.planner.plan({ball, ball + Eigen::Vector2d(d, 0.0), KickFoot::Right});
    ASSERT_TRUE(p.ok) << d << ": " << p.refusal;
    ASSERT_FALSE(p.clipped) << d;
    EXPECT_GT(p.retractionRadius, last);
    last = p.retractionRadius;
  }
}

// Forward, 45 and 90 degrees either way (inward: the left foot to the right), with either foot; every
// plan's contact normal is the direction, and its contact knot's joints put that point on the ball.
TEST(KickPlanner, KicksForwardAtFortyFiveAndNinetyDegreesWithEitherFoot) {
  Kick k;
  for (const Side foot : {Side::Left, Side::Right}) {
    for (const double deg : {0.0, 45.0, -45.0, 90.0, -90.0}) {  // + outward, - inward
      const double turn = foot == Side::Left ? deg : -deg;
      const Eigen::Vector2d d(std::cos(turn * M_PI / 180), std::sin(turn * M_PI / 180));
      const Eigen::Vector2d ball = k.planner.nominalBall(foot, d);
      SCOPED_TRACE(std::to_string(turn) + (foot == Side::Left ? " left" : " right"));
      const KickFoot which = foot == Side::Left ? KickFoot::Left : KickFoot::Right;
      const KickPlan p = k.planner.plan({ball, ball + 0.8 * d, which});
      ASSERT_TRUE(p.ok) << p.refusal;
      EXPECT_EQ(p.contact.inner, deg < 0);
      EXPECT_NEAR(p.contact.normal.dot(d), 1.0, 1e-9);
      EXPECT_GT(p.footSpeed, 0.3);
      EXPECT_LT((reachedContact(k, p) - surfacePoint(k, ball, d)).norm(), 1e-3);
      const KickPlan any = k.planner.plan({ball, ball + 0.8 * d, KickFoot::Auto});
      EXPECT_TRUE(any.ok);
    }
  }
}

TEST(KickPlanner, RefusesWithTheReasonAndTheAlignmentToMake) {
  Kick k;
  const KickPlan behind = k.planner.plan({{0.2, 0.0}, {-2.0, 0.0}, KickFoot::Auto});
  EXPECT_FALSE(behind.ok);
  EXPECT_NE(behind.refusal.find("behind"), std::string::npos);
  EXPECT_NEAR(std::abs(behind.alignment.z()), M_PI, 1e-9);
  // A ball 60 cm ahead: out of reach; the robot must walk about 40 cm toward it.
  const KickPlan far = k.planner.plan({{0.6, 0.05}, {3.0, 0.05}, KickFoot::Auto});
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.refusal.find("reach"), std::string::npos) << far.refusal;
  const Eigen::Vector2d nominal = k.planner.nominalBall(far.foot, {1, 0});
  EXPECT_TRUE(far.alignment.head<2>().isApprox(Eigen::Vector2d(0.6, 0.05) - nominal, 1e-12));
  EXPECT_GT(far.alignment.x(), 0.3);
  const KickPlan nan = k.planner.plan({{NAN, 0.0}, {1.0, 0.0}, KickFoot::Auto});
  EXPECT_FALSE(nan.ok);
  const KickPlan same = k.planner.plan({{0.2, 0.0}, {0.2, 0.01}, KickFoot::Auto});
  EXPECT_FALSE(same.ok);
}

TEST(KickPlanner, AVeryLongKickIsClippedAndSaysHowFarItGoes) {
  Kick k;
  const Eigen::Vector2d ball = k.planner.nominalBall(Side::Left, {1, 0});
  const KickPlan p = k.planner.plan({ball, ball + Eigen::Vector2d(30.0, 0.0), KickFoot::Left});
  ASSERT_TRUE(p.ok) << p.refusal;
  EXPECT_TRUE(p.clipped);
  EXPECT_LT(p.reachable, 30.0);
  EXPECT_LE(p.footSpeed, k.params.maxFootSpeed + 1e-12);
}

TEST(KickEngine, KeepsTheCentreOfMassOverTheStandingFootAndPassesTheContactKnot) {
  Kick k;
  KickEngine engine(k.model, k.params, test::naoStandPose());
  const Eigen::Vector2d ball = engine.planner().nominalBall(Side::Left, {1, 0});
  const KickPlan plan = engine.plan({ball, ball + Eigen::Vector2d(2.0, 0.0), KickFoot::Auto});
  ASSERT_TRUE(engine.start(plan));
  const KickStance& stance = engine.planner().stance();
  const double dt = 0.012;
  int cycles = 0;
  bool passedContact = false;
  JointAngles previous = test::naoStandPose();
  while (engine.active() && cycles < 1000) {
    const KickPhase phase = engine.phase();
    const JointAngles q = engine.cycle(dt);
    ++cycles;
    // No joint jumps further than its speed limit allows in a cycle.
    for (int j = joint::LHipYawPitch; j <= joint::RAnkleRoll; ++j) {
      const auto i = static_cast<std::size_t>(j);
      EXPECT_LE(std::abs(q[i] - previous[i]), k.model.maxSpeed[i] * dt * 1.05) << j << " at " << cycles;
      EXPECT_GE(q[i], k.model.lower[i] - 1e-9);
      EXPECT_LE(q[i], k.model.upper[i] + 1e-9);
    }
    previous = q;
    if (phase == KickPhase::Kick) {
      // The standing (right) foot stays where it stood, and the centre of mass over its sole.
      const Eigen::Isometry3d torsoInGround = [&] {
        const Eigen::Isometry3d ankle = linkPose(k.model, q, k.model.leg(Side::Right).links[5]);
        return stance.ankleAtStand(Side::Right) * ankle.inverse();
      }();
      const Eigen::Vector3d com = torsoInGround * centreOfMass(k.model, q);
      EXPECT_LT((com.head<2>() - stance.balancePoint(Side::Right)).norm(), 0.003) << cycles;
    }
    passedContact = passedContact || engine.struck();
  }
  EXPECT_TRUE(passedContact);
  EXPECT_FALSE(engine.active());
  EXPECT_NEAR(cycles * dt, plan.trajectory.end, 2 * dt);  // the first cycle plays t = 0
  // Back in the stand.
  const JointAngles end = engine.cycle(dt);
  for (int j = 0; j < joint::Count; ++j)
    EXPECT_NEAR(end[static_cast<std::size_t>(j)], test::naoStandPose()[static_cast<std::size_t>(j)], 0.02)
        << j;
}

TEST(KickPlanner, AnAngledKickIsAlignedForAndMadeWithTheInwardFoot) {
  Kick k;
  const Eigen::Vector2d left45(std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_EQ(k.planner.preferredFoot({0.2, 0.05}, left45), Side::Right);
  EXPECT_EQ(k.planner.preferredFoot({0.2, -0.05}, {left45.x(), -left45.y()}), Side::Left);
  EXPECT_EQ(k.planner.preferredFoot({0.2, 0.05}, {1.0, 0.1}),
            Side::Left);  // nearly straight: the ball's side
  const Eigen::Vector2d ball = k.planner.nominalBall(Side::Right, left45);
  const KickPlan p = k.planner.plan({ball, ball + 2.0 * left45, KickFoot::Auto});
  ASSERT_TRUE(p.ok) << p.refusal;
  EXPECT_EQ(p.foot, Side::Right);
  EXPECT_TRUE(p.contact.inner);
  EXPECT_LT(p.contactTilt, 0.06);  // the inward strike keeps the foot level
  // Out of reach: the alignment is toward the inward foot's spot.
  const KickPlan far = k.planner.plan({{0.7, 0.0}, Eigen::Vector2d(0.7, 0.0) + 2.0 * left45, KickFoot::Auto});
  ASSERT_FALSE(far.ok);
  EXPECT_EQ(far.foot, Side::Right);
  EXPECT_TRUE(far.alignment.head<2>().isApprox(Eigen::Vector2d(0.7, 0.0) - ball, 1e-12));
}
