#include "modules/field/FieldConfig.h"

namespace splkit {

namespace {
void areaInto(const ConfigNode& n, double& length, double& width) {
  n.checkKeys({"length", "width"});
  length = n["length"].asInRange<double>(0.01, 100.0);
  width = n["width"].asInRange<double>(0.01, 100.0);
}
}  // namespace

FieldDescription fieldFromConfig(const ConfigNode& f) {
  if (!f.isDefined()) throw ConfigError(f.location(), "missing 'field' section");
  f.checkKeys({"name", "length", "width", "border", "line_width", "goal_area", "penalty_area", "penalty_mark",
               "centre_circle_diameter", "goal", "ball", "carpet"});
  FieldDescription d;
  d.name = f.required<std::string>("name");
  d.length = f["length"].asInRange<double>(1.0, 100.0);
  d.width = f["width"].asInRange<double>(1.0, 100.0);
  d.border = f["border"].asInRange<double>(0.0, 10.0);
  d.lineWidth = f["line_width"].asInRange<double>(0.001, 1.0);
  areaInto(f["goal_area"], d.goalAreaLength, d.goalAreaWidth);
  areaInto(f["penalty_area"], d.penaltyAreaLength, d.penaltyAreaWidth);
  const ConfigNode mark = f["penalty_mark"];
  mark.checkKeys({"distance", "size"});
  // Every size is positive: a mark, a circle or an area of size 0 would be a marking nothing can see.
  d.penaltyMarkDistance = mark["distance"].asInRange<double>(0.1, 50.0);
  d.penaltyMarkSize = mark["size"].asInRange<double>(0.01, 1.0);
  d.centreCircleDiameter = f["centre_circle_diameter"].asInRange<double>(0.1, 50.0);
  const ConfigNode goal = f["goal"];
  goal.checkKeys({"inner_width", "depth", "height", "post_diameter"});
  d.goal.innerWidth = goal["inner_width"].asInRange<double>(0.1, 20.0);
  d.goal.depth = goal["depth"].asInRange<double>(0.05, 5.0);
  d.goal.height = goal["height"].asInRange<double>(0.1, 5.0);
  d.goal.postDiameter = goal["post_diameter"].asInRange<double>(0.01, 1.0);
  const ConfigNode ball = f["ball"];
  ball.checkKeys({"radius", "mass", "rolling_deceleration", "friction", "restitution"});
  d.ball.radius = ball["radius"].asInRange<double>(0.005, 1.0);
  d.ball.mass = ball["mass"].asInRange<double>(0.001, 10.0);
  d.ball.rollingDeceleration = ball["rolling_deceleration"].asInRange<double>(0.0, 10.0);
  d.ball.friction = ball["friction"].asInRange<double>(0.0, 10.0);
  d.ball.restitution = ball["restitution"].asInRange<double>(0.0, 1.0);
  if (f.has("carpet")) {
    const ConfigNode carpet = f["carpet"];
    carpet.checkKeys({"friction"});
    d.carpetFriction = carpet["friction"].asInRange<double>(0.0, 10.0);
  }
  if (d.penaltyAreaWidth >= d.width || d.goal.innerWidth >= d.width)
    f.fail("areas and goal must fit the field's width");
  if (d.goalAreaLength > d.penaltyAreaLength || d.goalAreaWidth > d.penaltyAreaWidth)
    f["goal_area"].fail("the goal area lies inside the penalty area");
  if (d.penaltyAreaLength >= d.length / 2 || d.penaltyMarkDistance >= d.length / 2)
    f["penalty_area"].fail("the penalty area and mark lie in their own half");
  if (d.centreCircleDiameter >= d.width)
    f["centre_circle_diameter"].fail("the centre circle must fit the field");
  return d;
}

}  // namespace splkit
