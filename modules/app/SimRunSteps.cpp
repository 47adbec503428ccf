// The stages of one body cycle of a simulated run (SimRunner::step): scripted events, the referee, and
// what the run measures of every robot against the ground truth.

#include "modules/app/SimRunner.h"

#include <cmath>

#include "modules/behaviour/BehaviourKeys.h"
#include "modules/behaviour/TeamAllocator.h"
#include "modules/motion/MotionKeys.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/sim/TruthPercepts.h"
#include "motion/MotionRequest.h"

namespace splkit {

// The velocity that rolls the ball from where it lies to rest at `target`: v^2 = 2 a d at the field's
// rolling deceleration (the simulator's ball is calibrated to it, bench sim's ball_roll_error_pct).
Eigen::Vector2d SimRunner::kickToward(const Eigen::Vector2d& target) const {
  const Eigen::Vector2d along = target - world_->ball().position.head<2>();
  const double distance = along.norm();
  if (distance < 1e-9) return Eigen::Vector2d::Zero();
  return along / distance * std::sqrt(2.0 * world_->field().ball.rollingDeceleration * distance);
}

void SimRunner::applyEvent(Time t, const ScenarioEvent& e) {
  RobotRun* r = e.robot >= 0 ? robots_[static_cast<std::size_t>(e.robot)].get() : nullptr;
  nlohmann::json j = {{"event", e.describe()}};
  switch (e.kind) {
    case ScenarioEvent::Kind::Pause:
    case ScenarioEvent::Kind::Resume:
      r->controller().setPaused(e.thread, e.kind == ScenarioEvent::Kind::Pause);
      break;
    case ScenarioEvent::Kind::Silent:
    case ScenarioEvent::Kind::Talk:
      r->silent = e.kind == ScenarioEvent::Kind::Silent;
      network_->setSilent(r->address, r->silent);
      break;
    case ScenarioEvent::Kind::Fall: {
      const Eigen::Matrix3d R = r->embodiment->torsoPose().linear();
      const Eigen::Vector3d dir = R * Eigen::Vector3d(e.values.x(), e.values.y(), 0.0);
      // About 1.5 m/s on the torso: enough to fell a standing NAO that does not step.
      r->embodiment->push(dir.normalized() * 8.0);
      break;
    }
    case ScenarioEvent::Kind::Kidnap:
      r->embodiment->teleport(e.values.head<2>(), e.values.z());
      localisation_.kidnapped(e.robot, toSeconds(t));
      j["to"] = {e.values.x(), e.values.y(), e.values.z()};
      break;
    case ScenarioEvent::Kind::Touch:
      r->body->press(e.touch, e.seconds);
      break;
    case ScenarioEvent::Kind::Penalize:
      // The referee's call by hand: the robot leaves at once (the referee's own calls come back from
      // update() as events, applyRefereeEvent).
      if (referee_) {
        referee_->penalize(t, r->spec.team, r->spec.player, e.penalty);
        r->penalized = true;
        removeFromField(*r);
      }
      break;
    case ScenarioEvent::Kind::Ball:
      world_->rollBall(e.values.head<2>(), e.values.tail<2>());
      break;
    case ScenarioEvent::Kind::Kick:
      world_->rollBall(world_->ball().position.head<2>(), e.values.head<2>());
      break;
    case ScenarioEvent::Kind::KickTo:
      world_->rollBall(world_->ball().position.head<2>(), kickToward(e.values.head<2>()));
      break;
  }
  logEvent(t, j);
}

// A diverged physics state must stop the run with a clear message, not feed NaN to the robots.
void SimRunner::checkFinite(Time t) const {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Eigen::Isometry3d pose = robots_[i]->embodiment->torsoPose();
    if (!pose.matrix().allFinite() || !world_->ball().position.allFinite())
      throw std::runtime_error("the simulation diverged at " + std::to_string(toSeconds(t)) + " s (robot " +
                               std::to_string(i + 1) + " or the ball is no longer finite)");
  }
}

// The referee sees the truth and acts on it; then the GameController sends what it decided.
void SimRunner::refereeStep(Time t) {
  RefereeInput in;
  in.ball = world_->ball().position;
  for (auto& r : robots_) {
    const Eigen::Vector2d p = r->embodiment->torsoPose().translation().head<2>();
    if ((p - r->lastPosition).norm() > 0.02) {
      r->lastPosition = p;
      r->lastMoved = t;
    }
    in.robots.push_back(
        {r->spec.team, r->spec.player, p, r->embodiment->fallen(), t - r->lastMoved < fromSeconds(5.0)});
  }
  for (const RefereeEvent& re : referee_->update(t, in)) {
    logEvent(t, {{"event", "referee"}, {"what", re.describe()}});
    applyRefereeEvent(re);
  }
  gameController_->deliver(t);
}

// How long after a SET or a return from a penalty the estimate is judged (LocalisationReport checkpoints):
// time for a robot that stands and looks around to have seen the field.
constexpr double kJudgeAfterSeconds = 5.0;

void SimRunner::applyRefereeEvent(const RefereeEvent& re) {
  switch (re.kind) {
    case RefereeEvent::Kind::State:
      if (re.state == GameState::Set)
        for (std::size_t i = 0; i < robots_.size(); ++i)
          localisation_.checkpoint(static_cast<int>(i), toSeconds(re.time) + kJudgeAfterSeconds, "set");
      break;
    case RefereeEvent::Kind::Goal:
    case RefereeEvent::Kind::BallOut:
      world_->rollBall(re.placement, Eigen::Vector2d::Zero());
      break;
    case RefereeEvent::Kind::Penalty:
      for (auto& r : robots_) {
        if (r->spec.team == re.team && r->spec.player == re.player) {
          r->penalized = true;
          removeFromField(*r);
        }
      }
      break;
    case RefereeEvent::Kind::Unpenalised:
      for (auto& r : robots_) {
        if (r->spec.team == re.team && r->spec.player == re.player) {
          r->penalized = false;
          r->embodiment->teleport(re.placement, re.placement.y() > 0 ? -M_PI / 2 : M_PI / 2);
          const int robot = static_cast<int>(&r - &robots_[0]);
          localisation_.returned(robot, toSeconds(re.time));
          localisation_.checkpoint(robot, toSeconds(re.time) + kJudgeAfterSeconds, "return");
        }
      }
      break;
    default:
      break;
  }
}

void SimRunner::countFalls(Time t) {
  for (auto& r : robots_) {
    const bool f = r->embodiment->fallen();
    if (f && !r->wasFallen) {
      ++r->falls;
      logEvent(t, {{"event", "fallen"}, {"robot", &r - &robots_[0] + 1}});
    } else if (!f && r->wasFallen) {
      // Back within 60 degrees of upright (a get-up's time is from its fall to the last of these).
      logEvent(t, {{"event", "stood_up"}, {"robot", &r - &robots_[0] + 1}});
    }
    r->wasFallen = f;
  }
}

// Every robot's ground truth into its memory (the truth modules read it), and the others' for modules
// that read them.
void SimRunner::measureAll(Time t) {
  for (auto& r : robots_) {
    r->body->measure(t);
    SimTruth truth = r->body->truth();
    r->recentTruth.push_back(truth);
    if (r->recentTruth.size() > 8) r->recentTruth.pop_front();
    r->truthHistory.push_back(truth);
    while (r->truthHistory.front().time < truth.time - kNanosPerSecond)
      r->truthHistory.pop_front();
    if (!r->served()) r->memory().insertData(r->truthKey, std::move(truth));
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRun& r = *robots_[i];
    if (!r.robotsKey) continue;
    SimRobotsTruth others;
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      if (j == i) continue;
      const RobotRun& o = *robots_[j];
      others.robots.push_back({o.embodiment->torsoPose().matrix(), o.spec.team, o.spec.player,
                               scenario_.jerseys[static_cast<std::size_t>(o.spec.team)],
                               o.embodiment->fallen()});
    }
    r.memory().insertData(*r.robotsKey, std::move(others));
  }
}

// What perception reported since the last look, against the truth at the percepts' capture time.
void SimRunner::scoreVision() {
  for (auto& rp : robots_) {
    RobotRun& r = *rp;
    for (std::size_t c = 0; c < 2; ++c) {
      if (!r.perceptKeys[c]) continue;
      const auto sample = r.memory().getData(*r.perceptKeys[c]);
      if (!sample || sample->sequence == r.lastPerceptSequence[c]) continue;
      r.lastPerceptSequence[c] = sample->sequence;
      ++r.perceptsSeen[c];
      if (sample->balls.empty()) continue;
      const SimTruth* truth = &r.recentTruth.back();
      for (const SimTruth& old : r.recentTruth)
        if (old.time == sample->time) truth = &old;
      Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
      torso.translation() = truth->torso;
      torso.linear() = Eigen::AngleAxisd(truth->groundPose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d ball = robotToField(torso).inverse() * truth->ball;
      ++r.ballFrames[c];
      r.ballError[c] += (sample->balls.front().position - ball.head<2>()).norm();
    }
  }
  scoreLocalisation();
}

namespace {

// The truth nearest in time to `time` (the estimates' inputs are a few body cycles old).
const SimTruth& truthAt(const std::deque<SimTruth>& history, Time time) {
  const SimTruth* best = &history.back();
  for (const SimTruth& h : history)
    if (std::abs(h.time - time) < std::abs(best->time - time)) best = &h;
  return *best;
}

// The simulator's world frame into a team's own frame (+x toward the goal it attacks): sign -1 turns
// the field half a turn, (x, y, theta) -> (-x, -y, theta + pi).
Eigen::Vector3d toTeamFrame(const Eigen::Vector3d& pose, int sign) {
  if (sign > 0) return pose;
  return {-pose.x(), -pose.y(), std::remainder(pose.z() + M_PI, 2.0 * M_PI)};
}

}  // namespace

// Each robot's new estimates, once per sequence; none while it is penalised (off the field, where the
// estimate means nothing).
void SimRunner::scoreLocalisation() {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRun& r = *robots_[i];
    if (r.served() || r.penalized || r.truthHistory.empty()) continue;
    Memory& memory = r.memory();
    // Which goal the team attacks now; without a referee teams[0] attacks +x.
    const int sign = referee_ ? referee_->attackSign(r.spec.team) : (r.spec.team == 0 ? 1 : -1);
    const int robot = static_cast<int>(i);
    if (memory.hasKey(keys::localisationPose)) {
      const auto pose = memory.getData(keys::localisationPose);
      if (pose && pose.sequence() != r.lastPoseSequence) {
        r.lastPoseSequence = pose.sequence();
        const SimTruth& truth = truthAt(r.truthHistory, pose->time);
        localisation_.sample(robot, toSeconds(pose->time), toTeamFrame(truth.groundPose, sign), *pose);
      }
    }
    if (memory.hasKey(keys::worldBall)) {
      const auto ball = memory.getData(keys::worldBall);
      if (ball && ball.sequence() != r.lastBallSequence) {
        r.lastBallSequence = ball.sequence();
        const SimTruth& truth = truthAt(r.truthHistory, ball->time);
        const Eigen::Vector2d inRobot =
            Eigen::Rotation2Dd(-truth.groundPose.z()) * (truth.ball.head<2>() - truth.groundPose.head<2>());
        const Eigen::Vector2d onField = double(sign) * truth.ball.head<2>();
        localisation_.ball(robot, toSeconds(ball->time), inRobot, onField, *ball);
      }
    }
    if (memory.hasKey(keys::teamBall)) {
      const auto team = memory.getData(keys::teamBall);
      if (team && team.sequence() != r.lastTeamBallSequence) {
        r.lastTeamBallSequence = team.sequence();
        // The team ball has no time of its own: the truth when it was written.
        const SimTruth& truth = truthAt(r.truthHistory, team.writeTime());
        localisation_.teamBall(robot, toSeconds(team.writeTime()), double(sign) * truth.ball.head<2>(),
                               *team);
      }
    }
  }
}

// The allocator's state, four times a second, for the scenario's plots.
void SimRunner::sampleAllocation(Time t) {
  if (t < nextAllocationSample_) return;
  nextAllocationSample_ += kNanosPerSecond / 4;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRun& r = *robots_[i];
    if (r.served() || !r.memory().hasKey(keys::allocationStatus)) continue;
    if (auto st = r.memory().getData<AllocationStatus>(keys::allocationStatus))
      allocation_.sample(toSeconds(t), static_cast<int>(i), *st);
  }
}

// The ground-truth path each robot walked since its odometry began, once a second.
void SimRunner::samplePaths(Time t) {
  if (t < nextPathSample_) return;
  nextPathSample_ += kNanosPerSecond;
  for (auto& rp : robots_) {
    RobotRun& r = *rp;
    if (r.served() || !r.memory().hasKey(keys::odometry)) continue;
    const Eigen::Vector3d ground = r.body->truth().groundPose;
    if (!r.odometryStarted) {
      if (!r.memory().getData<motion::Odometry>(keys::odometry)) continue;
      r.odometryStarted = true;
      r.odometryStart = ground;
    } else {
      r.pathLength += (ground.head<2>() - r.pathLast).norm();
      r.turned += std::remainder(ground.z() - r.lastHeading, 2.0 * M_PI);
    }
    r.lastHeading = ground.z();
    r.pathLast = ground.head<2>();
  }
}

}  // namespace splkit
