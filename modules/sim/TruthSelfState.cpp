#include "modules/sim/TruthSelfState.h"

namespace splkit {

TruthSelfState::TruthSelfState() : Module(kName, kDescription) {}

void TruthSelfState::cycle() {
  const SimTruth* t = truth_().get();
  if (t == nullptr) return;
  RobotStateMessage m;
  m.x = t->groundPose.x();
  m.y = t->groundPose.y();
  m.theta = t->groundPose.z();
  m.poseConfidence = 1.0;
  m.ballKnown = true;
  m.ballX = t->ball.x();
  m.ballY = t->ball.y();
  m.ballAge = 0.0;
  m.fallen = t->fallen;
  self_.set(m);
}

}  // namespace splkit
