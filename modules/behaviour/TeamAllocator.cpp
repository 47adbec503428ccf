#include "modules/behaviour/TeamAllocator.h"

#include <algorithm>
#include <cmath>

#include "modules/behaviour/AhpConfig.h"
#include "teamcomm/GameControlData.h"

namespace splkit {

namespace {
constexpr std::size_t kMaxEvents = 2000;
}

TeamAllocator::TeamAllocator() : Module(kName, kDescription) {}

void TeamAllocator::configureExtra(const ConfigNode& section) {
  natureNames_.clear(), kinds_.clear(), needs_.clear(), tasks_.clear(), robots_.clear();
  if (!section.isDefined()) return;
  if (section.has("natures")) readNatures(section["natures"]);
  if (kinds_.size() > 32) section["natures"].fail("at most 32 task natures");
  if (section.has("tasks")) readTasks(section["tasks"]);
  if (section.has("robots")) readRobots(section["robots"]);
}

void TeamAllocator::readNatures(const ConfigNode& natures) {
  ahp::Settings settings;
  if (!natures.isMap()) natures.failExpected("a map from nature name to {criteria, matrix}");
  for (const std::string& name : natures.keys()) {
    const ConfigNode n = natures[name];
    n.checkKeys({"criteria", "matrix", "needs"});
    const ConfigNode crit = n["criteria"];
    if (!crit.isSequence() || crit.size() != alloc::kCriteria)
      crit.failExpected("the three criteria the cost model knows: [time, energy, distance]");
    std::vector<std::string> names;
    for (const auto& c : crit.elements())
      names.push_back(c.as<std::string>());
    const Eigen::MatrixXd m = readPairwiseMatrix(n["matrix"], alloc::kCriteria, "nature '" + name + "'");
    ahp::Nature nature;
    try {
      nature = ahp::makeNature(name, names, m, settings);
    } catch (const ahp::AhpError& e) {
      throw ConfigError(n["matrix"].location(), e.what());
    }
    natureNames_.push_back(name);
    kinds_.push_back(alloc::TaskKind{name, nature.priorities.weights});
    needs_.push_back(readNeeds(n));
  }
}

alloc::Needs TeamAllocator::readNeeds(const ConfigNode& nature) {
  alloc::Needs needs;
  needs[alloc::Capability::Walk] = 1.0;
  needs[alloc::Capability::Standing] = 1.0;
  if (!nature.has("needs")) return needs;
  const ConfigNode nd = nature["needs"];
  if (!nd.isMap()) nd.failExpected("a map from capability to the least availability (0..1)");
  needs = alloc::Needs{};
  for (const std::string& cap : nd.keys()) {
    const ConfigNode level = nd[cap];
    const auto c = alloc::parseCapability(cap);
    if (!c)
      level.fail("unknown capability '" + cap + "' (walk, kick, vision, localisation, standing, battery)");
    needs[*c] = level.asInRange<double>(0.0, 1.0);
  }
  return needs;
}

void TeamAllocator::readTasks(const ConfigNode& tasks) {
  if (!tasks.isSequence()) tasks.failExpected("a list of {nature, target, radius, auctioneer, at}");
  for (const auto& t : tasks.elements()) {
    t.checkKeys({"nature", "target", "radius", "auctioneer", "at"});
    TaskSpec spec;
    const std::string nature = t.required<std::string>("nature");
    const auto it = std::find(natureNames_.begin(), natureNames_.end(), nature);
    if (it == natureNames_.end()) t["nature"].fail("no nature '" + nature + "' in natures");
    spec.nature = static_cast<int>(it - natureNames_.begin());
    const ConfigNode target = t["target"];
    if (!target.isSequence() || target.size() != 2) target.failExpected("[x, y] on the field (m)");
    spec.site.target =
        Eigen::Vector2d(target[0].asInRange<double>(-6.0, 6.0), target[1].asInRange<double>(-4.5, 4.5));
    if (t.has("radius")) spec.site.radius = t["radius"].asInRange<double>(0.05, 3.0);
    spec.auctioneer = t.has("auctioneer") ? t["auctioneer"].asInRange<int>(1, 20) : 1;
    spec.at = t.has("at") ? t["at"].asInRange<double>(0.0, 1e5) : 0.0;
    tasks_.push_back(spec);
  }
}

void TeamAllocator::readRobots(const ConfigNode& robots) {
  if (!robots.isMap()) robots.failExpected("a map from player number to {speed, energy_per_metre, battery}");
  for (const std::string& player : robots.keys()) {
    const ConfigNode r = robots[player];
    r.checkKeys({"speed", "energy_per_metre", "battery"});
    char* end = nullptr;
    const long p = std::strtol(player.c_str(), &end, 10);
    if (end == player.c_str() || *end != '\0' || p < 1 || p > 20)
      r.fail("robots are keyed by player number 1..20");
    RobotSpec spec;
    if (r.has("speed")) spec.speed = r["speed"].asInRange<double>(0.01, 1.0);
    if (r.has("energy_per_metre")) spec.energyPerMetre = r["energy_per_metre"].asInRange<double>(0.0, 100.0);
    if (r.has("battery")) spec.battery = r["battery"].asInRange<double>(0.0, 1.0);
    robots_.emplace_back(static_cast<int>(p), spec);
  }
}

void TeamAllocator::init() {
  identity_ = requireIdentity(environment().services, "TeamAllocator");
  if (kinds_.empty()) throw std::runtime_error("TeamAllocator: no task natures configured (natures: {...})");
  alloc::HybridParams p;
  const auto ratio = ahp::parseRatioMode(ratioMode_());
  if (!ratio)
    throw std::runtime_error("TeamAllocator: ratio_mode '" + ratioMode_() + "' is not lookup or exact");
  const auto weights = ahp::parseWeightMethod(weights_());
  if (!weights)
    throw std::runtime_error("TeamAllocator: weights '" + weights_() + "' is not column-mean or eigenvector");
  p.ahp.ratios = *ratio;
  p.ahp.weights = *weights;
  p.biddingSeconds = bidding_();
  p.ackPeriod = ackPeriod_();
  p.ackTimeout = ackTimeout_();
  p.awardRepeat = std::min(ackTimeout_() / 2, ackPeriod_() * 1.5);
  p.gamma = gamma_();
  p.stallSeconds = stall_();
  p.hysteresis = hysteresis_();
  p.useBehaviourLayer = behaviourLayer_();
  p.behaviour.alpha = alpha_();
  p.behaviour.beta = beta_();
  p.queuedReauctionDelay = 2.0 * bidding_();
  allocator_ = std::make_unique<alloc::HybridAllocator>(identity_.playerNumber, p, kinds_);
  for (const auto& [player, spec] : robots_) {
    if (player == identity_.playerNumber) body_ = spec;
  }
  status_value_.player = identity_.playerNumber;
}

void TeamAllocator::cycle() {
  const double t = toSeconds(now());
  const RobotStateMessage* self = self_().get();
  const GameControlData* game = game_().get();
  const bool playing = game == nullptr || game->state == GameState::Playing;
  TeamOutbox box;
  motion::MotionRequest request;
  request.pose = "stand";
  if (self == nullptr) {
    outbox_.set(box);
    request_.set(request);
    status_.set(status_value_);
    return;
  }
  const Eigen::Vector2d position(self->x, self->y);
  // A jump is the referee carrying the robot (or a kidnap), not walking: it costs no energy.
  if (havePosition_ && (position - lastPosition_).norm() < 0.2) {
    status_value_.energySpent +=
        (position - lastPosition_).norm() * body_.energyPerMetre / std::max(body_.battery, 0.05);
  }
  lastPosition_ = position;
  havePosition_ = true;

  if (playing && playingSince_ < 0) playingSince_ = t;
  if (playing) {
    for (TaskSpec& task : tasks_) {
      if (!task.added && task.auctioneer == identity_.playerNumber && t - playingSince_ >= task.at) {
        allocator_->addTask(task.nature, task.site);
        task.added = true;
      }
    }
  }

  const alloc::SelfState state = selfState(*self, position);
  heard_.clear();
  if (const TeamInbox* in = inbox_().get(); in && inbox_().writeTime() == now()) {
    for (const InboxEntry& e : in->messages)
      heard_.push_back({static_cast<std::uint8_t>(e.player), e.message});
  }
  out_.clear();
  if (playing) allocator_->step(t, state, heard_, out_);
  for (const alloc::Outgoing& o : out_)
    box.messages.push_back({o.message, 0.0, std::max(0.5, o.expiresIn)});
  outbox_.set(box);

  walkToActiveTask(*self, position, playing, request);
  request_.set(request);
  recordAllocator(t);
  status_.set(status_value_);
}

alloc::SelfState TeamAllocator::selfState(const RobotStateMessage& self, const Eigen::Vector2d& position) {
  // The capability matrix: what this robot could do now (SPEC.md 7.3).
  alloc::HealthReadings health;
  health.fallen = self.fallen;
  health.walkOk = !self.fallen;
  health.localisationConfidence = self.poseConfidence;
  health.batteryFraction = body_.battery;
  const alloc::Availability available =
      alloc::availability(alloc::CapabilityVector::filled(1.0), health, alloc::FeedbackParams{});
  alloc::SelfState state;
  state.player = identity_.playerNumber;
  state.robot.position = position;
  state.robot.speed = body_.speed;
  state.robot.energyPerMetre = body_.energyPerMetre;
  state.robot.battery = body_.battery;
  state.bidKinds = 0;
  for (std::size_t k = 0; k < needs_.size(); ++k) {
    if (alloc::canBid(needs_[k], available)) state.bidKinds |= 1u << k;
  }
  status_value_.canBid = (state.bidKinds & 1u) != 0;
  const auto unmet = alloc::firstUnmetNeed(needs_.front(), available);
  status_value_.cannotBidBecause = unmet ? alloc::describe(*unmet) : "";
  return state;
}

void TeamAllocator::walkToActiveTask(const RobotStateMessage& self, const Eigen::Vector2d& position,
                                     bool playing, motion::MotionRequest& request) {
  // Walk to the active task's target: turn toward it, forward as far as facing it allows.
  const alloc::PlanEntry* active = allocator_->active();
  status_value_.active = active != nullptr;
  status_value_.distanceToGo = 0;
  status_value_.timeLeft = 0;
  if (active == nullptr || !playing || self.fallen) return;
  const Eigen::Vector2d d = active->site.target - position;
  const double heading = std::atan2(d.y(), d.x());
  const double error = std::remainder(heading - self.theta, 2.0 * M_PI);
  request.walk = true;
  request.walkVelocity =
      Eigen::Vector3f(static_cast<float>(body_.speed * std::max(0.0, std::cos(error))), 0.0f,
                      static_cast<float>(std::clamp(walkGain_() * error, -1.0, 1.0)));
  status_value_.origin = active->task.origin;
  status_value_.serial = active->task.serial;
  status_value_.targetX = active->site.target.x();
  status_value_.targetY = active->site.target.y();
  status_value_.distanceToGo = d.norm();
  status_value_.timeLeft = d.norm() / body_.speed;
}

void TeamAllocator::recordAllocator(double t) {
  status_value_.subsumption = allocator_->subsumption();
  status_value_.messagesSent = allocator_->messagesSent();
  const auto& events = allocator_->events();
  for (std::size_t i = status_value_.events.size(); i < events.size() && i < kMaxEvents; ++i) {
    const alloc::AllocationEvent& e = events[i];
    status_value_.events.push_back(
        {e.time, alloc::eventName(e.kind), e.task.origin, e.task.serial, e.round, e.robot, e.detail});
  }
  const auto& decisions = allocator_->decisions();
  for (std::size_t i = status_value_.decisions.size(); i < decisions.size() && i < kMaxEvents; ++i) {
    const auto& d = decisions[i];
    status_value_.decisions.push_back(
        {t, d.task.origin, d.task.serial, d.round, d.winner, d.bidders, d.fitness});
  }
}

}  // namespace splkit
