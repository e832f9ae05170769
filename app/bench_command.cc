#include "app/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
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

// The process's CPU time (every thread's, should SUMO start any): on a machine
// that other jobs share, the wall time of a one-core benchmark says more about
// the neighbours than about footfall.
double ProcessCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Figures of the timed part of a run: from the end of the warm-up (while the
// crowd fills the network) to the scenario's end.
struct Figures {
  double simulated_s{0.0};
  double wall_s{0.0};
  double cpu_s{0.0};
  double person_s{0.0};  // simulated person-seconds: sum over time of persons present
  int max_at_once{0};

  void Add(int persons, double dt_s) {
    person_s += persons * dt_s;
    simulated_s += dt_s;
    max_at_once = std::max(max_at_once, persons);
  }
};

// Both clocks, started once the warm-up is over.
class Stopwatch {
 public:
  void Start() {
    wall_start_ = Clock::now();
    cpu_start_s_ = ProcessCpuS();
  }
  void Stop(Figures* f) const {
    f->wall_s = SecondsSince(wall_start_);
    f->cpu_s = ProcessCpuS() - cpu_start_s_;
  }

 private:
  Clock::time_point wall_start_;
  double cpu_start_s_{0.0};
};

// SUMO alone: step the crowd through the scenario.
Figures BenchCrowd(const Scenario& s, double warmup_s, const std::filesystem::path& work_dir) {
  Figures f;
  Stopwatch watch;
  Crowd crowd(s.crowd, s.seed, s.duration_s, work_dir);
  while (crowd.time_s() < warmup_s - 1e-9) crowd.Step();
  watch.Start();
  while (crowd.time_s() < s.duration_s - 1e-9) {
    crowd.Step();
    int persons = 0;
    for (const AgentSample& a : crowd.agents()) persons += a.cls == AgentClass::kPerson;
    f.Add(persons, crowd.step_s());
  }
  watch.Stop(&f);
  return f;
}

// The crowd and the body model: every agent's state (trajectory, gait: body
// centre, velocity, heading, both feet) at `rate_hz`, as gt.csv, the sensors and
// the camera query it; with `meshes`, also every person's posed mesh vertices at
// `rate_hz`, an upper bound of what the sensors pose (a laser poses a person only
// for the moments its rays pass, a camera only the persons in view).
Figures BenchWorld(const Scenario& s, double rate_hz, double warmup_s, bool meshes,
                   const std::filesystem::path& work_dir) {
  Figures f;
  Stopwatch watch;
  World world({s.crowd, s.bodies, s.gait}, s.seed, s.duration_s, work_dir);
  std::vector<Eigen::Vector3f> vertices;
  double checksum = 0.0;  // keeps the optimiser from dropping the posing
  const int first = static_cast<int>(std::ceil(warmup_s * rate_hz - 1e-9));
  const int last = static_cast<int>(std::floor(s.duration_s * rate_hz + 1e-9));
  world.AdvanceTo(first / rate_hz);
  world.ForgetBefore(first / rate_hz);
  watch.Start();
  for (int k = first + 1; k <= last; ++k) {
    const double t_s = k / rate_hz;
    world.AdvanceTo(t_s);
    const std::vector<AgentState> states = world.StateAt(t_s);
    int persons = 0;
    for (const AgentState& a : states) {
      if (a.cls != AgentClass::kPerson) continue;
      ++persons;
      checksum += a.left_foot_W.x();
      if (!meshes) continue;
      const BodyMesh& mesh = world.mesh(a.id);
      vertices.resize(mesh.num_vertices());
      mesh.Pose(world.PersonPoseAt(a.id, t_s), vertices);
      checksum += vertices[0].x();
    }
    f.Add(persons, 1.0 / rate_hz);
    world.ForgetBefore(t_s);
  }
  watch.Stop(&f);
  if (std::isnan(checksum)) std::fputs("(nan in a pose)\n", stderr);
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

// The real-time factor is for the crowd as it was: with `mean` persons on
// average; person-s per CPU-s divided by a crowd size gives it for that size.
void Print(const char* what, const Figures& f) {
  std::printf("%-28s %7.3f s wall %7.3f s CPU %8.0f person-s/CPU-s %7.1fx real time (CPU), %.0f "
              "persons on average, %d at most\n",
              what, f.wall_s, f.cpu_s, f.person_s / f.cpu_s, f.simulated_s / f.cpu_s,
              f.person_s / f.simulated_s, f.max_at_once);
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Measure footfall's speed (docs/benchmarks.md)");
  bench->require_subcommand(1);
  struct Args {
    std::string scenario{"scenarios/bench_crowd/scenario.yaml"};
    std::vector<std::string> overrides;
    double rate_hz{10.0};
    double warmup_s{60.0};
  };
  auto args = std::make_shared<Args>();
  CLI::App* sim = bench->add_subcommand(
      "sim",
      "Crowd and body model speed on one core: SUMO alone; SUMO + trajectories + gait, every\n"
      "agent's state at --rate-hz (as gt.csv and the sensors query it); then also posing every\n"
      "person's mesh at --rate-hz. Reports wall and CPU time, simulated person-seconds per\n"
      "CPU second and the real-time factor in CPU time.");
  sim->add_option("SCENARIO", args->scenario, "Scenario (default: the 500-person bench_crowd)");
  sim->add_option("--set", args->overrides, "Override a scenario key: KEY.PATH=VALUE");
  sim->add_option("--rate-hz", args->rate_hz, "Posing rate of the body model (default 10)")
      ->check(CLI::PositiveNumber);
  sim->add_option("--warmup-s", args->warmup_s,
                  "Simulated seconds run untimed first, while the crowd fills the network "
                  "(default 60)")
      ->check(CLI::NonNegativeNumber);
  sim->callback([args] {
    const Scenario s = LoadScenario(args->scenario, args->overrides);
    OutputDir work(std::filesystem::temp_directory_path() / ("footfall-bench-" + s.name));
    if (args->warmup_s >= s.duration_s) {
      throw InputError("--warmup-s " + ShortestText(args->warmup_s) +
                       ": expected less than the scenario's duration_s, " +
                       ShortestText(s.duration_s));
    }
    std::printf("footfall bench sim: %s, %s s timed after %s s of warm-up, SUMO step %s s, "
                "states at %s Hz\n",
                s.name.c_str(), ShortestText(s.duration_s - args->warmup_s).c_str(),
                ShortestText(args->warmup_s).c_str(), ShortestText(s.crowd.step_s).c_str(),
                ShortestText(args->rate_hz).c_str());
    Print("crowd (libsumo) alone", BenchCrowd(s, args->warmup_s, work.staging()));
    Print("crowd + trajectories, gait",
          BenchWorld(s, args->rate_hz, args->warmup_s, false, work.staging()));
    Print("crowd + gait + every mesh",
          BenchWorld(s, args->rate_hz, args->warmup_s, true, work.staging()));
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
