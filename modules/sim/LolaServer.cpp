#include "modules/sim/LolaServer.h"

#include <algorithm>
#include <array>

#include "framework/Logging.h"

namespace splkit {

namespace {

constexpr std::chrono::milliseconds kSendTimeout{100};

void fnv(std::uint64_t& h, std::span<const std::uint8_t> bytes) {
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
}

}  // namespace

LolaServer::LolaServer(const std::filesystem::path& path, const LolaServerOptions& options)
    : path_(path),
      options_(options),
      listener_(UnixSocket::listen(path)),
      syncListener_(UnixSocket::listen(path.string() + ".sync")) {
  out_.reserve(lola::kSensorMapBytes);
  inbox_.reserve(2 * lola::kMaxMapBytes);
  command_.stiffness.fill(0.0f);
}

void LolaServer::acceptClient() {
  if (UnixSocket sync = syncListener_.accept(); sync.valid()) {
    syncClient_ = std::move(sync);
    syncInbox_.clear();
  }
  UnixSocket fresh = listener_.accept();
  if (!fresh.valid()) return;
  if (client_.valid()) log().warn("LoLA {}: a new client replaces the connected one", path_.string());
  client_ = std::move(fresh);
  inbox_.clear();
  answered_ = true;
  waitFor_ = true;
  stats_.connected = true;
  ++stats_.connections;
  justConnected_ = true;
}

void LolaServer::dropClient(const std::string& why) {
  log().warn("LoLA {}: client gone ({})", path_.string(), why);
  client_.close();
  stats_.connected = false;
  waitFor_ = false;
  justGone_ = true;
}

void LolaServer::sendSensors(const SensorFrame& frame, Time now) {
  acceptClient();
  if (!client_.valid()) return;
  lola::encodeSensorMap(frame, options_.ids, out_);
  std::string error;
  if (!client_.writeAll(out_, kSendTimeout, &error)) {
    ++stats_.sendFailures;
    dropClient("send: " + error);
    return;
  }
  if (firstPacket_ < 0) firstPacket_ = now;
  fnv(digest_, out_);
  ++stats_.packetsSent;
  sentAt_ = std::chrono::steady_clock::now();
  answered_ = false;
}

std::chrono::microseconds LolaServer::patienceLeft() const {
  if (!client_.valid() || answered_) return std::chrono::microseconds(0);
  const std::chrono::microseconds budget = waitFor_ ? options_.answerTimeout : options_.lateAnswerTimeout;
  const auto waited =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - sentAt_);
  return std::max(budget - waited, std::chrono::microseconds(0));
}

void LolaServer::receive() {
  if (!client_.valid()) return;
  std::array<std::uint8_t, 4096> chunk{};
  for (;;) {
    std::string error;
    const long n = client_.readSome(chunk, &error);
    if (n == 0 || (n < 0 && !error.empty())) {
      dropClient(n == 0 ? "closed" : "read: " + error);
      return;
    }
    if (n < 0) break;
    inbox_.insert(inbox_.end(), chunk.begin(), chunk.begin() + n);
  }
  takeMaps();
  takeReports();
}

void LolaServer::sendPermit(const DatagramCounts& totals) {
  if (!syncClient_.valid()) return;
  std::vector<std::uint8_t> permit;
  encodeStepPermit(totals, permit);
  if (!syncClient_.writeAll(permit, kSendTimeout)) syncClient_.close();
}

void LolaServer::takeReports() {
  if (!syncClient_.valid()) {
    if (UnixSocket sync = syncListener_.accept(); sync.valid()) syncClient_ = std::move(sync);
    if (!syncClient_.valid()) return;
  }
  std::array<std::uint8_t, 1024> chunk{};
  for (;;) {
    const long n = syncClient_.readSome(chunk);
    if (n == 0) {
      syncClient_.close();
      break;
    }
    if (n < 0) break;
    syncInbox_.insert(syncInbox_.end(), chunk.begin(), chunk.begin() + n);
  }
  const std::optional<std::size_t> used = takeStepReports(syncInbox_, reported_);
  if (!used) {
    log().warn("LoLA {}: step reports out of step: closing them", path_.string());
    syncClient_.close();
    syncInbox_.clear();
    return;
  }
  syncInbox_.erase(syncInbox_.begin(), syncInbox_.begin() + static_cast<std::ptrdiff_t>(*used));
}

void LolaServer::takeMaps() {
  std::size_t used = 0;
  while (used < inbox_.size()) {
    const std::span<const std::uint8_t> rest(inbox_.data() + used, inbox_.size() - used);
    const lola::Scan scan = lola::scanObject(rest);
    if (scan.status == lola::Scan::Status::Incomplete) break;
    lola::Rejection rejection{
        scan.status == lola::Scan::Status::Oversized ? lola::Reject::Oversized : lola::Reject::Malformed,
        std::to_string(rest.size()) + " bytes dropped to find the next map"};
    std::size_t length = rest.size();
    if (scan.status == lola::Scan::Status::Complete) {
      length = scan.bytes;
      fnv(digest_, rest.first(length));
      const lola::Decoded<lola::ActuatorPacket> d = lola::decodeActuatorMap(rest.first(length));
      if (d.ok()) {
        d.value->applyTo(command_);
        if (!answered_) {
          roundtrips_.push_back(
              std::chrono::duration<float, std::micro>(std::chrono::steady_clock::now() - sentAt_).count());
          ++stats_.answers;
        }
        answered_ = true;
        waitFor_ = true;
        everAnswered_ = true;
        used += length;
        continue;
      }
      rejection = d.rejection;
      answered_ = true;  // it did answer, with something unusable: the joints keep what they had
    }
    ++stats_.rejected[static_cast<std::size_t>(rejection.reason)];
    if (++stats_.rejectedTotal == 1 || stats_.rejectedTotal % 100 == 0)
      log().warn("LoLA {}: actuator map rejected ({} so far): {}: {}", path_.string(), stats_.rejectedTotal,
                 lola::rejectName(rejection.reason), rejection.detail);
    stats_.lastRejection = std::string(lola::rejectName(rejection.reason)) + ": " + rejection.detail;
    used += length;
  }
  inbox_.erase(inbox_.begin(), inbox_.begin() + static_cast<std::ptrdiff_t>(used));
}

void LolaServer::endCycle() {
  if (client_.valid() && !answered_) {
    ++stats_.missed;
    ++misses_;
    waitFor_ = false;  // until it answers again it gets only lateAnswerTimeout
  } else if (client_.valid()) {
    misses_ = 0;
  }
  const bool limp = everAnswered_ && (!client_.valid() || misses_ >= options_.limpAfterMisses);
  if (limp && !limp_) {
    ++stats_.limpPeriods;
    log().warn("LoLA {}: {}: the body goes limp", path_.string(),
               client_.valid() ? "the client missed " + std::to_string(misses_) + " cycles" : "no client");
  }
  limp_ = limp;
  if (limp_) ++stats_.limpCycles;
}

float LolaServer::lastAnswerStiffnessMax() const {
  float m = 0.0f;
  for (float k : command_.stiffness)
    m = std::max(m, k);
  return m;
}

ActuatorFrame LolaServer::command() const {
  if (!limp_) return command_;
  ActuatorFrame limp = command_;
  limp.stiffness.fill(0.0f);
  return limp;
}

}  // namespace splkit
