#pragma once

// Helpers shared by the sensor tests: worlds to cast against and the hand
// geometry (point-to-triangle distance, ray-triangle intersection) that the
// tests check the ray caster with.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "base/archive.h"
#include "sensors/sim/laser_simulator.h"
#include "sim/world.h"
#include "tests/sim/plaza_fixture.h"
#include "tests/temp_dir_test.h"

namespace footfall::testing {

inline std::filesystem::path TestDir(const std::string& name) {
  return ProcessTempDir("sensors_test", name);
}

/// A world without anyone in it (no SUMO run).
inline World EmptyWorld(double duration_s) {
  return World(World::Config{}, 1, duration_s, TestDir("empty"));
}

/// The test plaza (tests/data/crowd/plaza.net.xml, a 20 m x 20 m walking area
/// between x, y = 0 and 20 with four access edges per side) with people
/// crossing west-east and south-north, all walking at `speed_mps`.
inline World::Config PlazaConfig(double speed_mps, double rate_per_min) {
  World::Config config;
  const std::string speed = std::to_string(speed_mps);
  const std::string rate = std::to_string(rate_per_min);
  config.crowd = PlazaCrowd(
      "walking_speed: {mean_mps: " + speed + ", sd_mps: 0, min_mps: " + speed +
      ", max_mps: " + speed + "}\n"
      "pedestrian_flows:\n"
      "  - {from: west, to: east, rate_per_min: " + rate + "}\n"
      "  - {from: south, to: north, rate_per_min: " + rate + "}\n");
  return config;
}

/// Drives `lasers` over [0, until_s] in intervals of `step_s`, calling
/// `consume(output)` for each, as `footfall run` does.
template <class Consume>
void Drive(World& world, LaserSimulator& lasers, double until_s, double step_s,
           Consume consume) {
  const int steps = static_cast<int>(std::round(until_s / step_s));
  for (int k = 1; k <= steps; ++k) {
    world.AdvanceTo(k * step_s);
    consume(lasers.Simulate(world, (k - 1) * step_s, k * step_s));
    world.ForgetBefore(k * step_s);
  }
}

/// Runs the plaza's crowd (PlazaConfig(1.5, 30), seed 4) up to `from_s`
/// (people arrive), then `sensors` (master seed 4) over [from_s, from_s +
/// duration_s] in 0.1 s intervals, handing each output, the simulator and the
/// world to `check(world, lasers, output)` while the world can still answer
/// for the output's times.
template <class Check>
void RunPlazaCrowd(const SceneConfig& scene, const std::vector<LaserSensor>& sensors,
                   double from_s, double duration_s, int threads, const std::string& dir_name,
                   Check check) {
  World world(PlazaConfig(1.5, 30), 4, from_s + duration_s + 1, TestDir(dir_name));
  for (int k = 0; k <= static_cast<int>(from_s * 10); ++k) {
    world.AdvanceTo(k * 0.1);
    world.ForgetBefore(k * 0.1 - 0.5);
  }
  LaserSimulator lasers(scene, sensors, 4, {.num_threads = threads});
  const int steps = static_cast<int>(std::round(duration_s * 10));
  for (int k = 1; k <= steps; ++k) {
    const double t0 = from_s + (k - 1) * 0.1, t1 = from_s + k * 0.1;
    world.AdvanceTo(t1);
    check(world, lasers, lasers.Simulate(world, t0, t1));
    // Keep half a second of history: a sweep's first firings are up to 0.1 s old.
    world.ForgetBefore(t1 - 0.5);
  }
}

/// Distance from p to the triangle abc (Ericson, "Real-Time Collision
/// Detection", 5.1.5: closest point by Voronoi regions).
inline double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// Distance along the ray o + t d (t > 0) to triangle abc, or infinity
/// (Moeller & Trumbore 1997).
inline double RayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-15) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return std::numeric_limits<double>::infinity();
  const double t = e2.dot(q) / det;
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

/// Distance from p_W to person `id`'s mesh posed at t_s.
inline double DistanceToPerson(const World& world, int id, double t_s,
                               const Eigen::Vector3d& p_W) {
  const BodyMesh& mesh = world.mesh(id);
  const std::vector<Eigen::Vector3f> v = mesh.Pose(world.PersonPoseAt(id, t_s));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles()) {
    best = std::min(best, PointTriangleDistance(p_W, v[t[0]].cast<double>(),
                                                v[t[1]].cast<double>(), v[t[2]].cast<double>()));
  }
  return best;
}

/// Two runs' returns are the same bit for bit (firing by firing), over 100 000
/// of them with over 100 on people.
inline void ExpectSameReturns(const std::vector<LaserReturn>& one,
                              const std::vector<LaserReturn>& two) {
  ASSERT_EQ(one.size(), two.size());
  ASSERT_GT(one.size(), 100000u);
  std::size_t people = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    const LaserReturn& a = one[i];
    const LaserReturn& b = two[i];
    ASSERT_TRUE(a.t_s == b.t_s && a.range_m == b.range_m && a.p_S == b.p_S && a.p_W == b.p_W &&
                a.intensity == b.intensity && a.label == b.label && a.has_return == b.has_return)
        << "firing " << i;
    people += a.label.kind == HitKind::kPerson;
  }
  EXPECT_GT(people, 100u);
}

/// Mean and standard deviation.
struct Stats {
  double mean{0.0};
  double sd{0.0};
  std::size_t n{0};
};
template <class Range>
Stats StatsOf(const Range& values) {
  Stats s;
  for (double v : values) {
    s.mean += v;
    ++s.n;
  }
  s.mean /= std::max<std::size_t>(s.n, 1);
  for (double v : values) s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / std::max<std::size_t>(s.n - 1, 1));
  return s;
}

}  // namespace footfall::testing
