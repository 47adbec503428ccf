#include "modules/sim/TruthPercepts.h"

#include "modules/sim/TruthSight.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace splkit {

namespace {

// The part [lo, hi] of the segment from a to b (camera frame) that lies in front of the camera, inside
// the image and nearer than maxDistance on the ground; nothing if none. Every image bound is a plane
// through the camera centre, so each is a linear condition on the segment's parameter.
std::optional<std::pair<double, double>> clipToView(const vision::CameraIntrinsics& k,
                                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                    const Eigen::Vector2d& aGround,
                                                    const Eigen::Vector2d& bGround,
                                                    const Eigen::Vector2d& cameraGround, double maxDistance) {
  double lo = 0.0, hi = 1.0;
  // f(p) >= 0 for p on the segment: f(a) + t (f(b) - f(a)) >= 0.
  auto keep = [&](double fa, double fb) {
    if (fa < 0 && fb < 0) {
      lo = 1, hi = 0;
      return;
    }
    if (fa >= 0 && fb >= 0) return;
    const double t = fa / (fa - fb);
    if (fa < 0)
      lo = std::max(lo, t);
    else
      hi = std::min(hi, t);
  };
  const double nearPlane = 0.01;
  keep(a.x() - nearPlane, b.x() - nearPlane);
  // u = cx - fx y / x in [0, W]; v = cy - fy z / x in [0, H] (x > 0).
  keep(k.cx * a.x() - k.fx * a.y(), k.cx * b.x() - k.fx * b.y());
  keep((k.width - k.cx) * a.x() + k.fx * a.y(), (k.width - k.cx) * b.x() + k.fx * b.y());
  keep(k.cy * a.x() - k.fy * a.z(), k.cy * b.x() - k.fy * b.z());
  keep((k.height - k.cy) * a.x() + k.fy * a.z(), (k.height - k.cy) * b.x() + k.fy * b.z());
  if (lo >= hi) return std::nullopt;
  // |p(t) - c|^2 <= r^2: a quadratic in t whose roots bound the kept interval.
  const Eigen::Vector2d d = bGround - aGround, m = aGround - cameraGround;
  const double qa = d.squaredNorm(), qb = 2 * m.dot(d), qc = m.squaredNorm() - maxDistance * maxDistance;
  const double disc = qb * qb - 4 * qa * qc;
  if (qa <= 0 || disc <= 0) return std::nullopt;
  const double s = std::sqrt(disc);
  lo = std::max(lo, (-qb - s) / (2 * qa));
  hi = std::min(hi, (-qb + s) / (2 * qa));
  if (lo >= hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

}  // namespace

Eigen::Isometry3d robotToField(const Eigen::Isometry3d& torsoToField) {
  const Eigen::Vector3d forward = torsoToField.linear().col(0);
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.translation() = Eigen::Vector3d(torsoToField.translation().x(), torsoToField.translation().y(), 0.0);
  r.linear() =
      Eigen::AngleAxisd(std::atan2(forward.y(), forward.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return r;
}

TruthPerceiver::TruthPerceiver(const FieldDescription& field, const TruthPerceptionParameters& params)
    : field_(field), params_(params) {
  for (std::size_t c = 0; c < 2; ++c) {
    if (params_.size(c)[0] <= 0 || params_.size(c)[1] <= 0 || params_.size(c)[0] % 2 != 0)
      throw std::invalid_argument("truth perception: image size " + std::to_string(params_.size(c)[0]) + "x" +
                                  std::to_string(params_.size(c)[1]) + " is not a camera size");
  }
  if (!(params_.sigma >= 0 && params_.sigmaPerMetre >= 0))
    throw std::invalid_argument("truth perception: noise sigmas are >= 0");
  if (!(params_.dropout >= 0 && params_.dropout <= 1))
    throw std::invalid_argument("truth perception: dropout is a probability (0..1)");
  if (!(params_.maxDistance > 0)) throw std::invalid_argument("truth perception: max distance is > 0");
  if (!(params_.maxMiss >= 0 && params_.maxMiss <= 1))
    throw std::invalid_argument("truth perception: max_miss is a probability (0..1)");
  if (!(params_.missPerMetre >= 0 && params_.tiltSigma >= 0 && params_.falseRate >= 0 &&
        params_.confidencePerMetre >= 0))
    throw std::invalid_argument(
        "truth perception: miss_per_metre, tilt_sigma, false_rate and confidence_per_metre are >= 0");
  if (!(params_.falseRate <= 20 && params_.tiltSigma <= 0.5))
    throw std::invalid_argument(
        "truth perception: false_rate is at most 20 a frame, tilt_sigma at most 0.5 rad");

  const double shortBar = std::max(2 * field.penaltyMarkSize, 0.3);
  for (const FieldLine& l : field.lines())
    if ((l.to - l.from).norm() > shortBar) lines_.push_back(l);
  // The field's own list of L/T/X (including the centre circle's crossings with the halfway line), marks
  // and posts, so that truth mode, the renderer and SimWorld agree on where everything is.
  for (const FieldIntersection& x : field.intersections())
    junctions_.push_back({x.type, x.point, Eigen::Vector2d(std::cos(x.direction), std::sin(x.direction))});
  penaltyMarks_ = field.penaltyMarks();
  posts_ = field.goalPosts();
}

vision::CameraModel TruthPerceiver::cameraModel(vision::Camera camera, const TruthView& view) const {
  const auto c = static_cast<std::size_t>(camera);
  const Eigen::Isometry3d fieldToRobot = robotToField(view.torsoToField).inverse();
  return vision::CameraModel(vision::cameraIntrinsics(params_.size(c)[0], params_.size(c)[1]),
                             fieldToRobot * view.cameraToField[c]);
}

vision::CameraPercepts TruthPerceiver::perceive(vision::Camera camera, const TruthView& view,
                                                Random& random) const {
  const vision::CameraModel model = cameraModel(camera, view);
  Sight sight{model,
              params_,
              random,
              robotToField(view.torsoToField).inverse(),
              model.cameraToGround().inverse(),
              model.position().head<2>()};
  if (params_.occlusion) {
    std::vector<Eigen::Vector2d> robots;
    for (const TruthRobot& r : view.robots)
      robots.push_back(sight.toRobot(r.torsoToField.translation().head<2>()).head<2>());
    sight.occluders.emplace(std::move(robots), model.position());
  }
  if (params_.tiltSigma > 0) {
    sight.tilted = true;
    sight.tilt.pitch = random.normal(0.0, params_.tiltSigma);
    sight.tilt.roll = random.normal(0.0, params_.tiltSigma);
  }
  vision::CameraPercepts out;
  out.camera = static_cast<std::uint8_t>(camera);
  recordView(out, model);
  seeBalls(sight, view, out);
  seeLines(sight, out);
  seeJunctions(sight, out);
  seeMarks(sight, out);
  seeGoalPosts(sight, out);
  seeRobots(sight, view, out);
  seeFalsePoints(sight, out);
  return out;
}

void TruthPerceiver::seeBalls(Sight& sight, const TruthView& view, vision::CameraPercepts& out) const {
  for (const Eigen::Vector3d& ball : view.balls) {
    const Eigen::Vector3d p = sight.toRobot(ball.head<2>(), ball.z());
    const auto px = sight.visible(p);
    if (!px || sight.hidden(p) || sight.missed(p.head<2>().norm())) continue;
    const Eigen::Vector2d noisy = sight.noisy(p.head<2>());
    const auto at = sight.placed(noisy, p.z());
    if (!at) continue;
    vision::BallPercept b;
    b.position = *at;
    b.covariance = sight.covariance(p.head<2>(), p.z());
    b.pixel = sight.pixelOf(noisy, p.z(), *px);
    b.radiusPx = sight.model.sphereRadiusPixels(noisy, field_.ball.radius);
    b.confidence = sight.confidenceAt(p.head<2>().norm());
    out.balls.push_back(b);
  }
}

void TruthPerceiver::seeLines(Sight& sight, vision::CameraPercepts& out) const {
  const vision::CameraModel& model = sight.model;
  for (const FieldLine& l : lines_) {
    const Eigen::Vector3d a = sight.toRobot(l.from), b = sight.toRobot(l.to);
    const auto part = clipToView(model.intrinsics(), sight.robotToCamera * a, sight.robotToCamera * b,
                                 a.head<2>(), b.head<2>(), sight.cameraGround, params_.maxDistance);
    if (!part) continue;
    const Eigen::Vector2d from = a.head<2>() + part->first * (b - a).head<2>();
    const Eigen::Vector2d to = a.head<2>() + part->second * (b - a).head<2>();
    if (!sight.occluders) {
      seeLinePart(sight, from, to, out);
      continue;
    }
    // Split where robots hide it: each visible piece is a line of its own, as the detector sees it.
    for (const auto& [t0, t1] : sight.occluders->visibleParts(from, to))
      seeLinePart(sight, from + t0 * (to - from), from + t1 * (to - from), out);
  }
}

void TruthPerceiver::seeLinePart(Sight& sight, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                 vision::CameraPercepts& out) const {
  const vision::CameraModel& model = sight.model;
  if ((to - from).norm() < params_.minLineLength) return;
  if (params_.falseRate > 0) sight.linesInView.emplace_back(from, to);
  // Its distance is that of its nearest point to the robot: a line that starts at the feet is seen.
  const Eigen::Vector2d along = to - from;
  const double t = std::clamp(-from.dot(along) / std::max(along.squaredNorm(), 1e-12), 0.0, 1.0);
  const double distance = (from + t * along).norm();
  if (sight.missed(distance)) return;
  const Eigen::Vector2d noisyFrom = sight.noisy(from), noisyTo = sight.noisy(to);
  const auto atFrom = sight.placed(noisyFrom), atTo = sight.placed(noisyTo);
  if (!atFrom || !atTo) return;
  vision::LinePercept lp;
  lp.from = *atFrom;
  lp.to = *atTo;
  // The clipped ends lie on the image border (or the near plane): project the true ends if noise
  // moved one behind the camera.
  const auto pf = model.pointToPixel(Eigen::Vector3d(from.x(), from.y(), 0.0));
  const auto pt = model.pointToPixel(Eigen::Vector3d(to.x(), to.y(), 0.0));
  lp.pixelFrom = sight.pixelOf(noisyFrom, 0.0, pf.value_or(Eigen::Vector2d::Zero()));
  lp.pixelTo = sight.pixelOf(noisyTo, 0.0, pt.value_or(Eigen::Vector2d::Zero()));
  lp.confidence = sight.confidenceAt(distance);
  out.lines.push_back(lp);
}

void TruthPerceiver::seeJunctions(Sight& sight, vision::CameraPercepts& out) const {
  for (const Junction& j : junctions_) {
    const Eigen::Vector3d p = sight.toRobot(j.position);
    const auto px = sight.visible(p);
    if (!px || sight.hidden(p) || sight.missed(p.head<2>().norm())) continue;
    const Eigen::Vector2d noisy = sight.noisy(p.head<2>());
    const auto at = sight.placed(noisy);
    if (!at) continue;
    vision::IntersectionPercept ip;
    ip.type = j.type;
    ip.position = *at;
    ip.covariance = sight.covariance(p.head<2>());
    ip.pixel = sight.pixelOf(noisy, 0.0, *px);
    const Eigen::Vector3d dir =
        sight.fieldToRobot.linear() * Eigen::Vector3d(j.direction.x(), j.direction.y(), 0.0);
    ip.direction = std::atan2(dir.y(), dir.x());
    // Through a tilted camera the junction's arms turn with the ground under them.
    if (sight.tilted) {
      if (const auto ahead = sight.placed(noisy + 0.1 * dir.head<2>()))
        ip.direction = std::atan2((*ahead - *at).y(), (*ahead - *at).x());
    }
    ip.confidence = sight.confidenceAt(p.head<2>().norm());
    out.intersections.push_back(ip);
  }
}

// The centre circle's centre and the penalty marks, as points.
void TruthPerceiver::seeMarks(Sight& sight, vision::CameraPercepts& out) const {
  auto point = [&](const Eigen::Vector2d& field, std::vector<vision::PointPercept>& into) {
    const Eigen::Vector3d p = sight.toRobot(field);
    const auto px = sight.visible(p);
    if (!px || sight.hidden(p) || sight.missed(p.head<2>().norm())) return;
    const Eigen::Vector2d noisy = sight.noisy(p.head<2>());
    const auto at = sight.placed(noisy);
    if (!at) return;
    vision::PointPercept pp;
    pp.position = *at;
    pp.covariance = sight.covariance(p.head<2>());
    pp.pixel = sight.pixelOf(noisy, 0.0, *px);
    pp.confidence = sight.confidenceAt(p.head<2>().norm());
    into.push_back(pp);
  };
  point(field_.centreCircleCentre(), out.centreCircle);
  for (const Eigen::Vector2d& m : penaltyMarks_)
    point(m, out.penaltyMarks);
}

// A post is found by its foot (as vision does), so a robot in front of the foot hides it.
void TruthPerceiver::seeGoalPosts(Sight& sight, vision::CameraPercepts& out) const {
  const vision::CameraIntrinsics& k = sight.model.intrinsics();
  for (const Eigen::Vector2d& post : posts_) {
    const Eigen::Vector3d p = sight.toRobot(post);
    const auto px = sight.visible(p);
    if (!px || sight.hidden(p) || sight.missed(p.head<2>().norm())) continue;
    const Eigen::Vector2d noisy = sight.noisy(p.head<2>());
    const auto at = sight.placed(noisy);
    if (!at) continue;
    vision::GoalPostPercept gp;
    gp.position = *at;
    gp.covariance = sight.covariance(p.head<2>());
    gp.pixelBase = sight.pixelOf(noisy, 0.0, *px);
    const auto top = sight.model.pointToPixel(sight.toRobot(post, field_.goal.height));
    gp.pixelTop = top ? *top : Eigen::Vector2d(px->x(), 0.0);
    gp.pixelTop.y() = std::max(gp.pixelTop.y(), 0.0);
    const double depth = (sight.robotToCamera * p).x();
    gp.widthPx = depth > 0 ? k.fx * field_.goal.postDiameter / depth : 0.0;
    gp.confidence = sight.confidenceAt(p.head<2>().norm());
    out.goalPosts.push_back(gp);
  }
}

namespace {

// The box of a standing NAO (0.57 m tall, 0.27 m wide) at p facing the camera, clipped to the image.
Eigen::Vector4d robotBox(const vision::CameraModel& model, const Eigen::Vector3d& p,
                         const Eigen::Vector2d& cameraGround) {
  const vision::CameraIntrinsics& k = model.intrinsics();
  const Eigen::Vector2d toward = (p.head<2>() - cameraGround).normalized();
  const Eigen::Vector2d side(-toward.y(), toward.x());
  double u0 = k.width, v0 = k.height, u1 = 0, v1 = 0;
  for (double z : {0.0, 0.57}) {
    for (double s : {-0.135, 0.135}) {
      const Eigen::Vector2d g = p.head<2>() + s * side;
      if (const auto c = model.pointToPixel(Eigen::Vector3d(g.x(), g.y(), z))) {
        u0 = std::min(u0, c->x()), u1 = std::max(u1, c->x());
        v0 = std::min(v0, c->y()), v1 = std::max(v1, c->y());
      }
    }
  }
  u0 = std::clamp(u0, 0.0, double(k.width)), u1 = std::clamp(u1, 0.0, double(k.width));
  v0 = std::clamp(v0, 0.0, double(k.height)), v1 = std::clamp(v1, 0.0, double(k.height));
  return Eigen::Vector4d(u0, v0, std::max(0.0, u1 - u0), std::max(0.0, v1 - v0));
}

}  // namespace

void TruthPerceiver::seeRobots(Sight& sight, const TruthView& view, vision::CameraPercepts& out) const {
  for (std::size_t i = 0; i < view.robots.size(); ++i) {
    const TruthRobot& r = view.robots[i];
    const Eigen::Vector2d foot = r.torsoToField.translation().head<2>();
    const Eigen::Vector3d p = sight.toRobot(foot);
    const auto px = sight.visible(p);
    if (!px || sight.hidden(p, static_cast<int>(i)) || sight.missed(p.head<2>().norm())) continue;
    const Eigen::Vector2d noisy = sight.noisy(p.head<2>());
    const auto at = sight.placed(noisy);
    if (!at) continue;
    vision::RobotPercept rp;
    rp.position = *at;
    rp.covariance = sight.covariance(p.head<2>());
    rp.pixelFoot = sight.pixelOf(noisy, 0.0, *px);
    rp.box = robotBox(sight.model, p, sight.cameraGround);
    rp.jersey = r.jersey;
    rp.confidence = sight.confidenceAt(p.head<2>().norm());
    out.robots.push_back(rp);
  }
}

}  // namespace splkit
