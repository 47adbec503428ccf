// Controls: the good inputs every other case starts from (the camera image, the plain scenario, the
// worked AHP example, the captured packet) must be accepted, or a refusal elsewhere could be the base
// input's fault and not the mutation's.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

BadInput control(std::string name, std::vector<std::string> args, std::vector<std::string> mentions) {
  BadInput c = refused(std::move(name), "control", std::move(args), std::move(mentions));
  c.expect = Expect::Accepted;
  return c;
}

}  // namespace

Cases controlCases() {
  BadInput scenario = scenarioCase("plain", scenarioText(""), {"scenario bad"});
  scenario.name = "control_plain_scenario";
  scenario.klass = "control";
  scenario.expect = Expect::Accepted;
  BadInput render = control("render", {"render", "{dir}/r.png"}, {"r.png"});
  render.present = {"r.png"};
  BadInput json = control(
      "vision_json", {"vision", "{dir}/" + std::string(kCameraImage), "--json", "{dir}/p.json"}, {"p.json"});
  json.present = {"p.json"};
  return {
      scenario,
      control("camera_image", {"vision", "{dir}/" + std::string(kCameraImage)}, {"640x480"}),
      json,
      render,
      control("ahp_worked_example", {"ahp", "{config}/ahp/worked_example.yaml"}, {"worked_example.yaml"}),
      control("gc_captured_packet", {"gc", "decode", dataDir() + "/gc_v18_playing.bin"}, {"PLAYING"}),
  };
}

}  // namespace splkit::badinput
