// splkit bench teamcomm: a whole simulated game of seven against seven with auction traffic on a
// lossy radio (config/bench/teamcomm_game.yaml), then the codec's speed against a checksum of the
// same bytes as the baseline.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "modules/app/SimRun.h"
#include "modules/app/bench/Benchmarks.h"
#include "teamcomm/BitStream.h"
#include "teamcomm/TeamMessage.h"

namespace splkit {

namespace {

// A full packet of the kind the game produces most: state, a bid of three costs (one missing), an
// acknowledgement and a heartbeat.
TeamPacket typicalPacket() {
  TeamPacket p;
  p.teamNumber = 5;
  p.playerNumber = 3;
  p.sequence = 4711;
  RobotStateMessage s;
  s.x = -1.234;
  s.y = 2.1;
  s.theta = 0.7;
  s.poseConfidence = 0.8;
  s.ballKnown = true;
  s.ballX = 0.5;
  s.ballY = -0.25;
  s.ballAge = 1.3;
  s.role = Role::Supporter;
  s.task = {2, 17};
  p.add(s);
  Bid b;
  b.task = {4, 9};
  b.auctioneer = 4;
  b.costs.count = 3;
  b.costs.value = {12.5f, std::nanf(""), 3.2f};
  p.add(b);
  p.add(Acknowledgement{{2, 17}, 0, 0.4});
  p.add(Heartbeat{{2, 17}, 1, 0.4, 20.0f});
  return p;
}

template <class F>
double nanosPer(std::size_t n, F&& f) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i)
    f(i);
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
         static_cast<double>(n);
}

// One whole game: the figures from the robots' and the referee's counters.
// Sums over a game's robots, per team index (team number & 1).
struct RobotTotals {
  std::uint64_t maxBytes = 0;
  std::array<std::uint64_t, 2> sent{}, allocation{}, received{}, rejected{}, expired{}, over1s{};
  std::array<double, 2> delaySum{}, delayMax{};
  nlohmann::json traffic = nlohmann::json::object();
};

RobotTotals robotTotals(const nlohmann::json& summary) {
  RobotTotals s;
  for (const auto& r : summary["robots"]) {
    const std::size_t team = r.at("team").get<std::size_t>() & 1;
    const auto& tc = r.at("teamcomm");
    s.maxBytes = std::max(s.maxBytes, tc["maxPacketBytes"].get<std::uint64_t>());
    s.sent[team] += tc["packetsSentCounted"].get<std::uint64_t>();
    s.allocation[team] += tc["allocationMessagesSent"].get<std::uint64_t>();
    s.received[team] += tc["packetsReceived"].get<std::uint64_t>();
    s.rejected[team] += tc["packetsRejected"].get<std::uint64_t>();
    s.expired[team] += tc["pendingExpired"].get<std::uint64_t>();
    s.over1s[team] += tc["allocationDelayedOver1s"].get<std::uint64_t>();
    s.delaySum[team] += tc["allocationDelayMean"].get<double>() * tc["allocationMessagesSent"].get<double>();
    s.delayMax[team] = std::max(s.delayMax[team], tc["allocationDelayMax"].get<double>());
    if (r.contains("traffic"))
      for (const auto& [k, v] : r["traffic"].items())
        s.traffic[k] = s.traffic.value(k, 0ull) + v.get<std::uint64_t>();
  }
  return s;
}

// The GameController's view of both teams: packets counted, budget, legality, the busiest minute.
void teamFigures(const nlohmann::json& summary, nlohmann::json& out) {
  std::uint64_t perTeam = 0;
  std::int64_t budgetLeft = 65535;
  bool illegal = false;
  std::uint32_t busiest = 0;
  for (const auto& t : summary["teamcomm"]["teams"]) {
    perTeam = std::max(perTeam, t["packets_counted"].get<std::uint64_t>());
    budgetLeft = std::min(budgetLeft, t["message_budget_left"].get<std::int64_t>());
    illegal = illegal || t["illegal_communication"].get<bool>();
    for (const auto& m : t["packets_per_minute"])
      busiest = std::max(busiest, m.get<std::uint32_t>());
  }
  out["packets_per_team_per_game"] = perTeam;
  out["budget_left_min"] = budgetLeft;
  out["illegal_communication"] = illegal;
  out["busiest_minute_packets"] = busiest;
}

void printGame(const nlohmann::json& summary, const RobotTotals& totals, const nlohmann::json& out) {
  std::printf("    %.0f s simulated (rtf %.0f), game %s\n", summary["sim_seconds"].get<double>(),
              summary["rtf"].get<double>(), out["game_state_at_end"].get<std::string>().c_str());
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& t = summary["teamcomm"]["teams"][i];
    std::printf(
        "    team %3d: %4llu packets counted by the GameController (robots counted %llu), budget left %d, "
        "%llu allocation messages, illegal communication: %s\n",
        t["team"].get<int>(), static_cast<unsigned long long>(t["packets_counted"].get<std::uint64_t>()),
        static_cast<unsigned long long>(totals.sent[i]), t["message_budget_left"].get<int>(),
        static_cast<unsigned long long>(totals.allocation[i]),
        t["illegal_communication"].get<bool>() ? "yes" : "no");
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& t = out["per_team"][i];
    std::printf(
        "    team index %zu: allocation messages waited %.3f s on average for the budget (max %.2f s, %llu "
        "over "
        "1 s, %llu expired unsent)\n",
        i, t["allocation_delay_mean_s"].get<double>(), t["allocation_delay_max_s"].get<double>(),
        static_cast<unsigned long long>(totals.over1s[i]),
        static_cast<unsigned long long>(totals.expired[i]));
  }
  std::printf("    auctions: %s\n", totals.traffic.dump().c_str());
  std::printf("    radio: %s\n", summary["network"].dump().c_str());
}

nlohmann::json playGame(const BenchOptions& options, const std::filesystem::path& configDir,
                        const char* label, const std::string& overrides) {
  nlohmann::json out;
  SimOptions sim;
  sim.configDir = configDir;
  sim.scenario = (configDir / "bench" / "teamcomm_game.yaml").string();
  if (options.quick) sim.duration = 75.0;  // into PLAYING, where the auctions start
  sim.physicsThreads = defaultPhysicsThreads();
  sim.overrides = overrides;
  std::printf("  %s: %s (%s)%s%s\n", label, sim.scenario.c_str(), options.quick ? "first 75 s" : "whole game",
              overrides.empty() ? "" : ", ", overrides.c_str());
  const nlohmann::json summary = runSimulation(sim);
  const RobotTotals totals = robotTotals(summary);
  teamFigures(summary, out);
  out["max_message_bytes"] = totals.maxBytes;
  out["game_state_at_end"] = summary.value("game_state", "");
  out["sim_seconds"] = summary["sim_seconds"];
  out["rtf"] = summary["rtf"];
  out["network"] = summary["network"];
  out["traffic"] = totals.traffic;
  out["teams"] = summary["teamcomm"]["teams"];
  for (std::size_t i = 0; i < 2; ++i) {
    out["per_team"].push_back(
        {{"packets_sent_counted", totals.sent[i]},
         {"allocation_messages_sent", totals.allocation[i]},
         {"packets_received", totals.received[i]},
         {"packets_rejected", totals.rejected[i]},
         {"messages_expired_unsent", totals.expired[i]},
         {"allocation_delay_mean_s",
          totals.allocation[i] ? totals.delaySum[i] / static_cast<double>(totals.allocation[i]) : 0.0},
         {"allocation_delay_max_s", totals.delayMax[i]},
         {"allocation_delayed_over_1s", totals.over1s[i]}});
  }
  printGame(summary, totals, out);
  return out;
}

}  // namespace

nlohmann::json benchTeamComm(const BenchOptions& options, const std::filesystem::path& configDir) {
  std::printf("team communication benchmark\n");
  // The game as configured (an auction every 30 s per team, acknowledgements every 10 s: about half
  // of what the budget carries), then the same game with three times the auctions and acknowledgements
  // every 4 s, more than the budget can carry, to show what the governor gives up.
  nlohmann::json out = playGame(options, configDir, "the game", "");
  out["overload"] =
      playGame(options, configDir, "overloaded",
               "modules: {AuctionTraffic: {announce_interval: 10, ack_interval: 4, ack_timeout: 15}}");
  // The codec: encode and decode the typical packet; a CRC-16 over the same bytes is the baseline
  // (every packet must be checksummed at least once anyway).
  const TeamPacket packet = typicalPacket();
  std::array<std::uint8_t, kTeamPacketMaxBytes> bytes{};
  const std::size_t n = encodeTeamPacket(packet, bytes);
  const std::size_t iterations = options.quick ? 20000 : 400000;
  volatile std::size_t sink = 0;
  const double crcNs = nanosPer(iterations, [&](std::size_t i) {
    bytes[0] = static_cast<std::uint8_t>(bytes[0] ^ (i & 1));  // keep the compiler from hoisting it
    sink = sink + crc16(std::span<const std::uint8_t>(bytes.data(), n));
  });
  encodeTeamPacket(packet, bytes);
  TeamPacket varied = packet;
  const double encodeNs = nanosPer(iterations, [&](std::size_t i) {
    varied.sequence = static_cast<std::uint16_t>(i);
    sink = sink + encodeTeamPacket(varied, bytes);
  });
  encodeTeamPacket(packet, bytes);
  const double decodeNs = nanosPer(iterations, [&](std::size_t) {
    const TeamPacketResult r = decodeTeamPacket(std::span<const std::uint8_t>(bytes.data(), n));
    sink = sink + r.packet.count;
  });
  out["typical_packet_bytes"] = n;
  out["encode_ns"] = encodeNs;
  out["decode_ns"] = decodeNs;
  out["crc_ns"] = crcNs;
  out["encode_over_crc"] = encodeNs / crcNs;
  out["decode_over_crc"] = decodeNs / crcNs;
  std::printf(
      "  codec, a %zu-byte packet of 4 messages: encode %.0f ns, decode %.0f ns; CRC-16 of it %.0f ns "
      "(encode %.1fx, decode %.1fx)\n",
      n, encodeNs, decodeNs, crcNs, encodeNs / crcNs, decodeNs / crcNs);
  std::printf(
      "  max_message_bytes %llu (target <= 128), packets_per_team_per_game %llu (target <= 1200); "
      "overloaded: %llu, %llu\n",
      out["max_message_bytes"].get<unsigned long long>(),
      out["packets_per_team_per_game"].get<unsigned long long>(),
      out["overload"]["max_message_bytes"].get<unsigned long long>(),
      out["overload"]["packets_per_team_per_game"].get<unsigned long long>());
  return out;
}

}  // namespace splkit
