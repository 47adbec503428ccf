#pragma once

// The runs `splkit bench kick` is made of: one kick, a whole program in full dynamics, judged by the
// simulator's ground truth; and the statistics of a series of them.

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace splkit {

struct KickResult {
  double reached = 0.0;         // m, from where the ball lay to where it stopped
  double directionErr = 0.0;    // rad, reached direction against the asked one
  double turn = 0.0;            // rad, the robot's heading change over the kick (its standing foot slipping)
  double seconds = 0.0;         // the kick's own duration, from the motion status (in-walk: the kick step)
  double preStepSeconds = 0.0;  // in-walk: the step before the kick step
  bool fell = false;
  bool refused = false;  // the engine said no (a kick cut short by a fall is a fall, not a refusal)
  std::string refusal;
};

// One kick: the robot at `at` facing +x, the ball at `ball` in its robot frame, kicked toward `target`.
// walkSpeed 0: from the stand; above 0: inside the walk, walking forward at that speed (m/s) toward the
// ball from the start, standing again `walkSeconds` after the request.
struct KickRun {
  Eigen::Vector2d at = Eigen::Vector2d::Zero(), ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  double rollSeconds = 0.0;
  double walkSpeed = 0.0;
  double walkSeconds = 4.0;
};
KickResult kickOnce(const std::filesystem::path& configDir, const std::filesystem::path& dir, int index,
                    const KickRun& run);

struct KickSeries {
  std::vector<double> reached, direction, turn, seconds, preStep;
  int falls = 0, refused = 0;
  void add(const KickResult& r);  // a fall or a refusal is counted, not measured
};

double kickMean(const std::vector<double>& v);
double kickSd(const std::vector<double>& v);
double kickRms(const std::vector<double>& v);
// key_mean_m, _sem_pct, _abs_err_pct, _sd_m, _kicks, _refused, _direction_rms_deg (and a line of text).
void reportSeries(const std::string& key, double distance, const KickSeries& s, nlohmann::json& out);

struct BenchOptions;
namespace motion {
struct BodyModel;
}
// The in-walk kicks (walk_kick_*): straight kicks at each of `asked` distances and turned and sideways
// ones, kicked while walking up to the ball. Runs are numbered on from `index`; returns the straight
// series.
std::vector<KickSeries> benchWalkKick(const BenchOptions& options, const std::filesystem::path& configDir,
                                      const motion::BodyModel& model, const std::filesystem::path& dir,
                                      const std::vector<double>& asked, int& index, nlohmann::json& out);

}  // namespace splkit
