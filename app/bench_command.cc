#include "app/bench_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/laser_recording.h"
#include "app/output_dir.h"
#include "app/scenario.h"
#include "base/input_error.h"
#include "base/number_text.h"
#include "sensors/sim/laser_simulator.h"
#include "sim/crowd.h"
#include "sim/world.h"

namespace footfall {

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Figures {
  double wall_s{0.0};
  double person_s{0.0};  // simulated person-seconds: sum over time of persons present
  int max_at_once{0};
};

// SUMO alone: step the crowd through the scenario.
Figures BenchCrowd(const Scenario& s, const std::filesystem::path& work_dir) {
  Figures f;
  const auto start = Clock::now();
  Crowd crowd(s.crowd, s.seed, s.duration_s, work_dir);
  while (crowd.time_s() < s.duration_s - 1e-9) {
    crowd.Step();
    int persons = 0;
    for (const AgentSample& a : crowd.agents()) persons += a.cls == AgentClass::kPerson;
    f.person_s += persons * crowd.step_s();
    f.max_at_once = std::max(f.max_at_once, persons);
  }
  f.wall_s = SecondsSince(start);
  return f;
}

// The crowd and the body model: the world's states at `rate_hz`, and every
// person's gait pose and mesh vertices at `rate_hz`, as a sensor would need them.
Figures BenchWorld(const Scenario& s, double rate_hz, const std::filesystem::path& work_dir) {
  Figures f;
  const auto start = Clock::now();
  World world({s.crowd, s.bodies, s.gait}, s.seed, s.duration_s, work_dir);
  std::vector<Eigen::Vector3f> vertices;
  double checksum = 0.0;  // keeps the optimiser from dropping the posing
  const int last = static_cast<int>(std::floor(s.duration_s * rate_hz + 1e-9));
  for (int k = 0; k <= last; ++k) {
    const double t_s = k / rate_hz;
    world.AdvanceTo(t_s);
    const std::vector<AgentState> states = world.StateAt(t_s);
    int persons = 0;
    for (const AgentState& a : states) {
      if (a.cls != AgentClass::kPerson) continue;
      ++persons;
      const BodyMesh& mesh = world.mesh(a.id);
      vertices.resize(mesh.num_vertices());
      mesh.Pose(world.PersonPoseAt(a.id, t_s), vertices);
      checksum += vertices[0].x();
    }
    f.person_s += persons / rate_hz;
    f.max_at_once = std::max(f.max_at_once, persons);
    world.ForgetBefore(t_s);
  }
  f.wall_s = SecondsSince(start);
  if (std::isnan(checksum)) std::fputs("(nan in mesh)\n", stderr);
  return f;
}

// One laser sensor of the scenario alone: the crowd advances untimed, each
// Simulate call over one evaluation interval is timed.
void BenchLaser(const Scenario& s, const SensorSpec& spec, int threads,
                const std::filesystem::path& work_dir) {
  World world({s.crowd, s.bodies, s.gait}, s.seed, s.duration_s, work_dir);
  LaserSimulator lasers(s.scene, {*ToLaserSensor(spec)}, s.seed, {.num_threads = threads});
  const double rate_hz = s.evaluation.rate_hz;
  const int last = static_cast<int>(std::floor(s.duration_s * rate_hz + 1e-9));
  double wall_s = 0.0, person_s = 0.0;
  world.AdvanceTo(0.0);
  for (int k = 1; k <= last; ++k) {
    const double t_s = k / rate_hz;
    world.AdvanceTo(t_s);
    person_s += static_cast<double>(world.PersonsAt(t_s).size()) / rate_hz;
    const auto start = Clock::now();
    lasers.Simulate(world, (k - 1) / rate_hz, t_s);
    wall_s += SecondsSince(start);
    world.ForgetBefore(t_s);
  }
  const double simulated_s = last / rate_hz;
  std::printf("%-8s %-7s %8.3f s wall  %8.2f M rays/s  %8.1fx real time  (%.1f persons on average)\n",
              spec.name.c_str(), spec.type.c_str(), wall_s, lasers.firings() / wall_s * 1e-6,
              simulated_s / wall_s, person_s / simulated_s);
}

void Print(const char* what, const Figures& f, double duration_s) {
  std::printf("%-34s %8.3f s wall  %10.0f person-s/s  %8.1fx real time  (max %d persons at once)\n",
              what, f.wall_s, f.person_s / f.wall_s, duration_s / f.wall_s, f.max_at_once);
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Measure footfall's speed (docs/benchmarks.md)");
  bench->require_subcommand(1);
  struct Args {
    std::string scenario{"scenarios/bench_crowd/scenario.yaml"};
    std::vector<std::string> overrides;
    double rate_hz{10.0};
  };
  auto args = std::make_shared<Args>();
  CLI::App* sim = bench->add_subcommand(
      "sim",
      "Crowd and body model speed on one core: SUMO alone, then SUMO + trajectories + gait +\n"
      "mesh posing of every person at --rate-hz. Reports simulated person-seconds per wall\n"
      "second and the real-time factor.");
  sim->add_option("SCENARIO", args->scenario, "Scenario (default: the 500-person bench_crowd)");
  sim->add_option("--set", args->overrides, "Override a scenario key: KEY.PATH=VALUE");
  sim->add_option("--rate-hz", args->rate_hz, "Posing rate of the body model (default 10)")
      ->check(CLI::PositiveNumber);
  sim->callback([args] {
    const Scenario s = LoadScenario(args->scenario, args->overrides);
    OutputDir work(std::filesystem::temp_directory_path() / ("footfall-bench-" + s.name));
    std::printf("footfall bench sim: %s, %s s simulated, posing at %s Hz\n", s.name.c_str(),
                ShortestText(s.duration_s).c_str(), ShortestText(args->rate_hz).c_str());
    const Figures crowd = BenchCrowd(s, work.staging());
    Print("crowd (libsumo) alone", crowd, s.duration_s);
    const Figures world = BenchWorld(s, args->rate_hz, work.staging());
    Print("crowd + bodies, gait, meshes", world, s.duration_s);
  });

  struct SensorArgs {
    std::string scenario{"scenarios/paris_square/scenario.yaml"};
    std::vector<std::string> overrides;
    int threads{0};
  };
  auto sargs = std::make_shared<SensorArgs>();
  CLI::App* sensors = bench->add_subcommand(
      "sensors",
      "Laser sensor speed: each LD-A and HDL-64E of the scenario alone over its duration,\n"
      "the full model (exact per-ray time, noise, labels), the crowd's own advance not\n"
      "timed. Reports rays per second and the real-time factor.");
  sensors->add_option("SCENARIO", sargs->scenario, "Scenario (default: paris_square)");
  sensors->add_option("--set", sargs->overrides, "Override a scenario key: KEY.PATH=VALUE");
  sensors->add_option("--threads", sargs->threads, "Threads casting rays (default 0: every core)")
      ->check(CLI::NonNegativeNumber);
  sensors->callback([sargs] {
    const Scenario s = LoadScenario(sargs->scenario, sargs->overrides);
    OutputDir work(std::filesystem::temp_directory_path() / ("footfall-bench-" + s.name));
    std::printf("footfall bench sensors: %s, %s s simulated at %s Hz intervals\n", s.name.c_str(),
                ShortestText(s.duration_s).c_str(), ShortestText(s.evaluation.rate_hz).c_str());
    bool any = false;
    for (const SensorSpec& spec : s.sensors) {
      if (!ToLaserSensor(spec)) continue;
      BenchLaser(s, spec, sargs->threads, work.staging());
      any = true;
    }
    if (!any) throw InputError(sargs->scenario + ": the scenario has no lda or hdl64e sensor");
  });
}

}  // namespace footfall
