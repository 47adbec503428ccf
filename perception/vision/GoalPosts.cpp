// Goal posts (a stage of FieldFeatureDetector::detect): white columns rising above the boundary whose
// foot stands on the green; a vertical post would be a streak pointing away from the camera in the
// bird's-eye view, so lines found there are dropped. Then the pieces of line beyond the goal line.

#include <algorithm>
#include <cmath>
#include <optional>

#include "perception/vision/FieldFeatureStages.h"

namespace splkit::vision::features {

namespace {

inline bool whiteAt(const FeatureFrame& f, int u, int v) {
  return f.colour.isWhite(f.image.y(u, v), f.image.cb(u, v), f.image.cr(u, v));
}
inline bool greenAt(const FeatureFrame& f, int u, int v) {
  return f.colour.isGreen(f.image.y(u, v), f.image.cb(u, v), f.image.cr(u, v));
}

// The foot: down from the boundary to where the green starts (none when that is the image's bottom).
std::optional<int> postFoot(const FeatureFrame& f, int uc) {
  int v = std::max(0, static_cast<int>(f.boundary.vAt(uc + 0.5)) - 3), misses = 0;
  for (; v < f.H - 1; ++v) {
    if (greenAt(f, uc, v)) {
      if (++misses >= 2) break;
    } else {
      misses = 0;
    }
  }
  if (v >= f.H - 1) return std::nullopt;
  return v - 1;
}

struct PostWidth {
  double width;  // pixels
  int ucFoot;    // the column at the middle of the median row's span
};

// The width: the median over rows between the boundary and the foot, leaving out the bottom quarter
// where the post stands on the goal line, whose white merges with it.
std::optional<PostWidth> postWidth(const FeatureFrame& f, int uc, int foot) {
  const int vb0 = std::max(0, static_cast<int>(f.boundary.vAt(uc + 0.5)) - 3);
  std::vector<std::pair<int, int>> spans;
  for (int k = 0; k < 5; ++k) {
    const int wv = vb0 + (foot - vb0) * 3 * k / 20;
    if (!whiteAt(f, uc, wv)) continue;
    int l = uc, r = uc;
    while (l > 0 && whiteAt(f, l - 1, wv))
      --l;
    while (r < f.W - 1 && whiteAt(f, r + 1, wv))
      ++r;
    spans.push_back({r - l + 1, (l + r) / 2});
  }
  if (spans.empty()) return std::nullopt;
  std::sort(spans.begin(), spans.end());
  return PostWidth{static_cast<double>(spans[spans.size() / 2].first), spans[spans.size() / 2].second};
}

// It must stand up: white up to half the goal's height above the foot (or the image top). Returns the
// highest row the white reached, none when it stops short.
std::optional<int> postTop(const FeatureFrame& f, const Vec2& centre, const Vec2& footPx, int ucFoot,
                           int foot) {
  const int W = f.W;
  const auto topPx = f.camera.pointToPixel(Eigen::Vector3d(centre.x(), centre.y(), 0.5 * f.P.goalHeight));
  if (!topPx) return std::nullopt;
  const int vCheckEnd = std::max(0, static_cast<int>(topPx->y()));
  int gaps = 0, vt = foot;
  for (; vt > vCheckEnd; vt -= 2) {
    const int uu = std::clamp(static_cast<int>(ucFoot + (topPx->x() - footPx.x()) * (foot - vt) /
                                                            std::max(1.0, footPx.y() - topPx->y())),
                              0, W - 1);
    if (!whiteAt(f, uu, vt) && !whiteAt(f, std::max(0, uu - 1), vt) &&
        !whiteAt(f, std::min(W - 1, uu + 1), vt)) {
      if (++gaps > 2) break;
    } else {
      gaps = 0;
    }
  }
  if (vt > vCheckEnd + 4) return std::nullopt;
  return vt;
}

// The post whose white rises above the boundary in columns u0..u1, if it is one.
std::optional<GoalPostPercept> measurePost(const FeatureFrame& f, int u0, int u1) {
  const FieldFeatureParameters& P = f.P;
  const CameraModel& camera = f.camera;
  const int uc = (u0 + u1) / 2;
  const std::optional<int> foot = postFoot(f, uc);
  if (!foot) return std::nullopt;
  const std::optional<PostWidth> span = postWidth(f, uc, *foot);
  if (!span) return std::nullopt;
  const double width = span->width;
  const int ucFoot = span->ucFoot;
  const Vec2 footPx(ucFoot + 0.5, *foot + 0.5);
  const auto g = camera.pixelToGround(footPx);
  if (!g) return std::nullopt;
  const Vec2 radial = (*g - f.camXY).normalized();
  // The foot pixel is where the green starts: the near edge of the goal line the post stands behind.
  const Vec2 centre = *g + radial * (0.5 * P.goalPostDiameter + P.lineWidth);
  const Eigen::Vector3d centre3(centre.x(), centre.y(), 0.0);
  const double range3 = (centre3 - camera.position()).norm();
  const double expected = f.K.fx * P.goalPostDiameter / range3;
  if (width < 0.5 * expected || width > 2.0 * expected + 2) return std::nullopt;
  const std::optional<int> vt = postTop(f, centre, footPx, ucFoot, *foot);
  if (!vt) return std::nullopt;
  GoalPostPercept post;
  post.pixelBase = footPx;
  post.pixelTop = Vec2(ucFoot + 0.5, std::max(0, *vt) + 0.5);
  post.widthPx = width;
  post.position = centre;
  post.covariance = camera.groundCovariance(footPx, P.pixelSigma, P.tiltSigma);
  post.confidence = std::clamp(1.0 - std::abs(width / expected - 1.0), 0.3, 1.0);
  return post;
}

}  // namespace

PostShadows detectGoalPosts(const FeatureFrame& f, CameraPercepts& out) {
  const FieldBoundaryPercept& boundary = f.boundary;
  PostShadows shadows;
  for (int u = 0; u < f.W;) {
    const int vb = static_cast<int>(boundary.vAt(u + 0.5));
    const int probe = vb - 3;
    if (probe < 1 || !whiteAt(f, u, probe)) {
      u += 2;
      continue;
    }
    int u1 = u;
    while (u1 + 2 < f.W && whiteAt(f, u1 + 2, std::max(1, static_cast<int>(boundary.vAt(u1 + 2.5)) - 3)))
      u1 += 2;
    const int u0 = u;
    u = u1 + 2;
    const std::optional<GoalPostPercept> post = measurePost(f, u0, u1);
    if (!post) continue;
    out.goalPosts.push_back(*post);
    const Vec2 rel = post->position - f.camXY;
    shadows.wedges.push_back(
        {std::atan2(rel.y(), rel.x()), std::atan2(f.P.goalPostDiameter, rel.norm()) + 0.02});
    shadows.distances.push_back(rel.norm());
  }
  return shadows;
}

// The goal's net and frame lie beyond the goal line, outside the field: drop what was found there.
// The goal line is the longest piece passing through a post (or the line through two posts).
void dropBeyondGoalLine(const FeatureFrame& f, const std::vector<GoalPostPercept>& posts,
                        std::vector<Segment>& pieces) {
  for (const GoalPostPercept& post : posts) {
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
    } else if (posts.size() == 2) {
      dir = (posts[1].position - posts[0].position).normalized();
    } else {
      continue;
    }
    Vec2 n(-dir.y(), dir.x());
    if (n.dot(post.position - f.camXY) < 0) n = -n;
    std::vector<Segment> kept;
    for (Segment& sg : pieces) {
      bool beyond = true;
      for (const Vec2& q : sg.pts)
        beyond = beyond && (q - post.position).dot(n) > 0.12;
      if (!beyond) kept.push_back(std::move(sg));
    }
    pieces = std::move(kept);
  }
}

}  // namespace splkit::vision::features
