#pragma once

// What a camera at a pose would see of the field, for the localisation tests: the landmarks within a
// wedge in front of the robot, in the robot frame, with seeded noise. A stand-in for the simulator's
// truth perception that needs neither the simulator nor a renderer.

#include <cmath>

#include "field/FieldDescription.h"
#include "framework/Random.h"
#include "perception/localisation/Pose2.h"
#include "perception/vision/Percepts.h"

namespace splkit::localisation::testing {

struct View {
  double range = 5.0;      // m
  double halfAngle = 0.9;  // rad: a head turning over the top camera's 61 degrees
  double sigma = 0.03;     // m
};

inline bool visible(const Pose2& pose, const Eigen::Vector2d& p, const View& v) {
  const Eigen::Vector2d r = pose.toLocal(p);
  return r.norm() < v.range && r.norm() > 0.2 && std::abs(std::atan2(r.y(), r.x())) < v.halfAngle;
}

inline Eigen::Vector2d noisy(const Eigen::Vector2d& p, Random& rng, double sigma) {
  return p + Eigen::Vector2d(rng.normal(0, sigma), rng.normal(0, sigma));
}

inline void addLines(vision::CameraPercepts& f, const FieldDescription& field, const Pose2& pose,
                     const View& v, Random& rng) {
  for (const FieldLine& l : field.lines()) {
    if ((l.to - l.from).norm() <= std::max(2 * field.penaltyMarkSize, 0.3)) continue;
    int first = -1, last = -1;
    for (int i = 0; i <= 60; ++i) {
      if (!visible(pose, l.from + (l.to - l.from) * (i / 60.0), v)) continue;
      if (first < 0) first = i;
      last = i;
    }
    if (first < 0 || last - first < 5) continue;
    vision::LinePercept lp;
    lp.from = noisy(pose.toLocal(l.from + (l.to - l.from) * (first / 60.0)), rng, v.sigma);
    lp.to = noisy(pose.toLocal(l.from + (l.to - l.from) * (last / 60.0)), rng, v.sigma);
    lp.confidence = 1;
    f.lines.push_back(lp);
  }
}

inline vision::PointPercept point(const Eigen::Vector2d& inRobot, const Eigen::Matrix2d& cov) {
  vision::PointPercept p;
  p.position = inRobot;
  p.covariance = cov;
  p.confidence = 1;
  return p;
}

inline vision::CameraPercepts perceive(const FieldDescription& field, const Pose2& pose, Random& rng,
                                       std::int64_t time, const View& v = {}) {
  vision::CameraPercepts f;
  f.time = time;
  const Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * v.sigma * v.sigma;
  for (const FieldIntersection& i : field.intersections()) {
    if (!visible(pose, i.point, v)) continue;
    vision::IntersectionPercept p;
    p.type = i.type;
    p.position = noisy(pose.toLocal(i.point), rng, v.sigma);
    p.direction = wrapAngle(i.direction - pose.theta + rng.normal(0, 0.05));
    p.covariance = cov;
    p.confidence = 1;
    f.intersections.push_back(p);
  }
  for (const Eigen::Vector2d& m : field.penaltyMarks()) {
    if (!visible(pose, m, v)) continue;
    f.penaltyMarks.push_back(point(noisy(pose.toLocal(m), rng, v.sigma), cov));
  }
  for (const Eigen::Vector2d& g : field.goalPosts()) {
    if (!visible(pose, g, v)) continue;
    vision::GoalPostPercept p;
    p.position = noisy(pose.toLocal(g), rng, v.sigma);
    p.covariance = cov;
    p.confidence = 1;
    f.goalPosts.push_back(p);
  }
  if (visible(pose, field.centreCircleCentre(), v))
    f.centreCircle.push_back(point(noisy(pose.toLocal(field.centreCircleCentre()), rng, v.sigma), cov));
  addLines(f, field, pose, v, rng);
  return f;
}

}  // namespace splkit::localisation::testing
