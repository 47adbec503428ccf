// The command line itself: unknown subcommands and flags, missing and extra arguments, a configuration
// folder that is not one, a log level that does not exist.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

BadInput cli(std::string name, std::vector<std::string> args, std::vector<std::string> mentions) {
  return refused(std::move(name), "cli", std::move(args), std::move(mentions));
}

BadInput ownConfig(std::string name, std::vector<std::string> args, std::vector<std::string> mentions) {
  BadInput c = cli(std::move(name), std::move(args), std::move(mentions));
  c.ownConfig = true;
  return c;
}

}  // namespace

Cases commandLineCases() {
  const std::string image = "{dir}/" + std::string(kCameraImage);
  const std::string packet = dataDir() + "/gc_v18_playing.bin";
  Cases out = {
      cli("unknown_subcommand", {"frob"}, {"frob"}),
      cli("unknown_subcommand_uppercase", {"SIM"}, {"SIM"}),
      cli("unknown_subcommand_dash", {"-x"}, {"-x"}),
      cli("no_subcommand", {}, {"sim"}),
      cli("unknown_global_flag", {"--frob", "sim"}, {"--frob"}),
      cli("sim_unknown_flag", {"sim", "--frob"}, {"--frob"}),
      cli("sim_unknown_flag_value", {"sim", "--frob=1"}, {"--frob"}),
      cli("sim_extra_argument", {"sim", "extra"}, {"extra"}),
      cli("sim_missing_value", {"sim", "--duration"}, {"--duration"}),
      cli("sim_flag_with_a_value", {"sim", "--quiet=7"}, {"--quiet"}),
      cli("sim_flag_with_no", {"sim", "--realtime=no"}, {"--realtime"}),
      cli("sim_bad_fidelity", {"sim", "--fidelity", "fast"}, {"--fidelity", "fast"}),
      cli("sim_bad_perception", {"sim", "--perception", "eyes"}, {"--perception", "eyes"}),
      cli("sim_unknown_scenario", {"sim", "--scenario", "nosuch"}, {"nosuch"}),
      cli("scenarios_unknown_flag", {"scenarios", "--frob"}, {"--frob"}),
      cli("scenarios_extra_argument", {"scenarios", "extra"}, {"extra"}),
      cli("modules_unknown_module", {"modules", "NoSuchModule"}, {"NoSuchModule"}),
      cli("modules_unknown_flag", {"modules", "--frob"}, {"--frob"}),
      cli("bench_unknown_benchmark", {"bench", "frob"}, {"frob"}),
      cli("bench_missing_name", {"bench"}, {"NAME"}),
      cli("bench_unknown_flag", {"bench", "memory", "--frob"}, {"--frob"}),
      cli("vision_missing_image", {"vision"}, {"IMAGE"}),
      cli("vision_unknown_flag", {"vision", image, "--frob"}, {"--frob"}),
      cli("vision_bad_camera", {"vision", image, "--camera", "middle"}, {"--camera", "middle"}),
      cli("vision_extra_argument", {"vision", image, image}, {image}),
      cli("render_missing_output", {"render"}, {"OUT"}),
      cli("render_bad_camera", {"render", "{dir}/r.png", "--camera", "middle"}, {"--camera", "middle"}),
      cli("render_unknown_flag", {"render", "{dir}/r.png", "--frob"}, {"--frob"}),
      cli("gc_missing_subcommand", {"gc"}, {"decode"}),
      cli("gc_unknown_subcommand", {"gc", "encode"}, {"encode"}),
      cli("gc_decode_missing_file", {"gc", "decode"}, {"file"}),
      cli("gc_decode_unknown_league", {"gc", "decode", "--league", "frob", packet}, {"frob"}),
      cli("gc_decode_unknown_flag", {"gc", "decode", packet, "--frob"}, {"--frob"}),
      cli("ahp_missing_file", {"ahp"}, {"file"}),
      cli("ahp_unknown_flag", {"ahp", "{config}/ahp/worked_example.yaml", "--frob"}, {"--frob"}),
      cli("log_level_unknown", {"--log-level", "loud", "scenarios"}, {"loud", "warn"}),
      cli("log_level_empty", {"--log-level", "", "scenarios"}, {"--log-level"}),
      ownConfig("config_missing", {"--config", "{dir}/nowhere", "scenarios"}, {"{dir}/nowhere"}),
      ownConfig("config_is_a_file", {"--config", "{dir}/file", "sim"}, {"{dir}/file"}),
      ownConfig("config_empty_folder", {"--config", "{dir}/empty", "sim"}, {"{dir}/empty"}),
      ownConfig("config_dev_null", {"--config", "/dev/null", "sim"}, {"/dev/null"}),
  };
  for (BadInput& c : out) {
    if (c.name == "cli_config_is_a_file") c.files = {{"file", "x"}};
    if (c.name == "cli_config_empty_folder")
      c.prepare = [](const std::string& dir) { makeFolder(dir + "/empty"); };
  }
  return out;
}

}  // namespace splkit::badinput
