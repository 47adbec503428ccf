// `splkit render` (declared in VisionTool.h beside `splkit vision`, whose test images it makes).

#include "modules/app/tools/VisionTool.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <new>
#include <numbers>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "modules/app/OutputFile.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/app/tools/ToolChecks.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/CameraRenderer.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/Yuyv.h"

namespace splkit {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void checkRenderOptions(const RenderToolOptions& o) {
  if (o.robot.size() != 3) throw ToolUsageError("--robot: x,y,heading expected");
  if (!o.ball.empty() && o.ball.size() != 2) throw ToolUsageError("--ball: x,y expected");
  checkWithin(o.robot[0], -kFieldReach, kFieldReach, "--robot: x", "m");
  checkWithin(o.robot[1], -kFieldReach, kFieldReach, "--robot: y", "m");
  checkWithin(o.robot[2], -kTwoPi, kTwoPi, "--robot: heading", "rad");
  for (std::size_t i = 0; i < o.ball.size(); ++i)
    checkWithin(o.ball[i], -kFieldReach, kFieldReach, i == 0 ? "--ball: x" : "--ball: y", "m");
  checkCameraPose(o.headYaw, o.headPitch, o.torsoHeight, 0.0, 0.0);
  if (!(o.exposure > 0 && o.exposure <= 4)) throw ToolUsageError("--exposure: between 0 and 4 expected");
  if (!(o.colourTemperature >= 2000 && o.colourTemperature <= 12000)) {
    throw ToolUsageError("--colour-temperature: between 2000 and 12000 K expected");
  }
  if (!(o.noise >= 0 && o.noise <= 64)) throw ToolUsageError("--noise: between 0 and 64 expected");
  if (!(o.blur >= 0 && o.blur <= 1)) throw ToolUsageError("--blur: between 0 and 1 expected");
}

vision::JerseyColour jerseyFromName(const std::string& name) {
  for (int c = -1; c <= 9; ++c) {
    const auto colour = static_cast<vision::JerseyColour>(c);
    if (name == vision::jerseyColourName(colour)) return colour;
  }
  throw ToolUsageError("--other: unknown jersey colour '" + name + "'");
}

// --other x,y,heading,colour: another robot in the scene.
RenderRobot parseOtherRobot(const std::string& text) {
  std::istringstream in(text);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(in, part, ','))
    parts.push_back(part);
  if (parts.size() != 4) throw ToolUsageError("--other '" + text + "': x,y,heading,colour expected");
  const std::string what = "--other '" + text + "': ";
  const double x = parseNumber(parts[0], what + "x"), y = parseNumber(parts[1], what + "y");
  const double heading = parseNumber(parts[2], what + "heading");
  checkWithin(x, -kFieldReach, kFieldReach, what + "x", "m");
  checkWithin(y, -kFieldReach, kFieldReach, what + "y", "m");
  checkWithin(heading, -kTwoPi, kTwoPi, what + "heading", "rad");
  RenderRobot r;
  r.torsoToField.translation() = Eigen::Vector3d(x, y, r.torsoHeight);
  r.torsoToField.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.jersey = jerseyFromName(parts[3]);
  return r;
}

std::vector<std::uint8_t> renderScene(const RenderToolOptions& o, const FieldDescription& field,
                                      vision::Camera camera, int w, int h) {
  RenderScene scene;
  scene.field = &field;
  if (!o.ball.empty()) {
    RenderBall b;
    b.radius = field.ball.radius;
    b.centre = Eigen::Vector3d(o.ball[0], o.ball[1], b.radius);
    scene.balls.push_back(b);
  }
  for (const std::string& text : o.others)
    scene.robots.push_back(parseOtherRobot(text));
  const vision::CameraModel robotCamera =
      vision::standingCamera(camera, w, h, o.headYaw, o.headPitch, o.torsoHeight);
  Eigen::Isometry3d robotToField = Eigen::Isometry3d::Identity();
  robotToField.translation() = Eigen::Vector3d(o.robot[0], o.robot[1], 0.0);
  robotToField.linear() = Eigen::AngleAxisd(o.robot[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const vision::CameraModel fieldCamera(robotCamera.intrinsics(),
                                        robotToField * robotCamera.cameraToGround());
  ImagingSettings imaging;
  imaging.exposure = o.exposure;
  imaging.colourTemperature = o.colourTemperature;
  imaging.noiseSigma = o.noise;
  imaging.blur = o.blur;
  imaging.seed = o.seed;
  const CameraRenderer renderer(field);
  std::vector<std::uint8_t> yuyv;
  renderer.render(scene, fieldCamera, imaging, yuyv);
  return yuyv;
}

}  // namespace

int runRender(const RenderToolOptions& o, const std::string& configDir, std::ostream& out,
              std::ostream& err) {
  try {
    const vision::Camera camera = parseCamera(o.camera);
    const auto [w, h] = parseImageSize(o.size, "--size");
    checkRenderOptions(o);
    const FieldDescription field = fieldFromConfig(
        Config::loadFile((std::filesystem::path(configDir) / "fields" / "spl2025.yaml").string())
            .root()["field"]);
    const std::vector<std::uint8_t> yuyv = renderScene(o, field, camera, w, h);
    const std::string ext = std::filesystem::path(o.out).extension().string();
    if (ext == ".yuv" || ext == ".yuyv" || ext == ".raw") {
      writeFileAtomically(o.out, std::string_view(reinterpret_cast<const char*>(yuyv.data()), yuyv.size()));
    } else {
      writeImageFile(o.out, vision::bgrFromYuyv(vision::YuyvView(yuyv.data(), w, h)));
    }
    out << "wrote " << o.out << " (" << w << "x" << h << ", " << o.camera << " camera)\n";
    return 0;
  } catch (const ToolUsageError& e) {
    err << "splkit render: " << e.what() << "\n";
    return 2;
  } catch (const cv::Exception&) {
    err << "splkit render: " << o.out << ": rendering the picture failed\n";
  } catch (const std::bad_alloc&) {
    err << "splkit render: " << o.out << ": out of memory while rendering\n";
  } catch (const std::exception& e) {
    err << "splkit render: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace splkit
