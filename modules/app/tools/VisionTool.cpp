#include "modules/app/tools/VisionTool.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/CameraRenderer.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/VisionPipeline.h"
#include "perception/vision/Yuyv.h"

namespace splkit {

namespace {

// A command-line mistake: the message names the option and the value.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

vision::Camera parseCamera(const std::string& name) {
  if (name == "top") return vision::Camera::Top;
  if (name == "bottom") return vision::Camera::Bottom;
  throw UsageError("--camera: '" + name + "' is neither top nor bottom");
}

std::pair<int, int> parseSize(const std::string& text, const std::string& what) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || !in.eof() || w <= 0 || h <= 0) {
    throw UsageError(what + ": '" + text + "' is not a size like 640x480");
  }
  if (w % 2 != 0) throw UsageError(what + ": width " + std::to_string(w) + " is odd; YUYV needs pixel pairs");
  return {w, h};
}

void checkFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw UsageError(what + ": not a finite number");
}

// FACTS 1 joint limits; the head pitch range narrows with yaw (shell contact), linearly here between the
// limits at yaw 0 and at the yaw limit.
void checkPose(const VisionToolOptions& o) {
  checkFinite(o.headYaw, "--head-yaw");
  checkFinite(o.headPitch, "--head-pitch");
  checkFinite(o.torsoHeight, "--torso-height");
  checkFinite(o.torsoRoll, "--torso-roll");
  checkFinite(o.torsoPitch, "--torso-pitch");
  const double yawLimit = 2.0857;
  if (std::abs(o.headYaw) > yawLimit) {
    throw UsageError("--head-yaw " + std::to_string(o.headYaw) + ": outside the NAO's range +-2.0857 rad");
  }
  const double f = std::abs(o.headYaw) / yawLimit;
  const double pitchMin = -0.672 + f * (0.672 - 0.449), pitchMax = 0.5149 - f * (0.5149 - 0.330);
  if (o.headPitch < pitchMin - 1e-9 || o.headPitch > pitchMax + 1e-9) {
    throw UsageError("--head-pitch " + std::to_string(o.headPitch) + ": outside the NAO's range " +
                     std::to_string(pitchMin) + ".." + std::to_string(pitchMax) + " rad at this yaw");
  }
  if (o.torsoHeight < 0.05 || o.torsoHeight > 1.0) {
    throw UsageError("--torso-height " + std::to_string(o.torsoHeight) +
                     ": a NAO's torso is between 0.05 and 1 m above the ground");
  }
  if (std::abs(o.torsoRoll) > std::numbers::pi / 2 || std::abs(o.torsoPitch) > std::numbers::pi / 2) {
    throw UsageError("--torso-roll/--torso-pitch: beyond 90 degrees the robot is lying, not looking");
  }
}

struct LoadedImage {
  std::vector<std::uint8_t> yuyv;
  cv::Mat bgr;
  int width = 0, height = 0;
};

LoadedImage loadImage(const VisionToolOptions& o) {
  LoadedImage img;
  const std::string ext = std::filesystem::path(o.image).extension().string();
  if (!o.size.empty() || ext == ".yuv" || ext == ".yuyv" || ext == ".raw") {
    if (o.size.empty()) throw UsageError(o.image + ": a raw YUYV file needs --size WxH");
    const auto [w, h] = parseSize(o.size, "--size");
    std::ifstream in(o.image, std::ios::binary);
    if (!in) throw vision::ImageError(o.image + ": cannot open");
    img.yuyv.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const std::size_t expected = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 2;
    if (img.yuyv.size() != expected) {
      throw vision::ImageError(o.image + ": " + std::to_string(img.yuyv.size()) + " bytes, but YUYV at " +
                               o.size + " needs " + std::to_string(expected));
    }
    img.width = w;
    img.height = h;
    img.bgr = vision::bgrFromYuyv(vision::YuyvView(img.yuyv.data(), w, h));
    return img;
  }
  if (!std::filesystem::exists(o.image)) throw vision::ImageError(o.image + ": no such file");
  cv::Mat raw = cv::imread(o.image, cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw vision::ImageError(o.image + ": not an image OpenCV can read (PNG or JPG expected)");
  if (raw.depth() != CV_8U) throw vision::ImageError(o.image + ": pixels are not 8 bits per channel");
  if (raw.channels() == 1) {
    throw vision::ImageError(o.image + ": a one-channel (grey) image; vision needs colour (BGR or YUYV)");
  }
  if (raw.channels() == 4) {
    cv::cvtColor(raw, img.bgr, cv::COLOR_BGRA2BGR);
  } else if (raw.channels() == 3) {
    img.bgr = raw;
  } else {
    throw vision::ImageError(o.image + ": " + std::to_string(raw.channels()) + " channels; expected 3");
  }
  img.width = img.bgr.cols;
  img.height = img.bgr.rows;
  if (img.width % 2 != 0) {
    throw vision::ImageError(o.image + ": width " + std::to_string(img.width) +
                             " is odd; camera images come in pixel pairs");
  }
  img.yuyv = vision::yuyvFromBgr(img.bgr);
  return img;
}

nlohmann::json xy(const Eigen::Vector2d& v) {
  return nlohmann::json::array({v.x(), v.y()});
}

vision::JerseyColour jerseyFromName(const std::string& name) {
  for (int c = -1; c <= 9; ++c) {
    const auto colour = static_cast<vision::JerseyColour>(c);
    if (name == vision::jerseyColourName(colour)) return colour;
  }
  throw UsageError("--other: unknown jersey colour '" + name + "'");
}

}  // namespace

nlohmann::json perceptsJson(const vision::CameraPercepts& p) {
  nlohmann::json j;
  j["camera"] = p.camera == 0 ? "top" : "bottom";
  j["width"] = p.width;
  j["height"] = p.height;
  j["balls"] = nlohmann::json::array();
  for (const auto& b : p.balls) {
    j["balls"].push_back({{"u", b.pixel.x()},
                          {"v", b.pixel.y()},
                          {"radius_px", b.radiusPx},
                          {"x", b.position.x()},
                          {"y", b.position.y()},
                          {"sigma", {std::sqrt(b.covariance(0, 0)), std::sqrt(b.covariance(1, 1))}},
                          {"confidence", b.confidence},
                          {"tracked", b.tracked}});
  }
  j["lines"] = nlohmann::json::array();
  for (const auto& l : p.lines) {
    j["lines"].push_back({{"pixel_from", xy(l.pixelFrom)},
                          {"pixel_to", xy(l.pixelTo)},
                          {"from", xy(l.from)},
                          {"to", xy(l.to)},
                          {"confidence", l.confidence}});
  }
  j["intersections"] = nlohmann::json::array();
  for (const auto& i : p.intersections) {
    j["intersections"].push_back({{"type", vision::intersectionTypeName(i.type)},
                                  {"u", i.pixel.x()},
                                  {"v", i.pixel.y()},
                                  {"x", i.position.x()},
                                  {"y", i.position.y()},
                                  {"direction", i.direction},
                                  {"confidence", i.confidence}});
  }
  const auto points = [](const std::vector<vision::PointPercept>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& q : list) {
      a.push_back({{"u", q.pixel.x()},
                   {"v", q.pixel.y()},
                   {"x", q.position.x()},
                   {"y", q.position.y()},
                   {"confidence", q.confidence}});
    }
    return a;
  };
  j["centre_circle"] = points(p.centreCircle);
  j["penalty_marks"] = points(p.penaltyMarks);
  j["goal_posts"] = nlohmann::json::array();
  for (const auto& g : p.goalPosts) {
    j["goal_posts"].push_back({{"u", g.pixelBase.x()},
                               {"v", g.pixelBase.y()},
                               {"top_v", g.pixelTop.y()},
                               {"width_px", g.widthPx},
                               {"x", g.position.x()},
                               {"y", g.position.y()},
                               {"confidence", g.confidence}});
  }
  j["robots"] = nlohmann::json::array();
  for (const auto& r : p.robots) {
    j["robots"].push_back({{"box", {r.box[0], r.box[1], r.box[2], r.box[3]}},
                           {"u", r.pixelFoot.x()},
                           {"v", r.pixelFoot.y()},
                           {"x", r.position.x()},
                           {"y", r.position.y()},
                           {"jersey", vision::jerseyColourName(r.jersey)},
                           {"confidence", r.confidence}});
  }
  j["field_boundary"] = nlohmann::json::array();
  for (const auto& q : p.fieldBoundary.points)
    j["field_boundary"].push_back(xy(q));
  return j;
}

cv::Mat annotatePercepts(const cv::Mat& bgr, const vision::CameraPercepts& p) {
  cv::Mat out = bgr.clone();
  const auto pt = [](const Eigen::Vector2d& v) {
    return cv::Point(static_cast<int>(std::lround(v.x())), static_cast<int>(std::lround(v.y())));
  };
  const int thick = std::max(1, out.cols / 320);
  const double font = 0.35 * std::max(1, out.cols / 320);
  for (std::size_t i = 1; i < p.fieldBoundary.points.size(); ++i) {
    cv::line(out, pt(p.fieldBoundary.points[i - 1]), pt(p.fieldBoundary.points[i]), {0, 255, 255}, thick);
  }
  for (const auto& l : p.lines)
    cv::line(out, pt(l.pixelFrom), pt(l.pixelTo), {255, 0, 0}, thick);
  for (const auto& i : p.intersections) {
    cv::drawMarker(out, pt(i.pixel), {0, 0, 255}, cv::MARKER_CROSS, 12 * thick, thick);
    cv::putText(out, vision::intersectionTypeName(i.type), pt(i.pixel) + cv::Point(5, -5),
                cv::FONT_HERSHEY_SIMPLEX, font, {0, 0, 255}, thick);
  }
  for (const auto& c : p.centreCircle)
    cv::drawMarker(out, pt(c.pixel), {255, 0, 255}, cv::MARKER_DIAMOND, 14 * thick, thick);
  for (const auto& m : p.penaltyMarks)
    cv::drawMarker(out, pt(m.pixel), {255, 0, 255}, cv::MARKER_TILTED_CROSS, 10 * thick, thick);
  for (const auto& g : p.goalPosts) {
    cv::line(out, pt(g.pixelBase), pt(g.pixelTop), {0, 165, 255},
             std::max(thick, static_cast<int>(g.widthPx / 3)));
    cv::circle(out, pt(g.pixelBase), 3 * thick, {0, 165, 255}, cv::FILLED);
  }
  for (const auto& r : p.robots) {
    const cv::Rect box(static_cast<int>(r.box[0]), static_cast<int>(r.box[1]), static_cast<int>(r.box[2]),
                       static_cast<int>(r.box[3]));
    cv::rectangle(out, box, {255, 255, 0}, thick);
    cv::putText(out, vision::jerseyColourName(r.jersey), box.tl() + cv::Point(0, -3),
                cv::FONT_HERSHEY_SIMPLEX, font, {255, 255, 0}, thick);
  }
  for (const auto& b : p.balls) {
    cv::circle(out, pt(b.pixel), std::max(2, static_cast<int>(std::lround(b.radiusPx))), {0, 0, 255}, thick);
    char text[64];
    std::snprintf(text, sizeof text, "%.2f,%.2f", b.position.x(), b.position.y());
    cv::putText(out, text, pt(b.pixel) + cv::Point(static_cast<int>(b.radiusPx) + 3, 0),
                cv::FONT_HERSHEY_SIMPLEX, font, {0, 0, 255}, thick);
  }
  return out;
}

int runVision(const VisionToolOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const vision::Camera camera = parseCamera(o.camera);
    checkPose(o);
    vision::CameraMountParameters mounts;
    if (!o.fov.empty()) {
      if (o.fov.size() != 2 || !(o.fov[0] > 10 && o.fov[0] < 170 && o.fov[1] > 10 && o.fov[1] < 170)) {
        throw UsageError("--fov: two angles in degrees between 10 and 170 expected (horizontal,vertical)");
      }
      mounts.horizontalFov = o.fov[0] * std::numbers::pi / 180;
      mounts.verticalFov = o.fov[1] * std::numbers::pi / 180;
    }
    const LoadedImage img = loadImage(o);
    if (img.width * 3 != img.height * 4) {
      throw vision::ImageError(o.image + ": " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                               " is not 4:3 like the NAO's camera images (1280x960, 640x480, 320x240)");
    }
    if (img.width < 80) throw vision::ImageError(o.image + ": smaller than 80x60; too small to see anything");
    const vision::CameraModel model(vision::cameraIntrinsics(img.width, img.height, mounts),
                                    vision::torsoToRobot(o.torsoHeight, o.torsoRoll, o.torsoPitch) *
                                        vision::cameraToTorso(camera, o.headYaw, o.headPitch, mounts));
    vision::VisionParameters params;
    params.trackBall = false;  // one image: a full detection
    vision::VisionPipeline pipeline(params);
    vision::CameraPercepts percepts =
        pipeline.process(vision::YuyvView(img.yuyv.data(), img.width, img.height), model);
    percepts.camera = static_cast<std::uint8_t>(camera);
    const nlohmann::json j = perceptsJson(percepts);
    out << o.image << " (" << img.width << "x" << img.height << ", " << o.camera
        << " camera): " << percepts.balls.size() << " balls, " << percepts.lines.size() << " lines, "
        << percepts.intersections.size() << " intersections, " << percepts.goalPosts.size() << " goal posts, "
        << percepts.robots.size() << " robots\n";
    for (const auto& b : percepts.balls) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "  ball at (%.0f, %.0f) r %.1f px: %.3f m ahead, %.3f m left, conf %.2f\n", b.pixel.x(),
                    b.pixel.y(), b.radiusPx, b.position.x(), b.position.y(), b.confidence);
      out << line;
    }
    if (!o.json.empty()) {
      std::ofstream f(o.json);
      if (!f) throw std::runtime_error(o.json + ": cannot write");
      f << j.dump(2) << "\n";
      if (!f) throw std::runtime_error(o.json + ": write failed");
      out << "wrote " << o.json << "\n";
    }
    if (!o.annotate.empty()) {
      if (!cv::imwrite(o.annotate, annotatePercepts(img.bgr, percepts))) {
        throw std::runtime_error(o.annotate + ": cannot write the picture (PNG or JPG name expected)");
      }
      out << "wrote " << o.annotate << "\n";
    }
    return 0;
  } catch (const UsageError& e) {
    err << "splkit vision: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "splkit vision: " << e.what() << "\n";
    return 1;
  }
}

namespace {

void checkRenderOptions(const RenderToolOptions& o) {
  if (o.robot.size() != 3) throw UsageError("--robot: x,y,heading expected");
  if (!o.ball.empty() && o.ball.size() != 2) throw UsageError("--ball: x,y expected");
  for (double v : o.robot)
    checkFinite(v, "--robot");
  for (double v : o.ball)
    checkFinite(v, "--ball");
  VisionToolOptions pose;
  pose.headYaw = o.headYaw;
  pose.headPitch = o.headPitch;
  pose.torsoHeight = o.torsoHeight;
  checkPose(pose);
  if (!(o.exposure > 0 && o.exposure <= 4)) throw UsageError("--exposure: between 0 and 4 expected");
  if (!(o.colourTemperature >= 2000 && o.colourTemperature <= 12000)) {
    throw UsageError("--colour-temperature: between 2000 and 12000 K expected");
  }
  if (!(o.noise >= 0 && o.noise <= 64)) throw UsageError("--noise: between 0 and 64 expected");
  if (!(o.blur >= 0 && o.blur <= 1)) throw UsageError("--blur: between 0 and 1 expected");
}

// --other x,y,heading,colour: another robot in the scene.
RenderRobot parseOtherRobot(const std::string& text) {
  std::istringstream in(text);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(in, part, ','))
    parts.push_back(part);
  if (parts.size() != 4) throw UsageError("--other '" + text + "': x,y,heading,colour expected");
  RenderRobot r;
  try {
    r.torsoToField.translation() = Eigen::Vector3d(std::stod(parts[0]), std::stod(parts[1]), r.torsoHeight);
    r.torsoToField.linear() =
        Eigen::AngleAxisd(std::stod(parts[2]), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } catch (const std::exception&) {
    throw UsageError("--other '" + text + "': x, y and heading must be numbers");
  }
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
    const auto [w, h] = parseSize(o.size, "--size");
    checkRenderOptions(o);
    const FieldDescription field = fieldFromConfig(
        Config::loadFile((std::filesystem::path(configDir) / "fields" / "spl2025.yaml").string())
            .root()["field"]);
    const std::vector<std::uint8_t> yuyv = renderScene(o, field, camera, w, h);
    const std::string ext = std::filesystem::path(o.out).extension().string();
    if (ext == ".yuv" || ext == ".yuyv" || ext == ".raw") {
      std::ofstream f(o.out, std::ios::binary);
      f.write(reinterpret_cast<const char*>(yuyv.data()), static_cast<std::streamsize>(yuyv.size()));
      if (!f) throw std::runtime_error(o.out + ": cannot write");
    } else if (!cv::imwrite(o.out, vision::bgrFromYuyv(vision::YuyvView(yuyv.data(), w, h)))) {
      throw std::runtime_error(o.out + ": cannot write the picture (PNG, JPG or .yuv name expected)");
    }
    out << "wrote " << o.out << " (" << w << "x" << h << ", " << o.camera << " camera)\n";
    return 0;
  } catch (const UsageError& e) {
    err << "splkit render: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "splkit render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace splkit
