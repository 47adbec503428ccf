#include <chrono>
#include <cmath>
#include <cstdio>

#include "modules/app/Benchmarks.h"
#include "modules/sim/SimWorld.h"

namespace splkit {

nlohmann::json benchSim(const BenchOptions& options, const std::filesystem::path& configDir) {
  const Config config = Config::loadFile((configDir / "fields" / "spl2025.yaml").string());
  const FieldDescription field = FieldDescription::fromConfig(config.root()["field"]);
  nlohmann::json out;
  std::printf("simulator benchmark (Bullet %s precision, %.0f Hz physics)\n", "double",
              SimWorldOptions{}.stepHz);
  std::printf("  ball roll on the carpet, a = %.2f m/s^2: distance until rest against d = v^2 / (2a)\n",
              field.ball.rollingDeceleration);
  std::printf("  %8s %10s %10s %9s\n", "v m/s", "d m", "expected", "error %");
  double worst = 0.0;
  SimWorld world(field);
  const auto wallStart = std::chrono::steady_clock::now();
  Time simulated = 0;
  for (double v = 0.5; v <= 2.5 + 1e-9; v += options.quick ? 1.0 : 0.25) {
    world.rollBall({-5.0, 2.5}, {v, 0.0});  // beside the goals: 10 m of free carpet and floor
    const double start = world.ball().position.x();
    const Time t0 = world.time();
    while (world.ball().velocity.head<2>().norm() >= 1e-3 && world.time() - t0 < fromSeconds(60))
      world.step();
    simulated += world.time() - t0;
    const double d = world.ball().position.x() - start;
    const double expected = v * v / (2.0 * field.ball.rollingDeceleration);
    const double error = 100.0 * (d - expected) / expected;
    worst = std::max(worst, std::fabs(error));
    out["ball_roll"].push_back(
        {{"speed_mps", v}, {"distance_m", d}, {"expected_m", expected}, {"error_pct", error}});
    std::printf("  %8.2f %10.4f %10.4f %+9.3f\n", v, d, expected, error);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  out["ball_roll_error_pct"] = worst;
  out["rtf_ball_only"] = wall > 0 ? toSeconds(simulated) / wall : 0.0;
  out["physics_hz"] = SimWorldOptions{}.stepHz;
  out["pending"] =
      "rtf_dynamic_1, rtf_dynamic_14, rtf_kinematic_14 and stand_falls_60s arrive with the NAO bodies";
  std::printf("  ball_roll_error_pct (worst) %.3f; world with ball only: rtf %.0f\n", worst,
              out["rtf_ball_only"].get<double>());
  std::printf("  not yet measured: %s\n", out["pending"].get<std::string>().c_str());
  return out;
}

}  // namespace splkit
