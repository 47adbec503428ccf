// Scenario files that parse as YAML but make no sense: wrong types, unknown names, robots off the carpet,
// on a goal post or on each other, an impossible ball, numbers nobody means.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

std::string team(const std::string& robots, const std::string& number = "5") {
  return "teams:\n  - number: " + number + "\n    robots: " + robots + "\n";
}

std::string oneRobot(const std::string& fields) {
  return team("[{player: 1, " + fields + "}]");
}

// Cases whose text replaces one top-level key of the plain scenario.
struct KeyCase {
  std::string name, extra, mention;
};

std::vector<KeyCase> topLevel() {
  return {
      {"modules_is_a_list", "modules: [1, 2]\n", "modules"},
      {"modules_is_a_number", "modules: 5\n", "modules"},
      {"modules_unknown_module", "modules: {MotoinScript: {steps: []}}\n", "MotoinScript"},
      {"modules_module_is_a_list", "modules: {MotionScript: [1]}\n", "MotionScript"},
      {"modules_unknown_parameter", "modules: {MotionEngine: {bogus: 1}}\n", "bogus"},
      {"modules_walk_out_of_range", "modules: {MotionEngine: {walk: {max_forward: -3}}}\n", "max_forward"},
      {"modules_walk_not_a_number", "modules: {MotionEngine: {walk: {max_forward: fast}}}\n", "max_forward"},
      {"modules_walk_nan", "modules: {MotionEngine: {walk: {max_forward: .nan}}}\n", "max_forward"},
      {"modules_script_bad_pose", "modules: {MotionScript: {steps: [{at: 0.5, pose: moonwalk}]}}\n",
       "moonwalk"},
      {"unknown_key", "frobnicate: 1\n", "frobnicate"},
      {"duration_zero", "duration: 0\n", "duration"},
      {"duration_negative", "duration: -5\n", "duration"},
      {"duration_nan", "duration: .nan\n", "duration"},
      {"duration_inf", "duration: .inf\n", "duration"},
      {"duration_huge", "duration: 1e12\n", "duration"},
      {"duration_text", "duration: long\n", "duration"},
      {"duration_over_a_week", "duration: 700000\n", "604800"},
      {"event_after_a_week", "events: [{at: 700000, robot: 1, fall: front}]\n", "604800"},
      {"seed_negative", "seed: -1\n", "seed"},
      {"seed_fraction", "seed: 1.5\n", "seed"},
      {"seed_huge", "seed: 99999999999999999999999\n", "seed"},
      {"fidelity_unknown", "fidelity: fast\n", "fidelity"},
      {"physics_hz_zero", "physics_hz: 0\n", "physics_hz"},
      {"physics_hz_huge", "physics_hz: 1e9\n", "physics_hz"},
      {"robot_model_unknown", "robot_model: nao_v9\n", "nao_v9"},
      {"robot_model_escape", "robot_model: ../../../etc/passwd\n", "robot_model"},
      {"threads_unknown", "threads: nothreads\n", "nothreads"},
      {"name_invalid_utf8", "name: bad\xff\xfe\n", "name"},
      {"name_raw_invalid_utf8", "description: caf\xc3\x28\n", "description"},
      {"ball_far_off", "ball: {at: [100, 0]}\n", "ball"},
      {"ball_nan", "ball: {at: [.nan, 0]}\n", "ball"},
      {"ball_too_fast", "ball: {at: [0, 0], velocity: [141, 0]}\n", "velocity"},
      {"ball_velocity_inf", "ball: {at: [0, 0], velocity: [.inf, 0]}\n", "velocity"},
      {"ball_at_one_number", "ball: {at: [1]}\n", "at"},
      {"game_bad_state", "game: {state: dancing}\n", "dancing"},
      {"game_same_team_numbers", "game: {team_numbers: [5, 5]}\n", "team_numbers"},
      {"game_team_number_255", "game: {team_numbers: [255, 6]}\n", "team_numbers"},
      {"game_half_zero", "game: {half_seconds: 0}\n", "half_seconds"},
      {"sensors_negative_noise", "sensors: {imu_noise: -1}\n", "sensors"},
      {"network_loss_over_one", "network: {loss: 2}\n", "loss"},
      {"cameras_odd_size", "cameras: {top: [7, 7]}\n", "top"},
      {"events_not_a_list", "events: 5\n", "events"},
      {"event_unknown_kind", "events: [{at: 1, robot: 1, dance: true}]\n", "dance"},
      {"event_negative_time", "events: [{at: -1, robot: 1, pause: motion}]\n", "at"},
      {"event_no_such_robot", "events: [{at: 1, robot: 9, fall: front}]\n", "robot"},
      {"event_bad_fall", "events: [{at: 1, robot: 1, fall: sideways}]\n", "sideways"},
      {"event_kidnap_off_carpet", "events: [{at: 1, robot: 1, kidnap: [50, 0, 0]}]\n", "kidnap"},
      {"event_kidnap_nan", "events: [{at: 1, robot: 1, kidnap: [.nan, 0, 0]}]\n", "kidnap"},
      {"event_ball_too_fast", "events: [{at: 1, ball: [0, 0, 200, 0]}]\n", "ball"},
      {"event_kick_nan", "events: [{at: 1, kick: [.nan, 0]}]\n", "kick"},
  };
}

}  // namespace

Cases scenarioCases() {
  Cases out;
  for (const KeyCase& k : topLevel())
    out.push_back(scenarioCase(k.name, scenarioText(k.extra), {"s.yaml:", k.mention}));
  const std::string r2 = "{player: 2, at: [1.0, 0.0, 0.0]}";
  const std::vector<KeyCase> teams = {
      {"pose_unknown", oneRobot("at: [-1, 0, 0], pose: moonwalk"), "moonwalk"},
      {"robot_far_off_carpet", oneRobot("at: [100, 0, 0]"), "at"},
      {"robot_beside_carpet", oneRobot("at: [0, 3.9, 0]"), "at"},
      {"robot_nan_position", oneRobot("at: [.nan, 0, 0]"), "at"},
      {"robot_inf_yaw", oneRobot("at: [0, 0, .inf]"), "at"},
      {"robot_on_goal_post", oneRobot("at: [4.5, 0.8, 0]"), "post"},
      {"robot_on_own_goal_post", oneRobot("at: [-4.5, -0.8, 0]"), "post"},
      {"robot_two_numbers", oneRobot("at: [1, 2]"), "at"},
      {"robot_player_zero", team("[{player: 0, at: [-1, 0, 0]}]"), "player"},
      {"robot_player_21", team("[{player: 21, at: [-1, 0, 0]}]"), "player"},
      {"robot_player_twice", team("[{player: 1, at: [-1, 0, 0]}, {player: 1, at: [1, 0, 0]}]"), "player"},
      {"robots_on_each_other", team("[{player: 1, at: [0, 0, 0]}, {player: 2, at: [0.1, 0, 0]}]"), "at"},
      {"robot_lying_sideways", oneRobot("at: [-1, 0, 0], lying: sideways"), "sideways"},
      {"robot_unknown_key", oneRobot("at: [-1, 0, 0], colour: red"), "colour"},
      {"team_number_255", team("[{player: 1, at: [-1, 0, 0]}]", "255"), "number"},
      {"team_number_zero", team("[{player: 1, at: [-1, 0, 0]}]", "0"), "number"},
      {"team_number_256", team("[{player: 1, at: [-1, 0, 0]}]", "256"), "number"},
      {"teams_same_number",
       team("[{player: 1, at: [-1, 0, 0]}]") + "  - number: 5\n    robots: [" + r2 + "]\n", "number"},
      {"teams_three",
       team("[{player: 1, at: [-1, 0, 0]}]") + "  - number: 6\n    robots: []\n  - number: 7\n"
                                               "    robots: []\n",
       "teams"},
      {"team_eight_robots",
       team("[{player: 1, at: [-4, 0, 0]}, {player: 2, at: [-3, 0, 0]}, {player: 3, at: [-2, 0, 0]}, "
            "{player: 4, at: [-1, 0, 0]}, {player: 5, at: [0, 1, 0]}, {player: 6, at: [1, 0, 0]}, "
            "{player: 7, at: [2, 0, 0]}, {player: 8, at: [3, 0, 0]}]"),
       "robots"},
      {"teams_is_a_map", "teams: {number: 5}\n", "teams"},
      {"robots_is_text", team("many"), "robots"},
  };
  for (const KeyCase& k : teams)
    out.push_back(scenarioCase(k.name, scenarioText("", k.extra), {"s.yaml:", k.mention}));
  // A kidnap onto where another robot starts (robots move; the check compares start positions).
  out.push_back(scenarioCase("event_kidnap_onto_robot",
                             scenarioText("events: [{at: 1, robot: 1, kidnap: [1.0, 0.05, 0]}]\n",
                                          team("[{player: 1, at: [-1, 0, 0]}, " + r2 + "]")),
                             {"s.yaml:", "kidnap"}));
  out.push_back(scenarioCase("empty_file", "", {"s.yaml", "empty"}));
  out.push_back(scenarioCase("only_comments", "# a scenario to be written\n", {"s.yaml", "empty"}));
  out.push_back(
      scenarioCase("two_documents", scenarioText("") + "---\nname: other\n", {"s.yaml:", "document"}));
  out.push_back(scenarioCase("tab_indented", "name: x\nteams:\n\t- number: 5\n", {"s.yaml:"}));
  out.push_back(scenarioCase("unclosed_bracket", "name: [x\n", {"s.yaml:"}));
  // Legal but unusual: a ball faster than any NAO kick sends it (a few m/s), slower than impossible.
  BadInput fast = scenarioCase("ball_fast_but_possible",
                               scenarioText("ball: {at: [0, 0], velocity: [8, 0]}\n"), {"s.yaml:", "8 m/s"});
  fast.expect = Expect::Warned;
  out.push_back(fast);
  return out;
}

}  // namespace splkit::badinput
