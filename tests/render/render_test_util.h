#pragma once

// Worlds and cameras shared by the render tests and benchmark.

#include <filesystem>
#include <string>

#include "render/camera_config.h"
#include "sim/world.h"
#include "tests/sim/plaza_fixture.h"
#include "tests/temp_dir_test.h"

namespace footfall::testing {

inline std::filesystem::path RenderTestDir(const std::string& name) {
  return ProcessTempDir("render_test", name);
}

/// The test plaza (tests/sim/plaza_fixture.h: walking area x, y in [0, 20])
/// with people crossing west-east and south-north at `rate_per_min` each.
inline World::Config RenderPlaza(double rate_per_min) {
  World::Config config;
  const std::string rate = std::to_string(rate_per_min);
  config.crowd = PlazaCrowd("pedestrian_flows:\n  - {from: west, to: east, rate_per_min: " + rate +
                            "}\n  - {from: south, to: north, rate_per_min: " + rate + "}\n");
  return config;
}

/// Runs `world` up to `t_s` as footfall run would (10 Hz, forgetting behind).
inline void AdvanceWorld(World& world, double t_s) {
  const int steps = static_cast<int>(t_s * 10);
  for (int k = 0; k <= steps; ++k) {
    world.AdvanceTo(k * 0.1);
    world.ForgetBefore(k * 0.1 - 1.0);
  }
  world.AdvanceTo(t_s);
}

/// A camera south of the plaza, 5 m up, looking north and 30 degrees down:
/// the whole walking area in view.
inline Eigen::Isometry3d PlazaCameraPose() {
  return PoseConfig{.position_m = {10, -8, 5}, .pitch_deg = 30, .yaw_deg = 90}.ToIsometry();
}

}  // namespace footfall::testing
