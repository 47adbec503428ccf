// The false detections of truth perception (TruthPerceiver::seeFalsePoints): what a detector reports
// that is not there. A camera image gets a Poisson number of them (mean false_rate). Most are points on
// the lines: a line's end cut off by a robot or the image border taken for a junction, a piece of line
// taken for a penalty mark. The rest are balls anywhere on the ground in view. Each is reported the way a
// true percept at its place would be (covariance, confidence, the frame's tilt error), because the
// detector cannot tell them apart; their positions carry no noise of their own.

#include <cmath>

#include "modules/sim/TruthPercepts.h"
#include "modules/sim/TruthSight.h"

namespace splkit {

namespace {

// Shares of the kinds of false points: junctions and marks near lines, then balls. The real pipeline's
// false balls are rare (docs/benchmarks.md#vision: at most 0.001 per frame in simulation), its line and
// post precision 0.91-0.94, so most of what it invents lies on the lines.
constexpr double kFalseJunctionShare = 0.4;
constexpr double kFalseMarkShare = 0.4;
// How far (m, one sigma) a false point lies off the line it is made from.
constexpr double kFalseOffLine = 0.1;

// Knuth's method: fine for the small means used here (false_rate is at most 20); at most 100.
int truthPoissonCount(Random& random, double mean) {
  const double limit = std::exp(-mean);
  double product = random.uniform();
  int k = 0;
  while (product > limit && k < 100) {
    product *= random.uniform();
    ++k;
  }
  return k;
}

}  // namespace

// A point in view at height z: near a line in view (when asked and there is one), else on a random
// pixel's ray. A few tries; nothing when all fall outside the view.
std::optional<Eigen::Vector3d> TruthPerceiver::falsePoint(Sight& sight, bool nearLine, double height) const {
  const vision::CameraIntrinsics& k = sight.model.intrinsics();
  for (int attempt = 0; attempt < 4; ++attempt) {
    Eigen::Vector2d ground;
    if (nearLine && !sight.linesInView.empty()) {
      const std::size_t n = sight.linesInView.size();
      const auto& [a, b] =
          sight.linesInView[std::min(n - 1, static_cast<std::size_t>(sight.random.uniform() * n))];
      const Eigen::Vector2d along = b - a;
      const Eigen::Vector2d across = Eigen::Vector2d(-along.y(), along.x()).normalized();
      const double t = sight.random.uniform();
      ground = a + t * along + sight.random.normal(0.0, kFalseOffLine) * across;
    } else {
      const double u = sight.random.uniform(0.0, k.width), v = sight.random.uniform(0.0, k.height);
      const auto g = sight.model.pixelToGround(Eigen::Vector2d(u, v), height, params_.maxDistance);
      if (!g) continue;
      ground = *g;
    }
    const Eigen::Vector3d p(ground.x(), ground.y(), height);
    if (sight.visible(p)) return p;
  }
  return std::nullopt;
}

void TruthPerceiver::seeFalsePoints(Sight& sight, vision::CameraPercepts& out) const {
  if (!(params_.falseRate > 0)) return;
  const int count = truthPoissonCount(sight.random, params_.falseRate);
  for (int i = 0; i < count; ++i) {
    const double kind = sight.random.uniform();
    const bool ball = kind >= kFalseJunctionShare + kFalseMarkShare;
    const double height = ball ? field_.ball.radius : 0.0;
    const auto p = falsePoint(sight, !ball, height);
    if (!p) continue;
    const Eigen::Vector2d ground = p->head<2>();
    const auto px = sight.visible(*p);
    const auto at = sight.placed(ground, height);
    if (!px || !at) continue;
    const Eigen::Matrix2d covariance = sight.covariance(ground, height);
    const double confidence = sight.confidenceAt(ground.norm());
    if (ball) {
      vision::BallPercept b;
      b.position = *at, b.covariance = covariance, b.pixel = *px, b.confidence = confidence;
      b.radiusPx = sight.model.sphereRadiusPixels(ground, field_.ball.radius);
      out.balls.push_back(b);
    } else if (kind < kFalseJunctionShare) {
      vision::IntersectionPercept ip;
      ip.type =
          static_cast<vision::IntersectionType>(std::min(2, static_cast<int>(sight.random.uniform() * 3)));
      ip.direction = sight.random.uniform(-M_PI, M_PI);
      ip.position = *at, ip.covariance = covariance, ip.pixel = *px, ip.confidence = confidence;
      out.intersections.push_back(ip);
    } else {
      vision::PointPercept pp;
      pp.position = *at, pp.covariance = covariance, pp.pixel = *px, pp.confidence = confidence;
      out.penaltyMarks.push_back(pp);
    }
  }
}

}  // namespace splkit
