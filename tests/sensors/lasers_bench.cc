// Cost of the laser models on a crowded scene: about 200 persons walking across
// the test plaza (four flows of 105 persons/min, 60 s of warm-up), walls,
// boxes, pillars, a fence and trees. One benchmark iteration is one HDL-64E
// revolution (0.1 s of scenario time; the crowd's own advance is not timed):
//   rays_per_s  - firings cast per wall second;
//   realtime_x  - simulated seconds per wall second.
// BM_Hdl64eFull is the whole model (exact per-ray time with the bodies posed
// every 2.5 ms, labels, noise, intensity); BM_Hdl64ePlain casts the same rays
// with rtcIntersect1 on the static scene only, nothing else, in the same run,
// and BM_Hdl64ePlainPacket as the full model casts them there: 16 at a time.
// BM_Hdl64eEmpty is the whole model in the plaza with nobody in it: the
// per-ray work of the model against BM_Hdl64ePlain's casting alone.
// BM_Hdl64eMoving is the whole model on a moving mount (MountTrajectory).
// BM_Hdl64eDivergent is the whole model with beam divergence on (3 mrad, 7
// sub-rays per firing); its rays_per_s counts firings, as the others' do.
//
//   build-sensors/tests/sensors/lasers_bench --benchmark_min_time=3

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <thread>

#include <benchmark/benchmark.h>

#include "base/malloc_tuning.h"
#include "sensor_test_util.h"

namespace footfall {
namespace {

constexpr double kWarmUpS = 60.0;
constexpr double kSweepS = 0.1;
constexpr double kFlowPerMin = 105.0;

SceneConfig BenchScene() {
  SceneConfig scene;
  scene.walls.push_back({.name = "n", .from_m = {-5, 21}, .to_m = {25, 21}});
  scene.walls.push_back({.name = "s", .from_m = {-5, -1}, .to_m = {25, -1}, .height_m = 2});
  scene.boxes.push_back({.name = "desk", .center_m = {3, 17}, .size_m = {2, 1, 0.8}});
  scene.boxes.push_back({.name = "booth", .center_m = {17, 3}, .size_m = {2, 2, 2.5}});
  scene.pillars.push_back({.name = "p", .center_m = {5, 5}});
  scene.fences.push_back({.name = "f", .from_m = {22, 0}, .to_m = {22, 20}});
  TreeConfig tree;
  tree.center_m = {-3, 10};
  scene.trees.push_back(tree);
  return scene;
}

// The plaza with its four flows, or with nobody (crowded false).
std::unique_ptr<World> CrowdedPlaza(bool crowded = true) {
  World::Config config = testing::PlazaConfig(1.34, kFlowPerMin);
  if (crowded) {
    for (const auto& [from, to] : {std::pair{"east", "west"}, std::pair{"north", "south"}}) {
      PedestrianFlowConfig flow;
      flow.from = from;
      flow.to = to;
      flow.rate_per_min = kFlowPerMin;
      config.crowd.pedestrian_flows.push_back(flow);
    }
  } else {
    config.crowd.pedestrian_flows.clear();
  }
  auto world = std::make_unique<World>(config, 1, 3600.0, testing::TestDir("bench"));
  for (int k = 0; k <= static_cast<int>(kWarmUpS * 10); ++k) {
    world->AdvanceTo(k * 0.1);
    world->ForgetBefore(k * 0.1);
  }
  return world;
}

LaserSensor Hdl() {
  return {.name = "hdl", .X_WS = PoseConfig{.position_m = {10, 10, 1.8}}.ToIsometry(),
          .config = Hdl64eConfig{}};
}
LaserSensor Lda() {
  return {.name = "lda", .X_WS = PoseConfig{.position_m = {-0.5, 10, 0.16}}.ToIsometry(),
          .config = LdaConfig{}};
}

void RunModel(benchmark::State& state, const LaserSensor& sensor, bool crowded = true) {
  const int threads = static_cast<int>(state.range(0));
  std::unique_ptr<World> world = CrowdedPlaza(crowded);
  LaserSimulator lasers(BenchScene(), {sensor}, 1, {.num_threads = threads});
  std::int64_t k = 0;
  double persons = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const double t0 = kWarmUpS + k * kSweepS, t1 = kWarmUpS + (k + 1) * kSweepS;
    world->AdvanceTo(t1);
    persons += world->PersonsAt(t1).size();
    state.ResumeTiming();
    benchmark::DoNotOptimize(lasers.Simulate(*world, t0, t1));
    state.PauseTiming();
    world->ForgetBefore(t1);
    ++k;
    state.ResumeTiming();
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(lasers.firings()), benchmark::Counter::kIsRate);
  state.counters["realtime_x"] =
      benchmark::Counter(static_cast<double>(k) * kSweepS, benchmark::Counter::kIsRate);
  state.counters["persons"] = persons / std::max<std::int64_t>(k, 1);
  state.counters["objects_in_scene"] = lasers.scene().num_dynamic_objects();
}

void BM_Hdl64eFull(benchmark::State& state) { RunModel(state, Hdl()); }
void BM_Hdl64eEmpty(benchmark::State& state) { RunModel(state, Hdl(), false); }
// The same sensor on a vehicle shuttling through the crowd at 10 m/s between
// x = 0 and 20 m, its yaw swinging by 10 degrees on every leg, so that every
// firing takes a slerp (the worst case of MountTrajectory::PoseAt).
void BM_Hdl64eMoving(benchmark::State& state) {
  LaserSensor sensor = Hdl();
  std::vector<TimedPose> path;
  for (int leg = 0; leg <= 600; ++leg) {
    const PoseConfig pose{.position_m = {leg % 2 ? 20.0 : 0.0, 10, 1.8},
                          .yaw_deg = leg % 2 ? 10.0 : 0.0};
    path.push_back({.t_s = kWarmUpS + 2.0 * leg, .X_WS = pose.ToIsometry()});
  }
  sensor.X_WS = Eigen::Isometry3d::Identity();
  sensor.trajectory = MountTrajectory(std::move(path));
  RunModel(state, sensor);
}
void BM_Hdl64eDivergent(benchmark::State& state) {
  LaserSensor sensor = Hdl();
  std::get<Hdl64eConfig>(sensor.config).beam_divergence_mrad = 3.0;
  RunModel(state, sensor);
}

// Posing and committing the bodies of one 0.1 s window for the HDL-64E's rays
// alone, by motion step (0.1 ms units).
void BM_SceneUpdate(benchmark::State& state) {
  const double step_s = state.range(0) * 1e-4;
  std::unique_ptr<World> world = CrowdedPlaza();
  LaserScene scene(BenchScene());
  const LaserSensor sensor = Hdl();
  const Hdl64eModel model(std::get<Hdl64eConfig>(sensor.config), LoadHdl64eCalibration({}));
  std::vector<Firing> firings;
  std::int64_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const double t0 = kWarmUpS + k * kSweepS, t1 = kWarmUpS + (k + 1) * kSweepS;
    world->AdvanceTo(t1);
    firings.clear();
    model.FiringsIn(t0, t1, &firings);
    std::vector<RayCoverage> coverage{RayCoverage(sensor.X_WS.translation().head<2>(), step_s)};
    for (const Firing& f : firings) {
      coverage[0].Add(sensor.X_WS * f.origin_S, sensor.X_WS.linear() * f.direction_S, f.t_s);
    }
    state.ResumeTiming();
    scene.Update(*world, t0, t1, step_s, coverage);
    state.PauseTiming();
    world->ForgetBefore(t1);
    ++k;
    state.ResumeTiming();
  }
  state.counters["objects_in_scene"] = scene.num_dynamic_objects();
  state.counters["poses"] = scene.num_poses();
}
BENCHMARK(BM_SceneUpdate)->Arg(25)->Arg(100)->Arg(500)->UseRealTime()->Unit(benchmark::kMillisecond);
void BM_LdaFull(benchmark::State& state) { RunModel(state, Lda()); }

// The same rays as one HDL-64E revolution, plain rtcIntersect1 on the static
// scene (BM_Hdl64ePlain) or plain rtcIntersect16 on packets of 16 consecutive
// firings, as the full model forms them (BM_Hdl64ePlainPacket).
void CastPlain(benchmark::State& state, bool packets) {
  const int threads = static_cast<int>(state.range(0));
  const LaserSensor sensor = Hdl();
  const Hdl64eModel model(std::get<Hdl64eConfig>(sensor.config), LoadHdl64eCalibration({}));
  std::vector<Firing> firings;
  model.FiringsIn(0.0, kSweepS, &firings);
  std::vector<SceneRay> rays(firings.size());
  for (std::size_t i = 0; i < firings.size(); ++i) {
    rays[i].origin_W = sensor.X_WS * firings[i].origin_S;
    rays[i].direction_W = sensor.X_WS.linear() * firings[i].direction_S;
    rays[i].max_distance_m = 120.0;
  }
  const LaserScene scene(BenchScene());
  std::int64_t cast = 0;
  for (auto _ : state) {
    std::vector<double> sums(threads, 0.0);
    std::vector<std::thread> workers;
    for (int w = 0; w < threads; ++w) {
      workers.emplace_back([&, w] {
        const std::size_t step = packets ? LaserScene::kPacket : 1;
        std::array<double, LaserScene::kPacket> d;
        for (std::size_t i = w * step; i < rays.size(); i += threads * step) {
          const std::size_t n = std::min(step, rays.size() - i);
          if (packets) {
            scene.CastStaticPacket(std::span(rays).subspan(i, n), std::span(d).first(n));
          } else {
            d[0] = scene.CastStatic(rays[i]);
          }
          for (std::size_t j = 0; j < n; ++j) {
            if (std::isfinite(d[j])) sums[w] += d[j];
          }
        }
      });
    }
    for (std::thread& t : workers) t.join();
    benchmark::DoNotOptimize(sums);
    cast += static_cast<std::int64_t>(rays.size());
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(cast), benchmark::Counter::kIsRate);
}

void BM_Hdl64ePlain(benchmark::State& state) { CastPlain(state, false); }
void BM_Hdl64ePlainPacket(benchmark::State& state) { CastPlain(state, true); }

BENCHMARK(BM_Hdl64eFull)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hdl64eEmpty)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hdl64eMoving)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hdl64eDivergent)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hdl64ePlain)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hdl64ePlainPacket)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LdaFull)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footfall

// As footfall's own main does (base/malloc_tuning.h).
int main(int argc, char** argv) {
  footfall::KeepFreedMemory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
