#include "modules/sim/TruthSelfState.h"

#include <cmath>

namespace splkit {

TruthSelfState::TruthSelfState() : Module(kName, kDescription) {}

void TruthSelfState::init() {
  const Services* services = environment().services;
  if (services != nullptr && services->find<const RobotIdentity>() != nullptr)
    identity_ = *services->find<const RobotIdentity>();
}

void TruthSelfState::cycle() {
  const SimTruth* t = truth_().get();
  if (t == nullptr) return;
  // The first team listed in the packet attacks +x in the first half (the referee's attackSign).
  double sign = 1.0;
  if (const GameControlData* g = game_().get(); g != nullptr && identity_.teamNumber != 0) {
    const bool first = g->teams[0].teamNumber == identity_.teamNumber;
    if (first != (g->firstHalf != 0)) sign = -1.0;
  }
  RobotStateMessage m;
  m.x = sign * t->groundPose.x();
  m.y = sign * t->groundPose.y();
  m.theta = sign > 0 ? t->groundPose.z() : std::remainder(t->groundPose.z() + M_PI, 2.0 * M_PI);
  m.poseConfidence = 1.0;
  m.ballKnown = true;
  m.ballX = sign * t->ball.x();
  m.ballY = sign * t->ball.y();
  m.ballAge = 0.0;
  m.fallen = t->fallen;
  self_.set(m);
}

}  // namespace splkit
