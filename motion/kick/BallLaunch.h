#pragma once

// The ball after a kick: how fast it must leave the foot to stop a given distance away. A foot that
// strikes the ball at the height of its centre pushes through the centre, so the ball leaves sliding
// without spin. The carpet's friction (mu g) slows the slide and spins the ball up until it rolls, at
// v0 / (1 + k) for a ball of inertia k m r^2 (5/7 of v0 for a solid ball); from then on it rolls at the
// field's rolling deceleration until it stops. Without a sliding phase (slidingFriction 0) the ball is
// taken to roll from the start.

namespace splkit::motion {

struct BallLaunchModel {
  double rollingDeceleration = 0.33;  // m/s^2 (FACTS 3; the simulator's calibrated carpet)
  double slidingFriction = 0.8;       // ball on carpet while it slides; 0: no sliding phase
  double inertiaRatio = 0.4;          // I / (m r^2): 0.4 a solid ball, 2/3 a thin shell
  double gravity = 9.81;              // m/s^2
};

// Speed once the slide ends and the ball rolls, for a launch speed v0 (m/s).
double rollingSpeedAfterSlide(const BallLaunchModel& m, double v0);
// Distance the slide takes (0 without one), m.
double slideDistance(const BallLaunchModel& m, double v0);
// Where a ball launched at v0 stops, m (the slide plus the roll).
double reachedDistance(const BallLaunchModel& m, double v0);
// The launch speed that stops the ball `distance` m away (the inverse of reachedDistance); 0 for
// distance <= 0 and for a model that cannot stop a ball (no deceleration).
double launchSpeed(const BallLaunchModel& m, double distance);

}  // namespace splkit::motion
