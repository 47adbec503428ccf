// The robot model overridden from a scenario (its `robot:` section lays over config/robots/nao_v6.yaml):
// masses, inertias, lengths and limits no body has.

#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

Cases modelCases() {
  struct ModelCase {
    std::string name, robot, mention;
  };
  const std::vector<ModelCase> cases = {
      {"torso_mass_zero", "{links: {torso: {mass: 0}}}", "mass"},
      {"torso_mass_negative", "{links: {torso: {mass: -1}}}", "mass"},
      {"torso_mass_nan", "{links: {torso: {mass: .nan}}}", "mass"},
      {"torso_mass_text", "{links: {torso: {mass: heavy}}}", "mass"},
      {"head_mass_zero", "{links: {HeadYaw: {mass: 0}}}", "mass"},
      {"head_mass_huge", "{links: {HeadYaw: {mass: 1e9}}}", "mass"},
      {"head_com_nan", "{links: {HeadYaw: {com: [.nan, 0, 0]}}}", "com"},
      {"head_axis_zero", "{links: {HeadYaw: {axis: [0, 0, 0]}}}", "axis"},
      {"torso_box_negative", "{links: {torso: {shape: {box: [-0.05, 0.07, 0.09]}}}}", "shape"},
      {"cycle_zero", "{cycle_ms: 0}", "cycle_ms"},
      {"cycle_negative", "{cycle_ms: -12}", "cycle_ms"},
      {"links_is_a_list", "{links: [1, 2]}", "links"},
      {"unknown_link_parent", "{links: {HeadYaw: {parent: nosuch}}}", "nosuch"},
  };
  Cases out;
  for (const ModelCase& m : cases) {
    BadInput c = scenarioCase(m.name, scenarioText("robot: " + m.robot + "\n"), {"s.yaml:", m.mention});
    c.name = "model_" + m.name;
    c.klass = "model";
    out.push_back(c);
  }
  return out;
}

}  // namespace splkit::badinput
