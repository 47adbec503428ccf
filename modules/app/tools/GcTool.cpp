#include "modules/app/tools/GcTool.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "framework/BoundedFile.h"
#include "framework/InputLimits.h"

namespace splkit {

namespace {

// A float as the shortest decimal that reads back to the same float, so 0.1f prints as 0.1 rather
// than as the double 0.10000000149011612.
double shortestDouble(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  if (ec != std::errc()) return static_cast<double>(v);
  *end = '\0';
  return std::strtod(buf, nullptr);
}

struct ReadResult {
  std::vector<std::uint8_t> bytes;
  std::string error;
};

// Standard input cannot be sized before reading: read at most one byte past the limit, then stop.
ReadResult readStandardInput(std::istream& in) {
  ReadResult r;
  char chunk[4096];
  while (in && r.bytes.size() <= limits::kGcPacketFileBytes) {
    const std::size_t room = limits::kGcPacketFileBytes + 1 - r.bytes.size();
    in.read(chunk, static_cast<std::streamsize>(std::min(room, sizeof(chunk))));
    const auto n = static_cast<std::size_t>(in.gcount());
    r.bytes.insert(r.bytes.end(), reinterpret_cast<const std::uint8_t*>(chunk),
                   reinterpret_cast<const std::uint8_t*>(chunk) + n);
  }
  if (in.bad()) r.error = "read failed";
  if (r.bytes.size() > limits::kGcPacketFileBytes) {
    r.error = "more than " + formatBytes(limits::kGcPacketFileBytes) +
              ", the limit for a GameController packet (docs/limits.md)";
  }
  return r;
}

ReadResult readInput(const std::string& file) {
  if (file == "-") return readStandardInput(std::cin);
  try {
    const std::string bytes = readBoundedFile(file, limits::kGcPacketFileBytes, "a GameController packet");
    return {std::vector<std::uint8_t>(bytes.begin(), bytes.end()), ""};
  } catch (const InputFileError& e) {
    // what() starts with the path, which the caller's prefix already names.
    const std::string what = e.what();
    const std::string prefix = file + ": ";
    return {{}, what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what};
  }
}

}  // namespace

nlohmann::ordered_json gameControlDataJson(const GameControlData& d) {
  nlohmann::ordered_json j;
  j["header"] = "RGme";
  j["version"] = d.version;
  j["packetNumber"] = d.packetNumber;
  j["playersPerTeam"] = d.playersPerTeam;
  j["competitionPhase"] = d.competitionPhase;
  j["competitionPhaseName"] = competitionPhaseName(d.competitionPhase);
  j["competitionType"] = d.competitionType;
  j["competitionTypeName"] = competitionTypeName(d.competitionType);
  j["gamePhase"] = static_cast<int>(d.gamePhase);
  j["gamePhaseName"] = gamePhaseName(d.gamePhase);
  j["state"] = static_cast<int>(d.state);
  j["stateName"] = gameStateName(d.state);
  j["setPlay"] = static_cast<int>(d.setPlay);
  j["setPlayName"] = setPlayName(d.setPlay);
  j["firstHalf"] = d.firstHalf;
  j["kickingTeam"] = d.kickingTeam;
  j["secsRemaining"] = d.secsRemaining;
  j["secondaryTime"] = d.secondaryTime;
  nlohmann::ordered_json teams = nlohmann::ordered_json::array();
  for (const TeamInfo& t : d.teams) {
    nlohmann::ordered_json team;
    team["teamNumber"] = t.teamNumber;
    team["fieldPlayerColour"] = t.fieldPlayerColour;
    team["fieldPlayerColourName"] = teamColourName(t.fieldPlayerColour);
    team["goalkeeperColour"] = t.goalkeeperColour;
    team["goalkeeperColourName"] = teamColourName(t.goalkeeperColour);
    team["goalkeeper"] = t.goalkeeper;
    team["score"] = t.score;
    team["penaltyShot"] = t.penaltyShot;
    team["singleShots"] = t.singleShots;
    team["messageBudget"] = t.messageBudget;
    nlohmann::ordered_json players = nlohmann::ordered_json::array();
    for (const RobotInfo& p : t.players) {
      players.push_back({{"penalty", static_cast<int>(p.penalty)},
                         {"penaltyName", penaltyName(p.penalty)},
                         {"secsTillUnpenalised", p.secsTillUnpenalised}});
    }
    team["players"] = std::move(players);
    teams.push_back(std::move(team));
  }
  j["teams"] = std::move(teams);
  return j;
}

nlohmann::ordered_json returnDataJson(const GameControlReturnData& d, int returnVersion) {
  nlohmann::ordered_json j;
  j["header"] = "RGrt";
  j["version"] = returnVersion;
  j["playerNum"] = d.playerNum;
  j["teamNum"] = d.teamNum;
  j["fallen"] = d.fallen;
  j["pose"] = {shortestDouble(d.pose[0]), shortestDouble(d.pose[1]), shortestDouble(d.pose[2])};
  j["ballAge"] = shortestDouble(d.ballAge);
  j["ball"] = {shortestDouble(d.ball[0]), shortestDouble(d.ball[1])};
  return j;
}

int runGcDecode(const std::string& file, const std::string& league, int version, std::ostream& out,
                std::ostream& err, bool returnPacket, int returnVersion) {
  const std::string where = "splkit gc decode " + (file == "-" ? std::string("stdin") : file) + ": ";
  GameControllerProtocol protocol;
  try {
    protocol = GameControllerProtocol::make(league, version, returnVersion);
  } catch (const UnsupportedProtocol& e) {
    err << "splkit gc decode: " << e.what() << "\n";
    return 2;
  }
  const ReadResult input = readInput(file);
  if (!input.error.empty()) {
    err << where << input.error << "\n";
    return 1;
  }
  if (returnPacket) {
    const GcReturnDecodeResult r = decodeReturnData(input.bytes, protocol);
    if (!r.ok()) {
      err << where << r.detail;
      if (decodeGameControlData(input.bytes, protocol).ok())
        err << "; it decodes as GameController data without --return";
      err << "\n";
      return 1;
    }
    out << returnDataJson(r.data, protocol.returnVersion).dump(2) << "\n";
  } else {
    const GcDecodeResult r = decodeGameControlData(input.bytes, protocol);
    if (!r.ok()) {
      err << where << r.detail;
      if (decodeReturnData(input.bytes, protocol).ok())
        err << "; it decodes as a return packet with --return";
      err << "\n";
      return 1;
    }
    out << gameControlDataJson(r.data).dump(2) << "\n";
  }
  if (!out) {
    err << where << "cannot write the output\n";
    return 1;
  }
  return 0;
}

}  // namespace splkit
