// LocalisationReport::writePictures: localisation.png (LocalisationReport.h says what it shows).

#include <cmath>
#include <limits>

#include "modules/app/LocalisationReport.h"
#include "modules/app/plot/FieldPlot.h"
#include "modules/app/plot/Plot.h"

namespace splkit {

namespace {

constexpr int kPicturePixelsPerMetre = 80;
constexpr int kChartHeight = 300;
// A jump this long between two samples is a teleport (kidnap, return) or a relocalisation, not a walk:
// the path is broken there rather than drawn across the field.
constexpr double kPathJumpMetres = 0.75;

void appendPathPoint(std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!path.empty() && path.back().allFinite() && p.allFinite() && (p - path.back()).norm() > kPathJumpMetres)
    path.emplace_back(nan, nan);
  path.push_back(p);
}

}  // namespace

std::vector<std::string> LocalisationReport::writePictures(const std::filesystem::path& folder,
                                                           const FieldDescription& field,
                                                           const std::vector<int>& robots) const {
  std::vector<plot::FieldPath> paths;
  plot::Chart position, heading, mode;
  position.title = "Position error";
  position.yLabel = "m";
  heading.title = "Heading error";
  heading.yLabel = "deg";
  mode.title = "Filter mode (0 none, 1 particles, 2 Kalman)";
  mode.yLabel = "mode";
  mode.yRange = std::make_pair(0.0, 2.0);
  std::size_t colour = 0;
  for (int robot : robots) {
    const auto found = robots_.find(robot);
    if (found == robots_.end() || found->second.poses.empty()) continue;
    const Trace& tr = found->second;
    const std::string name = "robot " + std::to_string(robot + 1);
    if (colour % 8 == 6) ++colour;  // the palette's black is the truth's
    const plot::Rgb rgb = plot::paletteColor(colour++);
    plot::FieldPath truth{name + " truth", {}, {0, 0, 0}, 2, false, true};
    plot::FieldPath estimate{name + " estimate", {}, rgb, 2, false, true};
    plot::Series pe{name, {}, {}, false, rgb, 2}, he{name, {}, {}, false, rgb, 2},
        me{name, {}, {}, true, rgb, 2};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const PoseSample& s : tr.poses) {
      appendPathPoint(truth.points, s.truth.head<2>());
      appendPathPoint(estimate.points,
                      s.valid ? Eigen::Vector2d(s.estimate.head<2>()) : Eigen::Vector2d(nan, nan));
      pe.x.push_back(s.t);
      he.x.push_back(s.t);
      me.x.push_back(s.t);
      pe.y.push_back(s.valid ? s.positionError : nan);
      he.y.push_back(s.valid ? s.headingError * 180.0 / M_PI : nan);
      me.y.push_back(!s.valid ? 0.0 : s.mode == localisation::FilterMode::Kalman ? 2.0 : 1.0);
    }
    paths.push_back(std::move(truth));
    paths.push_back(std::move(estimate));
    position.series.push_back(std::move(pe));
    heading.series.push_back(std::move(he));
    mode.series.push_back(std::move(me));
    for (const Event& e : tr.events) {
      const plot::Marker m{e.t, (e.kidnap ? "kidnap r" : "return r") + std::to_string(robot + 1)};
      for (plot::Chart* c : {&position, &heading, &mode})
        c->markers.push_back(m);
    }
  }
  if (paths.empty()) return {};
  const cv::Mat top = plot::renderFieldPaths(field, paths, kPicturePixelsPerMetre);
  const cv::Size panel(top.cols, kChartHeight);
  position.xLabel = heading.xLabel = mode.xLabel = "time (s)";
  cv::Mat image;
  cv::vconcat(std::vector<cv::Mat>{top, plot::renderChart(position, panel), plot::renderChart(heading, panel),
                                   plot::renderChart(mode, panel)},
              image);
  const auto file = folder / "localisation.png";
  plot::writePng(file, image);
  return {file.string()};
}

}  // namespace splkit
