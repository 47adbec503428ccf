// Field lines in the bird's-eye view (a stage of FieldFeatureDetector::detect): line points from runs
// of white between green, chained from scan to scan, split into straight pieces; then the pieces of one
// line merged, and what only looks like a field line dropped.

#include <algorithm>
#include <cmath>

#include "perception/vision/FieldFeatureStages.h"

namespace splkit::vision::features {

namespace {

struct Run {
  int scan;
  float centre;
  float width;  // m
};

// A chain of run centres that continue each other from scan to scan: one stretch of line.
struct Chain {
  std::vector<Vec2> pts;  // robot frame
  std::vector<float> widths;
  int lastScan = 0;
  float lastCentre = 0;
  bool open = true;
};

// Scan s's cells: grid row s when alongForward, else grid column s.
void readScan(const BirdsEyeView& bev, bool alongForward, int s, std::vector<std::uint8_t>& line) {
  const int nAlong = static_cast<int>(line.size());
  if (alongForward) {
    const std::uint8_t* p = bev.classes.ptr<std::uint8_t>(s);
    std::copy(p, p + nAlong, line.begin());
  } else {
    for (int a = 0; a < nAlong; ++a)
      line[a] = bev.classes.at<std::uint8_t>(a, s);
  }
}

// Runs of white between green along one scan, no wider than a line seen at that distance.
std::vector<Run> whiteRuns(const FeatureFrame& f, const std::vector<std::uint8_t>& line, int s,
                           bool alongForward) {
  const int nAlong = static_cast<int>(line.size());
  const double cell = f.cell;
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
    const Vec2 g = f.bev.toGround(cellPos.x(), cellPos.y());
    const double d = (g - f.camXY).norm();
    const double foot =
        alongForward ? radialFootprint(d, f.camH, f.fpxV) : lateralFootprint(d, f.camH, f.fpxU);
    // A soft (blurred or defocused) edge leaves a pixel of neither white nor green between them,
    // which far away covers several cells.
    const int gap = 2 + std::min(4, static_cast<int>(foot / cell));
    bool greenBefore = false, greenAfter = false;
    for (int k = 1; k <= gap && !greenBefore && a - k >= 0; ++k)
      greenBefore = line[a - k] == kGreen;
    for (int k = 1; k <= gap && !greenAfter && b + k < nAlong; ++k)
      greenAfter = line[b + k] == kGreen;
    if (greenBefore && greenAfter) {
      const double maxWidth = 1.8 * f.P.lineWidth + 2.5 * foot + cell;
      if ((b - a + 1) * cell <= maxWidth)
        runs.push_back({s, static_cast<float>(c), static_cast<float>((b - a + 1) * cell)});
    }
    a = b + 1;
  }
  return runs;
}

// Continue chains: a line within 45 degrees of the scan's normal moves at most a cell per scan.
void continueChains(const BirdsEyeView& bev, const std::vector<Run>& runs, bool alongForward,
                    std::vector<Chain>& chains) {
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
}

// Retire chains that have not continued for a while.
void retireChains(int s, std::vector<Chain>& chains, std::vector<Chain>& done) {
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

// Split a chain into straight pieces where it bends (the centre circle, corners); a short chain is a
// penalty mark candidate as well.
void splitChain(const FeatureFrame& f, const Chain& ch, bool alongForward, std::vector<Segment>& pieces,
                std::vector<Vec2>& shortBlobs) {
  if (ch.pts.size() < 2) return;
  if (!alongForward && ch.pts.size() >= 6) {
    Segment whole;
    whole.pts = ch.pts;
    whole.widths = ch.widths;
    whole.alongView = true;
    fit(whole);
    if (looksVertical(whole, f.camXY)) return;
  }
  const double extent = (ch.pts.front() - ch.pts.back()).norm();
  if (extent < 0.2) {
    Vec2 m = Vec2::Zero();
    for (const Vec2& p : ch.pts)
      m += p;
    shortBlobs.push_back(m / ch.pts.size());
    if (extent < 0.1 || ch.pts.size() < 4) return;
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
      const double tol = 0.03 + 0.5 * radialFootprint((ch.pts[i] - f.camXY).norm(), f.camH, f.fpxV);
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
    if (seg.length() >= 0.08 && !looksVertical(seg, f.camXY)) pieces.push_back(std::move(seg));
  }
}

// Merge the straight pieces of one line (found by both scan directions, or split by an occluder),
// longest first; returns which pieces were merged into another.
std::vector<bool> mergeCollinear(const FeatureFrame& f, std::vector<Segment>& segs) {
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
        const double dist = (b.centre - f.camXY).norm();
        const double tol = 0.06 + 0.015 * dist;
        if (std::abs((b.from() - a.centre).dot(n)) > tol || std::abs((b.to() - a.centre).dot(n)) > tol)
          continue;
        const double tb0 = (b.from() - a.centre).dot(a.dir), tb1 = (b.to() - a.centre).dot(a.dir);
        const double gap = std::max(std::min(tb0, tb1) - a.t1, a.t0 - std::max(tb0, tb1));
        if (gap > f.P.maxMergeGap) continue;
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
  return gone;
}

// The net's bottom edges: from a post straight away from the camera (the goal line instead passes
// through the post), and, between two posts, anything farther than both.
void dropNetEdges(const FeatureFrame& f, const std::vector<GoalPostPercept>& posts,
                  std::vector<Segment>& lines) {
  if (posts.empty()) return;
  const Vec2 camXY = f.camXY;
  std::vector<Segment> kept;
  for (Segment& sg : lines) {
    bool net = false;
    for (const GoalPostPercept& post : posts) {
      const double dp = (post.position - camXY).norm();
      const Vec2 ends[2] = {sg.from(), sg.to()};
      for (int e = 0; e < 2; ++e) {
        if ((ends[e] - post.position).norm() < 0.2 && (ends[1 - e] - camXY).norm() > dp + 0.15) net = true;
      }
    }
    if (posts.size() == 2) {
      const Vec2 a0 = posts[0].position - camXY, a1 = posts[1].position - camXY;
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

// Lines seen wholly in the wedge behind a post's foot are the goal's frame and net.
void dropBehindPosts(const FeatureFrame& f, const PostShadows& shadows, std::vector<Segment>& lines) {
  if (shadows.wedges.empty()) return;
  std::vector<Segment> kept;
  for (Segment& s : lines) {
    bool behindPost = false;
    for (std::size_t i = 0; i < shadows.wedges.size(); ++i) {
      int inside = 0;
      for (const Vec2& e : {s.from(), s.to()}) {
        const Vec2 rel = e - f.camXY;
        const double da = std::remainder(std::atan2(rel.y(), rel.x()) - shadows.wedges[i].first, 2 * M_PI);
        inside += std::abs(da) < shadows.wedges[i].second && rel.norm() > shadows.distances[i] - 0.15 ? 1 : 0;
      }
      behindPost = behindPost || inside == 2;
    }
    if (!behindPost) kept.push_back(std::move(s));
  }
  lines = std::move(kept);
}

// A short piece pointing away from the camera whose far end runs into something that is neither green
// nor white, though in view, is most likely the foot of a robot or a leg rather than a field line.
void dropRobotFeet(const FeatureFrame& f, std::vector<Segment>& lines) {
  const CameraModel& camera = f.camera;
  const Vec2 camXY = f.camXY;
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
        if (!px || !camera.inImage(*px, 1) || px->y() < f.boundary.vAt(px->x()) + 1) continue;
        ++inView;
        const int k = std::min(f.cw - 1, static_cast<int>(px->x()) / f.su), v = static_cast<int>(px->y());
        blocked += f.cls.at<std::uint8_t>(v, k) == kUnknown ? 1 : 0;
      }
      suspicious = inView >= 2 && blocked * 2 > inView;
    }
    if (!suspicious) kept.push_back(std::move(sg));
  }
  lines = std::move(kept);
}

// Chords of the found circle that escaped as short straight lines.
void dropCircleChords(const FeatureFrame& f, const std::vector<PointPercept>& circle,
                      std::vector<Segment>& lines) {
  if (circle.empty()) return;
  const double Rc = f.P.centreCircleRadius;
  const Vec2 cc = circle.front().position;
  std::vector<Segment> kept;
  for (Segment& sg : lines) {
    const double tol = 0.08 + 0.02 * (sg.centre - f.camXY).norm();
    const bool chord = std::abs((sg.from() - cc).norm() - Rc) < tol &&
                       std::abs((sg.to() - cc).norm() - Rc) < tol &&
                       std::abs((sg.centre - cc).norm() - Rc) < tol;
    if (!chord) kept.push_back(std::move(sg));
  }
  lines = std::move(kept);
}

}  // namespace

void scanLinePieces(const FeatureFrame& f, bool alongForward, std::vector<Segment>& pieces,
                    std::vector<Vec2>& shortBlobs) {
  // alongForward: scans run along a grid row (cells c), one scan per row r.
  const int nScans = alongForward ? f.rows : f.cols, nAlong = alongForward ? f.cols : f.rows;
  std::vector<Chain> chains;
  std::vector<Chain> done;
  std::vector<std::uint8_t> line(nAlong);
  for (int s = 0; s < nScans; ++s) {
    readScan(f.bev, alongForward, s, line);
    const std::vector<Run> runs = whiteRuns(f, line, s, alongForward);
    continueChains(f.bev, runs, alongForward, chains);
    retireChains(s, chains, done);
  }
  for (Chain& c : chains)
    done.push_back(std::move(c));
  for (const Chain& ch : done)
    splitChain(f, ch, alongForward, pieces, shortBlobs);
}

std::vector<Segment> fieldLines(const FeatureFrame& f, std::vector<Segment>& pieces,
                                const std::vector<bool>& onCircle, const CameraPercepts& out,
                                const PostShadows& shadows) {
  std::vector<Segment> segs;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (!onCircle[i]) segs.push_back(std::move(pieces[i]));
  }
  std::sort(segs.begin(), segs.end(),
            [](const Segment& a, const Segment& b) { return a.length() > b.length(); });
  const std::vector<bool> gone = mergeCollinear(f, segs);
  std::vector<Segment> lines;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (!gone[i] && segs[i].length() >= f.P.minLineLength && segs[i].pts.size() >= 8 &&
        !looksVertical(segs[i], f.camXY))
      lines.push_back(segs[i]);
  }
  dropNetEdges(f, out.goalPosts, lines);
  dropBehindPosts(f, shadows, lines);
  dropRobotFeet(f, lines);
  dropCircleChords(f, out.centreCircle, lines);
  return lines;
}

void reportLines(const FeatureFrame& f, const std::vector<Segment>& lines, CameraPercepts& out) {
  for (const Segment& s : lines) {
    LinePercept lp;
    lp.from = s.from();
    lp.to = s.to();
    if (auto a = f.camera.pointToPixel({lp.from.x(), lp.from.y(), 0})) lp.pixelFrom = *a;
    if (auto b = f.camera.pointToPixel({lp.to.x(), lp.to.y(), 0})) lp.pixelTo = *b;
    lp.confidence =
        std::clamp(s.length() / 1.5, 0.2, 1.0) * std::clamp(1.0 - rmsResidual(s) / 0.05, 0.2, 1.0);
    out.lines.push_back(lp);
  }
}

}  // namespace splkit::vision::features
