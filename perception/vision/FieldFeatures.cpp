#include "perception/vision/FieldFeatures.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace splkit::vision {

namespace {

using Vec2 = Eigen::Vector2d;

constexpr std::uint8_t kUnknown = 0, kGreen = 1, kWhite = 2;

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// How much ground one image pixel covers at a horizontal distance d from a camera at height h with
// focal length f (pixels): along the view (stretched by the grazing angle) and across it.
double radialFootprint(double d, double h, double f) {
  return (d * d + h * h) / (h * f);
}
double lateralFootprint(double d, double h, double f) {
  return std::sqrt(d * d + h * h) / f;
}

// A straight piece of field line in the robot frame, with the points it was fitted to.
struct Segment {
  std::vector<Vec2> pts;
  std::vector<float> widths;  // run width (m) at each point
  bool alongView = false;     // found by scans across the view direction's normal
  Vec2 centre = Vec2::Zero(), dir = Vec2::UnitX();
  double t0 = 0, t1 = 0;  // extent along dir from centre
  Vec2 from() const { return centre + t0 * dir; }
  Vec2 to() const { return centre + t1 * dir; }
  double length() const { return t1 - t0; }
};

void fit(Segment& s) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : s.pts)
    c += p;
  c /= static_cast<double>(s.pts.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : s.pts) {
    const Vec2 d = p - c;
    sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  s.centre = c;
  s.dir = Vec2(std::cos(angle), std::sin(angle));
  s.t0 = 1e9, s.t1 = -1e9;
  for (const Vec2& p : s.pts) {
    const double t = (p - c).dot(s.dir);
    s.t0 = std::min(s.t0, t), s.t1 = std::max(s.t1, t);
  }
}

double rmsResidual(const Segment& s) {
  double sum = 0;
  const Vec2 n(-s.dir.y(), s.dir.x());
  for (const Vec2& p : s.pts)
    sum += std::pow((p - s.centre).dot(n), 2);
  return std::sqrt(sum / s.pts.size());
}

struct Run {
  int scan;
  float centre;
  float width;  // m
};

// A vertical object (a robot's leg, a post) projects onto the ground as a streak pointing away from the
// camera whose width grows with the distance, while a field line keeps its width.
bool looksVertical(const Segment& s, const Vec2& cam) {
  if (!s.alongView || s.pts.size() < 6) return false;
  const Vec2 bearing = (s.centre - cam).normalized();
  if (std::abs(bearing.dot(s.dir)) < std::cos(25.0 * M_PI / 180)) return false;
  double sd = 0, sw = 0, sdd = 0, sdw = 0;
  const double n = static_cast<double>(s.pts.size());
  double dMin = 1e9, dMax = 0;
  for (std::size_t i = 0; i < s.pts.size(); ++i) {
    const double d = (s.pts[i] - cam).norm(), w = s.widths[i];
    sd += d, sw += w, sdd += d * d, sdw += d * w;
    dMin = std::min(dMin, d), dMax = std::max(dMax, d);
  }
  const double den = n * sdd - sd * sd;
  if (dMax < 1.15 * dMin || den <= 1e-12) return false;
  const double slope = (n * sdw - sd * sw) / den, icpt = (sw - slope * sd) / n;
  const double wNear = icpt + slope * dMin, wFar = icpt + slope * dMax;
  // Proportional growth would give wFar / wNear = dMax / dMin; a line gives about 1.
  return wNear > 0 && wFar > wNear * (1.0 + 0.5 * (dMax / dMin - 1.0)) && wFar - wNear > 0.02;
}

// A chain of run centres that continue each other from scan to scan: one stretch of line.
struct Chain {
  std::vector<Vec2> pts;  // robot frame
  std::vector<float> widths;
  int lastScan = 0;
  float lastCentre = 0;
  bool open = true;
};

}  // namespace

Vec2 BirdsEyeView::toGround(double col, double row) const {
  const Vec2 ex(std::cos(yaw), std::sin(yaw)), ey(-std::sin(yaw), std::cos(yaw));
  return origin + cell * (col * ex + row * ey);
}

Vec2 BirdsEyeView::toCell(const Vec2& ground) const {
  const Vec2 ex(std::cos(yaw), std::sin(yaw)), ey(-std::sin(yaw), std::cos(yaw));
  const Vec2 d = ground - origin;
  return Vec2(d.dot(ex), d.dot(ey)) / cell;
}

FieldFeatureDetector::FieldFeatureDetector(const FieldFeatureParameters& params) : params_(params) {
  if (params.birdsEyeCell < 0.005 || params.birdsEyeCell > 0.2) {
    throw std::invalid_argument("field features: birdsEyeCell must lie in [0.005, 0.2] m, is " +
                                std::to_string(params.birdsEyeCell));
  }
  if (params.birdsEyeRange < 0.5)
    throw std::invalid_argument("field features: birdsEyeRange must be >= 0.5 m");
  if (params.boundaryColumns < 2) throw std::invalid_argument("field features: boundaryColumns must be >= 2");
  if (params.lineWidth <= 0 || params.centreCircleRadius <= 0 || params.goalPostDiameter <= 0) {
    throw std::invalid_argument(
        "field features: line width, circle radius and post diameter must be positive");
  }
}

FieldBoundaryPercept FieldFeatureDetector::detectBoundary(const YuyvView& image, const CameraModel& camera,
                                                          const FieldColour& colour) const {
  if (image.empty()) throw ImageError("field boundary: empty image");
  checkYuyvSize(image.width, image.height, "field boundary");
  FieldBoundaryPercept out;
  if (!colour.valid) return out;
  const int W = image.width, H = image.height, n = params_.boundaryColumns;
  const int step = std::max(1, H / 240);
  // Lines, balls and robots inside the field interrupt the green; a gap longer than this ends the field.
  const int maxGap = std::max(8, H / 8);
  std::vector<Vec2> pts;
  pts.reserve(n);
  for (int k = 0; k < n; ++k) {
    const int u = std::min(W - 1, static_cast<int>(std::lround(k * (W - 1.0) / (n - 1))));
    const double hv = camera.horizonV(u + 0.5);
    if (std::isnan(hv) || hv >= H) continue;
    const int vTop = hv > 0 ? static_cast<int>(std::ceil(hv)) : 0;
    int top = -1, run = 0, gap = 0;
    for (int v = H - 1 - (H - 1) % step; v >= vTop; v -= step) {
      if (colour.isGreen(image.y(u, v), image.cb(u, v), image.cr(u, v))) {
        ++run;
        // A few green samples in a row: noisy samples of a grey floor do not lift the boundary.
        if (run >= 4) top = v, gap = 0;
      } else {
        run = 0;
        gap += step;
        if (top >= 0 && gap > maxGap) break;
      }
    }
    if (top >= 0) pts.emplace_back(u + 0.5, top <= step ? 0 : top);
  }
  if (pts.size() < 2) return out;
  // Single columns far above both neighbours are green things off the field, not its edge.
  std::vector<Vec2> kept;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0 && i + 1 < pts.size() && pts[i].y() < 0.5 * (pts[i - 1].y() + pts[i + 1].y()) - 0.025 * H)
      continue;
    kept.push_back(pts[i]);
  }
  // The field is convex, so its image edge is a convex function v(u): the lower hull in v of the column
  // tops ignores the dents of robots and other things standing in front of it.
  std::vector<Vec2> hull;
  for (const Vec2& p : kept) {
    while (hull.size() >= 2 &&
           cross(hull[hull.size() - 1] - hull[hull.size() - 2], p - hull[hull.size() - 2]) <= 0) {
      hull.pop_back();
    }
    hull.push_back(p);
  }
  // Report it at every column, from the image's left edge to its right.
  FieldBoundaryPercept h;
  h.points = hull;
  for (int k = 0; k < n; ++k) {
    const double u = k * (W - 1.0) / (n - 1) + 0.5;
    out.points.emplace_back(u, std::clamp(h.vAt(u), 0.0, H - 1.0));
  }
  out.points.front().x() = 0.0;
  out.points.back().x() = W;
  return out;
}

void FieldFeatureDetector::detect(const YuyvView& image, const CameraModel& camera, const FieldColour& colour,
                                  const FieldBoundaryPercept& boundary, CameraPercepts& out,
                                  BirdsEyeView* view) const {
  checkImageMatchesCamera(image, camera, "field features");
  const CameraIntrinsics& K = camera.intrinsics();
  if (!colour.valid || boundary.points.empty()) return;
  const int W = image.width, H = image.height;
  const double camH = camera.position().z();
  if (camH <= 0.05) return;
  const Vec2 camXY = camera.position().head<2>();
  const FieldFeatureParameters& P = params_;

  // --- Colour classes at full row and half column resolution (one sample per YUYV pair) below the
  // boundary: far lines are only a pixel or two high, so rows are not skipped.
  const int su = W >= 480 ? 2 : 1;
  const int cw = W / su;
  std::vector<int> bnd(cw);
  int vStart = H;
  for (int k = 0; k < cw; ++k) {
    bnd[k] = std::max(0, static_cast<int>(std::ceil(boundary.vAt(su * k + 0.5 * su))));
    vStart = std::min(vStart, bnd[k]);
  }
  cv::Mat cls(H, cw, CV_8U, cv::Scalar(kUnknown));
  for (int v = vStart; v < H; ++v) {
    const std::uint8_t* row = image.row(v);
    std::uint8_t* o = cls.ptr<std::uint8_t>(v);
    for (int k = 0; k < cw; ++k) {
      if (v < bnd[k]) continue;
      int y, cu, cr;
      if (su == 2) {
        const std::uint8_t* p = row + 4 * k;
        y = (p[0] + p[2] + 1) >> 1, cu = p[1], cr = p[3];
      } else {
        y = row[2 * k], cu = row[4 * (k / 2) + 1], cr = row[4 * (k / 2) + 3];
      }
      o[k] = colour.isWhite(y, cu, cr) ? kWhite : (colour.isGreen(y, cu, cr) ? kGreen : kUnknown);
    }
  }

  // --- Bird's-eye view: a grid aligned with the camera's heading, covering the ground seen below the
  // boundary up to the range.
  const Eigen::Matrix3d R = camera.cameraToGround().linear();
  Vec2 heading = R.col(0).head<2>();
  if (heading.norm() < 0.2) heading += R.col(2).head<2>();  // looking straight down: image up is ahead
  const double yaw = std::atan2(heading.y(), heading.x());
  const Vec2 ex(std::cos(yaw), std::sin(yaw)), ey(-std::sin(yaw), std::cos(yaw));
  double fMin = 1e9, fMax = -1e9, lMin = 1e9, lMax = -1e9;
  const auto extend = [&](double u, double v) {
    const Vec2 px(u, v);
    auto g = camera.pixelToGround(px);
    Vec2 d;
    if (g) {
      d = *g - camXY;
      if (d.norm() > P.birdsEyeRange) d *= P.birdsEyeRange / d.norm();
    } else {
      const Eigen::Vector3d r = camera.groundRay(px);
      if (r.head<2>().norm() < 1e-9) return;
      d = r.head<2>().normalized() * P.birdsEyeRange;
    }
    const double f = d.dot(ex), l = d.dot(ey);
    fMin = std::min(fMin, f), fMax = std::max(fMax, f), lMin = std::min(lMin, l), lMax = std::max(lMax, l);
  };
  for (int i = 0; i <= 16; ++i) {
    const double u = i * (W - 1.0) / 16 + 0.5;
    extend(u, std::min(H - 0.5, boundary.vAt(u) + 1.0));
    extend(u, H - 0.5);
  }
  for (int i = 1; i < 8; ++i) {
    extend(0.5, boundary.vAt(0.5) + i * (H - boundary.vAt(0.5)) / 8);
    extend(W - 0.5, boundary.vAt(W - 0.5) + i * (H - boundary.vAt(W - 0.5)) / 8);
  }
  fMin = std::max(fMin, 0.05);
  if (fMax <= fMin + 0.1 || lMax <= lMin + 0.1) return;
  const double cell = P.birdsEyeCell;
  const int cols = std::min(1000, static_cast<int>(std::ceil((fMax - fMin) / cell)));
  const int rows = std::min(1000, static_cast<int>(std::ceil((lMax - lMin) / cell)));
  BirdsEyeView bev;
  bev.cell = cell;
  bev.yaw = yaw;
  bev.origin = camXY + fMin * ex + lMin * ey;
  {
    Eigen::Matrix3d C;  // destination cell (c, r) -> robot-frame ground point (homogeneous)
    C << cell * ex.x(), cell * ey.x(), bev.origin.x() + 0.5 * cell * (ex.x() + ey.x()), cell * ex.y(),
        cell * ey.y(), bev.origin.y() + 0.5 * cell * (ex.y() + ey.y()), 0, 0, 1;
    Eigen::Matrix3d S;  // full-resolution pixel -> class image sample
    S << 1.0 / su, 0, -0.5, 0, 1.0, -0.5, 0, 0, 1;
    const Eigen::Matrix3d M = S * camera.groundToImage() * C;
    cv::Matx33d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        m(i, j) = M(i, j);
    cv::warpPerspective(cls, bev.classes, m, cv::Size(cols, rows), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                        cv::BORDER_CONSTANT, cv::Scalar(kUnknown));
  }
  const double fpxV = K.fy, fpxU = K.fx / su;

  // --- Line points: runs of white between green along the grid's rows (they cross lines running
  // across the view) and columns (lines running along it), no wider than a line seen at that distance.
  std::vector<Segment> pieces;
  std::vector<Vec2> shortBlobs;  // centres of short chains: penalty mark candidates
  const auto scanAll = [&](bool alongForward) {
    // alongForward: scans run along a grid row (cells c), one scan per row r.
    const int nScans = alongForward ? rows : cols, nAlong = alongForward ? cols : rows;
    std::vector<Chain> chains;
    std::vector<Chain> done;
    std::vector<std::uint8_t> line(nAlong);
    for (int s = 0; s < nScans; ++s) {
      if (alongForward) {
        const std::uint8_t* p = bev.classes.ptr<std::uint8_t>(s);
        std::copy(p, p + nAlong, line.begin());
      } else {
        for (int a = 0; a < nAlong; ++a)
          line[a] = bev.classes.at<std::uint8_t>(a, s);
      }
      std::vector<Run> runs;
      for (int a = 0; a < nAlong;) {
        if (line[a] != kWhite) {
          ++a;
          continue;
        }
        int b = a;
        while (b + 1 < nAlong && line[b + 1] == kWhite)
          ++b;
        const double c = 0.5 * (a + b + 1);
        const Vec2 cellPos = alongForward ? Vec2(c, s + 0.5) : Vec2(s + 0.5, c);
        const Vec2 g = bev.toGround(cellPos.x(), cellPos.y());
        const double d = (g - camXY).norm();
        const double foot = alongForward ? radialFootprint(d, camH, fpxV) : lateralFootprint(d, camH, fpxU);
        // A soft (blurred or defocused) edge leaves a pixel of neither white nor green between them,
        // which far away covers several cells.
        const int gap = 2 + std::min(4, static_cast<int>(foot / cell));
        bool greenBefore = false, greenAfter = false;
        for (int k = 1; k <= gap && !greenBefore && a - k >= 0; ++k)
          greenBefore = line[a - k] == kGreen;
        for (int k = 1; k <= gap && !greenAfter && b + k < nAlong; ++k)
          greenAfter = line[b + k] == kGreen;
        if (greenBefore && greenAfter) {
          const double maxWidth = 1.8 * P.lineWidth + 2.5 * foot + cell;
          if ((b - a + 1) * cell <= maxWidth)
            runs.push_back({s, static_cast<float>(c), static_cast<float>((b - a + 1) * cell)});
        }
        a = b + 1;
      }
      // Continue chains: a line within 45 degrees of the scan's normal moves at most a cell per scan.
      std::vector<bool> used(chains.size(), false);
      for (const Run& r : runs) {
        int best = -1;
        float bestD = 1e9f;
        for (std::size_t i = 0; i < chains.size(); ++i) {
          if (used[i]) continue;
          const int ds = r.scan - chains[i].lastScan;
          const float d = std::abs(r.centre - chains[i].lastCentre);
          if (ds >= 1 && ds <= 4 && d <= 1.6f * ds + 0.5f && d < bestD) best = static_cast<int>(i), bestD = d;
        }
        const Vec2 cellPos = alongForward ? Vec2(r.centre, r.scan + 0.5) : Vec2(r.scan + 0.5, r.centre);
        if (best < 0) {
          chains.push_back({});
          used.push_back(true);
          best = static_cast<int>(chains.size()) - 1;
        } else {
          used[best] = true;
        }
        Chain& ch = chains[best];
        ch.pts.push_back(bev.toGround(cellPos.x(), cellPos.y()));
        ch.widths.push_back(r.width);
        ch.lastScan = r.scan;
        ch.lastCentre = r.centre;
      }
      // Retire chains that have not continued for a while.
      for (std::size_t i = 0; i < chains.size();) {
        if (s - chains[i].lastScan > 4) {
          done.push_back(std::move(chains[i]));
          chains[i] = std::move(chains.back());
          chains.pop_back();
        } else {
          ++i;
        }
      }
    }
    for (Chain& c : chains)
      done.push_back(std::move(c));
    // Split each chain into straight pieces where it bends (the centre circle, corners).
    for (const Chain& ch : done) {
      if (ch.pts.size() < 2) continue;
      if (!alongForward && ch.pts.size() >= 6) {
        Segment whole;
        whole.pts = ch.pts;
        whole.widths = ch.widths;
        whole.alongView = true;
        fit(whole);
        if (looksVertical(whole, camXY)) continue;
      }
      const double extent = (ch.pts.front() - ch.pts.back()).norm();
      if (extent < 0.2) {
        Vec2 m = Vec2::Zero();
        for (const Vec2& p : ch.pts)
          m += p;
        shortBlobs.push_back(m / ch.pts.size());
        if (extent < 0.1 || ch.pts.size() < 4) continue;
      }
      std::vector<std::pair<int, int>> stack{{0, static_cast<int>(ch.pts.size()) - 1}};
      while (!stack.empty()) {
        const auto [i0, i1] = stack.back();
        stack.pop_back();
        const Vec2 a = ch.pts[i0], b = ch.pts[i1];
        const Vec2 dir = (b - a).norm() > 1e-9 ? Vec2((b - a).normalized()) : Vec2::UnitX();
        double worst = 0;
        int iw = -1;
        for (int i = i0 + 1; i < i1; ++i) {
          const double dev = std::abs(cross(dir, ch.pts[i] - a));
          const double tol = 0.03 + 0.5 * radialFootprint((ch.pts[i] - camXY).norm(), camH, fpxV);
          if (dev / tol > worst) worst = dev / tol, iw = i;
        }
        if (worst > 1.0 && iw - i0 >= 2 && i1 - iw >= 2) {
          stack.push_back({i0, iw});
          stack.push_back({iw, i1});
          continue;
        }
        if (i1 - i0 + 1 < 4) continue;
        Segment seg;
        seg.pts.assign(ch.pts.begin() + i0, ch.pts.begin() + i1 + 1);
        seg.widths.assign(ch.widths.begin() + i0, ch.widths.begin() + i1 + 1);
        seg.alongView = !alongForward;
        fit(seg);
        if (seg.length() >= 0.08 && !looksVertical(seg, camXY)) pieces.push_back(std::move(seg));
      }
    }
  };
  scanAll(true);
  scanAll(false);

  // --- Goal posts: white columns rising above the boundary whose foot stands on the green; a vertical
  // post would be a streak pointing away from the camera in the bird's-eye view, so lines found there
  // are dropped.
  const auto white = [&](int u, int v) {
    return colour.isWhite(image.y(u, v), image.cb(u, v), image.cr(u, v));
  };
  const auto green = [&](int u, int v) {
    return colour.isGreen(image.y(u, v), image.cb(u, v), image.cr(u, v));
  };
  std::vector<std::pair<double, double>> postWedges;  // bearing and half-angle behind each post's foot
  std::vector<double> postDistances;
  for (int u = 0; u < W;) {
    const int vb = static_cast<int>(boundary.vAt(u + 0.5));
    const int probe = vb - 3;
    if (probe < 1 || !white(u, probe)) {
      u += 2;
      continue;
    }
    int u1 = u;
    while (u1 + 2 < W && white(u1 + 2, std::max(1, static_cast<int>(boundary.vAt(u1 + 2.5)) - 3)))
      u1 += 2;
    const int u0 = u;
    u = u1 + 2;
    const int uc = (u0 + u1) / 2;
    // The foot: down from the boundary to where the green starts.
    int v = std::max(0, static_cast<int>(boundary.vAt(uc + 0.5)) - 3), misses = 0;
    for (; v < H - 1; ++v) {
      if (green(uc, v)) {
        if (++misses >= 2) break;
      } else {
        misses = 0;
      }
    }
    if (v >= H - 1) continue;
    const int foot = v - 1;
    // The width: the median over rows between the boundary and the foot, leaving out the bottom quarter
    // where the post stands on the goal line, whose white merges with it.
    const int vb0 = std::max(0, static_cast<int>(boundary.vAt(uc + 0.5)) - 3);
    std::vector<std::pair<int, int>> spans;
    for (int k = 0; k < 5; ++k) {
      const int wv = vb0 + (foot - vb0) * 3 * k / 20;
      if (!white(uc, wv)) continue;
      int l = uc, r = uc;
      while (l > 0 && white(l - 1, wv))
        --l;
      while (r < W - 1 && white(r + 1, wv))
        ++r;
      spans.push_back({r - l + 1, (l + r) / 2});
    }
    if (spans.empty()) continue;
    std::sort(spans.begin(), spans.end());
    const double width = spans[spans.size() / 2].first;
    const int ucFoot = spans[spans.size() / 2].second;
    const Vec2 footPx(ucFoot + 0.5, foot + 0.5);
    const auto g = camera.pixelToGround(footPx);
    if (!g) continue;
    const Vec2 radial = (*g - camXY).normalized();
    // The foot pixel is where the green starts: the near edge of the goal line the post stands behind.
    const Vec2 centre = *g + radial * (0.5 * P.goalPostDiameter + P.lineWidth);
    const Eigen::Vector3d centre3(centre.x(), centre.y(), 0.0);
    const double range3 = (centre3 - camera.position()).norm();
    const double expected = K.fx * P.goalPostDiameter / range3;
    if (width < 0.5 * expected || width > 2.0 * expected + 2) continue;
    // It must stand up: white up to half the goal's height above the foot (or the image top).
    const auto topPx = camera.pointToPixel(Eigen::Vector3d(centre.x(), centre.y(), 0.5 * P.goalHeight));
    if (!topPx) continue;
    const int vCheckEnd = std::max(0, static_cast<int>(topPx->y()));
    int gaps = 0, vt = foot;
    for (; vt > vCheckEnd; vt -= 2) {
      const int uu = std::clamp(static_cast<int>(ucFoot + (topPx->x() - footPx.x()) * (foot - vt) /
                                                              std::max(1.0, footPx.y() - topPx->y())),
                                0, W - 1);
      if (!white(uu, vt) && !white(std::max(0, uu - 1), vt) && !white(std::min(W - 1, uu + 1), vt)) {
        if (++gaps > 2) break;
      } else {
        gaps = 0;
      }
    }
    if (vt > vCheckEnd + 4) continue;
    GoalPostPercept post;
    post.pixelBase = footPx;
    post.pixelTop = Vec2(ucFoot + 0.5, std::max(0, vt) + 0.5);
    post.widthPx = width;
    post.position = centre;
    post.covariance = camera.groundCovariance(footPx, P.pixelSigma, P.tiltSigma);
    post.confidence = std::clamp(1.0 - std::abs(width / expected - 1.0), 0.3, 1.0);
    out.goalPosts.push_back(post);
    const Vec2 rel = centre - camXY;
    postWedges.push_back({std::atan2(rel.y(), rel.x()), std::atan2(P.goalPostDiameter, rel.norm()) + 0.02});
    postDistances.push_back(rel.norm());
  }

  // The goal's net and frame lie beyond the goal line, outside the field: drop what was found there.
  // The goal line is the longest piece passing through a post (or the line through two posts).
  for (const GoalPostPercept& post : out.goalPosts) {
    const Segment* goalLine = nullptr;
    for (const Segment& sg : pieces) {
      const Vec2 n(-sg.dir.y(), sg.dir.x());
      const double t = (post.position - sg.centre).dot(sg.dir);
      if (std::abs((post.position - sg.centre).dot(n)) > 0.12 || t < sg.t0 - 1.0 || t > sg.t1 + 1.0) continue;
      if (sg.length() >= 0.25 && (!goalLine || sg.length() > goalLine->length())) goalLine = &sg;
    }
    Vec2 dir;
    if (goalLine) {
      dir = goalLine->dir;
    } else if (out.goalPosts.size() == 2) {
      dir = (out.goalPosts[1].position - out.goalPosts[0].position).normalized();
    } else {
      continue;
    }
    Vec2 n(-dir.y(), dir.x());
    if (n.dot(post.position - camXY) < 0) n = -n;
    std::vector<Segment> kept;
    for (Segment& sg : pieces) {
      bool beyond = true;
      for (const Vec2& q : sg.pts)
        beyond = beyond && (q - post.position).dot(n) > 0.12;
      if (!beyond) kept.push_back(std::move(sg));
    }
    pieces = std::move(kept);
  }

  // --- Centre circle: every straight piece short enough to be a chord of the circle votes for the two
  // centres at the circle's radius on either side; the centre with the most votes is refined on all
  // points of its pieces with the radius fixed.
  const double Rc = P.centreCircleRadius;
  std::vector<bool> onCircle(pieces.size(), false);
  {
    std::vector<std::pair<Vec2, int>> votes;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Segment& s = pieces[i];
      const double L = s.length();
      if (L < 0.12 || L > 1.3) continue;
      const Vec2 mid = s.centre + 0.5 * (s.t0 + s.t1) * s.dir, n(-s.dir.y(), s.dir.x());
      const double off = std::sqrt(std::max(0.0, Rc * Rc - 0.25 * L * L));
      votes.push_back({mid + off * n, static_cast<int>(i)});
      votes.push_back({mid - off * n, static_cast<int>(i)});
    }
    int bestCount = 0;
    Vec2 best = Vec2::Zero();
    for (const auto& [c, i] : votes) {
      int count = 0;
      for (const auto& [c2, j] : votes)
        count += (c2 - c).norm() < 0.15 ? 1 : 0;
      if (count > bestCount) bestCount = count, best = c;
    }
    if (bestCount >= 3) {
      Vec2 centre = best;
      std::vector<Vec2> support;
      for (int iter = 0; iter < 5; ++iter) {
        // Pieces whose points all lie near the circle support it.
        support.clear();
        std::fill(onCircle.begin(), onCircle.end(), false);
        for (std::size_t i = 0; i < pieces.size(); ++i) {
          double worst = 0;
          for (const Vec2& p : pieces[i].pts)
            worst = std::max(worst, std::abs((p - centre).norm() - Rc));
          if (worst < 0.07 + 0.02 * (pieces[i].centre - camXY).norm()) {
            onCircle[i] = true;
            support.insert(support.end(), pieces[i].pts.begin(), pieces[i].pts.end());
          }
        }
        if (support.size() < 8) break;
        // Gauss-Newton on the centre with the radius fixed.
        Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
        Vec2 b = Vec2::Zero();
        for (const Vec2& p : support) {
          const Vec2 d = centre - p;
          const double r = d.norm();
          if (r < 1e-6) continue;
          const Vec2 J = d / r;
          A += J * J.transpose();
          b -= J * (r - Rc);
        }
        if (std::abs(A.determinant()) < 1e-9) break;
        centre += A.ldlt().solve(b);
      }
      // Enough of the circle must be seen, over a wide enough angle, to tell it from a straight line.
      double span = 0;
      if (support.size() >= 12) {
        std::vector<double> angles;
        for (const Vec2& p : support)
          angles.push_back(std::atan2(p.y() - centre.y(), p.x() - centre.x()));
        std::sort(angles.begin(), angles.end());
        double maxGap = angles.front() + 2 * M_PI - angles.back();
        for (std::size_t i = 1; i < angles.size(); ++i)
          maxGap = std::max(maxGap, angles[i] - angles[i - 1]);
        span = 2 * M_PI - maxGap;
      }
      double rms = 0;
      for (const Vec2& p : support)
        rms += std::pow((p - centre).norm() - Rc, 2);
      rms = support.empty() ? 1.0 : std::sqrt(rms / support.size());
      // Where the bird's-eye view sees the circle's path, it must be white nearly all along: a circle
      // inscribed in a corner touches its two lines but runs over green between them.
      int seen = 0, whiteOnPath = 0;
      for (int k = 0; k < 90; ++k) {
        const Vec2 radial(std::cos(k * M_PI / 45), std::sin(k * M_PI / 45));
        bool any = false, isWhite = false;
        for (int o = -2; o <= 2; ++o) {
          const Vec2 c = bev.toCell(centre + (Rc + o * cell) * radial);
          const int ci = static_cast<int>(std::floor(c.x())), ri = static_cast<int>(std::floor(c.y()));
          if (ci < 0 || ri < 0 || ci >= cols || ri >= rows) continue;
          const std::uint8_t k2 = bev.classes.at<std::uint8_t>(ri, ci);
          any = any || k2 != kUnknown;
          isWhite = isWhite || k2 == kWhite;
        }
        seen += any ? 1 : 0;
        whiteOnPath += isWhite ? 1 : 0;
      }
      if (span > 1.0 && rms < 0.05 && seen >= 12 && whiteOnPath >= 0.75 * seen) {
        PointPercept c;
        c.position = centre;
        if (auto px = camera.pointToPixel({centre.x(), centre.y(), 0})) c.pixel = *px;
        c.covariance = camera.groundCovariance(c.pixel, P.pixelSigma, P.tiltSigma);
        if (!camera.inImage(c.pixel)) {
          // The centre itself is not in view: judge by the nearest supporting point instead.
          c.covariance = camera.groundCovariance(*camera.pointToPixel({support[0].x(), support[0].y(), 0}),
                                                 P.pixelSigma, P.tiltSigma) +
                         Eigen::Matrix2d::Identity() * 0.01;
        }
        c.confidence = std::min(1.0, span / 3.0) * std::clamp(1.0 - rms / 0.05, 0.2, 1.0);
        out.centreCircle.push_back(c);
      } else {
        std::fill(onCircle.begin(), onCircle.end(), false);
      }
    } else {
      std::fill(onCircle.begin(), onCircle.end(), false);
    }
  }

  // --- Merge the straight pieces of one line (found by both scan directions, or split by an occluder).
  std::vector<Segment> segs;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (!onCircle[i]) segs.push_back(std::move(pieces[i]));
  }
  std::sort(segs.begin(), segs.end(),
            [](const Segment& a, const Segment& b) { return a.length() > b.length(); });
  std::vector<bool> gone(segs.size(), false);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (gone[i]) continue;
    bool merged = true;
    while (merged) {
      merged = false;
      for (std::size_t j = i + 1; j < segs.size(); ++j) {
        if (gone[j]) continue;
        Segment& a = segs[i];
        const Segment& b = segs[j];
        // Short pieces far away have poor directions; their offsets below bound the merge.
        const double maxAngle = std::min(a.length(), b.length()) < 0.6 ? 15.0 : 8.0;
        if (std::abs(a.dir.dot(b.dir)) < std::cos(maxAngle * M_PI / 180)) continue;
        const Vec2 n(-a.dir.y(), a.dir.x());
        const double dist = (b.centre - camXY).norm();
        const double tol = 0.06 + 0.015 * dist;
        if (std::abs((b.from() - a.centre).dot(n)) > tol || std::abs((b.to() - a.centre).dot(n)) > tol)
          continue;
        const double tb0 = (b.from() - a.centre).dot(a.dir), tb1 = (b.to() - a.centre).dot(a.dir);
        const double gap = std::max(std::min(tb0, tb1) - a.t1, a.t0 - std::max(tb0, tb1));
        if (gap > P.maxMergeGap) continue;
        Segment m;
        m.pts = a.pts;
        m.pts.insert(m.pts.end(), b.pts.begin(), b.pts.end());
        m.widths = a.widths;
        m.widths.insert(m.widths.end(), b.widths.begin(), b.widths.end());
        m.alongView = a.alongView && b.alongView;
        fit(m);
        if (rmsResidual(m) > 0.03 + 0.01 * dist) continue;
        a = std::move(m);
        gone[j] = true;
        merged = true;
      }
    }
  }
  std::vector<Segment> lines;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (!gone[i] && segs[i].length() >= P.minLineLength && segs[i].pts.size() >= 8 &&
        !looksVertical(segs[i], camXY))
      lines.push_back(segs[i]);
  }

  // The net's bottom edges: from a post straight away from the camera (the goal line instead passes
  // through the post), and, between two posts, anything farther than both.
  if (!out.goalPosts.empty()) {
    std::vector<Segment> kept;
    for (Segment& sg : lines) {
      bool net = false;
      for (const GoalPostPercept& post : out.goalPosts) {
        const double dp = (post.position - camXY).norm();
        const Vec2 ends[2] = {sg.from(), sg.to()};
        for (int e = 0; e < 2; ++e) {
          if ((ends[e] - post.position).norm() < 0.2 && (ends[1 - e] - camXY).norm() > dp + 0.15) net = true;
        }
      }
      if (out.goalPosts.size() == 2) {
        const Vec2 a0 = out.goalPosts[0].position - camXY, a1 = out.goalPosts[1].position - camXY;
        const double far = std::max(a0.norm(), a1.norm());
        bool allBehind = true;
        for (const Vec2& e : {sg.from(), sg.to()}) {
          const Vec2 r = e - camXY;
          const bool between = cross(a0, r) * cross(a0, a1) > 0 && cross(a1, r) * cross(a1, a0) > 0;
          allBehind = allBehind && between && r.norm() > far + 0.1;
        }
        net = net || allBehind;
      }
      if (!net) kept.push_back(std::move(sg));
    }
    lines = std::move(kept);
  }
  if (!postWedges.empty()) {
    std::vector<Segment> kept;
    for (Segment& s : lines) {
      bool behindPost = false;
      for (std::size_t i = 0; i < postWedges.size(); ++i) {
        int inside = 0;
        for (const Vec2& e : {s.from(), s.to()}) {
          const Vec2 rel = e - camXY;
          const double da = std::remainder(std::atan2(rel.y(), rel.x()) - postWedges[i].first, 2 * M_PI);
          inside += std::abs(da) < postWedges[i].second && rel.norm() > postDistances[i] - 0.15 ? 1 : 0;
        }
        behindPost = behindPost || inside == 2;
      }
      if (!behindPost) kept.push_back(std::move(s));
    }
    lines = std::move(kept);
  }

  // A short piece pointing away from the camera whose far end runs into something that is neither green
  // nor white, though in view, is most likely the foot of a robot or a leg rather than a field line.
  {
    std::vector<Segment> kept;
    for (Segment& sg : lines) {
      const Vec2 bearing = (sg.centre - camXY).normalized();
      bool suspicious = false;
      if (sg.length() < 0.8 && std::abs(bearing.dot(sg.dir)) > std::cos(25.0 * M_PI / 180)) {
        const Vec2 far = (sg.from() - camXY).norm() > (sg.to() - camXY).norm() ? sg.from() : sg.to();
        const Vec2 out2 = (far - camXY).normalized();
        int inView = 0, blocked = 0;
        for (double t = 0.04; t <= 0.2; t += 0.04) {
          const Vec2 q = far + t * out2;
          const auto px = camera.pointToPixel({q.x(), q.y(), 0.0});
          if (!px || !camera.inImage(*px, 1) || px->y() < boundary.vAt(px->x()) + 1) continue;
          ++inView;
          const int k = std::min(cw - 1, static_cast<int>(px->x()) / su), v = static_cast<int>(px->y());
          blocked += cls.at<std::uint8_t>(v, k) == kUnknown ? 1 : 0;
        }
        suspicious = inView >= 2 && blocked * 2 > inView;
      }
      if (!suspicious) kept.push_back(std::move(sg));
    }
    lines = std::move(kept);
  }

  // Chords of the found circle that escaped as short straight lines.
  if (!out.centreCircle.empty()) {
    const Vec2 cc = out.centreCircle.front().position;
    std::vector<Segment> kept;
    for (Segment& sg : lines) {
      const double tol = 0.08 + 0.02 * (sg.centre - camXY).norm();
      const bool chord = std::abs((sg.from() - cc).norm() - Rc) < tol &&
                         std::abs((sg.to() - cc).norm() - Rc) < tol &&
                         std::abs((sg.centre - cc).norm() - Rc) < tol;
      if (!chord) kept.push_back(std::move(sg));
    }
    lines = std::move(kept);
  }

  const auto groundPercept = [&](const Vec2& g, Vec2& pixel, Eigen::Matrix2d& cov) {
    const auto px = camera.pointToPixel({g.x(), g.y(), 0.0});
    pixel = px ? *px : Vec2::Zero();
    cov = px ? camera.groundCovariance(*px, P.pixelSigma, P.tiltSigma) : Eigen::Matrix2d::Identity();
  };
  for (const Segment& s : lines) {
    LinePercept lp;
    lp.from = s.from();
    lp.to = s.to();
    if (auto a = camera.pointToPixel({lp.from.x(), lp.from.y(), 0})) lp.pixelFrom = *a;
    if (auto b = camera.pointToPixel({lp.to.x(), lp.to.y(), 0})) lp.pixelTo = *b;
    lp.confidence =
        std::clamp(s.length() / 1.5, 0.2, 1.0) * std::clamp(1.0 - rmsResidual(s) / 0.05, 0.2, 1.0);
    out.lines.push_back(lp);
  }

  // --- Intersections of lines at right angles: each line either passes the crossing point or ends at it.
  // An end only counts where the bird's-eye view shows green beyond it (not an image border, the
  // boundary or an occluder cutting the line short).
  const auto seenBeyond = [&](const Vec2& p, const Vec2& d) {
    int known = 0, total = 0;
    for (double t = 0.08; t <= 0.3; t += 0.04) {
      const Vec2 c = bev.toCell(p + t * d);
      const int ci = static_cast<int>(std::floor(c.x())), ri = static_cast<int>(std::floor(c.y()));
      ++total;
      if (ci < 0 || ri < 0 || ci >= cols || ri >= rows) continue;
      known += bev.classes.at<std::uint8_t>(ri, ci) == kGreen ? 1 : 0;
    }
    return known * 3 >= total * 2;
  };
  enum class Rel { Passes, Ends, None };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const Segment& a = lines[i];
      const Segment& b = lines[j];
      const double c = std::abs(a.dir.dot(b.dir));
      if (c > 0.35) continue;
      const double den = cross(a.dir, b.dir);
      const double ta = cross(b.centre - a.centre, b.dir) / den;
      const Vec2 p = a.centre + ta * a.dir;
      const double dist = (p - camXY).norm();
      const auto relation = [&](const Segment& s, Vec2& away) {
        const double t = (p - s.centre).dot(s.dir);
        const double ext = std::min(t - s.t0, s.t1 - t);
        const double passTol = P.passTolerance + 0.01 * dist, endTol = P.endTolerance + 0.01 * dist;
        const double gapTol = 0.35 + 0.05 * dist;
        away = (t - s.t0 < s.t1 - t) ? s.dir : Vec2(-s.dir);
        if (ext >= passTol) return Rel::Passes;
        if (ext <= endTol && ext >= -gapTol) return seenBeyond(p, -away) ? Rel::Ends : Rel::None;
        return Rel::None;
      };
      Vec2 awayA, awayB;
      const Rel ra = relation(a, awayA), rb = relation(b, awayB);
      if (ra == Rel::None || rb == Rel::None) continue;
      IntersectionPercept ip;
      if (ra == Rel::Passes && rb == Rel::Passes) {
        ip.type = IntersectionType::X;
        ip.direction = std::atan2(a.dir.y(), a.dir.x());
      } else if (ra == Rel::Ends && rb == Rel::Ends) {
        ip.type = IntersectionType::L;
        const Vec2 bis = awayA + awayB;
        ip.direction = std::atan2(bis.y(), bis.x());
      } else {
        ip.type = IntersectionType::T;
        const Vec2 stem = ra == Rel::Ends ? awayA : awayB;
        ip.direction = std::atan2(stem.y(), stem.x());
      }
      ip.position = p;
      groundPercept(p, ip.pixel, ip.covariance);
      ip.confidence = std::min(a.length(), b.length()) >= 0.6 ? 0.9 : 0.6;
      out.intersections.push_back(ip);
    }
  }
  // The centre circle crosses the lines through its centre (the halfway line) in an X.
  if (!out.centreCircle.empty()) {
    const Vec2 cc = out.centreCircle.front().position;
    for (const Segment& s : lines) {
      const Vec2 n(-s.dir.y(), s.dir.x());
      if (std::abs((cc - s.centre).dot(n)) > 0.15) continue;
      const double tc = (cc - s.centre).dot(s.dir);
      for (const double side : {-1.0, 1.0}) {
        const double t = tc + side * Rc;
        if (t < s.t0 - 0.3 || t > s.t1 + 0.3) continue;
        IntersectionPercept ip;
        ip.type = IntersectionType::X;
        ip.position = s.centre + t * s.dir;
        ip.direction = std::atan2(s.dir.y(), s.dir.x());
        groundPercept(ip.position, ip.pixel, ip.covariance);
        if (!camera.inImage(ip.pixel) || ip.pixel.y() < boundary.vAt(ip.pixel.x())) continue;
        ip.confidence = 0.8;
        out.intersections.push_back(ip);
      }
    }
  }

  // One corner seen through pieces of its lines gives several answers; a line seen passing is stronger
  // evidence than one seen ending (an end may be a gap), so X beats T beats L.
  {
    auto& xs = out.intersections;
    std::stable_sort(xs.begin(), xs.end(), [](const IntersectionPercept& p, const IntersectionPercept& q) {
      return static_cast<int>(p.type) > static_cast<int>(q.type);
    });
    std::vector<IntersectionPercept> kept;
    for (const IntersectionPercept& x : xs) {
      bool dup = false;
      for (const IntersectionPercept& k : kept) {
        dup = dup || (k.position - x.position).norm() < 0.25 + 0.05 * (x.position - camXY).norm();
      }
      if (!dup) kept.push_back(x);
    }
    xs = std::move(kept);
  }

  // --- Penalty marks: a small white blob, isolated on green.
  std::vector<Vec2> marks;
  for (const Vec2& m : shortBlobs) {
    bool dup = false;
    for (const Vec2& o : marks)
      dup = dup || (o - m).norm() < 0.15;
    if (dup) continue;
    const double d = (m - camXY).norm();
    // Farther away a broken-up line leaves blobs like a mark; marks lie well away from every line (the
    // centre mark, on the halfway line, is not a penalty mark).
    if (d > 4.0) continue;
    bool nearLine = false;
    for (const Segment& sg : lines) {
      const double t = std::clamp((m - sg.centre).dot(sg.dir), sg.t0, sg.t1);
      nearLine = nearLine || (sg.centre + t * sg.dir - m).norm() < 0.3;
    }
    if (nearLine) continue;
    const double foot = radialFootprint(d, camH, fpxV);
    const double inner = 0.12 + 1.5 * foot, outer = inner + 0.12;
    const Vec2 mc = bev.toCell(m);
    const int reach = static_cast<int>(std::ceil(outer / cell));
    int whiteIn = 0, ringWhite = 0, ringGreen = 0, ringTotal = 0;
    Vec2 sum = Vec2::Zero();
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        const int ci = static_cast<int>(mc.x()) + dc, ri = static_cast<int>(mc.y()) + dr;
        const double rr = cell * std::hypot(ci + 0.5 - mc.x(), ri + 0.5 - mc.y());
        if (rr > outer) continue;
        const std::uint8_t k =
            (ci < 0 || ri < 0 || ci >= cols || ri >= rows) ? kUnknown : bev.classes.at<std::uint8_t>(ri, ci);
        if (rr <= inner) {
          if (k == kWhite) ++whiteIn, sum += bev.toGround(ci + 0.5, ri + 0.5);
        } else {
          ++ringTotal;
          ringWhite += k == kWhite ? 1 : 0;
          ringGreen += k == kGreen ? 1 : 0;
        }
      }
    }
    const double markArea = 2 * P.penaltyMarkSize * P.lineWidth;
    if (whiteIn * cell * cell < 0.3 * markArea || whiteIn * cell * cell > 4.0 * markArea + 0.01) continue;
    if (ringWhite > 0.02 * ringTotal || ringGreen < 0.85 * ringTotal) continue;
    const Vec2 pos = sum / whiteIn;
    marks.push_back(pos);
    PointPercept pm;
    pm.position = pos;
    groundPercept(pos, pm.pixel, pm.covariance);
    pm.confidence = 0.7;
    out.penaltyMarks.push_back(pm);
  }

  if (view) {
    bev.white = bev.classes == kWhite;
    *view = std::move(bev);
  }
}

}  // namespace splkit::vision
