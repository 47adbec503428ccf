#include "modules/app/tools/VisionTool.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "modules/app/OutputFile.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/app/tools/ToolChecks.h"
#include "modules/assembly/RobotModels.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/VisionPipeline.h"
#include "perception/vision/Yuyv.h"

namespace splkit {

namespace {

nlohmann::json xy(const Eigen::Vector2d& v) {
  return nlohmann::json::array({v.x(), v.y()});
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

namespace {

void printPercepts(std::ostream& out, const VisionToolOptions& o, const LoadedImage& img,
                   const vision::CameraPercepts& percepts) {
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
}

// Drawing is OpenCV on our own picture, but a percept far outside it could still trip an assertion.
cv::Mat annotateImage(const std::string& path, const cv::Mat& bgr, const vision::CameraPercepts& percepts) {
  try {
    return annotatePercepts(bgr, percepts);
  } catch (const cv::Exception&) {
    throw std::runtime_error(path + ": could not draw the percepts onto the picture");
  }
}

}  // namespace

vision::CameraModel posedCamera(const VisionToolOptions& o, int width, int height, const std::string& what) {
  const vision::Camera camera = parseCamera(o.camera);
  checkCameraPose(o.headYaw, o.headPitch, o.torsoHeight, o.torsoRoll, o.torsoPitch);
  vision::CameraMountParameters mounts;
  if (!o.fov.empty()) {
    if (o.fov.size() != 2 || !(o.fov[0] > 10 && o.fov[0] < 170 && o.fov[1] > 10 && o.fov[1] < 170)) {
      throw ToolUsageError("--fov: two angles in degrees between 10 and 170 expected (horizontal,vertical)");
    }
    mounts.horizontalFov = o.fov[0] * std::numbers::pi / 180;
    mounts.verticalFov = o.fov[1] * std::numbers::pi / 180;
  }
  if (width * 3 != height * 4) {
    throw vision::ImageError(what + ": " + std::to_string(width) + "x" + std::to_string(height) +
                             " is not 4:3 like the NAO's camera images (1280x960, 640x480, 320x240)");
  }
  if (width < 80) throw vision::ImageError(what + ": smaller than 80x60; too small to see anything");
  return vision::CameraModel(vision::cameraIntrinsics(width, height, mounts),
                             vision::torsoToRobot(o.torsoHeight, o.torsoRoll, o.torsoPitch) *
                                 vision::cameraToTorso(camera, o.headYaw, o.headPitch, mounts));
}

namespace {

void checkSingleImageFlags(const VisionToolOptions& o) {
  if (o.only != "all" || !o.split.empty() || !o.annotateDir.empty()) {
    throw ToolUsageError(std::string(o.only != "all"    ? "--only"
                                     : !o.split.empty() ? "--split"
                                                        : "--annotate-dir") +
                         ": only with --annotations (a folder of images with ball boxes)");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(o.image, ec)) {
    throw vision::ImageError(
        o.image + ": is a folder, not a file (to evaluate the images in it, give --annotations FILE)");
  }
}

}  // namespace

int runVision(const VisionToolOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (!o.annotations.empty()) {
      evaluateVisionFolder(o, out);
      return 0;
    }
    checkSingleImageFlags(o);
    const vision::Camera camera = parseCamera(o.camera);
    posedCamera(o, 640, 480, o.image);  // the flags, before the file is read
    const LoadedImage img = loadVisionImage(o.image, o.size);
    const vision::CameraModel model = posedCamera(o, img.width, img.height, o.image);
    vision::VisionParameters params;
    params.trackBall = false;  // one image: a full detection
    // The ball classifier the robot loads (or --model): the same judgement as on the robot.
    vision::VisionPipeline pipeline(
        params, std::make_shared<vision::BallClassifier>(loadBallClassifier(ballModelPath(o))));
    vision::CameraPercepts percepts =
        pipeline.process(vision::YuyvView(img.yuyv.data(), img.width, img.height), model);
    percepts.camera = static_cast<std::uint8_t>(camera);
    printPercepts(out, o, img, percepts);
    if (!o.json.empty()) {
      writeJsonFile(o.json, perceptsJson(percepts));
      out << "wrote " << o.json << "\n";
    }
    if (!o.annotate.empty()) {
      writeImageFile(o.annotate, annotateImage(o.annotate, img.bgr, percepts));
      out << "wrote " << o.annotate << "\n";
    }
    return 0;
  } catch (const ToolUsageError& e) {
    err << "splkit vision: " << e.what() << "\n";
    return 2;
  } catch (const cv::Exception&) {
    // OpenCV's text names its own source files; the pipeline's own errors are ImageError, with ours.
    err << "splkit vision: " << o.image << ": the vision pipeline could not process this image\n";
    return 1;
  } catch (const std::bad_alloc&) {
    err << "splkit vision: " << o.image << ": out of memory while processing the image\n";
    return 1;
  } catch (const std::exception& e) {
    err << "splkit vision: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace splkit
