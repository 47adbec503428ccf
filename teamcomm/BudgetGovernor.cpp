#include "teamcomm/BudgetGovernor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace splkit {

void BudgetOptions::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("team budget: ") + what);
  };
  need(gameBudget >= 0 && gameBudget <= 65535, "game_budget must be 0..65535");
  need(teamSize >= 1 && teamSize <= static_cast<int>(kMaxPlayers), "team_size must be 1..20");
  need(halfSeconds > 0 && std::isfinite(halfSeconds), "half_seconds must be positive");
  need(stoppageSecondsPerHalf >= 0 && std::isfinite(stoppageSecondsPerHalf), "stoppage_seconds must be >= 0");
  need(floor >= 0, "floor must be >= 0");
  need(creditCap >= 1 && std::isfinite(creditCap), "credit_cap must be >= 1");
  need(routineReserve >= 0 && routineReserve < creditCap, "routine_reserve must be in [0, credit_cap)");
  need(allocationBorrow >= 0 && std::isfinite(allocationBorrow), "allocation_borrow must be >= 0");
  need(phase >= 0 && phase < 1, "phase must be in [0, 1)");
  need(minRoutineInterval >= 0 && minAllocationInterval >= 0 && uncountedInterval > 0,
       "intervals must be >= 0 (uncounted_interval > 0)");
}

bool budgetCounts(GameState state) {
  return state == GameState::Standby || state == GameState::Ready || state == GameState::Set ||
         state == GameState::Playing;
}

BudgetGovernor::BudgetGovernor(BudgetOptions options) : o_(options) {
  o_.validate();
  budgetLeft_ = o_.gameBudget;
  sharing_ = o_.teamSize;
  credit_ = std::min(o_.creditCap, 1.0 + o_.phase);
  lastSent_ = (o_.phase - 1.0) * o_.uncountedInterval;
}

void BudgetGovernor::update(double now, const GameControlData* game, int team, bool newPacket) {
  const double dt = started_ ? std::max(0.0, now - lastUpdate_) : 0.0;
  started_ = true;
  lastUpdate_ = now;
  const bool valid = game && (team == 0 || team == 1);
  counting_ = valid ? budgetCounts(game->state) : true;
  if (valid && newPacket) {
    haveGame_ = true;
    gameBudget_ = game->teams[static_cast<std::size_t>(team)].messageBudget;
    sinceGame_ = 0;
  }
  if (valid && game->playersPerTeam >= 1 && game->playersPerTeam <= kMaxPlayers)
    sharing_ = game->playersPerTeam;
  const long long left = haveGame_ ? gameBudget_ - static_cast<long long>(sinceGame_)
                                   : o_.gameBudget - static_cast<long long>(total_);
  budgetLeft_ = static_cast<int>(std::max(0LL, left));

  if (counting_) elapsedCounted_ += dt;
  if (valid) {
    // What is left of this half's clock, the whole second half if this is the first, and the
    // stoppages still to come (spread over a half in proportion to its clock).
    const double clock = std::clamp(static_cast<double>(game->secsRemaining), 0.0, o_.halfSeconds);
    // A timeout happens within a half; overtime and a penalty shoot-out come after both.
    const bool first = game->firstHalf != 0 &&
                       (game->gamePhase == GamePhase::Normal || game->gamePhase == GamePhase::Timeout);
    const double halvesLeft = clock / o_.halfSeconds + (first ? 1.0 : 0.0);
    secondsLeft_ = halvesLeft * (o_.halfSeconds + o_.stoppageSecondsPerHalf);
  } else {
    secondsLeft_ = std::max(0.0, 2.0 * (o_.halfSeconds + o_.stoppageSecondsPerHalf) - elapsedCounted_);
  }
  // The last seconds of a half would otherwise make the rate explode: never plan on less than a minute.
  const double horizon = std::max(secondsLeft_, 60.0);
  rate_ = std::max(0.0, static_cast<double>(budgetLeft_ - o_.floor)) / (sharing_ * horizon);
  if (counting_) credit_ = std::min(o_.creditCap, credit_ + rate_ * dt);
}

bool BudgetGovernor::mayRoutine(double now) const {
  if (!counting_) return now - lastSent_ >= o_.uncountedInterval;
  if (budgetLeft_ <= o_.floor) return false;
  return now - lastSent_ >= std::max(o_.minRoutineInterval, o_.minAllocationInterval) &&
         credit_ >= 1.0 + o_.routineReserve;
}

bool BudgetGovernor::mayAllocation(double now) const {
  if (now - lastSent_ < o_.minAllocationInterval) return false;
  if (!counting_) return true;
  if (budgetLeft_ <= o_.floor) return false;
  return credit_ >= 1.0 - o_.allocationBorrow;
}

void BudgetGovernor::sent(double now) {
  lastSent_ = now;
  if (!counting_) {
    ++sentUncounted_;
    return;
  }
  ++sentCounted_;
  credit_ -= 1.0;
  ++sinceGame_;
  ++total_;
  budgetLeft_ = std::max(0, budgetLeft_ - 1);
}

void BudgetGovernor::heard(std::uint64_t packets) {
  if (!counting_ || packets == 0) return;
  sinceGame_ += packets;
  total_ += packets;
  budgetLeft_ = static_cast<int>(
      std::max<long long>(0, budgetLeft_ - static_cast<long long>(std::min<std::uint64_t>(packets, 65535))));
}

}  // namespace splkit
