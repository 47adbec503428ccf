// Every numeric flag against values no reader should take: not numbers, not finite, beyond any sensible
// range, wrapped by a sign.

#include <string>
#include <thread>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

struct Flag {
  std::vector<std::string> command;  // what comes before the flag
  std::string flag;
  std::vector<std::string> bad;  // values bad for this flag in particular
  bool list = false;             // takes "a,b,..." (only the generic values that break any list)
};

const std::vector<std::string>& genericBad() {
  static const std::vector<std::string> values = {"nan", "inf",  "-inf", "1e308", "-1e308", "abc",
                                                  "1x",  "0x10", "1e",   "1..2",  "9e999"};
  return values;
}

std::vector<Flag> flags() {
  const std::string image = "{dir}/" + std::string(kCameraImage);
  const std::vector<std::string> sim = {"sim", "--quiet"};
  const std::vector<std::string> vision = {"vision", image};
  const std::vector<std::string> render = {"render", "{dir}/r.png"};
  const std::vector<std::string> gc = {"gc", "decode", dataDir() + "/gc_v18_playing.bin"};
  return {
      {sim, "--duration", {"0", "-1", "1e12", "1e-9", "-0"}},
      {sim, "--seed", {"-1", "1.5", "1e3", "18446744073709551616", "99999999999999999999999", "+-1"}},
      {sim, "--physics-threads", {"0", "-1", "65", "1.5", "1e9", "4294967297"}},
      {vision, "--head-yaw", {"10", "-10", "1e9"}},
      {vision, "--head-pitch", {"5", "-5"}},
      {vision, "--torso-height", {"-1", "0", "100"}},
      {vision, "--torso-roll", {"10", "-10"}},
      {vision, "--torso-pitch", {"10", "-10"}},
      {vision, "--fov", {"0,0", "-1,47", "200,47", "60,nan", "60,47,3"}, true},
      {render, "--head-yaw", {"10", "-10"}},
      {render, "--head-pitch", {"5", "-5"}},
      {render, "--exposure", {"-1", "0", "1e6"}},
      {render, "--colour-temperature", {"0", "-1", "1e7"}},
      {render, "--noise", {"-1", "1e6"}},
      {render, "--blur", {"-0.5", "2"}},
      {render, "--seed", {"-1", "1.5"}},
      {render, "--robot", {"nan,0,0", "100,0,0", "0,100,0", "0,0,1e9", "1,2,3,4"}, true},
      {render, "--ball", {"nan,0", "100,0", "0,-100", "inf,inf"}, true},
      {render, "--other", {"nan,0,0,red", "100,0,0,red", "0,0,0,mauve", "1,2"}, true},
      {gc, "--version", {"-1", "256", "1e3", "1.5"}},
      {gc, "--return-version", {"-1", "256", "1.5"}},
      {{"bench", "controller"}, "--seconds", {"0", "-1", "1e9"}},
  };
}

BadInput flagCase(const Flag& f, const std::string& value) {
  std::vector<std::string> args = f.command;
  args.push_back(f.flag + "=" + value);
  std::string command;
  for (const std::string& part : f.command) {
    if (part.find('/') != std::string::npos || part.rfind("--", 0) == 0) break;
    command += (command.empty() ? "" : "_") + part;
  }
  return refused(command + "_" + nameSafe(f.flag.substr(2)) + "_" + nameSafe(value), "numbers", args,
                 {f.flag});
}

}  // namespace

Cases flagCases() {
  Cases out;
  for (const Flag& f : flags()) {
    for (const std::string& value : f.bad)
      out.push_back(flagCase(f, value));
    for (const std::string& value : genericBad()) {
      if (f.list && value != "nan" && value != "inf" && value != "abc") continue;
      out.push_back(flagCase(f, value));
    }
  }
  // More physics threads than cores is legal (the results do not change) but only slows the run.
  if (std::thread::hardware_concurrency() < 64) {
    BadInput c =
        refused("sim_physics_threads_more_than_cores", "numbers",
                {"sim", "--quiet", "--duration", "0.1", "--physics-threads", "64"}, {"--physics-threads 64"});
    c.expect = Expect::Warned;
    out.push_back(c);
  }
  return out;
}

}  // namespace splkit::badinput
