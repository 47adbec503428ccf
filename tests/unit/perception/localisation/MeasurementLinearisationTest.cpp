#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "perception/localisation/MeasurementModel.h"

namespace splkit::localisation {
namespace {

constexpr double kLinearPi = 3.14159265358979323846;

Observation linearPointObservation(ObservationKind kind, Eigen::Vector2d z) {
  Observation o;
  o.kind = kind;
  o.a = o.b = z;
  o.covariance = 0.01 * 0.01 * Eigen::Matrix2d::Identity();
  return o;
}

struct MeasurementLinearise : ::testing::Test {
  FieldDescription field;
  FieldLandmarks landmarks{field};
  MeasurementModel model{landmarks, MeasurementParameters{}};

  // An observation set as seen from `truth` with small errors: a line, a T, the circle with its line.
  ObservationSet seenFrom(const Pose2& truth) const {
    ObservationSet set;
    Observation line;
    line.kind = ObservationKind::Line;
    line.a = truth.toLocal({0.05, -1.5});
    line.b = truth.toLocal({-0.02, 1.5});
    set.items.push_back(line);
    for (const FieldIntersection& x : landmarks.intersections) {
      if (x.type != IntersectionType::T || std::abs(x.point.x()) > 1e-9 || x.point.y() < 0) continue;
      Observation t = linearPointObservation(ObservationKind::Intersection,
                                             truth.toLocal(x.point) + Eigen::Vector2d(0.04, 0.01));
      t.type = x.type;
      t.hasDirection = true;
      t.direction = wrapAngle(x.direction - truth.theta - 0.05);
      set.items.push_back(t);
    }
    Observation circle = linearPointObservation(ObservationKind::CentreCircle, truth.toLocal({0.03, -0.02}));
    circle.hasDirection = true;
    circle.direction = wrapAngle(kLinearPi / 2 - truth.theta + 0.04 + kLinearPi);  // the line, reversed
    set.items.push_back(circle);
    return set;
  }
};

TEST_F(MeasurementLinearise, JacobiansMatchFiniteDifferences) {
  const Pose2 truth{-1.0, 0.6, 0.5};
  const ObservationSet set = seenFrom(truth);
  const Eigen::Matrix3d none = Eigen::Matrix3d::Zero();
  const std::vector<LinearMeasurement> at = model.linearise(truth, none, set);
  ASSERT_EQ(at.size(), 3u);
  EXPECT_EQ(at[0].residual.size(), 2);
  EXPECT_EQ(at[1].residual.size(), 3);
  EXPECT_EQ(at[2].residual.size(), 3);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step(k) = h;
    const std::vector<LinearMeasurement> plus =
        model.linearise(Pose2::from(truth.vector() + step), none, set);
    const std::vector<LinearMeasurement> minus =
        model.linearise(Pose2::from(truth.vector() - step), none, set);
    ASSERT_EQ(plus.size(), 3u);
    ASSERT_EQ(minus.size(), 3u);
    for (std::size_t m = 0; m < at.size(); ++m) {
      // residual = z - h(pose), so dh/dpose = -d(residual)/dpose.
      const Eigen::VectorXd numeric = -(plus[m].residual - minus[m].residual) / (2 * h);
      EXPECT_LT((numeric - at[m].jacobian.col(k)).norm(), 1e-6) << "measurement " << m << " column " << k;
    }
  }
}

TEST_F(MeasurementLinearise, ResidualsAndNoiseAgreeWithTheLikelihood) {
  const Pose2 truth{-1.0, 0.6, 0.5};
  const ObservationSet set = seenFrom(truth);
  const std::vector<LinearMeasurement> at = model.linearise(truth, Eigen::Matrix3d::Zero(), set);
  ASSERT_EQ(at.size(), set.items.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double m2 = at[i].residual.dot(at[i].noise.inverse() * at[i].residual);
    EXPECT_NEAR(m2, model.associate(truth, set.items[i]).mahalanobis2, 1e-9) << i;
    EXPECT_TRUE(at[i].noise.isApprox(at[i].noise.transpose()));
  }
  // The circle's direction residual is taken modulo pi: 0.04, not 0.04 - pi.
  EXPECT_NEAR(at[2].residual(2), 0.04, 1e-9);
  EXPECT_NEAR(at[1].residual(2), -0.05, 1e-9);
}

TEST_F(MeasurementLinearise, TheGateWidensWithThePoseCovariance) {
  const Pose2 truth{-3.0, -1.0, 0.2};
  const Pose2 believed{-2.6, -1.0, 0.2};  // 0.4 m off: a mark seen from the truth falls outside the gate
  ObservationSet set;
  set.items.push_back(
      linearPointObservation(ObservationKind::PenaltyMark, truth.toLocal(landmarks.penaltyMarks[0])));
  EXPECT_TRUE(model.linearise(believed, Eigen::Matrix3d::Zero(), set).empty());
  EXPECT_EQ(model.associate(believed, set.items[0]).landmark, -1);
  const Eigen::Matrix3d wide = Eigen::Vector3d(0.25, 0.25, 0.05).asDiagonal();
  const std::vector<LinearMeasurement> out = model.linearise(believed, wide, set);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].jacobian.rows(), 2);
  EXPECT_EQ(out[0].jacobian.cols(), 3);
}

TEST_F(MeasurementLinearise, NonFinitePosesGiveNothing) {
  const ObservationSet set = seenFrom({-1, 0.6, 0.5});
  EXPECT_TRUE(model.linearise({std::nan(""), 0, 0}, Eigen::Matrix3d::Zero(), set).empty());
  Eigen::Matrix3d bad = Eigen::Matrix3d::Zero();
  bad(0, 0) = std::nan("");
  EXPECT_TRUE(model.linearise({-1, 0.6, 0.5}, bad, set).empty());
}

}  // namespace
}  // namespace splkit::localisation
