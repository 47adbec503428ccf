#include "perception/vision/FieldFeatures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

using visiontest::toRobot;
using Vec2 = Eigen::Vector2d;

struct Result {
  visiontest::Frame frame;
  CameraPercepts out;
  BirdsEyeView bev;
  FieldColour colour;
};

Result look(const Eigen::Vector3d& pose, double headYaw = 0.0, RenderScene scene = {},
            const ImagingSettings& imaging = {}) {
  CameraRenderer renderer(visiontest::standardField());
  if (!scene.field) scene.field = &visiontest::standardField();
  visiontest::View v;
  v.robot = pose;
  v.headYaw = headYaw;
  Result r;
  r.frame = visiontest::render(renderer, scene, v, imaging);
  r.colour = estimateFieldColour(r.frame.view(), r.frame.robotCamera, {});
  const FieldFeatureDetector det;
  if (r.colour.valid) {
    r.out.fieldBoundary = det.detectBoundary(r.frame.view(), r.frame.robotCamera, r.colour);
    det.detect(r.frame.view(), r.frame.robotCamera, r.colour, r.out.fieldBoundary, r.out, &r.bev);
  }
  return r;
}

double pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// The detected line lying on the truth line (robot frame) with both ends, if any.
const LinePercept* lineOn(const CameraPercepts& out, const Vec2& a, const Vec2& b, double tol) {
  for (const LinePercept& l : out.lines) {
    if (pointToSegment(l.from, a, b) < tol && pointToSegment(l.to, a, b) < tol &&
        (l.to - l.from).norm() > 0.3) {
      return &l;
    }
  }
  return nullptr;
}

const IntersectionPercept* intersectionNear(const CameraPercepts& out, const Vec2& p, double tol) {
  const IntersectionPercept* best = nullptr;
  for (const IntersectionPercept& x : out.intersections) {
    if ((x.position - p).norm() < tol && (!best || (x.position - p).norm() < (best->position - p).norm()))
      best = &x;
  }
  return best;
}

TEST(FieldFeatureDetector, SeesTheHalfwayLineAndTheCentreCircle) {
  const Eigen::Vector3d pose(-2.0, 0.0, 0.0);
  const Result r = look(pose);
  ASSERT_TRUE(r.colour.valid);
  // The halfway line runs across the view 2 m ahead.
  const LinePercept* halfway = lineOn(r.out, toRobot(pose, {0, -3}), toRobot(pose, {0, 3}), 0.1);
  ASSERT_NE(halfway, nullptr);
  EXPECT_NEAR(halfway->from.x(), 2.0, 0.1);
  EXPECT_NEAR(halfway->to.x(), 2.0, 0.1);
  EXPECT_GT(std::abs(halfway->to.y() - halfway->from.y()), 1.5);
  // Its pixels are where the camera sees its ground points.
  const auto px = r.frame.robotCamera.pointToPixel({halfway->from.x(), halfway->from.y(), 0});
  ASSERT_TRUE(px);
  EXPECT_NEAR((*px - halfway->pixelFrom).norm(), 0.0, 1.0);
  // The circle's centre is the field's centre, and the circle's arcs are not reported as lines.
  ASSERT_EQ(r.out.centreCircle.size(), 1u);
  EXPECT_LT((r.out.centreCircle[0].position - Vec2(2.0, 0.0)).norm(), 0.15);
  EXPECT_GT(r.out.centreCircle[0].confidence, 0.0);
  for (const LinePercept& l : r.out.lines) {
    const double rf = (l.from - Vec2(2, 0)).norm(), rt = (l.to - Vec2(2, 0)).norm();
    EXPECT_FALSE(std::abs(rf - 0.725) < 0.1 && std::abs(rt - 0.725) < 0.1) << "arc as a line";
  }
  // The circle crosses the halfway line in two X.
  for (const double side : {-1.0, 1.0}) {
    const IntersectionPercept* x = intersectionNear(r.out, {2.0, side * 0.725}, 0.25);
    ASSERT_NE(x, nullptr) << side;
    EXPECT_EQ(x->type, IntersectionType::X);
  }
}

TEST(FieldFeatureDetector, ClassifiesAFieldCornerAsL) {
  const Vec2 corner(4.475, 2.975);
  const Eigen::Vector3d pose(3.0, 1.5, std::atan2(corner.y() - 1.5, corner.x() - 3.0));
  const Result r = look(pose);
  const Vec2 c = toRobot(pose, corner);
  const IntersectionPercept* x = intersectionNear(r.out, c, 0.3);
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->type, IntersectionType::L);
  // The bisector points into the field, away from the corner.
  const Vec2 inward = toRobot(pose, corner + Vec2(-1, -1)) - c;
  EXPECT_GT(std::cos(x->direction - std::atan2(inward.y(), inward.x())), std::cos(0.3));
  EXPECT_GT(x->covariance.determinant(), 0.0);
  EXPECT_NEAR(
      (r.frame.robotCamera.pointToPixel({x->position.x(), x->position.y(), 0}).value() - x->pixel).norm(),
      0.0, 1e-6);
}

TEST(FieldFeatureDetector, ClassifiesThePenaltyAreaMeetingTheGoalLineAsT) {
  const Vec2 t(4.475, 1.975);
  const Eigen::Vector3d pose(3.0, 1.2, std::atan2(t.y() - 1.2, t.x() - 3.0));
  const Result r = look(pose);
  const IntersectionPercept* x = intersectionNear(r.out, toRobot(pose, t), 0.3);
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->type, IntersectionType::T);
  // The stem is the penalty area's side line, running back into the field (-x on the field).
  const Vec2 stem = toRobot(pose, t + Vec2(-1, 0)) - toRobot(pose, t);
  EXPECT_GT(std::cos(x->direction - std::atan2(stem.y(), stem.x())), std::cos(0.3));
}

TEST(FieldFeatureDetector, FindsThePenaltyMark) {
  const Eigen::Vector3d pose(1.5, 0.0, 0.0);
  const Result r = look(pose);
  const Vec2 mark = toRobot(pose, {3.2, 0.0});
  ASSERT_FALSE(r.out.penaltyMarks.empty());
  double best = 1e9;
  for (const PointPercept& m : r.out.penaltyMarks)
    best = std::min(best, (m.position - mark).norm());
  EXPECT_LT(best, 0.1);
  // Nothing else on this part of the field looks like a mark.
  EXPECT_EQ(r.out.penaltyMarks.size(), 1u);
}

TEST(FieldFeatureDetector, FindsGoalPostsAndNoLinesOnThem) {
  const Eigen::Vector3d pose(2.5, 0.0, 0.0);
  const Result r = look(pose);
  ASSERT_EQ(r.out.goalPosts.size(), 2u);
  for (const double side : {-1.0, 1.0}) {
    const Vec2 truth = toRobot(pose, {4.55, side * 0.8});
    double best = 1e9;
    for (const GoalPostPercept& p : r.out.goalPosts)
      best = std::min(best, (p.position - truth).norm());
    EXPECT_LT(best, 0.1 * truth.norm()) << side;
  }
  for (const GoalPostPercept& p : r.out.goalPosts) {
    EXPECT_GT(p.widthPx, 5.0);
    EXPECT_LT(p.pixelTop.y(), p.pixelBase.y());
  }
  // The goal line is seen; nothing is reported beyond it (the net lies there).
  EXPECT_NE(lineOn(r.out, toRobot(pose, {4.475, -3}), toRobot(pose, {4.475, 3}), 0.1), nullptr);
  for (const LinePercept& l : r.out.lines) {
    EXPECT_LT(std::max(l.from.x(), l.to.x()), 4.475 - 2.5 + 0.12);
  }
}

TEST(FieldFeatureDetector, PostsAndLinesSurviveDarkCastAndBlurredImages) {
  // A dark exposure (the posts' shaded side is dim), warm and cool light (white is cream or bluish)
  // and a soft lens (thin far lines lose contrast and gain mixed edge pixels).
  ImagingSettings dark, warm, cool, blurred;
  dark.exposure = 0.4;
  warm.colourTemperature = 3000;
  cool.colourTemperature = 8000;
  blurred.blur = 1;
  for (const ImagingSettings* im : {&dark, &warm, &cool, &blurred}) {
    SCOPED_TRACE(testing::Message() << "exposure " << im->exposure << " K " << im->colourTemperature
                                    << " blur " << im->blur);
    const Eigen::Vector3d pose(2.5, 0.0, 0.0);
    const Result r = look(pose, 0.0, {}, *im);
    ASSERT_TRUE(r.colour.valid);
    EXPECT_EQ(r.out.goalPosts.size(), 2u);
    EXPECT_NE(lineOn(r.out, toRobot(pose, {4.475, -3}), toRobot(pose, {4.475, 3}), 0.1), nullptr);
    // The halfway line 2 m ahead.
    const Eigen::Vector3d far(-2.0, 0.0, 0.0);
    const Result f = look(far, 0.0, {}, *im);
    EXPECT_NE(lineOn(f.out, toRobot(far, {0, -3}), toRobot(far, {0, 3}), 0.1), nullptr);
  }
}

TEST(FieldFeatureDetector, BoundaryFollowsTheCarpetEdge) {
  const Eigen::Vector3d pose(-2.0, 0.0, 0.0);
  const Result r = look(pose, 0.5);
  ASSERT_GE(r.out.fieldBoundary.points.size(), 2u);
  EXPECT_EQ(r.out.fieldBoundary.points.front().x(), 0.0);
  EXPECT_EQ(r.out.fieldBoundary.points.back().x(), 640.0);
  // The carpet's far corner region, to the left of the goal: the boundary is where it projects.
  for (const double y : {2.0, 3.0}) {
    const auto px = r.frame.fieldCamera.pointToPixel({5.2, y, 0.0});
    ASSERT_TRUE(px && r.frame.fieldCamera.inImage(*px)) << y;
    EXPECT_NEAR(r.out.fieldBoundary.vAt(px->x()), px->y(), 4.0) << y;
  }
}

TEST(FieldFeatureDetector, ARobotOnTheFieldMakesNoLines) {
  // A robot standing 1.5 m ahead between the halfway line and the penalty area, where no lines are.
  const Eigen::Vector3d pose(0.6, 1.0, 0.0);
  RenderScene scene;
  RenderRobot other;
  other.torsoToField = visiontest::robotToField({2.1, 1.0, M_PI});
  other.torsoToField.translation().z() = other.torsoHeight;
  scene.robots.push_back(other);
  const Result r = look(pose, 0.0, scene);
  for (const LinePercept& l : r.out.lines) {
    // Its legs would be streaks pointing away from the camera, starting at its feet.
    const double bearingFrom = std::atan2(l.from.y(), l.from.x()), bearingTo = std::atan2(l.to.y(), l.to.x());
    const bool onRobot = std::abs(bearingFrom) < 0.12 && std::abs(bearingTo) < 0.12 && l.from.x() > 1.3;
    EXPECT_FALSE(onRobot) << l.from.transpose() << " - " << l.to.transpose();
  }
  for (const IntersectionPercept& x : r.out.intersections)
    EXPECT_GT((x.position - Vec2(1.5, 0)).norm(), 0.5);
}

TEST(FieldFeatureDetector, BirdsEyeViewMapsTheGround) {
  const Result r = look({-2.0, 0.0, 0.0});
  ASSERT_FALSE(r.bev.classes.empty());
  EXPECT_EQ(r.bev.white.size(), r.bev.classes.size());
  const Vec2 g(2.0, 0.5);
  const Vec2 c = r.bev.toCell(g);
  EXPECT_LT((r.bev.toGround(c.x(), c.y()) - g).norm(), 1e-9);
  // The halfway line 2 m ahead is white in the view, the grass beside it green.
  const Vec2 onLine = r.bev.toCell({2.0, 0.3}), beside = r.bev.toCell({2.3, 0.3});
  EXPECT_EQ(r.bev.classes.at<std::uint8_t>(static_cast<int>(onLine.y()), static_cast<int>(onLine.x())), 2);
  EXPECT_EQ(r.bev.classes.at<std::uint8_t>(static_cast<int>(beside.y()), static_cast<int>(beside.x())), 1);
}

TEST(FieldFeatureDetector, BadInputIsHandled) {
  const FieldFeatureDetector det;
  const CameraModel cam = standingCamera(Camera::Top, 640, 480);
  FieldColour colour;
  EXPECT_THROW(det.detectBoundary(YuyvView(), cam, colour), ImageError);
  CameraPercepts out;
  EXPECT_THROW(det.detect(YuyvView(), cam, colour, {}, out), ImageError);
  std::vector<std::uint8_t> small(320 * 240 * 2, 128);
  EXPECT_THROW(det.detect(YuyvView(small.data(), 320, 240), cam, colour, {}, out), ImageError);
  // No field colour: nothing found, no error.
  std::vector<std::uint8_t> grey(640 * 480 * 2, 128);
  EXPECT_TRUE(det.detectBoundary(YuyvView(grey.data(), 640, 480), cam, colour).points.empty());
  det.detect(YuyvView(grey.data(), 640, 480), cam, colour, {}, out);
  EXPECT_TRUE(out.lines.empty() && out.intersections.empty() && out.goalPosts.empty());
  FieldFeatureParameters p;
  p.birdsEyeCell = 0.0;
  EXPECT_THROW(FieldFeatureDetector{p}, std::invalid_argument);
}

}  // namespace
}  // namespace splkit::vision
