#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "modules/app/SimRun.h"
#include "modules/app/bench/Benchmarks.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/SimRobot.h"
#include "modules/sim/SimWorld.h"
#include "modules/sim/StepWorkers.h"

namespace splkit {

namespace {

// What every phase of the stand measurements uses: the field, the NAO, and the command that holds it
// in the stand pose at stiffness 1 (no controller: the servos hold the pose).
struct StandSetup {
  FieldDescription field;
  RobotDescription robot;
  ActuatorFrame hold;
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void benchBallRoll(const BenchOptions& options, const FieldDescription& field, nlohmann::json& out) {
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
  const double wall = secondsSince(wallStart);
  out["ball_roll_error_pct"] = worst;
  out["rtf_ball_only"] = wall > 0 ? toSeconds(simulated) / wall : 0.0;
  out["physics_hz"] = SimWorldOptions{}.stepHz;
  std::printf("  ball_roll_error_pct (worst) %.3f; world with ball only: rtf %.0f\n", worst,
              out["rtf_ball_only"].get<double>());
}

// One NAO holding the stand pose at stiffness 1, dynamic.
void benchStand(const BenchOptions& options, const StandSetup& setup, nlohmann::json& out) {
  const FieldDescription& field = setup.field;
  const RobotDescription& robot = setup.robot;
  const ActuatorFrame& hold = setup.hold;
  const double standSeconds = options.quick ? 5.0 : 60.0;
  SimWorld standWorld(field);
  SimRobot nao(standWorld, robot, {{-1.0, 0.0}, 0.0, "stand"});
  nao.command(hold);
  int falls = 0;
  bool wasFallen = false;
  const auto standStart = std::chrono::steady_clock::now();
  while (standWorld.time() < fromSeconds(standSeconds)) {
    standWorld.step();
    const bool f = nao.fallen();
    if (f && !wasFallen) ++falls;
    wasFallen = f;
  }
  const double standWall = secondsSince(standStart);
  out["stand_seconds"] = standSeconds;
  out["stand_falls"] = falls;
  if (!options.quick) out["stand_falls_60s"] = falls;
  out["rtf_physics_only_1"] = standSeconds / standWall;
  out["step_us_stand_1"] = standWall / (standSeconds * SimWorldOptions{}.stepHz) * 1e6;
  std::printf("  one NAO standing at stiffness 1 for %.0f s: %d falls, rtf %.1f (%.1f us per physics step)\n",
              standSeconds, falls, out["rtf_physics_only_1"].get<double>(),
              out["step_us_stand_1"].get<double>());
}

// The reference: the same stand with Bullet's own row setup (an articulated-body pass per servo and
// ground contact row) and its dense iterations instead of SimSolver's (same physics to rounding; only
// the cost differs).
void benchBulletRows(const BenchOptions& options, const StandSetup& setup, nlohmann::json& out) {
  const FieldDescription& field = setup.field;
  const RobotDescription& robot = setup.robot;
  const ActuatorFrame& hold = setup.hold;
  const double referenceSeconds = options.quick ? 1.0 : 10.0;
  SimWorld referenceWorld(field);
  SimRobotPlacement placement{{-1.0, 0.0}, 0.0, "stand"};
  placement.bulletRowResponse = true;
  SimRobot reference(referenceWorld, robot, placement);
  reference.command(hold);
  const auto start = std::chrono::steady_clock::now();
  referenceWorld.advanceTo(fromSeconds(referenceSeconds));
  const double referenceWall = secondsSince(start);
  out["step_us_stand_1_bullet_rows"] = referenceWall / (referenceSeconds * SimWorldOptions{}.stepHz) * 1e6;
  out["row_response_speedup"] =
      out["step_us_stand_1_bullet_rows"].get<double>() / out["step_us_stand_1"].get<double>();
  std::printf(
      "  the same stand with Bullet's pass per servo and contact row: %.1f us per physics step "
      "(rows from the mass matrix, sparse iterations: %.2fx as fast)\n",
      out["step_us_stand_1_bullet_rows"].get<double>(), out["row_response_speedup"].get<double>());
}

// Fourteen NAOs standing, physics alone, on one thread and on two: two identical worlds stepped in
// turns of 25 steps, so that both see the same machine (this VM's speed drifts by a third within
// minutes). Same states to the bit (a test checks); only the wall time differs.
void benchFourteen(const BenchOptions& options, const StandSetup& setup, int threads, nlohmann::json& out) {
  const FieldDescription& field = setup.field;
  const RobotDescription& robot = setup.robot;
  const ActuatorFrame& hold = setup.hold;
  const double seconds = options.quick ? 0.5 : 5.0;
  struct Team {
    Team(const FieldDescription& f, const SimWorldOptions& o) : world(f, o) {}
    SimWorld world;
    std::vector<std::unique_ptr<SimRobot>> robots;
    double wall = 0.0;
  };
  auto makeTeam = [&](int n) {
    SimWorldOptions o;
    o.threads = n;
    auto team = std::make_unique<Team>(field, o);
    for (int i = 0; i < 14; ++i) {
      const double x = -4.0 + 0.6 * (i % 7) + (i >= 7 ? 4.3 : 0.0), y = i % 2 == 0 ? 1.0 : -1.0;
      team->robots.push_back(
          std::make_unique<SimRobot>(team->world, robot, SimRobotPlacement{{x, y}, 0.0, "stand"}));
      team->robots.back()->command(hold);
    }
    return team;
  };
  auto one = makeTeam(1), two = makeTeam(threads);
  while (one->world.time() < fromSeconds(seconds)) {
    for (Team* t : {one.get(), two.get()}) {
      const auto start = std::chrono::steady_clock::now();
      for (int k = 0; k < 25; ++k)
        t->world.step();
      t->wall += secondsSince(start);
    }
  }
  const double steps = seconds * SimWorldOptions{}.stepHz;
  out["step_us_stand_14_1_thread"] = one->wall / steps * 1e6;
  out["step_us_stand_14_threads"] = two->wall / steps * 1e6;
  out["physics_threads"] = threads;
  out["physics_threads_speedup_14"] = one->wall / two->wall;
  std::printf(
      "  14 NAOs standing, physics alone: %.0f us per physics step on 1 thread, %.0f us on %d (%.2fx as "
      "fast), interleaved\n",
      out["step_us_stand_14_1_thread"].get<double>(), out["step_us_stand_14_threads"].get<double>(), threads,
      out["physics_threads_speedup_14"].get<double>());
}

void benchArithmetic(const BenchOptions& options, int threads, nlohmann::json& out) {
  // The baseline for that figure: what the same workers gain on jobs of pure arithmetic that share
  // no memory (14 jobs of a dependent multiply-add chain each, in batches as a step has them,
  // interleaved the same way). The gap between the two is what the physics loses to its data
  // moving between the cores.
  StepWorkers serial(1), parallel(threads);
  struct alignas(64) Slot {
    double value = 0.0;
  };
  std::vector<Slot> slots(14);
  const auto chain = [&slots](int i, int) {
    double x = slots[static_cast<std::size_t>(i)].value + i;
    for (int k = 0; k < 5000; ++k)
      x = x * 0.999999 + 1e-3;
    slots[static_cast<std::size_t>(i)].value = x;
  };
  double serialWall = 0.0, parallelWall = 0.0;
  for (int round = 0; round < (options.quick ? 20 : 200); ++round) {
    for (StepWorkers* w : {&serial, &parallel}) {
      const auto start = std::chrono::steady_clock::now();
      for (int batch = 0; batch < 10; ++batch)
        w->run(14, chain);
      (w == &serial ? serialWall : parallelWall) += secondsSince(start);
    }
  }
  out["arithmetic_threads_speedup"] = serialWall / parallelWall;
  std::printf("  the same workers on arithmetic jobs that share no memory: %.2fx as fast on %d threads\n",
              out["arithmetic_threads_speedup"].get<double>(), threads);
}

// Stiffness 0: the same robot must fall.
void benchLimp(const StandSetup& setup, nlohmann::json& out) {
  const FieldDescription& field = setup.field;
  const RobotDescription& robot = setup.robot;
  SimWorld limpWorld(field);
  SimRobot limp(limpWorld, robot, {{-1.0, 0.0}, 0.0, "stand", 0.0f});
  // Its first 0.1 s, still upright on its feet: the articulated tree and its foot contacts with no
  // servo rows (a limp servo adds none), which is the floor under any servo model in Bullet.
  const auto limpStart = std::chrono::steady_clock::now();
  limpWorld.advanceTo(fromSeconds(0.1));
  const double limpWall = secondsSince(limpStart);
  out["step_us_no_servo_rows"] = limpWall / (0.1 * SimWorldOptions{}.stepHz) * 1e6;
  std::printf("  the same robot with no servo rows, upright on its feet: %.1f us per physics step\n",
              out["step_us_no_servo_rows"].get<double>());
  limpWorld.advanceTo(fromSeconds(5.0));
  out["limp_falls_within_5s"] = limp.fallen();
  std::printf("  the same robot at stiffness 0: %s within 5 s\n", limp.fallen() ? "falls" : "DOES NOT FALL");
}

// Whole runs: robots with their controllers, the referee and the ball, as `splkit sim` runs them
// (controller threads one after another, which is fastest on a small machine; results are identical).
double benchRun(const std::filesystem::path& configDir, const char* file, const char* key, double seconds,
                nlohmann::json& out) {
  SimOptions o;
  o.configDir = configDir;
  o.scenario = (configDir / "bench" / file).string();
  o.duration = seconds;
  o.parallel = false;
  o.physicsThreads = defaultPhysicsThreads();
  const nlohmann::json s = runSimulation(o);
  out[key] = s["rtf"];
  out[std::string(key) + "_falls"] = s["falls"];
  std::printf("  %-18s %2zu robot(s), %-9s %4.0f s simulated: rtf %6.1f, %d falls\n", key, s["robots"].size(),
              s["fidelity"].get<std::string>().c_str(), seconds, s["rtf"].get<double>(),
              s["falls"].get<int>());
  return s["rtf"].get<double>();
}

void benchWholeRuns(const BenchOptions& options, const std::filesystem::path& configDir,
                    nlohmann::json& out) {
  const double d1 =
      benchRun(configDir, "sim_dynamic_1.yaml", "rtf_dynamic_1", options.quick ? 3.0 : 20.0, out);
  benchRun(configDir, "sim_dynamic_14.yaml", "rtf_dynamic_14", options.quick ? 1.0 : 10.0, out);
  benchRun(configDir, "sim_kinematic_14.yaml", "rtf_kinematic_14", options.quick ? 3.0 : 60.0, out);
  out["controller_overhead_ratio_1"] = out["rtf_physics_only_1"].get<double>() / d1;
  std::printf("  physics alone runs %.2fx as fast as physics with the robot's controller\n",
              out["controller_overhead_ratio_1"].get<double>());
}

}  // namespace

nlohmann::json benchSim(const BenchOptions& options, const std::filesystem::path& configDir) {
  const Config config = Config::loadFile((configDir / "fields" / "spl2025.yaml").string());
  StandSetup setup;
  setup.field = fieldFromConfig(config.root()["field"]);
  nlohmann::json out;
  benchBallRoll(options, setup.field, out);
  setup.robot = RobotDescription::fromConfig(
      Config::loadFile((configDir / "robots" / "nao_v6.yaml").string()).root()["robot"]);
  setup.hold.position = setup.robot.pose("stand");
  setup.hold.stiffness.fill(1.0f);
  benchStand(options, setup, out);
  benchBulletRows(options, setup, out);
  const int threads = std::max(2, defaultPhysicsThreads());
  benchFourteen(options, setup, threads, out);
  benchArithmetic(options, threads, out);
  benchLimp(setup, out);
  benchWholeRuns(options, configDir, out);
  out["targets"] = {{"rtf_dynamic_1", ">= 50"},
                    {"rtf_dynamic_14", ">= 5"},
                    {"rtf_kinematic_14", ">= 100"},
                    {"ball_roll_error_pct", "<= 10"},
                    {"stand_falls_60s", "0"}};
  return out;
}

}  // namespace splkit
