// The one-million-row benchmark of issue 4: 1,000 people x 1,000 frames of ground
// truth (every gt.csv column, two laser visibility columns) and a tracker's output
// (noisy positions, misses, false positives, identity changes), scored as
// `footfall score` does: read both files, score "all" and "observable" under the
// chosen convention, write the JSON. Figures in docs/benchmarks.md ("Metrics").
//
// The files are written once to $FOOTFALL_BENCH_DIR (kept, so that the real
// command can be timed on them: footfall score DIR/gt_1m.csv DIR/tracks_1m.csv)
// or to a temporary folder.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "base/random.h"
#include "metrics/detections.h"
#include "metrics/report.h"
#include "metrics/score.h"

namespace footfall {
namespace {

constexpr int kObjects = 1000;
constexpr int kFrames = 1000;
constexpr double kRateHz = 10.0;
constexpr double kSide_m = 300.0;  // people walk in a 300 m square, wrapping around

struct BenchFiles {
  std::filesystem::path gt;
  std::filesystem::path tracks;
};

const BenchFiles& Files() {
  static const BenchFiles files = [] {
    const char* env = std::getenv("FOOTFALL_BENCH_DIR");
    const std::filesystem::path dir =
        env ? std::filesystem::path(env)
            : std::filesystem::temp_directory_path() / "footfall_score_bench";
    std::filesystem::create_directories(dir);
    BenchFiles f{dir / "gt_1m.csv", dir / "tracks_1m.csv"};
    if (std::filesystem::exists(f.gt) && std::filesystem::exists(f.tracks)) return f;

    std::mt19937_64 rng = DeriveRng(1, "tests/metrics/score_bench");
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> noise_m(0.0, 0.08);
    std::vector<double> x0(kObjects), y0(kObjects), heading(kObjects), speed(kObjects);
    for (int i = 0; i < kObjects; ++i) {
      x0[i] = kSide_m * uniform(rng);
      y0[i] = kSide_m * uniform(rng);
      heading[i] = 2 * std::numbers::pi * uniform(rng) - std::numbers::pi;
      speed[i] = 0.8 + 0.8 * uniform(rng);
    }
    // Written under temporary names and renamed, so that an interrupted run never
    // leaves a truncated file that a later run would reuse.
    const std::filesystem::path gt_tmp = f.gt.string() + ".tmp";
    const std::filesystem::path tracks_tmp = f.tracks.string() + ".tmp";
    std::ofstream gt(gt_tmp), tracks(tracks_tmp);
    gt << "frame,t_s,id,class,x_m,y_m,vx_mps,vy_mps,heading_deg,left_foot_x_m,left_foot_y_m,"
          "right_foot_x_m,right_foot_y_m,in_roi,returns_lda1,returns_lda2\n";
    tracks << "frame,t_s,id,x_m,y_m\n";
    char line[512];
    int next_false_id = 1000000;
    for (int k = 0; k < kFrames; ++k) {
      const double t_s = k / kRateHz;
      for (int i = 0; i < kObjects; ++i) {
        const double vx = speed[i] * std::cos(heading[i]);
        const double vy = speed[i] * std::sin(heading[i]);
        const double x = std::fmod(x0[i] + vx * t_s + 10 * kSide_m, kSide_m);
        const double y = std::fmod(y0[i] + vy * t_s + 10 * kSide_m, kSide_m);
        const int returns = uniform(rng) < 0.1 ? 0 : static_cast<int>(20 * uniform(rng));
        std::snprintf(line, sizeof line,
                      "%d,%.3f,%d,person,%.4f,%.4f,%.3f,%.3f,%.2f,%.4f,%.4f,%.4f,%.4f,1,%d,%d\n", k,
                      t_s, i + 1, x, y, vx, vy, heading[i] * 180 / std::numbers::pi, x + 0.1,
                      y + 0.1, x - 0.1, y - 0.1, returns, returns / 2);
        gt << line;
        // The tracker: misses 5 % of rows, changes an object's id every 250 frames.
        if (uniform(rng) < 0.05) continue;
        const int track_id = 1 + i + kObjects * (k / 250);
        std::snprintf(line, sizeof line, "%d,%.3f,%d,%.4f,%.4f\n", k, t_s, track_id,
                      x + noise_m(rng), y + noise_m(rng));
        tracks << line;
      }
      // 20 false positives a frame.
      for (int j = 0; j < 20; ++j) {
        std::snprintf(line, sizeof line, "%d,%.3f,%d,%.4f,%.4f\n", k, t_s, next_false_id++,
                      kSide_m * uniform(rng), kSide_m * uniform(rng));
        tracks << line;
      }
    }
    gt.close();
    tracks.close();
    std::filesystem::rename(gt_tmp, f.gt);
    std::filesystem::rename(tracks_tmp, f.tracks);
    return f;
  }();
  return files;
}

void BM_ReadGroundTruth1M(benchmark::State& state) {
  const BenchFiles& f = Files();
  for (auto _ : state) {
    DetectionTable gt = ReadDetections(f.gt, TableRole::kGroundTruth);
    benchmark::DoNotOptimize(gt.rows.frame.data());
  }
  state.SetItemsProcessed(state.iterations() * kObjects * kFrames);
}
BENCHMARK(BM_ReadGroundTruth1M)->Unit(benchmark::kMillisecond);

void BM_ScoreLoaded1M(benchmark::State& state) {
  const BenchFiles& f = Files();
  const DetectionTable gt = ReadDetections(f.gt, TableRole::kGroundTruth);
  const DetectionTable tracks = ReadDetections(f.tracks, TableRole::kTracks);
  ScoreConfig config;
  config.convention = state.range(0) ? Convention::kMotChallenge : Convention::kClear;
  for (auto _ : state) {
    const ScoreReport report = Score(gt, tracks, config);
    benchmark::DoNotOptimize(report.all.clear.mota);
  }
  state.SetLabel(ConventionName(config.convention));
}
BENCHMARK(BM_ScoreLoaded1M)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// What `footfall score GT TRACKS --json FILE` does, minus process start-up.
void BM_ScoreCommand1M(benchmark::State& state) {
  const BenchFiles& f = Files();
  for (auto _ : state) {
    const DetectionTable gt = ReadDetections(f.gt, TableRole::kGroundTruth);
    const DetectionTable tracks = ReadDetections(f.tracks, TableRole::kTracks);
    const ScoreReport report = Score(gt, tracks, ScoreConfig{});
    const std::string json = ScoreReportJson(report);
    benchmark::DoNotOptimize(json.data());
  }
}
BENCHMARK(BM_ScoreCommand1M)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footfall
