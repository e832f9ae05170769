// Frames per second of the camera renderer at 640 x 480 with about 50 people
// in view (docs/benchmarks.md records the figures).
#include <benchmark/benchmark.h>

#include "render/camera_renderer.h"
#include "tests/render/render_test_util.h"

namespace footfall {
namespace {

using testing::PlazaCameraPose;
using testing::RenderPlaza;
using testing::RenderTestDir;

// The plaza with 2 x 60 persons per minute: about 50 in view after 40 s.
World& CrowdedPlaza() {
  static World* world = [] {
    auto* w = new World(RenderPlaza(60), 2, 60.0, RenderTestDir("bench"));
    testing::AdvanceWorld(*w, 40.0);
    return w;
  }();
  return *world;
}

SceneConfig BenchScene() {
  SceneConfig scene;
  scene.walls.push_back({.name = "north", .from_m = {-5, 24}, .to_m = {25, 24}});
  scene.pillars.push_back({.name = "p", .center_m = {22, 10}});
  scene.boxes.push_back({.name = "booth", .center_m = {-2, 12}, .size_m = {2, 3, 1}});
  return scene;
}

void Render(benchmark::State& state, const CameraConfig& config) {
  World& world = CrowdedPlaza();
  const CameraCalibration camera = MakeCameraCalibration(config, PlazaCameraPose());
  CameraRenderer renderer(BenchScene(), config, camera, "cam", 1);
  int in_view = 0;
  std::int64_t k = 0;
  CameraFrame f;
  for (auto _ : state) {
    renderer.Render(world, k++, 40.0, &f);
    in_view = 0;
    for (const PersonInImage& p : f.persons) in_view += p.pixels > 0;
    benchmark::DoNotOptimize(f.image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["persons_in_view"] = in_view;
}

void BM_RenderPlain(benchmark::State& state) { Render(state, CameraConfig{}); }
void BM_RenderNoiseAndDistortion(benchmark::State& state) {
  CameraConfig c;
  c.noise_sigma = 2.0;
  c.distortion.k1 = -0.25;
  c.distortion.k2 = 0.05;
  Render(state, c);
}
void BM_RenderNoise(benchmark::State& state) {
  CameraConfig c;
  c.noise_sigma = 2.0;
  Render(state, c);
}
void BM_RenderDistortion(benchmark::State& state) {
  CameraConfig c;
  c.distortion.k1 = -0.25;
  c.distortion.k2 = 0.05;
  Render(state, c);
}
void BM_RenderMotionBlur4(benchmark::State& state) {
  CameraConfig c;
  c.motion_blur_subframes = 4;
  c.exposure_s = 0.02;
  Render(state, c);
}
BENCHMARK(BM_RenderPlain)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderNoiseAndDistortion)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderNoise)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderDistortion)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderMotionBlur4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace footfall

BENCHMARK_MAIN();
