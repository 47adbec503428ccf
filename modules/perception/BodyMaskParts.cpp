#include "modules/perception/BodyMaskParts.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>

namespace splkit {

namespace {

// The box around a link's shape (centre and half extents in the link frame); capsules along x or z.
BodyMaskParts::Shape boxAround(const ShapeDescription& s) {
  using Kind = ShapeDescription::Kind;
  BodyMaskParts::Shape box;
  box.centre = s.at;
  const double r = s.size.x(), halfLength = s.size.y();
  switch (s.kind) {
    case Kind::Box:
      box.halfSize = s.size;
      break;
    case Kind::Sphere:
      box.halfSize = Eigen::Vector3d::Constant(r);
      break;
    case Kind::CapsuleX:
      box.halfSize = {halfLength + r, r, r};
      break;
    case Kind::CapsuleZ:
      box.halfSize = {r, r, halfLength + r};
      break;
    case Kind::None:
      break;
  }
  return box;
}

}  // namespace

BodyMaskParts::BodyMaskParts(const RobotDescription& robot, motion::BodyModel model, double margin)
    : model_(std::move(model)) {
  if (!(margin >= 0.0 && margin <= 0.1))
    throw std::invalid_argument("BodyMaskParts: margin " + std::to_string(margin) + " m is outside [0, 0.1]");
  for (const char* name : kLinks) {
    const int link = robot.linkIndex(name);
    const int modelLink = model_.linkIndex(name);
    if (link < 0 || modelLink != link)
      throw std::invalid_argument(std::string("BodyMaskParts: robot '") + robot.name + "' has no link '" +
                                  name + "' (the body mask needs it)");
    const ShapeDescription& s = robot.links[static_cast<std::size_t>(link)].shape;
    if (s.kind == ShapeDescription::Kind::None)
      throw std::invalid_argument(std::string("BodyMaskParts: link '") + name + "' of robot '" + robot.name +
                                  "' has no shape (the body mask needs one)");
    Shape box = boxAround(s);
    box.link = link;
    if (std::string_view(name).ends_with("AnkleRoll")) {
      // The foot's box in the description is the sole plate the simulator stands on; the foot's shell
      // rises from it to the ankle joint (the link origin, FootHeight 45.19 mm above the sole, FACTS 1),
      // and all of that is in the bottom camera's view.
      const double bottom = box.centre.z() - box.halfSize.z(),
                   top = std::max(box.centre.z() + box.halfSize.z(), 0.0);
      box.centre.z() = 0.5 * (bottom + top);
      box.halfSize.z() = 0.5 * (top - bottom);
    }
    box.halfSize += Eigen::Vector3d::Constant(margin);
    shapes_.push_back(box);
  }
}

void BodyMaskParts::build(const motion::JointAngles& q, const Eigen::Isometry3d& torsoToRobot,
                          std::vector<vision::BodyBox>& out) {
  motion::linkPoses(model_, q, poses_);
  out.resize(shapes_.size());
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& s = shapes_[i];
    vision::BodyBox& b = out[i];
    b.pose = torsoToRobot * poses_[static_cast<std::size_t>(s.link)] * Eigen::Translation3d(s.centre);
    b.halfSize = s.halfSize;
  }
}

}  // namespace splkit
