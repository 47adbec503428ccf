// `splkit bench vision`: scripted camera frames with ground truth, rendered by the simulator's camera
// renderer and run through the vision pipeline. Ball frames at 0.3-6 m (fully visible, partly hidden by
// a robot, cut by the image border), frames without a ball looking at lines, penalty marks, goals and
// robots, all under a sweep of noise and lighting. Figures as the issue names them; timings on one core
// against a baseline measured in the same run (OpenCV's own YUYV-to-BGR conversion of the same frame).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "framework/Random.h"
#include "modules/app/bench/Benchmarks.h"
#include "modules/assembly/RobotModels.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/CameraRenderer.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/VisionPipeline.h"

namespace splkit {

namespace {

using SteadyClock = std::chrono::steady_clock;
using vision::Camera;
using vision::CameraModel;

struct Setting {
  const char* name;
  ImagingSettings imaging;
};

std::vector<Setting> settings() {
  std::vector<Setting> s;
  const auto add = [&](const char* name, double exposure, double kelvin, double noise, double blur) {
    ImagingSettings i;
    i.exposure = exposure;
    i.colourTemperature = kelvin;
    i.noiseSigma = noise;
    i.blur = blur;
    s.push_back({name, i});
  };
  add("nominal", 1.0, 5000, 2, 0);
  add("noisiest", 1.0, 5000, 8, 0);
  add("darkest", 0.4, 5000, 3, 0);
  add("bright", 1.8, 5000, 2, 0);
  add("warm_3000K", 1.0, 3000, 2, 0);
  add("cool_8000K", 1.0, 8000, 2, 0);
  add("blurred", 1.0, 5000, 2, 1);
  return s;
}

enum class Kind { BallVisible, BallOccluded, BallBorder, Field };

struct Other {
  Eigen::Vector2d position;
  double heading;
  vision::JerseyColour jersey;
};

struct Scripted {
  Kind kind = Kind::Field;
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();  // x, y, heading
  Camera camera = Camera::Top;
  double headYaw = 0, headPitch = 0;
  std::optional<Eigen::Vector2d> ball;  // field frame
  double ballDistance = 0;
  std::vector<Other> others;
};

Eigen::Isometry3d robotToField(const Eigen::Vector3d& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.x(), pose.y(), 0.0);
  t.linear() = Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

Eigen::Vector2d toField(const Eigen::Vector3d& pose, const Eigen::Vector2d& p) {
  return (robotToField(pose) * Eigen::Vector3d(p.x(), p.y(), 0.0)).head<2>();
}

Eigen::Vector2d toRobot(const Eigen::Vector3d& pose, const Eigen::Vector2d& p) {
  return (robotToField(pose).inverse() * Eigen::Vector3d(p.x(), p.y(), 0.0)).head<2>();
}

CameraModel robotCamera(const Scripted& f, int w, int h) {
  return vision::standingCamera(f.camera, w, h, f.headYaw, f.headPitch);
}

// FACTS 1 head pitch limits, narrowing linearly with yaw.
std::pair<double, double> pitchLimits(double yaw) {
  const double k = std::min(1.0, std::abs(yaw) / 2.0857);
  return {-0.672 + k * (0.672 - 0.449), 0.5149 - k * (0.5149 - 0.330)};
}

// The head pitch that puts a field point at image row `v` (searched over the allowed range).
double pitchFor(const Scripted& f, const Eigen::Vector3d& robotPoint, double v, int w, int h) {
  const auto [lo, hi] = pitchLimits(f.headYaw);
  double best = 0, bestErr = 1e9;
  for (int i = 0; i <= 80; ++i) {
    Scripted g = f;
    g.headPitch = lo + (hi - lo) * i / 80.0;
    const auto px = robotCamera(g, w, h).pointToPixel(robotPoint);
    if (px && std::abs(px->y() - v) < bestErr) bestErr = std::abs(px->y() - v), best = g.headPitch;
  }
  return best;
}

// A standing NAO as seen for visibility tests: a vertical cylinder of 0.15 m radius, 0.58 m tall.
constexpr double kRobotRadius = 0.15, kRobotHeight = 0.58;

// The pixel box of a robot standing at a robot-frame point; nothing if any part is behind the camera.
std::optional<cv::Rect2d> robotBox(const CameraModel& cam, const Eigen::Vector2d& p) {
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  const Eigen::Vector2d side = Eigen::Vector2d(-p.y(), p.x()).normalized() * kRobotRadius;
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(p + side), Eigen::Vector2d(p - side)}) {
    for (double z : {0.0, kRobotHeight}) {
      const auto px = cam.pointToPixel({q.x(), q.y(), z});
      if (!px) return std::nullopt;
      u0 = std::min(u0, px->x()), u1 = std::max(u1, px->x()), v0 = std::min(v0, px->y()),
      v1 = std::max(v1, px->y());
    }
  }
  return cv::Rect2d(u0, v0, u1 - u0, v1 - v0);
}

struct Generator {
  const FieldDescription& field;
  Random random;
  int w = 640, h = 480;

  vision::JerseyColour jersey() {
    static const vision::JerseyColour colours[] = {vision::JerseyColour::Blue, vision::JerseyColour::Red,
                                                   vision::JerseyColour::Yellow, vision::JerseyColour::Black};
    return colours[random.next() % 4];
  }

  Eigen::Vector3d pose(double margin) {
    return {random.uniform(-field.length / 2 + margin, field.length / 2 - margin),
            random.uniform(-field.width / 2 + margin, field.width / 2 - margin),
            random.uniform(-std::numbers::pi, std::numbers::pi)};
  }

  // Robots around the view that stay clear of the sight line to `keepClear` (robot frame) when given.
  void addOthers(Scripted& f, int count, const std::optional<Eigen::Vector2d>& keepClear) {
    for (int tries = 0; static_cast<int>(f.others.size()) < count && tries < 50; ++tries) {
      const double d = random.uniform(0.8, 5.0), b = f.headYaw + random.uniform(-0.5, 0.5);
      const Eigen::Vector2d rel(d * std::cos(b), d * std::sin(b));
      const Eigen::Vector2d world = toField(f.robot, rel);
      if (std::abs(world.x()) > field.length / 2 + 0.5 || std::abs(world.y()) > field.width / 2 + 0.5)
        continue;
      bool clear = true;
      if (keepClear) {
        // Clear of the ball by 0.5 m and of the sight line by 2.5 robot radii (angularly) when nearer.
        const double ang = std::abs(std::remainder(
            std::atan2(rel.y(), rel.x()) - std::atan2(keepClear->y(), keepClear->x()), 2 * std::numbers::pi));
        clear = (rel - *keepClear).norm() > 0.5 &&
                (rel.norm() > keepClear->norm() + 0.5 || ang > std::atan2(2.5 * kRobotRadius, rel.norm()));
      }
      for (const Other& o : f.others)
        clear &= (o.position - world).norm() > 0.6;
      if (clear) f.others.push_back({world, random.uniform(-std::numbers::pi, std::numbers::pi), jersey()});
    }
  }

  std::optional<Scripted> ballFrame(Kind kind, double d) {
    Scripted f;
    f.kind = kind;
    f.ballDistance = d;
    f.robot = pose(0.3);
    f.camera = d < 0.5 ? Camera::Bottom : Camera::Top;
    f.headYaw = random.uniform(-0.6, 0.6);
    const double bearing = f.headYaw + random.uniform(-0.3, 0.3);
    const Eigen::Vector2d rel(d * std::cos(bearing), d * std::sin(bearing));
    const Eigen::Vector2d ball = toField(f.robot, rel);
    if (std::abs(ball.x()) > field.length / 2 - 0.1 || std::abs(ball.y()) > field.width / 2 - 0.1) return {};
    f.ball = ball;
    const double r = field.ball.radius;
    const Eigen::Vector3d centre(rel.x(), rel.y(), r);
    f.headPitch = pitchFor(f, centre, random.uniform(0.35, 0.75) * h, w, h);
    const CameraModel cam = robotCamera(f, w, h);
    const auto px = cam.pointToPixel(centre);
    if (!px) return {};
    const double radius = cam.sphereRadiusPixels(rel, r);
    if (kind == Kind::BallBorder) {
      // Turn the head until the ball's centre sits within 0.6 radii of the left or right border.
      const double target = random.uniform() < 0.5 ? random.uniform(-0.6, 0.6) * radius
                                                   : w + random.uniform(-0.6, 0.6) * radius;
      double bestYaw = f.headYaw, bestErr = 1e9;
      for (int i = -400; i <= 400; ++i) {
        Scripted g = f;
        g.headYaw = f.headYaw + i * 0.002;
        const auto q = robotCamera(g, w, h).pointToPixel(centre);
        if (q && std::abs(q->x() - target) < bestErr)
          bestErr = std::abs(q->x() - target), bestYaw = g.headYaw;
      }
      if (bestErr > 1.0 || std::abs(bestYaw) > 2.0) return {};
      f.headYaw = bestYaw;
      addOthers(f, static_cast<int>(random.next() % 3), rel);
      return f;
    }
    if (!cam.inImage(*px, radius + 2)) return {};
    if (kind == Kind::BallOccluded) {
      // A robot halfway along the sight line, shifted sideways so that its outline crosses the ball.
      const double frac = random.uniform(0.4, 0.6);
      const Eigen::Vector2d across = Eigen::Vector2d(-rel.y(), rel.x()).normalized();
      const double shift = (random.uniform() < 0.5 ? -1 : 1) * (0.11 + random.uniform(-0.03, 0.03));
      f.others.push_back({toField(f.robot, frac * rel + shift * across),
                          random.uniform(-std::numbers::pi, std::numbers::pi), jersey()});
      return f;
    }
    addOthers(f, static_cast<int>(random.next() % 3), rel);
    return f;
  }

  Scripted fieldFrame(bool withRobots) {
    Scripted f;
    f.kind = Kind::Field;
    const double pick = random.uniform();
    if (pick < 0.3) {
      // Looking at a penalty mark from 1-3 m.
      const Eigen::Vector2d mark = field.penaltyMarks()[random.next() % 2];
      const double d = random.uniform(1.0, 3.0), a = random.uniform(-std::numbers::pi, std::numbers::pi);
      const Eigen::Vector2d at = mark + d * Eigen::Vector2d(std::cos(a), std::sin(a));
      f.robot = {std::clamp(at.x(), -4.4, 4.4), std::clamp(at.y(), -2.9, 2.9), 0};
      const Eigen::Vector2d to = mark - f.robot.head<2>();
      f.robot.z() = std::atan2(to.y(), to.x()) + random.uniform(-0.3, 0.3);
    } else if (pick < 0.5) {
      // Facing a goal from 1.5-5 m.
      const double side = random.uniform() < 0.5 ? -1 : 1;
      f.robot = {side * random.uniform(-0.5, 3.0), random.uniform(-2.0, 2.0), 0};
      const Eigen::Vector2d to = Eigen::Vector2d(side * field.length / 2, 0) - f.robot.head<2>();
      f.robot.z() = std::atan2(to.y(), to.x()) + random.uniform(-0.4, 0.4);
    } else {
      f.robot = pose(0.2);
    }
    f.camera = random.uniform() < 0.8 ? Camera::Top : Camera::Bottom;
    f.headYaw = random.uniform(-0.8, 0.8);
    const auto [lo, hi] = pitchLimits(f.headYaw);
    f.headPitch = f.camera == Camera::Top ? random.uniform(std::max(lo, -0.1), std::min(hi, 0.45))
                                          : random.uniform(std::max(lo, -0.3), std::min(hi, 0.3));
    if (withRobots) addOthers(f, 1 + static_cast<int>(random.next() % 3), std::nullopt);
    return f;
  }
};

RenderScene sceneOf(const Scripted& f, const FieldDescription& field) {
  RenderScene s;
  s.field = &field;
  if (f.ball) {
    RenderBall b;
    b.radius = field.ball.radius;
    b.centre = Eigen::Vector3d(f.ball->x(), f.ball->y(), b.radius);
    // Any orientation: the print turns with the ball.
    b.orientation =
        Eigen::AngleAxisd(f.ball->x() * 7.0 + f.ball->y() * 3.0, Eigen::Vector3d(1, 2, 3).normalized())
            .toRotationMatrix();
    s.balls.push_back(b);
  }
  for (const Other& o : f.others) {
    RenderRobot r;
    r.torsoToField.translation() = Eigen::Vector3d(o.position.x(), o.position.y(), r.torsoHeight);
    r.torsoToField.linear() = Eigen::AngleAxisd(o.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    r.jersey = o.jersey;
    s.robots.push_back(r);
  }
  return s;
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

struct Counts {
  long n = 0, hit = 0;
  void add(bool ok) { ++n, hit += ok ? 1 : 0; }
  double rate() const { return n ? static_cast<double>(hit) / n : std::nan(""); }
};

struct Mean {
  double sum = 0;
  long n = 0;
  void add(double v) { sum += v, ++n; }
  double value() const { return n ? sum / n : std::nan(""); }
};

struct Evaluation {
  std::vector<Counts> ballByDistance;  // per scripted distance
  std::vector<Mean> errorByDistance;
  Counts occluded, border, falseBallFrames, wrongBall;
  Counts linePrecision, lineRecall, intersectionType, intersectionRecall, postRecall, postPrecision;
  Counts robotRecall, jersey;
  std::vector<double> renderMs640, visionMs640, baselineMs640;
  std::vector<double> renderMs640Alone, renderMs640Robots;  // frames without / with other robots
};

const std::vector<double> kDistances = {0.3, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0};

// Whether a field point is within 5 m of the robot and in the image, margin pixels inside its border.
bool inView(const Scripted& f, const CameraModel& cam, const Eigen::Vector2d& fieldPoint, double margin) {
  const int w = cam.intrinsics().width, h = cam.intrinsics().height;
  const Eigen::Vector2d rel = toRobot(f.robot, fieldPoint);
  if (rel.norm() > 5.0) return false;
  const auto px = cam.pointToPixel({rel.x(), rel.y(), 0.0});
  return px && px->x() >= margin && px->y() >= margin && px->x() < w - margin && px->y() < h - margin;
}

// A frame with a ball: found, where, wrong detections.
void scoreBall(const Scripted& f, const vision::CameraPercepts& p, Evaluation& e) {
  const Eigen::Vector2d truth = toRobot(f.robot, *f.ball);
  const double d = truth.norm();
  double best = 1e9;
  for (const auto& b : p.balls)
    best = std::min(best, (b.position - truth).norm());
  const bool found = best <= std::max(0.15, 0.1 * d);
  for (const auto& b : p.balls)
    e.wrongBall.add((b.position - truth).norm() > std::max(0.3, 0.2 * d));
  if (f.kind == Kind::BallVisible) {
    const std::size_t i = static_cast<std::size_t>(
        std::find(kDistances.begin(), kDistances.end(), f.ballDistance) - kDistances.begin());
    e.ballByDistance[i].add(found);
    if (found) e.errorByDistance[i].add(best);
  } else if (f.kind == Kind::BallOccluded) {
    e.occluded.add(found);
  } else {
    e.border.add(found);
  }
}

// Robots: those fully in view within 4 m, not hidden behind another.
void scoreRobots(const Scripted& f, const CameraModel& cam, const vision::CameraPercepts& p, Evaluation& e) {
  for (std::size_t i = 0; i < f.others.size(); ++i) {
    const Eigen::Vector2d rel = toRobot(f.robot, f.others[i].position);
    const auto box = robotBox(cam, rel);
    if (!box || rel.norm() > 4.0 || box->x < 0 || box->y < 0 || box->br().x > cam.intrinsics().width ||
        box->br().y > cam.intrinsics().height) {
      continue;
    }
    bool hidden = false;
    for (std::size_t j = 0; j < f.others.size(); ++j) {
      const Eigen::Vector2d o = toRobot(f.robot, f.others[j].position);
      const auto ob = robotBox(cam, o);
      if (j != i && ob && o.norm() < rel.norm() && (*ob & *box).area() > 0) hidden = true;
    }
    if (hidden) continue;
    const vision::RobotPercept* match = nullptr;
    for (const auto& rp : p.robots) {
      if ((rp.position - rel).norm() <= 0.3 + 0.1 * rel.norm()) match = &rp;
    }
    e.robotRecall.add(match != nullptr);
    if (match) e.jersey.add(match->jersey == f.others[i].jersey);
  }
}

// Lines: precision over detections, recall over truth lines with > 0.5 m visible within 5 m.
void scoreLines(const Scripted& f, const CameraModel& cam, const vision::CameraPercepts& p,
                const FieldDescription& field, Evaluation& e) {
  const auto lines = field.lines();
  const double circleR = field.centreCircleRadius();
  const auto tolerance = [&](const Eigen::Vector2d& fieldPoint) {
    return std::max(0.1, 0.05 * (fieldPoint - f.robot.head<2>()).norm());
  };
  std::vector<bool> matched(lines.size(), false);
  for (const auto& l : p.lines) {
    const Eigen::Vector2d a = toField(f.robot, l.from), b = toField(f.robot, l.to);
    bool ok = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const Eigen::Vector2d dt = (lines[i].to - lines[i].from).normalized(), dd = (b - a).normalized();
      if (distanceToSegment(a, lines[i].from, lines[i].to) <= tolerance(a) &&
          distanceToSegment(b, lines[i].from, lines[i].to) <= tolerance(b) &&
          std::abs(dt.dot(dd)) >= std::cos(10.0 * std::numbers::pi / 180)) {
        ok = true;
        matched[i] = true;
      }
    }
    // A straight piece of the centre circle lies on paint too.
    ok |= std::abs(a.norm() - circleR) <= tolerance(a) && std::abs(b.norm() - circleR) <= tolerance(b);
    e.linePrecision.add(ok);
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double length = (lines[i].to - lines[i].from).norm();
    if (length < 0.5) continue;
    int seen = 0;
    const int steps = static_cast<int>(length / 0.02);
    for (int k = 0; k <= steps; ++k) {
      seen +=
          inView(f, cam, lines[i].from + (lines[i].to - lines[i].from) * (static_cast<double>(k) / steps), 3)
              ? 1
              : 0;
    }
    if (seen * 0.02 > 0.5) e.lineRecall.add(matched[i]);
  }
}

// Intersections: type accuracy over detections near a true one; recall over those visible within 4 m.
void scoreIntersections(const Scripted& f, const CameraModel& cam, const vision::CameraPercepts& p,
                        const FieldDescription& field, Evaluation& e) {
  const auto truthX = field.intersections();
  std::vector<bool> xSeen(truthX.size(), false);
  for (const auto& x : p.intersections) {
    const Eigen::Vector2d at = toField(f.robot, x.position);
    std::size_t best = truthX.size();
    double bestD = 1e9;
    for (std::size_t i = 0; i < truthX.size(); ++i) {
      const double d = (truthX[i].point - at).norm();
      if (d < bestD) bestD = d, best = i;
    }
    if (best < truthX.size() && bestD <= 0.3 + 0.05 * (at - f.robot.head<2>()).norm()) {
      e.intersectionType.add(x.type == truthX[best].type);
      xSeen[best] = true;
    }
  }
  for (std::size_t i = 0; i < truthX.size(); ++i) {
    if (inView(f, cam, truthX[i].point, 20) && (truthX[i].point - f.robot.head<2>()).norm() <= 4.0) {
      e.intersectionRecall.add(xSeen[i]);
    }
  }
}

// Goal posts whose foot is in view within 5 m.
void scorePosts(const Scripted& f, const CameraModel& cam, const vision::CameraPercepts& p,
                const FieldDescription& field, Evaluation& e) {
  const auto posts = field.goalPosts();
  for (const auto& g : p.goalPosts) {
    const Eigen::Vector2d at = toField(f.robot, g.position);
    bool ok = false;
    for (const auto& q : posts)
      ok |= (q - at).norm() <= 0.25 + 0.1 * (q - f.robot.head<2>()).norm();
    e.postPrecision.add(ok);
  }
  for (const auto& q : posts) {
    if (!inView(f, cam, q, 10)) continue;
    bool ok = false;
    for (const auto& g : p.goalPosts) {
      ok |= (toField(f.robot, g.position) - q).norm() <= 0.25 + 0.1 * (q - f.robot.head<2>()).norm();
    }
    e.postRecall.add(ok);
  }
}

// Scores one frame's percepts against its script.
void score(const Scripted& f, const CameraModel& cam, const vision::CameraPercepts& p,
           const FieldDescription& field, Evaluation& e) {
  if (f.ball) return scoreBall(f, p, e);
  e.falseBallFrames.add(!p.balls.empty());
  scoreRobots(f, cam, p, e);
  if (!f.others.empty()) return;  // field features are scored on frames without robots in the way
  scoreLines(f, cam, p, field, e);
  scoreIntersections(f, cam, p, field, e);
  scorePosts(f, cam, p, field, e);
}

double ms(SteadyClock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

nlohmann::json figures(const Evaluation& e) {
  Counts r3, r5;
  for (std::size_t i = 0; i < kDistances.size(); ++i) {
    if (kDistances[i] <= 3.0) r3.n += e.ballByDistance[i].n, r3.hit += e.ballByDistance[i].hit;
    if (kDistances[i] <= 5.0) r5.n += e.ballByDistance[i].n, r5.hit += e.ballByDistance[i].hit;
  }
  const auto errAt = [&](double d) {
    const auto it = std::find(kDistances.begin(), kDistances.end(), d);
    return e.errorByDistance[static_cast<std::size_t>(it - kDistances.begin())].value();
  };
  nlohmann::json byDistance = nlohmann::json::object();
  for (std::size_t i = 0; i < kDistances.size(); ++i) {
    char key[16];
    std::snprintf(key, sizeof key, "%.1f", kDistances[i]);
    byDistance[key] = {{"frames", e.ballByDistance[i].n},
                       {"recall", e.ballByDistance[i].rate()},
                       {"error_m", e.errorByDistance[i].value()}};
  }
  return {{"ball_recall_3m", r3.rate()},
          {"ball_recall_5m", r5.rate()},
          {"ball_false_positive_rate", e.falseBallFrames.rate()},
          {"ball_error_1m_m", errAt(1.0)},
          {"ball_error_2m_m", errAt(2.0)},
          {"ball_error_4m_m", errAt(4.0)},
          {"ball_recall_occluded", e.occluded.rate()},
          {"ball_recall_border", e.border.rate()},
          {"ball_wrong_detection_rate", e.wrongBall.rate()},
          {"ball_by_distance", byDistance},
          {"line_precision", e.linePrecision.rate()},
          {"line_recall", e.lineRecall.rate()},
          {"intersection_type_accuracy", e.intersectionType.rate()},
          {"intersection_recall_4m", e.intersectionRecall.rate()},
          {"goal_post_recall", e.postRecall.rate()},
          {"goal_post_precision", e.postPrecision.rate()},
          {"robot_recall_4m", e.robotRecall.rate()},
          {"robot_jersey_accuracy", e.jersey.rate()},
          {"frames",
           {{"ball_visible", r5.n},
            {"no_ball", e.falseBallFrames.n},
            {"lines_truth", e.lineRecall.n},
            {"lines_detected", e.linePrecision.n},
            {"intersections_matched", e.intersectionType.n},
            {"posts_truth", e.postRecall.n},
            {"robots_truth", e.robotRecall.n}}}};
}

// What every phase renders and evaluates: the field, its renderer, the scripted frames at w x h, and
// the image buffers reused from frame to frame.
struct VisionBench {
  const FieldDescription& field;
  const CameraRenderer& renderer;
  std::vector<Scripted> script;
  int w = 0, h = 0;
  std::vector<std::uint8_t> yuyv;
  cv::Mat bgr;
  std::shared_ptr<const vision::BallClassifier> classifier;  // config/vision/ball_classifier.txt
};

// One script for every setting, so that the settings differ only in imaging.
std::vector<Scripted> makeScript(const BenchOptions& options, const FieldDescription& field, int w, int h) {
  const int perDistance = options.quick ? 4 : 40;
  const int perSpecial = options.quick ? 4 : 30;
  const int fieldFrames = options.quick ? 100 : 1000;
  Generator gen{field, Random(20261215), w, h};
  std::vector<Scripted> script;
  for (double d : kDistances) {
    for (int k = 0; k < perDistance;) {
      if (auto f = gen.ballFrame(Kind::BallVisible, d)) script.push_back(*f), ++k;
    }
  }
  for (Kind kind : {Kind::BallOccluded, Kind::BallBorder}) {
    for (double d : {1.0, 2.0, 3.0}) {
      for (int k = 0; k < perSpecial;) {
        if (auto f = gen.ballFrame(kind, d)) script.push_back(*f), ++k;
      }
    }
  }
  for (int k = 0; k < fieldFrames; ++k)
    script.push_back(gen.fieldFrame(k % 2 == 1));
  return script;
}

std::vector<Setting> chosenSettings(const BenchOptions& options) {
  std::vector<Setting> chosen;
  for (const Setting& s : settings()) {
    if (options.settings.empty() ||
        std::find(options.settings.begin(), options.settings.end(), s.name) != options.settings.end()) {
      chosen.push_back(s);
    }
  }
  if (chosen.empty()) throw std::invalid_argument("bench vision: --settings names none of the settings");
  return chosen;
}

// Every scripted frame rendered in one setting and run through the vision pipeline, scored and timed.
Evaluation evaluate(VisionBench& b, const Setting& setting) {
  const FieldDescription& field = b.field;
  const CameraRenderer& renderer = b.renderer;
  const std::vector<Scripted>& script = b.script;
  const int w = b.w, h = b.h;
  std::vector<std::uint8_t>& yuyv = b.yuyv;
  cv::Mat& bgr = b.bgr;
  Evaluation e;
  e.ballByDistance.resize(kDistances.size());
  e.errorByDistance.resize(kDistances.size());
  vision::VisionParameters params;
  params.trackBall = false;  // independent scenes: every frame a full detection
  vision::VisionPipeline pipeline(params, b.classifier);
  for (std::size_t i = 0; i < script.size(); ++i) {
    const Scripted& f = script[i];
    const CameraModel cam = robotCamera(f, w, h);
    const CameraModel fieldCam(cam.intrinsics(), robotToField(f.robot) * cam.cameraToGround());
    ImagingSettings imaging = setting.imaging;
    imaging.seed = 1000 + i;
    const RenderScene scene = sceneOf(f, field);
    const auto t0 = SteadyClock::now();
    renderer.render(scene, fieldCam, imaging, yuyv);
    const auto t1 = SteadyClock::now();
    pipeline.reset();
    vision::CameraPercepts p = pipeline.process(vision::YuyvView(yuyv.data(), w, h), cam);
    const auto t2 = SteadyClock::now();
    if (f.camera == Camera::Top) {
      e.renderMs640.push_back(ms(t1 - t0));
      (f.others.empty() ? e.renderMs640Alone : e.renderMs640Robots).push_back(ms(t1 - t0));
      e.visionMs640.push_back(ms(t2 - t1));
      if (setting.name == std::string("nominal") && i % 4 == 0) {
        const cv::Mat src(h, w, CV_8UC2, yuyv.data());
        const auto b0 = SteadyClock::now();
        cv::cvtColor(src, bgr, cv::COLOR_YUV2BGR_YUYV);
        e.baselineMs640.push_back(ms(SteadyClock::now() - b0));
      }
    }
    score(f, cam, p, field, e);
  }
  return e;
}

// A setting's figures, with its row of the table.
nlohmann::json settingFigures(const Setting& setting, const Evaluation& e) {
  nlohmann::json fig = figures(e);
  fig["render_ms_640"] = percentile(e.renderMs640, 0.5);
  fig["render_ms_640_without_robots"] = percentile(e.renderMs640Alone, 0.5);
  fig["render_ms_640_with_robots"] = percentile(e.renderMs640Robots, 0.5);
  fig["vision_ms_640"] = percentile(e.visionMs640, 0.5);
  fig["vision_ms_640_p95"] = percentile(e.visionMs640, 0.95);
  std::printf("  %-12s %7.3f %7.3f %8.4f %7.3f %7.3f %7.3f %6.2f %6.2f %6.2f %6.2f %6.2f %9.2f %9.2f\n",
              setting.name, fig["ball_recall_3m"].get<double>(), fig["ball_recall_5m"].get<double>(),
              fig["ball_false_positive_rate"].get<double>(), fig["ball_error_1m_m"].get<double>(),
              fig["ball_error_2m_m"].get<double>(), fig["ball_error_4m_m"].get<double>(),
              fig["line_precision"].get<double>(), fig["line_recall"].get<double>(),
              fig["intersection_type_accuracy"].get<double>(), fig["goal_post_recall"].get<double>(),
              fig["robot_recall_4m"].get<double>(), fig["render_ms_640"].get<double>(),
              fig["vision_ms_640"].get<double>());
  return fig;
}

// 320x240: the same scenes at the bottom camera's usual size (timings only; the ball figures at 640 above).
void bench320(VisionBench& b, nlohmann::json& out) {
  const FieldDescription& field = b.field;
  const std::vector<Scripted>& script = b.script;
  std::vector<std::uint8_t>& yuyv = b.yuyv;
  vision::VisionParameters params;
  params.trackBall = false;
  vision::VisionPipeline pipeline(params, b.classifier);
  std::vector<double> visionMs, renderMs;
  for (std::size_t i = 0; i < script.size(); i += 2) {
    const Scripted& f = script[i];
    const CameraModel cam = robotCamera(f, 320, 240);
    const CameraModel fieldCam(cam.intrinsics(), robotToField(f.robot) * cam.cameraToGround());
    const auto t0 = SteadyClock::now();
    b.renderer.render(sceneOf(f, field), fieldCam, ImagingSettings{}, yuyv);
    const auto t1 = SteadyClock::now();
    pipeline.reset();
    (void)pipeline.process(vision::YuyvView(yuyv.data(), 320, 240), cam);
    const auto t2 = SteadyClock::now();
    renderMs.push_back(ms(t1 - t0));
    visionMs.push_back(ms(t2 - t1));
  }
  out["render_ms_320"] = percentile(renderMs, 0.5);
  out["vision_ms_320"] = percentile(visionMs, 0.5);
}

// One fixed frame rendered many times: a robot at (-2, 0) looking along the field over the ball at the
// centre mark with two robots and the far goal in view (the scripted frames above vary far more).
void benchTypicalFrame(const BenchOptions& options, VisionBench& b, nlohmann::json& out) {
  const FieldDescription& field = b.field;
  const int w = b.w, h = b.h;
  std::vector<std::uint8_t>& yuyv = b.yuyv;
  Scripted f;
  f.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  f.ball = Eigen::Vector2d(0.0, 0.0);
  f.others = {{{1.0, 0.8}, std::numbers::pi, vision::JerseyColour::Red},
              {{2.5, -1.0}, std::numbers::pi, vision::JerseyColour::Blue}};
  const CameraModel cam = robotCamera(f, w, h);
  const CameraModel fieldCam(cam.intrinsics(), robotToField(f.robot) * cam.cameraToGround());
  const RenderScene scene = sceneOf(f, field);
  std::vector<double> renderMs, visionMs;
  vision::VisionPipeline pipeline({}, b.classifier);
  for (int k = 0; k < (options.quick ? 20 : 200); ++k) {
    ImagingSettings imaging;
    imaging.seed = static_cast<std::uint64_t>(k);
    const auto t0 = SteadyClock::now();
    b.renderer.render(scene, fieldCam, imaging, yuyv);
    const auto t1 = SteadyClock::now();
    (void)pipeline.process(vision::YuyvView(yuyv.data(), w, h), cam);
    const auto t2 = SteadyClock::now();
    renderMs.push_back(ms(t1 - t0));
    visionMs.push_back(ms(t2 - t1));
  }
  out["render_ms_640_typical_frame"] = percentile(renderMs, 0.5);
  out["vision_ms_640_typical_frame"] = percentile(visionMs, 0.5);
  std::printf("  one typical frame at 640x480, %zu times: render %.2f ms, vision %.2f ms (ball tracked)\n",
              renderMs.size(), percentile(renderMs, 0.5), percentile(visionMs, 0.5));
}

}  // namespace

nlohmann::json benchVision(const BenchOptions& options, const std::filesystem::path& configDir) {
  cv::setNumThreads(1);  // one core, as on the robot's perception thread
  const FieldDescription field =
      fieldFromConfig(Config::loadFile((configDir / "fields" / "spl2025.yaml").string()).root()["field"]);
  const CameraRenderer renderer(field);
  const int w = 640, h = 480;
  VisionBench b{field, renderer, makeScript(options, field, w, h), w, h, {}, {}, {}};
  b.classifier = std::make_shared<vision::BallClassifier>(
      loadBallClassifier((configDir / "vision" / "ball_classifier.txt").string()));
  const std::vector<Setting> chosen = chosenSettings(options);
  std::printf("vision benchmark: %zu scripted frames at %dx%d per setting, %zu settings, one core\n",
              b.script.size(), b.w, b.h, chosen.size());
  std::printf("  %-12s %7s %7s %8s %7s %7s %7s %6s %6s %6s %6s %6s %9s %9s\n", "setting", "rec3m", "rec5m",
              "fp", "err1m", "err2m", "err4m", "lineP", "lineR", "xType", "post", "robot", "render_ms",
              "vision_ms");
  nlohmann::json out;
  nlohmann::json robustness = nlohmann::json::object();
  for (const Setting& setting : chosen) {
    const Evaluation e = evaluate(b, setting);
    nlohmann::json fig = settingFigures(setting, e);
    if (setting.name == std::string("nominal") || &setting == &chosen.front()) {
      out.update(fig);
      const double base = e.baselineMs640.empty() ? std::nan("") : percentile(e.baselineMs640, 0.5);
      out["baseline_yuyv_to_bgr_ms_640"] = base;
      out["vision_to_baseline_ratio"] = fig["vision_ms_640"].get<double>() / base;
      out["render_to_baseline_ratio"] = fig["render_ms_640"].get<double>() / base;
    } else {
      robustness[setting.name] = fig;
    }
  }
  bench320(b, out);
  benchTypicalFrame(options, b, out);
  benchVisionReal(configDir, out);
  out["robustness"] = robustness;
  out["targets"] = {{"ball_recall_5m", ">= 0.99"},
                    {"ball_false_positive_rate", "<= 0.001"},
                    {"ball_error_2m_m", "<= 0.05"},
                    {"intersection_type_accuracy", ">= 0.90"},
                    {"render_ms_640", "<= 2"},
                    {"vision_ms_640", "<= 3"},
                    {"real_held_back_ball_recall", ">= 0.95"},
                    {"real_held_back_ball_precision", ">= 0.95"}};
  std::printf("  320x240: render %.2f ms, vision %.2f ms; baseline (OpenCV YUYV->BGR, 640x480) %.3f ms\n",
              out["render_ms_320"].get<double>(), out["vision_ms_320"].get<double>(),
              out["baseline_yuyv_to_bgr_ms_640"].get<double>());
  return out;
}

}  // namespace splkit
