// GameController packets (`splkit gc decode`), mutated from a captured one (tests/data): cut short, too
// long, another header or version, both teams with one number, noise.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

// RoboCupGameControlData v18 (FACTS.md 5): teams[0] starts at byte 18, teams[1] at 68 (50 bytes each).
constexpr std::size_t kTeam0Number = 18;
constexpr std::size_t kTeam1Number = 68;
constexpr std::size_t kKickingTeam = 13;

BadInput gcCase(std::string name, std::function<std::string(std::string)> mutate,
                std::vector<std::string> mentions, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"gc", "decode"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("{dir}/p.bin");
  BadInput c = refused(std::move(name), "gc", args, std::move(mentions));
  c.prepare = [mutate](const std::string& dir) {
    writeBytes(dir + "/p.bin", mutate(readBytes(dataDir() + "/gc_v18_playing.bin")));
  };
  return c;
}

std::function<std::string(std::string)> setByte(std::size_t at, unsigned char value) {
  return [at, value](std::string p) {
    p[at] = static_cast<char>(value);
    return p;
  };
}

}  // namespace

Cases gcCases() {
  Cases out = {
      gcCase("both_teams_5", setByte(kTeam1Number, 5), {"p.bin", "team"}),
      gcCase("both_teams_12", setByte(kTeam0Number, 12), {"p.bin", "team"}),
      gcCase("kicking_team_neither", setByte(kKickingTeam, 77), {"p.bin", "77"}),
      gcCase("empty", [](std::string) { return std::string(); }, {"p.bin"}),
      gcCase("one_byte", [](std::string p) { return p.substr(0, 1); }, {"p.bin"}),
      gcCase("header_only", [](std::string p) { return p.substr(0, 4); }, {"p.bin"}),
      gcCase("one_short", [](std::string p) { return p.substr(0, p.size() - 1); }, {"p.bin", "117"}),
      gcCase("one_long", [](std::string p) { return p + "x"; }, {"p.bin", "119"}),
      gcCase("doubled", [](std::string p) { return p + p; }, {"p.bin"}),
      gcCase("wrong_header", [](std::string p) { return "RGxx" + p.substr(4); }, {"p.bin", "header"}),
      gcCase("return_header", [](std::string p) { return "RGrt" + p.substr(4); }, {"p.bin"}),
      gcCase("version_17", setByte(4, 17), {"p.bin", "version"}),
      gcCase("version_255", setByte(4, 255), {"p.bin", "version"}),
      gcCase("state_99", setByte(10, 99), {"p.bin", "state"}),
      gcCase("all_ff", [](std::string p) { return std::string(p.size(), '\xff'); }, {"p.bin"}),
      gcCase("noise", [](std::string p) { return randomBytes(p.size(), 11); }, {"p.bin"}),
      gcCase("as_return_packet", [](std::string p) { return p; }, {"p.bin"}, {"--return"}),
  };
  BadInput big = refused("oversized", "gc", {"gc", "decode", "{dir}/p.bin"}, {"p.bin", "limit"});
  big.prepare = [](const std::string& dir) { makeSparseFile(dir + "/p.bin", 100u << 20); };
  out.push_back(big);
  return out;
}

}  // namespace splkit::badinput
