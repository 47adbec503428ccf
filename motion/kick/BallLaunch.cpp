#include "motion/kick/BallLaunch.h"

#include <cmath>

namespace splkit::motion {

namespace {

bool ballSlides(const BallLaunchModel& m) {
  return m.slidingFriction > 0 && m.gravity > 0;
}

// Rolling speed over launch speed: 1 / (1 + k) after a slide, 1 without one.
double rollRatio(const BallLaunchModel& m) {
  return ballSlides(m) ? 1.0 / (1.0 + m.inertiaRatio) : 1.0;
}

// reachedDistance(v0) = c v0^2 with this c: both phases lose speed at a constant rate.
double distancePerSpeedSquared(const BallLaunchModel& m) {
  const double kappa = rollRatio(m);
  double c = kappa * kappa / (2.0 * m.rollingDeceleration);
  if (ballSlides(m)) c += (1.0 - kappa * kappa) / (2.0 * m.slidingFriction * m.gravity);
  return c;
}

}  // namespace

double rollingSpeedAfterSlide(const BallLaunchModel& m, double v0) {
  return v0 * rollRatio(m);
}

double slideDistance(const BallLaunchModel& m, double v0) {
  if (!ballSlides(m)) return 0.0;
  const double v1 = rollingSpeedAfterSlide(m, v0);
  return (v0 * v0 - v1 * v1) / (2.0 * m.slidingFriction * m.gravity);
}

double reachedDistance(const BallLaunchModel& m, double v0) {
  if (!(m.rollingDeceleration > 0)) return INFINITY;
  return distancePerSpeedSquared(m) * v0 * v0;
}

double launchSpeed(const BallLaunchModel& m, double distance) {
  if (!(distance > 0) || !(m.rollingDeceleration > 0)) return 0.0;
  return std::sqrt(distance / distancePerSpeedSquared(m));
}

}  // namespace splkit::motion
