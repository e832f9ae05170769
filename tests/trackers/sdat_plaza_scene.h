#pragma once

// A short simulated HDL-64E scene for the SDAT scenario tests: the test plaza
// (tests/sim/plaza_fixture.h) with people crossing west-east and south-north
// at 8 per minute each, 1.3 m/s (3-6 present at a time), an HDL-64E 1.8 m up
// in the middle and a wall along the north edge.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "sensors/sim/laser_simulator.h"
#include "sim/ground_truth.h"
#include "sim/world.h"
#include "tests/sim/plaza_fixture.h"

namespace footfall::testing {

struct SimulatedPlaza {
  std::vector<LaserSweep> sweeps;
  std::string gt_csv;  ///< Ground truth at 10 Hz over [from_s, from_s + duration_s].
  VelodyneCalibration calibration;  ///< The simulated HDL-64E's table.
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  double simulate_s{0.0};  ///< Wall time of the ray casting.
};

/// The sweeps of [from_s, from_s + duration_s] (the crowd runs from 0, so
/// that people have walked in by from_s), seed 11.
inline SimulatedPlaza SimulatePlaza(double from_s, double duration_s) {
  SimulatedPlaza out;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("footfall_sdat_plaza_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  World::Config config;
  config.crowd = PlazaCrowd(
      "walking_speed: {mean_mps: 1.3, sd_mps: 0, min_mps: 1.3, max_mps: 1.3}\n"
      "pedestrian_flows:\n"
      "  - {from: west, to: east, rate_per_min: 8}\n"
      "  - {from: south, to: north, rate_per_min: 8}\n");
  World world(config, 11, from_s + duration_s + 1, dir);
  for (int k = 0; k <= static_cast<int>(from_s * 10); ++k) {
    world.AdvanceTo(k * 0.1);
    world.ForgetBefore(k * 0.1 - 0.5);
  }
  SceneConfig scene;
  scene.walls.push_back({.name = "north", .from_m = {-5, 21}, .to_m = {25, 21}});
  out.X_WS = PoseConfig{.position_m = {10, 10, 1.8}}.ToIsometry();
  std::vector<LaserSensor> sensors;
  sensors.push_back({.name = "hdl", .X_WS = out.X_WS, .config = Hdl64eConfig{}});
  LaserSimulator lasers(scene, sensors, 11, {});
  out.calibration = lasers.hdl64e(0)->calibration();
  std::ostringstream gt;
  GroundTruthWriter writer(&gt, {});
  const auto start = std::chrono::steady_clock::now();
  const int steps = static_cast<int>(std::round(duration_s * 10));
  for (int k = 1; k <= steps; ++k) {
    const double t0 = from_s + (k - 1) * 0.1, t1 = from_s + k * 0.1;
    world.AdvanceTo(t1);
    LaserOutput o = lasers.Simulate(world, t0, t1);
    for (LaserSweep& s : o.sweeps) out.sweeps.push_back(std::move(s));
    const int frame = static_cast<int>(std::round(t1 * 10));
    writer.WriteFrame(frame, frame / 10.0, world.StateAt(frame / 10.0));
    world.ForgetBefore(t1 - 0.5);
  }
  out.simulate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.gt_csv = gt.str();
  std::filesystem::remove_all(dir);
  return out;
}

}  // namespace footfall::testing
