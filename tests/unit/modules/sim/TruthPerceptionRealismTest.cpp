// The realistic truth-perception features (occlusion, misses with distance, the per-frame tilt
// error, false percepts, confidences) and the promise that the defaults keep today's percepts.

#include "framework/Hash.h"
#include "framework/ValueTraits.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/TruthPercepts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace splkit {
namespace {

FieldDescription realismField() {
  return fieldFromConfig(
      Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml").root()["field"]);
}

// A robot standing upright at (x, y, yaw), head straight, with a ball at `ball` (field frame).
TruthView realismView(double x, double y, double yaw, const Eigen::Vector2d& ball) {
  TruthView v;
  Eigen::Isometry3d robot = Eigen::Isometry3d::Identity();
  robot.translation() = Eigen::Vector3d(x, y, 0.0);
  robot.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  v.torsoToField = robot * vision::torsoToRobot(0.32);
  for (auto c : {vision::Camera::Top, vision::Camera::Bottom})
    v.cameraToField[static_cast<std::size_t>(c)] =
        robot * vision::standingCamera(c, 640, 480).cameraToGround();
  v.balls.push_back(Eigen::Vector3d(ball.x(), ball.y(), 0.05));
  return v;
}

TruthRobot robotAt(double x, double y) {
  TruthRobot r;
  r.torsoToField.translation() = Eigen::Vector3d(x, y, 0.32);
  r.jersey = vision::JerseyColour::Red;
  return r;
}

// Numbers rounded to 1e-9 (so that the digest does not hang on the last bit of a libm call), in the
// order the percepts' visit() lists them.
void hashRounded(Hasher& h, const nlohmann::json& j) {
  if (j.is_number()) {
    h.u64(static_cast<std::uint64_t>(std::llround(j.get<double>() * 1e9)));
  } else if (j.is_boolean()) {
    h.u64(j.get<bool>() ? 1 : 0);
  } else if (j.is_array() || j.is_object()) {
    h.u64(j.size());
    for (const auto& e : j)
      hashRounded(h, e);
  }
}

// 40 frames over four views (robots in some), both cameras, one generator: every draw counts.
std::uint64_t perceptsDigest(const TruthPerceptionParameters& params, std::uint64_t seed) {
  const TruthPerceiver perceiver(realismField(), params);
  std::vector<TruthView> views = {
      realismView(-1.0, 0.0, 0.0, {0.5, 0.0}), realismView(2.5, 1.075, 0.0, {4.0, 1.075}),
      realismView(0.0, -2.0, 1.2, {1.0, 0.5}), realismView(-3.0, 2.0, -0.6, {-1.0, 1.0})};
  views[0].robots = {robotAt(0.0, 0.3), robotAt(1.5, -0.5)};
  views[2].robots = {robotAt(0.5, 0.0)};
  Random random(seed);
  Hasher h;
  for (int frame = 0; frame < 40; ++frame) {
    const TruthView& view = views[static_cast<std::size_t>(frame) % views.size()];
    for (auto c : {vision::Camera::Top, vision::Camera::Bottom})
      hashRounded(h, valueToJson(perceiver.perceive(c, view, random)));
  }
  return h.digest();
}

// Recorded from the truth perception as it was before occlusion, misses with distance, tilt, false
// percepts and confidences existed (commit aa8bb14): the defaults must keep those percepts.
TEST(TruthPerception, DefaultsReproduceThePerceptsOfBeforeTheRealisticFeatures) {
  TruthPerceptionParameters p;
  EXPECT_EQ(perceptsDigest(p, 17), 4112944645373997062ULL);
  p.dropout = 0.3;
  EXPECT_EQ(perceptsDigest(p, 18), 14485813957789421261ULL);
}

}  // namespace
}  // namespace splkit
