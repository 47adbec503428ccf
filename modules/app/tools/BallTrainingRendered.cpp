// addRenderedPatches and trainBallClassifier (BallTraining.h): seeded rendered frames, and the training
// itself.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "field/FieldDescription.h"
#include "framework/Random.h"
#include "modules/app/tools/BallTraining.h"
#include "modules/sim/CameraRenderer.h"
#include "modules/sim/ImagingRandomiser.h"
#include "perception/vision/BallCandidates.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {

namespace {

constexpr int kW = 640, kH = 480;

struct RenderedFrame {
  vision::CameraModel robotCamera;
  RenderScene scene;
  ImagingSettings imaging;
  Eigen::Isometry3d robot = Eigen::Isometry3d::Identity();  // robot frame to field
  std::optional<cv::Rect2d> ball;                           // its box in the image
};

// The image radius of a ball centred at a pixel, 0 where none can lie.
double expectedRadius(const vision::CameraModel& cam, double u, double v) {
  const auto g = cam.pixelToGround({u, v}, 0.05, 8.0);
  return g ? cam.sphereRadiusPixels(*g, 0.05) : 0.0;
}

// The camera looks about from anywhere on the field. (Aiming two frames in five at the penalty marks,
// goal posts and corners was tried: the simulated false-positive rate rose from 0.016 to 0.11.)
void placeCamera(Random& rng, RenderedFrame& f) {
  const vision::Camera cam = rng.next() % 2 ? vision::Camera::Top : vision::Camera::Bottom;
  const double yaw = rng.uniform(-1.0, 1.0), pitch = rng.uniform(-0.3, 0.45);
  f.robot.translation() = Eigen::Vector3d(rng.uniform(-3.5, 3.5), rng.uniform(-2.5, 2.5), 0.0);
  f.robot.linear() =
      Eigen::AngleAxisd(rng.uniform(-std::numbers::pi, std::numbers::pi), Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  f.robotCamera = vision::standingCamera(cam, kW, kH, yaw, pitch);
}

// A robot somewhere on the field, a ball under a random pixel (when one can lie there), up to three
// robots in front, and the light, noise and blur drawn from wide ranges.
RenderedFrame randomFrame(const FieldDescription& field, Random& rng) {
  RenderedFrame f;
  placeCamera(rng, f);
  const Eigen::Isometry3d& robot = f.robot;
  f.scene.field = &field;
  const double radius = field.ball.radius;
  const auto ground = f.robotCamera.pixelToGround({rng.uniform(0, kW), rng.uniform(0, kH)}, radius, 6.0);
  if (ground && rng.next() % 5 != 0) {
    RenderBall b;
    b.radius = radius;
    b.centre = robot * Eigen::Vector3d(ground->x(), ground->y(), radius);
    b.orientation =
        Eigen::AngleAxisd(rng.uniform(0, 6.3), Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    f.scene.balls.push_back(b);
    const auto px = f.robotCamera.pointToPixel({ground->x(), ground->y(), radius});
    const double r = f.robotCamera.sphereRadiusPixels(*ground, radius);
    if (px && r >= 3.0) f.ball = cv::Rect2d(px->x() - r, px->y() - r, 2 * r, 2 * r);
  }
  const int others = static_cast<int>(rng.next() % 4);
  for (int k = 0; k < others; ++k) {
    RenderRobot r;
    const Eigen::Vector3d p(rng.uniform(0.5, 4.0), rng.uniform(-2.0, 2.0), r.torsoHeight);
    r.torsoToField.translation() = robot * p;
    r.torsoToField.linear() =
        Eigen::AngleAxisd(rng.uniform(0, 6.3), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    static const vision::JerseyColour jerseys[] = {vision::JerseyColour::Blue, vision::JerseyColour::Red,
                                                   vision::JerseyColour::Yellow, vision::JerseyColour::Black};
    r.jersey = jerseys[rng.next() % 4];
    f.scene.robots.push_back(r);
  }
  // Half the frames in the renderer's own look (as the simulator shows it by default), half drawn from
  // randomImaging (carpet, light, white balance, blur, background: issue 21).
  if (rng.next() % 2) {
    f.imaging = randomImaging(rng.next());
  } else {
    f.imaging.exposure = rng.uniform(0.4, 1.8);
    f.imaging.colourTemperature = rng.uniform(3000, 8000);
    f.imaging.noiseSigma = rng.uniform(1.0, 8.0);
    f.imaging.blur = rng.next() % 3 == 0 ? 1.0 : 0.0;
    f.imaging.seed = rng.next();
  }
  return f;
}

}  // namespace

namespace {

// The seeded rendered frames in order, each given to `use` with its image and the ball's box (if any);
// the frames depend only on the seed, so mining sees the frames training saw.
template <class Use>
void forEachRenderedFrame(const FieldDescription& field, std::uint64_t seed, int frames, Use&& use) {
  Random rng(seed * 104729 + 3);
  const CameraRenderer renderer(field);
  std::vector<std::uint8_t> yuyv;
  for (int i = 0; i < frames; ++i) {
    const RenderedFrame f = randomFrame(field, rng);
    if (!f.ball && !f.scene.balls.empty()) continue;  // a ball too small or off the image: neither
    const vision::CameraModel fieldCam(f.robotCamera.intrinsics(), f.robot * f.robotCamera.cameraToGround());
    renderer.render(f.scene, fieldCam, f.imaging, yuyv);
    use(f, vision::YuyvView(yuyv.data(), kW, kH));
  }
}

}  // namespace

void addRenderedPatches(const FieldDescription& field, const BallTrainingOptions& o, PatchSet& set) {
  Random rng(o.seed * 15485863 + 11);  // the patches' augmentation; the frames have their own
  const vision::BallCandidateParameters params;
  forEachRenderedFrame(
      field, o.seed, o.renderedFrames, [&](const RenderedFrame& f, const vision::YuyvView& view) {
        std::vector<cv::Rect2d> balls;
        if (f.ball) {
          balls.push_back(*f.ball);
          const Eigen::Vector2d c(f.ball->x + 0.5 * f.ball->width, f.ball->y + 0.5 * f.ball->height);
          set.renderedPositives += addBallPatches(view, c, 0.5 * f.ball->width, 6, rng, set);
        }
        const vision::CandidateContext context{
            [&](double u, double v) { return expectedRadius(f.robotCamera, u, v); }, {}, {}};
        addCandidatePatches(view, vision::findBallCandidates(view, params, context), balls, {}, rng, set,
                            set.renderedPositives, set.renderedNegatives);
      });
}

int addRenderedHardNegatives(const FieldDescription& field, const vision::BallClassifier& model,
                             const BallTrainingOptions& o, PatchSet& set) {
  Random rng(o.seed * 32452843 + static_cast<std::uint64_t>(set.minedNegatives) + 13);
  int mined = 0;
  const int frames = std::min(o.renderedFrames, o.miningRenderedFrames);
  forEachRenderedFrame(field, o.seed, frames, [&](const RenderedFrame& f, const vision::YuyvView& view) {
    LabelledImage truth;
    if (f.ball) truth.balls.push_back(*f.ball);
    mined += addImageHardNegatives(view, truth, model, o, rng, set);
  });
  return mined;
}

vision::BallClassifier trainBallClassifier(PatchSet& set, const BallTrainingOptions& o) {
  // Shares of the total weight: the real patches weigh more than the rendered ones though they are
  // far fewer, and negatives more than balls (a false ball costs a game more than a missed one).
  constexpr double kShare[2][2] = {{0.30, 0.10}, {0.42, 0.18}};  // [real][ball]: rendered 0.4, real 0.6
  double count[2][2] = {{0, 0}, {0, 0}};
  for (std::size_t i = 0; i < set.size(); ++i)
    count[set.real[i]][set.y[i]] += 1;
  if (count[0][1] + count[1][1] == 0 || count[0][0] + count[1][0] == 0)
    throw std::invalid_argument("train-ball: no balls or no other patches to train on");
  double used = 0;  // a missing group's share goes to the others
  for (int r = 0; r < 2; ++r)
    for (int y = 0; y < 2; ++y)
      used += count[r][y] > 0 ? kShare[r][y] : 0.0;
  const double n = static_cast<double>(set.size());
  for (std::size_t i = 0; i < set.size(); ++i)
    set.w[i] = static_cast<float>(kShare[set.real[i]][set.y[i]] / used * n / count[set.real[i]][set.y[i]]);
  std::vector<vision::Mlp> members;
  for (int k = 0; k < o.members; ++k) {
    vision::MlpTrainingOptions m = o.mlp;
    m.seed = o.mlp.seed + static_cast<std::uint64_t>(k);
    members.push_back(vision::trainMlp(set.x, set.y, set.w, vision::kPatchFeatures, m));
  }
  return vision::BallClassifier(std::move(members));
}

}  // namespace splkit
