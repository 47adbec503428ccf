#include "modules/app/LocalisationReport.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace splkit {
namespace {

localisation::PoseEstimate estimateAt(const Eigen::Vector3d& pose,
                                      localisation::FilterMode mode = localisation::FilterMode::Kalman) {
  localisation::PoseEstimate e;
  e.valid = true;
  e.pose = pose;
  e.mode = mode;
  return e;
}

// Ten samples a second for `seconds`, the estimate off by `offset` from a truth standing at `truth`.
void feed(LocalisationReport& r, double from, double seconds, const Eigen::Vector3d& truth,
          const Eigen::Vector3d& offset, localisation::FilterMode mode = localisation::FilterMode::Kalman) {
  const int n = static_cast<int>(std::lround(seconds * 10));
  for (int i = 0; i < n; ++i)
    r.sample(0, from + i * 0.1, truth, estimateAt(truth + offset, mode));
}

TEST(LocalisationReport, RootMeanSquareErrorAndModeShares) {
  LocalisationReport r;
  const Eigen::Vector3d truth(1.0, 2.0, 0.5);
  // Half the samples 0.3 m off in x (particles), half 0.4 m off in y and 10 degrees off (Kalman).
  feed(r, 0.0, 1.0, truth, {0.3, 0.0, 0.0}, localisation::FilterMode::Particles);
  feed(r, 1.0, 1.0, truth, {0.0, 0.4, 10.0 * M_PI / 180.0});
  localisation::PoseEstimate invalid;
  for (int i = 0; i < 5; ++i)
    r.sample(0, 2.0 + i * 0.1, truth, invalid);
  const nlohmann::json s = r.summary(0);
  EXPECT_EQ(s["samples"], 25);
  EXPECT_EQ(s["valid_samples"], 20);
  EXPECT_NEAR(s["pose_rmse_m"].get<double>(), std::sqrt((0.09 + 0.16) / 2), 1e-9);
  EXPECT_NEAR(s["heading_rmse_deg"].get<double>(), std::sqrt(100.0 / 2), 1e-6);
  EXPECT_NEAR(s["share_particles"].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(s["share_kalman"].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(s["share_invalid"].get<double>(), 0.2, 1e-12);
  EXPECT_TRUE(r.summary(3).is_null());
}

TEST(LocalisationReport, RecoveryIsTheStartOfTheFirstSecondHeldWithinTheLimits) {
  LocalisationReport r;
  const Eigen::Vector3d truth(-2.0, 1.0, 0.0);
  r.kidnapped(0, 10.0);
  feed(r, 10.0, 2.0, truth, {1.5, 0.0, 0.0});  // lost for 2 s
  feed(r, 12.0, 0.5, truth, {0.1, 0.0, 0.0});  // near, but only for 0.5 s
  feed(r, 12.5, 0.5, truth, {0.0, 0.0, 0.5});  // position fine, heading 29 degrees off
  feed(r, 13.0, 3.0, truth, {0.2, 0.1, 0.1});  // 0.22 m, 5.7 degrees: held
  r.kidnapped(0, 20.0);
  feed(r, 20.0, 5.0, truth, {2.0, 0.0, 0.0});  // never recovers before the run ends
  const nlohmann::json k = r.summary(0)["kidnaps"];
  EXPECT_EQ(k["count"], 2);
  EXPECT_EQ(k["recovered"], 1);
  EXPECT_EQ(k["unrecovered"], 1);
  EXPECT_NEAR(k["events"][0]["recovery_s"].get<double>(), 3.0, 1e-9);
  EXPECT_TRUE(k["events"][1]["recovery_s"].is_null());
  EXPECT_NEAR(k["recovery_median_s"].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(r.summary(0)["returns"]["count"], 0);
}

TEST(LocalisationReport, RecoveryIsLookedForOnlyUntilTheNextEventAndMedianAndP90) {
  LocalisationReport r;
  const Eigen::Vector3d truth(0.5, 0.5, 1.0);
  const double after[] = {1.0, 2.0, 3.0, 4.0, 5.0};
  for (int k = 0; k < 5; ++k) {
    const double at = 100.0 + 20.0 * k;
    r.returned(0, at);
    feed(r, at, after[k], truth, {0.0, 1.0, 0.0});
    feed(r, at + after[k], 2.0, truth, {0.0, 0.0, 0.0});
  }
  // An event whose recovery would only come after the next event does not count as recovered.
  r.returned(0, 300.0);
  feed(r, 300.0, 1.0, truth, {0.0, 1.0, 0.0});
  r.returned(0, 301.0);
  feed(r, 301.0, 2.0, truth, {0.0, 0.0, 0.0});
  const nlohmann::json ret = r.summary(0)["returns"];
  EXPECT_EQ(ret["count"], 7);
  EXPECT_EQ(ret["recovered"], 6);
  EXPECT_TRUE(ret["events"][5]["recovery_s"].is_null());
  EXPECT_NEAR(ret["events"][6]["recovery_s"].get<double>(), 0.0, 1e-9);
  // {0, 1, 2, 3, 4, 5}: median 2.5, p90 4.5 (linear between order statistics).
  EXPECT_NEAR(ret["recovery_median_s"].get<double>(), 2.5, 1e-9);
  EXPECT_NEAR(ret["recovery_p90_s"].get<double>(), 4.5, 1e-9);
}

TEST(LocalisationReport, CountsTheTimeNearerTheMirroredTruth) {
  LocalisationReport r;
  const Eigen::Vector3d truth(2.0, 1.0, 0.3);
  const Eigen::Vector3d mirror(-2.0, -1.0, 0.3 - M_PI);
  feed(r, 0.0, 2.0, truth, {0.1, 0.0, 0.0});                                   // right
  feed(r, 2.0, 3.0, truth, mirror - truth + Eigen::Vector3d(0.2, 0.1, 0.05));  // mirrored, 3 s
  feed(r, 5.0, 1.0, truth, {0.0, 0.0, 0.0});                                   // right again
  const nlohmann::json s = r.summary(0);
  EXPECT_EQ(s["mirrored_samples"], 30);
  EXPECT_NEAR(s["mirrored_s"].get<double>(), 3.0, 1e-9);
  // Near the centre, a heading off by pi alone makes it mirrored; the position alone does not.
  LocalisationReport c;
  c.sample(0, 0.0, {0.1, 0.0, 0.0}, estimateAt({0.1, 0.0, M_PI}));
  c.sample(0, 0.1, {0.1, 0.0, 0.0}, estimateAt({-0.1, 0.0, 0.0}));
  c.sample(0, 0.2, {0.1, 0.0, 0.0}, estimateAt({0.1, 0.0, 0.0}));
  EXPECT_EQ(c.summary(0)["mirrored_samples"], 1);
}

TEST(LocalisationReport, CheckpointsJudgeTheFirstSampleAtOrAfterTheirTime) {
  LocalisationReport r;
  const Eigen::Vector3d truth(-3.0, 0.0, 0.0);
  feed(r, 0.0, 1.0, truth, {0.2, 0.0, 0.0});
  feed(r, 1.0, 1.0, truth, Eigen::Vector3d(6.0, 0.0, M_PI));
  r.checkpoint(0, 0.45, "set+5");
  r.checkpoint(0, 1.5, "return+5");
  r.checkpoint(0, 9.0, "late");
  const nlohmann::json c = r.summary(0)["checkpoints"];
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FALSE(c[0]["mirrored"].get<bool>());
  EXPECT_NEAR(c[0]["position_error_m"].get<double>(), 0.2, 1e-9);
  EXPECT_TRUE(c[1]["mirrored"].get<bool>());
  EXPECT_FALSE(c[2]["judged"].get<bool>());
}

TEST(LocalisationReport, BallAndTeamBallErrorsWhileKnown) {
  LocalisationReport r;
  worldmodel::BallEstimate own;
  worldmodel::TeamBallEstimate team;
  r.ball(0, 0.0, {2.0, 0.0}, {1.0, 1.0}, own, team);  // neither known
  own.known = team.known = true;
  own.positionInRobot = {2.1, 0.0};
  team.position = {1.0, 1.3};
  r.ball(0, 0.1, {2.0, 0.0}, {1.0, 1.0}, own, team);
  own.positionInRobot = {0.5, 0.2};  // 0.5 m away: outside 1-4 m
  r.ball(0, 0.2, {0.5, 0.0}, {1.0, 1.0}, own, team);
  const nlohmann::json s = r.summary(0);
  EXPECT_EQ(s["ball"]["samples"], 3);
  EXPECT_NEAR(s["ball"]["known_share"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s["ball"]["error_mean_m"].get<double>(), 0.15, 1e-9);
  EXPECT_NEAR(s["ball"]["error_1_4m_mean_m"].get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(s["team_ball"]["error_mean_m"].get<double>(), 0.3, 1e-9);
  EXPECT_EQ(s["samples"], 0);
}

TEST(LocalisationReport, WritesThePictureOnlyForRobotsWithSamples) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("splkit-locreport-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  LocalisationReport r;
  const FieldDescription field;
  EXPECT_TRUE(r.writePictures(dir, field, {0}).empty());
  r.kidnapped(0, 1.0);
  for (int i = 0; i < 50; ++i)
    r.sample(0, i * 0.1, {-3.0 + 0.05 * i, 0.5, 0.0},
             estimateAt({-3.0 + 0.05 * i, 0.6, 0.05},
                        i < 20 ? localisation::FilterMode::Particles : localisation::FilterMode::Kalman));
  const auto written = r.writePictures(dir, field, {0, 4});
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(std::filesystem::path(written[0]).filename(), "localisation.png");
  std::ifstream a(written[0], std::ios::binary);
  const std::string first((std::istreambuf_iterator<char>(a)), {});
  EXPECT_GT(first.size(), 1000u);
  r.writePictures(dir, field, {0});
  std::ifstream b(written[0], std::ios::binary);
  EXPECT_EQ(first, std::string((std::istreambuf_iterator<char>(b)), {}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace splkit
