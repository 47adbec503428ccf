#include "perception/vision/Percepts.h"

namespace splkit::vision {

void recordView(CameraPercepts& percepts, const CameraModel& camera) {
  const CameraIntrinsics& k = camera.intrinsics();
  percepts.width = k.width;
  percepts.height = k.height;
  percepts.intrinsics = {k.fx, k.fy, k.cx, k.cy};
  percepts.cameraToRobot = camera.cameraToGround().matrix();
}

std::optional<CameraModel> viewOf(const CameraPercepts& p) {
  if (!(p.intrinsics.allFinite() && p.cameraToRobot.allFinite())) return std::nullopt;
  CameraIntrinsics k;
  k.width = p.width, k.height = p.height;
  k.fx = p.intrinsics[0], k.fy = p.intrinsics[1], k.cx = p.intrinsics[2], k.cy = p.intrinsics[3];
  if (!k.valid()) return std::nullopt;
  const Eigen::Matrix3d r = p.cameraToRobot.topLeftCorner<3, 3>();
  const bool rigid = (r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 && r.determinant() > 0 &&
                     p.cameraToRobot.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
  if (!rigid) return std::nullopt;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix() = p.cameraToRobot;
  return CameraModel(k, pose);
}

const char* intersectionTypeName(IntersectionType t) {
  switch (t) {
    case IntersectionType::L:
      return "L";
    case IntersectionType::T:
      return "T";
    case IntersectionType::X:
      return "X";
  }
  return "?";
}

const char* jerseyColourName(JerseyColour c) {
  switch (c) {
    case JerseyColour::Unknown:
      return "unknown";
    case JerseyColour::Blue:
      return "blue";
    case JerseyColour::Red:
      return "red";
    case JerseyColour::Yellow:
      return "yellow";
    case JerseyColour::Black:
      return "black";
    case JerseyColour::White:
      return "white";
    case JerseyColour::Green:
      return "green";
    case JerseyColour::Orange:
      return "orange";
    case JerseyColour::Purple:
      return "purple";
    case JerseyColour::Brown:
      return "brown";
    case JerseyColour::Gray:
      return "gray";
  }
  return "?";
}

double FieldBoundaryPercept::vAt(double u) const {
  if (points.empty()) return 0.0;
  if (u <= points.front().x()) return points.front().y();
  if (u >= points.back().x()) return points.back().y();
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (u <= points[i].x()) {
      const Eigen::Vector2d& a = points[i - 1];
      const Eigen::Vector2d& b = points[i];
      const double span = b.x() - a.x();
      return span <= 0 ? b.y() : a.y() + (b.y() - a.y()) * (u - a.x()) / span;
    }
  }
  return points.back().y();
}

}  // namespace splkit::vision
