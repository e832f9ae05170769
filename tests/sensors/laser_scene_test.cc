#include "sensors/sim/laser_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sensor_test_util.h"

namespace footfall {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// A fine fan of horizontal beams: one LD-A-like scan of `beams` over +-30 deg.
LdaConfig Fan(int beams) {
  LdaConfig c;
  c.num_beams = beams;
  c.fov_deg = 60.0;
  c.range_noise_sigma_m = 0.0;
  return c;
}

std::vector<LaserReturn> OneScan(const SceneConfig& scene, const LdaConfig& config, double z_m,
                                 std::uint64_t seed) {
  LaserSensor sensor{.name = "fan", .X_WS = PoseConfig{.position_m = {0, 0, z_m}}.ToIsometry(),
                     .config = config};
  World world = testing::EmptyWorld(0.1);
  LaserSimulator lasers(scene, {sensor}, seed, {});
  std::vector<LaserReturn> returns;
  testing::Drive(world, lasers, 0.1, 0.1, [&](const LaserOutput& out) {
    EXPECT_FALSE(out.scans.empty());
    returns = out.scans.front().returns;
  });
  return returns;
}

// A fence of 2 cm bars 12 cm apart, 3 m ahead, a wall 3 m behind it; beams at
// 16 cm, below the top rail. A beam at angle a crosses the fence line over a
// width d / cos(a) that a bar blocks, so it passes with probability
// 1 - d / (s cos a) (the bar's polygon has the bar's mean width); averaged over
// the fan, by hand.
TEST(LaserSceneTest, FenceLetsTheGeometricShareThrough) {
  SceneConfig scene;
  scene.walls.push_back({.name = "", .from_m = {6.1, -20}, .to_m = {6.1, 20}});  // id 2
  scene.fences.push_back({.name = "", .from_m = {3, -20}, .to_m = {3, 20}});      // id 3
  const LdaConfig fan = Fan(100000);
  const std::vector<LaserReturn> returns = OneScan(scene, fan, 0.16, 1);
  const FenceConfig f = scene.fences[0];
  double expected = 0.0;
  int through = 0;
  for (const LaserReturn& r : returns) {
    expected += 1.0 - f.bar_diameter_m / (f.bar_spacing_m * std::cos(r.azimuth_deg * kDegToRad));
    ASSERT_TRUE(r.label == (HitLabel{HitKind::kStatic, 2}) ||
                r.label == (HitLabel{HitKind::kStatic, 3}));
    through += r.label.id == 2;
  }
  expected /= returns.size();
  const double share = static_cast<double>(through) / returns.size();
  // 0.83 at normal incidence. The fan samples 330 bar gaps finely (4e-5 m
  // between beams at the fence); the 12-gon's width varies by 1.7% of d with
  // direction, i.e. 0.3% of the share.
  EXPECT_NEAR(share, expected, 0.005) << "share " << share << " expected " << expected;
}

// A tree 10 m ahead (crown radius 2 m, from 2.5 to 5.5 m up), a wall behind at
// 20 m; beams at the crown's centre height. Beams within 11 degrees cross the
// crown (its silhouette is asin(2 / 10) = 11.5 degrees wide); of those, the
// configured share reaches the wall.
TEST(LaserSceneTest, TreeLetsTheConfiguredShareThrough) {
  SceneConfig scene;
  scene.walls.push_back({.name = "", .from_m = {20.1, -30}, .to_m = {20.1, 30}, .height_m = 10});  // id 2
  TreeConfig tree;
  tree.center_m = {10, 0};
  tree.foliage_transmittance = 0.4;
  scene.trees.push_back(tree);  // id 3
  const LdaConfig fan = Fan(20000);
  auto share_through = [&](std::uint64_t seed, std::vector<int>* labels) {
    int crossing = 0, through = 0;
    for (const LaserReturn& r : OneScan(scene, fan, 4.0, seed)) {
      labels->push_back(r.label.id);
      const double a = std::abs(r.azimuth_deg);
      if (a > 12.0) {
        EXPECT_EQ(r.label.id, 2) << "beam at " << r.azimuth_deg << " misses the crown";
      }
      if (a > 11.0) continue;
      ++crossing;
      through += r.label.id == 2;
      if (r.label.id == 3) {
        // Stopped on the crown's surface where it entered, at 8 to 10 m.
        EXPECT_GT(r.range_m, 7.9);
        EXPECT_LT(r.range_m, 10.0);
      }
    }
    EXPECT_GT(crossing, 7000);
    return static_cast<double>(through) / crossing;
  };
  std::vector<int> a, b, c;
  const double share = share_through(5, &a);
  // n > 7000 beams, each through with p = 0.4: sd of the share sqrt(0.24 / n)
  // < 0.006; 0.025 is four of those.
  EXPECT_NEAR(share, 0.4, 0.025);
  // The same seed gives the same beams through; another seed other ones.
  share_through(5, &b);
  share_through(6, &c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// CastPacket against Cast on every firing of an HDL-64E among the plaza's
// walking people, with a tree's foliage (passes and draws) and a wall: in
// packets of one laser's 16 consecutive firings, as LaserSimulator forms
// them, of 16 consecutive firings (one column's lasers), and of 1 to 16
// firings spread over the revolution, to show that a lane's answer does not
// depend on its packet's other rays.
TEST(LaserSceneTest, PacketsGiveWhatEachRayCastAloneGives) {
  SceneConfig scene;
  scene.walls.push_back({.name = "north", .from_m = {-5, 21}, .to_m = {25, 21}});
  TreeConfig tree;
  tree.center_m = {4, 14};
  tree.foliage_transmittance = 0.5;
  scene.trees.push_back(tree);
  const LaserSensor hdl{.name = "hdl", .X_WS = PoseConfig{.position_m = {10, 6, 1.2}}.ToIsometry(),
                        .config = Hdl64eConfig{}};
  int k = 0, on_people = 0, on_foliage = 0, rays_cast = 0;
  double worst_m = 0.0;
  testing::RunPlazaCrowd(scene, {hdl}, 20.0, 0.3, 2, "packets", [&](const World&,
                                                                   const LaserSimulator& lasers,
                                                                   const LaserOutput&) {
    const double t0 = 20.0 + 0.1 * k, t1 = 20.0 + 0.1 * (k + 1);
    ++k;
    std::vector<Firing> firings;
    lasers.hdl64e(0)->FiringsIn(t0, t1, &firings);
    std::vector<SceneRay> rays(firings.size());
    for (std::size_t i = 0; i < firings.size(); ++i) {
      rays[i].origin_W = hdl.X_WS * firings[i].origin_S;
      rays[i].direction_W = hdl.X_WS.linear() * firings[i].direction_S;
      rays[i].t_s = firings[i].t_s;
      rays[i].max_distance_m = 120.0;
      rays[i].foliage_key = 77;
      rays[i].index = static_cast<std::uint64_t>(firings[i].index);
    }
    const LaserScene& s = lasers.scene();
    std::vector<TrueHit> alone(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) alone[i] = s.Cast(rays[i]);
    const auto expect_same = [&](const std::vector<std::size_t>& lanes) {
      std::vector<SceneRay> packet;
      for (std::size_t i : lanes) packet.push_back(rays[i]);
      std::vector<TrueHit> hits(packet.size());
      s.CastPacket(packet, hits);
      for (std::size_t j = 0; j < lanes.size(); ++j) {
        const TrueHit& a = alone[lanes[j]];
        const TrueHit& b = hits[j];
        ASSERT_EQ(a.hit, b.hit) << "ray " << lanes[j];
        if (!a.hit) continue;
        ++rays_cast;
        EXPECT_EQ(a.label.kind, b.label.kind) << "ray " << lanes[j];
        EXPECT_EQ(a.label.id, b.label.id) << "ray " << lanes[j];
        EXPECT_NEAR(a.cos_incidence, b.cos_incidence, 1e-4) << "ray " << lanes[j];
        worst_m = std::max(worst_m, std::abs(a.distance_m - b.distance_m));
        on_people += a.label.kind == HitKind::kPerson;
        on_foliage += a.label.id == 3;
      }
    };
    // One laser over consecutive columns.
    for (int laser = 0; laser < 64; ++laser) {
      std::vector<std::size_t> lanes;
      for (std::size_t i = 0; i < rays.size(); ++i) {
        if (firings[i].beam != laser) continue;
        lanes.push_back(i);
        if (lanes.size() == LaserScene::kPacket) {
          expect_same(lanes);
          lanes.clear();
        }
      }
      if (!lanes.empty()) expect_same(lanes);
    }
    for (std::size_t first = 0; first < rays.size(); first += LaserScene::kPacket) {
      std::vector<std::size_t> lanes;
      for (std::size_t i = first; i < std::min(rays.size(), first + LaserScene::kPacket); ++i) {
        lanes.push_back(i);
      }
      expect_same(lanes);
    }
    // Packets of 1, 2, ..., 16 rays, each lane a ray far from the others.
    std::size_t next = 0;
    for (std::size_t size = 1; next < rays.size(); size = size % LaserScene::kPacket + 1) {
      std::vector<std::size_t> lanes;
      for (std::size_t j = 0; j < size; ++j) {
        lanes.push_back((next * 7919 + j * 104729) % rays.size());
      }
      next += size;
      expect_same(lanes);
    }
  });
  EXPECT_GT(on_people, 1000);
  EXPECT_GT(on_foliage, 100);
  // Measured 0 on AVX-512 (the packet and single-ray kernels round alike); a
  // float's rounding at 120 m is 8 um: anything larger is another surface.
  EXPECT_LT(worst_m, 1e-5) << "of " << rays_cast << " hits";
}

}  // namespace
}  // namespace footfall
