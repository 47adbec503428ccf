#include "modules/sim/Referee.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace splkit {

namespace {
std::int16_t wholeSeconds(double s) {
  return static_cast<std::int16_t>(std::clamp(std::ceil(s - 1e-9), -32768.0, 32767.0));
}
}  // namespace

std::string RefereeEvent::describe() const {
  std::ostringstream out;
  out.precision(3);
  out << toSeconds(time) << " s: ";
  switch (kind) {
    case Kind::State:
      out << gameStateName(state);
      break;
    case Kind::Goal:
      out << "goal for team index " << team;
      break;
    case Kind::BallOut:
      out << setPlayName(setPlay) << " for team index " << team << " at (" << placement.x() << ", "
          << placement.y() << ")";
      break;
    case Kind::SetPlayOver:
      out << "set play over";
      break;
    case Kind::Penalty:
      out << "penalty " << static_cast<int>(penalty) << " for team index " << team << " player " << player;
      break;
    case Kind::Unpenalised:
      out << "team index " << team << " player " << player << " returns at (" << placement.x() << ", "
          << placement.y() << ")";
      break;
    case Kind::IllegalCommunication:
      out << "illegal communication by team index " << team << ": score set to 0";
      break;
  }
  return out.str();
}

Referee::Referee(const FieldDescription& field, const RefereeRules& rules,
                 std::array<std::uint8_t, 2> teamNumbers, int kickOffTeam)
    : field_(field), rules_(rules), kickOffTeam_(kickOffTeam), firstKickOffTeam_(kickOffTeam) {
  if (kickOffTeam != 0 && kickOffTeam != 1)
    throw std::invalid_argument("Referee: kick-off team index must be 0 or 1");
  if (teamNumbers[0] == teamNumbers[1])
    throw std::invalid_argument("Referee: the two teams need different numbers");
  for (int t = 0; t < 2; ++t) {
    data_.teams[static_cast<std::size_t>(t)].teamNumber = teamNumbers[static_cast<std::size_t>(t)];
    data_.teams[static_cast<std::size_t>(t)].fieldPlayerColour = static_cast<std::uint8_t>(t);  // blue, red
  }
  data_.secsRemaining = wholeSeconds(rules_.halfSeconds);
  data_.kickingTeam = teamNumbers[static_cast<std::size_t>(kickOffTeam)];
}

int Referee::attackSign(int team) const {
  // teams[0] attacks +x in the first half; ends swap at half time.
  const int first = team == 0 ? 1 : -1;
  return data_.firstHalf ? first : -first;
}

void Referee::enter(GameState s, Time now, std::vector<RefereeEvent>& events) {
  // The game clock runs in PLAYING only.
  if (data_.state == GameState::Playing && s != GameState::Playing)
    playedBefore_ += toSeconds(now - playingSince_);
  data_.state = s;
  stateSince_ = now;
  data_.secondaryTime = 0;
  if (s == GameState::Ready) data_.secondaryTime = wholeSeconds(rules_.readySeconds);
  if (s == GameState::Set) data_.secondaryTime = wholeSeconds(rules_.setSeconds);
  if (s == GameState::Ready || s == GameState::Set || s == GameState::Playing) {
    data_.kickingTeam = data_.teams[static_cast<std::size_t>(kickOffTeam_)].teamNumber;
  }
  if (s == GameState::Playing) {
    data_.secondaryTime = wholeSeconds(rules_.kickOffFreeSeconds);
    playingSince_ = now;
  }
  RefereeEvent e{RefereeEvent::Kind::State, now};
  e.state = s;
  events.push_back(e);
}

std::vector<RefereeEvent> Referee::update(Time now, const RefereeInput& in) {
  std::vector<RefereeEvent> events;
  if (!started_) {
    started_ = true;
    lastUpdate_ = now;
    enter(GameState::Initial, now, events);
  }
  const double dt = std::max(0.0, toSeconds(now - lastUpdate_));
  lastUpdate_ = now;
  ++data_.packetNumber;

  // The timeline; a state whose duration is 0 passes at once.
  auto timed = [&](double seconds, GameState next, bool countdown) {
    const double elapsed = stateSeconds(now);
    if (countdown) data_.secondaryTime = wholeSeconds(seconds - elapsed);
    if (elapsed < seconds) return false;
    enter(next, now, events);
    return true;
  };
  for (bool moved = true; moved;) {
    moved = false;
    switch (data_.state) {
      case GameState::Initial:
        moved = timed(rules_.initialSeconds,
                      rules_.standbySeconds > 0 ? GameState::Standby : GameState::Ready, false);
        break;
      case GameState::Standby:
        moved = timed(rules_.standbySeconds, GameState::Ready, false);
        break;
      case GameState::Ready:
        moved = timed(rules_.readySeconds, GameState::Set, true);
        break;
      case GameState::Set:
        moved = timed(rules_.setSeconds, GameState::Playing, true);
        break;
      case GameState::Playing:
        break;
      case GameState::Finished:
        if (data_.firstHalf && rules_.secondHalf && stateSeconds(now) >= rules_.halfTimeBreakSeconds) {
          data_.firstHalf = 0;
          playedBefore_ = 0.0;
          data_.secsRemaining = wholeSeconds(rules_.halfSeconds);
          kickOffTeam_ = 1 - firstKickOffTeam_;
          enter(GameState::Initial, now, events);
          moved = true;
        }
        break;
    }
  }

  if (data_.state == GameState::Playing) playingClock(now, in, events);
  if (data_.state != GameState::Initial && data_.state != GameState::Finished) {
    // The robots are judged before the penalties tick: one whose penalty ends here is put back on the
    // field by the simulator after this update, and its position in `in` is still where it waited.
    // Penalties given in this update start counting from the next one.
    checkRobots(now, dt, in, events);
    tickPenalties(now, dt, events);
  }
  return events;
}

// While playing: the half's clock, the set play's time, the end of the half, and the ball.
void Referee::playingClock(Time now, const RefereeInput& in, std::vector<RefereeEvent>& events) {
  const double played = playedBefore_ + toSeconds(now - playingSince_);
  data_.secsRemaining = wholeSeconds(rules_.halfSeconds - played);
  if (data_.setPlay != SetPlay::None) {
    const double since = toSeconds(now - setPlaySince_);
    data_.secondaryTime = wholeSeconds(rules_.setPlaySeconds - since);
    // Over when its time is up, or when the placed ball has been played.
    const bool ballPlayed = !ballPlacementPending_ && (in.ball.head<2>() - setPlayBall_).norm() > 0.2;
    if (since >= rules_.setPlaySeconds || ballPlayed) {
      data_.setPlay = SetPlay::None;
      data_.secondaryTime = 0;
      events.push_back({RefereeEvent::Kind::SetPlayOver, now});
    }
  } else {
    data_.secondaryTime = wholeSeconds(std::max(0.0, rules_.kickOffFreeSeconds - stateSeconds(now)));
  }
  if (played >= rules_.halfSeconds - 1e-9) {
    data_.secsRemaining = 0;
    data_.setPlay = SetPlay::None;
    enter(GameState::Finished, now, events);
  } else {
    checkBall(now, in, events);
  }
}

void Referee::checkBall(Time now, const RefereeInput& in, std::vector<RefereeEvent>& events) {
  const double r = field_.ball.radius;
  const double halfL = field_.length / 2 + field_.lineWidth / 2;  // outer edges of the lines
  const double halfW = field_.width / 2 + field_.lineWidth / 2;
  const Eigen::Vector3d& b = in.ball;
  if (ballPlacementPending_) {
    // Wait until the caller has put the ball back inside before judging it again.
    if (std::abs(b.x()) < halfL && std::abs(b.y()) < halfW) ballPlacementPending_ = false;
    return;
  }
  if (std::abs(b.x()) > halfL + r) {
    const int side = b.x() > 0 ? 1 : -1;
    const int attacker = attackSign(0) == side ? 0 : 1;  // the team attacking this goal
    const bool goal = std::abs(b.y()) < field_.goal.innerWidth / 2 && b.z() < field_.goal.height;
    if (goal) {
      if (!illegal_[static_cast<std::size_t>(attacker)])
        ++data_.teams[static_cast<std::size_t>(attacker)].score;
      RefereeEvent e{RefereeEvent::Kind::Goal, now};
      e.team = attacker;
      events.push_back(e);
      kickOffTeam_ = 1 - attacker;
      data_.setPlay = SetPlay::None;
      ballPlacementPending_ = true;
      enter(GameState::Ready, now, events);
      return;
    }
    const int defender = 1 - attacker;
    const int ySide = b.y() >= 0 ? 1 : -1;
    RefereeEvent e{RefereeEvent::Kind::BallOut, now};
    if (in.lastTouchTeam == defender) {
      e.setPlay = SetPlay::CornerKick;
      e.team = attacker;
      e.placement = {side * field_.length / 2, ySide * field_.width / 2};
    } else {
      e.setPlay = SetPlay::GoalKick;
      e.team = defender;
      e.placement = {side * (field_.length / 2 - field_.goalAreaLength), ySide * field_.goalAreaWidth / 2};
    }
    startSetPlay(e, events);
    return;
  }
  if (std::abs(b.y()) > halfW + r) {
    RefereeEvent e{RefereeEvent::Kind::BallOut, now};
    e.setPlay = SetPlay::KickIn;
    e.team = in.lastTouchTeam == 0 ? 1 : in.lastTouchTeam == 1 ? 0 : (b.x() * attackSign(0) > 0 ? 1 : 0);
    e.placement = {std::clamp(b.x(), -field_.length / 2, field_.length / 2),
                   (b.y() > 0 ? 1 : -1) * field_.width / 2};
    startSetPlay(e, events);
  }
}

void Referee::startSetPlay(const RefereeEvent& e, std::vector<RefereeEvent>& events) {
  data_.setPlay = e.setPlay;
  data_.kickingTeam = data_.teams[static_cast<std::size_t>(e.team)].teamNumber;
  setPlaySince_ = e.time;
  setPlayBall_ = e.placement;
  data_.secondaryTime = wholeSeconds(rules_.setPlaySeconds);
  ballPlacementPending_ = true;  // the caller moves the ball to e.placement
  events.push_back(e);
}

void Referee::penalize(Time /*now*/, int team, int player, Penalty penalty) {
  if (team < 0 || team > 1 || player < 1 || player > static_cast<int>(kMaxPlayers)) {
    throw std::invalid_argument("Referee::penalize: no such team index or player number");
  }
  RobotInfo& info = data_.teams[static_cast<std::size_t>(team)].players[static_cast<std::size_t>(player - 1)];
  info.penalty = penalty;
  info.secsTillUnpenalised = static_cast<std::uint8_t>(std::clamp(rules_.penaltySeconds, 0.0, 255.0));
  timers_[static_cast<std::size_t>(team)][static_cast<std::size_t>(player - 1)] = {0.0, 0.0,
                                                                                   rules_.penaltySeconds};
}

void Referee::checkRobots(Time now, double dt, const RefereeInput& in, std::vector<RefereeEvent>& events) {
  // Left the field: beyond the lines' outer edge by more than half a foot (0.08 m of the NAO's 0.16 m
  // sole), so that a robot put back on the side line after a penalty, standing on it, is still in.
  constexpr double kBeyondLine = 0.08;
  const double halfL = field_.length / 2 + field_.lineWidth / 2 + kBeyondLine;
  const double halfW = field_.width / 2 + field_.lineWidth / 2 + kBeyondLine;
  for (const auto& robot : in.robots) {
    if (robot.team < 0 || robot.team > 1 || robot.player < 1 || robot.player > static_cast<int>(kMaxPlayers))
      continue;
    const auto t = static_cast<std::size_t>(robot.team);
    const auto p = static_cast<std::size_t>(robot.player - 1);
    if (data_.teams[t].players[p].penalty != Penalty::None) continue;
    RobotTimers& timer = timers_[t][p];
    timer.fallen = robot.fallen ? timer.fallen + dt : 0.0;
    timer.still = (data_.state == GameState::Playing && !robot.moving) ? timer.still + dt : 0.0;
    Penalty penalty = Penalty::None;
    if (data_.state == GameState::Playing &&
        (std::abs(robot.position.x()) > halfL || std::abs(robot.position.y()) > halfW)) {
      penalty = Penalty::LeavingTheField;
    } else if (timer.fallen >= rules_.fallenLimitSeconds || timer.still >= rules_.inactiveLimitSeconds) {
      penalty = Penalty::InactivePlayer;
    }
    if (penalty == Penalty::None) continue;
    penalize(now, robot.team, robot.player, penalty);
    RefereeEvent e{RefereeEvent::Kind::Penalty, now};
    e.team = robot.team;
    e.player = robot.player;
    e.penalty = penalty;
    events.push_back(e);
  }
}

void Referee::tickPenalties(Time now, double dt, std::vector<RefereeEvent>& events) {
  for (std::size_t t = 0; t < 2; ++t) {
    for (std::size_t p = 0; p < kMaxPlayers; ++p) {
      RobotInfo& info = data_.teams[t].players[p];
      if (info.penalty == Penalty::None || info.penalty == Penalty::Substitute) continue;
      const bool givenNow = std::any_of(events.begin(), events.end(), [&](const RefereeEvent& e) {
        return e.kind == RefereeEvent::Kind::Penalty && e.team == static_cast<int>(t) &&
               e.player == static_cast<int>(p) + 1;
      });
      if (givenNow) continue;
      RobotTimers& timer = timers_[t][p];
      timer.penaltyLeft -= dt;
      info.secsTillUnpenalised =
          static_cast<std::uint8_t>(std::clamp(std::ceil(timer.penaltyLeft - 1e-9), 0.0, 255.0));
      if (timer.penaltyLeft > 1e-9) continue;
      info.penalty = Penalty::None;
      info.secsTillUnpenalised = 0;
      timer = {};
      // Back on the side line in the robot's own half, level with its penalty mark.
      RefereeEvent e{RefereeEvent::Kind::Unpenalised, now};
      e.team = static_cast<int>(t);
      e.player = static_cast<int>(p) + 1;
      e.placement = {-attackSign(e.team) * (field_.length / 2 - field_.penaltyMarkDistance),
                     field_.width / 2};
      events.push_back(e);
    }
  }
}

std::optional<RefereeEvent> Referee::teamMessage(Time now, int team, std::size_t bytes) {
  const auto i = static_cast<std::size_t>(team & 1);
  TeamInfo& t = data_.teams[i];
  const bool counts = data_.state == GameState::Standby || data_.state == GameState::Ready ||
                      data_.state == GameState::Set || data_.state == GameState::Playing;
  bool broke = bytes > 128;
  if (counts) {
    ++counted_[i];
    if (t.messageBudget == 0) {
      broke = true;
    } else {
      --t.messageBudget;
    }
  }
  if (!broke || illegal_[i]) return std::nullopt;
  illegal_[i] = true;
  t.score = 0;
  RefereeEvent e{RefereeEvent::Kind::IllegalCommunication, now};
  e.team = team & 1;
  return e;
}

}  // namespace splkit
