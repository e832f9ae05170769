#include "sensors/sim/beam_divergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sensor_test_util.h"

namespace footfall {
namespace {

// The HDL-64E's detection exponent at its defaults, ln 8 / ln(120 / 50).
const double kExponent = std::log(8.0) / std::log(120.0 / 50.0);

TEST(BeamDivergenceTest, SevenSubraysAreTheCentreAndARingOnTheBeamsEdge) {
  const BeamDivergence beam(0.004, 7, 0.75, kExponent);  // 4 mrad: w = 2 mrad
  ASSERT_EQ(beam.num_subrays(), 7);
  // Centre weight 1 and ring weight exp(-2) each, normalised: 1 / (1 + 6 / e^2).
  const double sum = 1.0 + 6.0 * std::exp(-2.0);
  EXPECT_NEAR(beam.weight(0), 1.0 / sum, 1e-12);
  EXPECT_NEAR(beam.offset_rad(0).norm(), 0.0, 1e-15);
  for (int j = 1; j < 7; ++j) {
    EXPECT_NEAR(beam.weight(j), std::exp(-2.0) / sum, 1e-12);
    EXPECT_NEAR(beam.offset_rad(j).norm(), 0.002, 1e-12);
  }
  EXPECT_NEAR(beam.offset_rad(1).y(), 0.0, 1e-15);  // the first corner on the horizontal
  // Directions: unit, w off the axis (tan w = w to 1e-6), the first corner
  // beside it horizontally. A beam along +y with 30 degrees of elevation.
  const double e = 30.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d axis(0.0, std::cos(e), std::sin(e));
  BeamDivergence::Directions d;
  beam.SubrayDirections(axis, &d);
  EXPECT_EQ(d[0], axis);
  for (int j = 1; j < 7; ++j) {
    EXPECT_NEAR(d[j].norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::acos(std::clamp(d[j].dot(axis), -1.0, 1.0)), 0.002, 1e-8);
  }
  // The first corner lies beside the axis horizontally: d[1] = (axis + w side) /
  // sqrt(1 + w^2) with side horizontal.
  EXPECT_NEAR(d[1].z() * std::sqrt(1.0 + 0.002 * 0.002), axis.z(), 1e-12);
}

TEST(BeamDivergenceTest, LargerPatternsFillTheFootprint) {
  for (const auto& [n, rings] : {std::pair{19, 2}, std::pair{37, 3}, std::pair{61, 4}}) {
    const BeamDivergence beam(0.004, n, 0.75, kExponent);
    ASSERT_EQ(beam.num_subrays(), n);
    double sum = 0.0, widest = 0.0, nearest = 1.0;
    for (int j = 0; j < n; ++j) {
      sum += beam.weight(j);
      widest = std::max(widest, beam.offset_rad(j).norm());
      for (int m = 0; m < j; ++m) {
        nearest = std::min(nearest, (beam.offset_rad(j) - beam.offset_rad(m)).norm());
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_NEAR(widest, 0.002, 1e-12) << n;  // the outer corners on the 1/e^2 radius
    EXPECT_NEAR(nearest, 0.002 / rings, 1e-12) << n;  // a lattice: no two sub-rays closer
  }
  EXPECT_FALSE(BeamDivergence::IsSubrayCount(1));
  EXPECT_FALSE(BeamDivergence::IsSubrayCount(8));
  EXPECT_FALSE(BeamDivergence::IsSubrayCount(91));
}

TrueHit Hit(double distance_m, int id) {
  return {.hit = true, .distance_m = distance_m, .reflectivity = 0.5, .cos_incidence = 1.0,
          .label = {HitKind::kStatic, id}};
}

// Seven sub-rays on an edge: the centre and ring sub-rays 1, 2 on a box (id 3)
// at 8 m, ring sub-rays 3-6 on a wall (id 2) behind it. By hand: centre share
// c = 1 / (1 + 6 / e^2) = 0.5520, ring share s = c / e^2 = 0.0747; a sub-ray's
// energy is share x 0.5 / d^k.
struct Edge {
  BeamDivergence beam{0.004, 7, 0.75, kExponent};
  double c = beam.weight(0), s = beam.weight(1);
  std::vector<TrueHit> Hits(double wall_m) const {
    return {Hit(8.0, 3), Hit(8.0, 3), Hit(8.0, 3), Hit(wall_m, 2),
            Hit(wall_m, 2), Hit(wall_m, 2), Hit(wall_m, 2)};
  }
};

TEST(BeamDivergenceTest, HitsWithinTheRangeResolutionMergeIntoOneEcho) {
  const Edge edge;
  // The wall 0.5 m behind, within 0.75 m: one echo at the energy-weighted mean.
  const double e_box = (edge.c + 2 * edge.s) * 0.5 / std::pow(8.0, kExponent);
  const double e_wall = 4 * edge.s * 0.5 / std::pow(8.5, kExponent);
  const double range = (e_box * 8.0 + e_wall * 8.5) / (e_box + e_wall);  // 8.13 m
  const TrueHit echo = edge.beam.Combine(edge.Hits(8.5));
  ASSERT_TRUE(echo.hit);
  EXPECT_NEAR(echo.distance_m, range, 1e-12);
  EXPECT_GT(echo.distance_m, 8.1);  // between the two: a mixed return
  EXPECT_LT(echo.distance_m, 8.2);
  // Its reflectivity gives its energy at its range; the box carries most of it.
  EXPECT_NEAR(echo.reflectivity / std::pow(echo.distance_m, kExponent), e_box + e_wall, 1e-15);
  EXPECT_EQ(echo.cos_incidence, 1.0);
  EXPECT_EQ(echo.label, (HitLabel{HitKind::kStatic, 3}));
}

TEST(BeamDivergenceTest, FartherApartTheStrongestEchoIsReported) {
  const Edge edge;
  // The wall 1.5 m behind: two echoes. Box (c + 2s) 0.5 / 8^k against wall
  // 4s 0.5 / 9.5^k: the box's, at its own range.
  TrueHit echo = edge.beam.Combine(edge.Hits(9.5));
  EXPECT_NEAR(echo.distance_m, 8.0, 1e-12);
  EXPECT_EQ(echo.label, (HitLabel{HitKind::kStatic, 3}));
  EXPECT_NEAR(echo.reflectivity, (edge.c + 2 * edge.s) * 0.5, 1e-12);
  // Only the centre on the wall, the whole ring on the box: in units of
  // 0.5 / 8^k, the wall's c (8 / 9.5)^k = 0.552 x 0.665 = 0.367 against the
  // box's 6s = 0.448: the ring on the nearer box outweighs the centre.
  std::vector<TrueHit> hits(7, Hit(8.0, 3));
  hits[0] = Hit(9.5, 2);
  echo = edge.beam.Combine(hits);
  EXPECT_NEAR(echo.distance_m, 8.0, 1e-12);
  EXPECT_EQ(echo.label, (HitLabel{HitKind::kStatic, 3}));
  // A brighter wall (0.9 against the box's 0.5) wins it back: 0.9 x 0.367 > 0.5 x 0.448.
  hits[0].reflectivity = 0.9;
  echo = edge.beam.Combine(hits);
  EXPECT_NEAR(echo.distance_m, 9.5, 1e-12);
  EXPECT_EQ(echo.label, (HitLabel{HitKind::kStatic, 2}));
}

TEST(BeamDivergenceTest, SubraysThatMissAddNothing) {
  const Edge edge;
  std::vector<TrueHit> hits(7);  // all miss
  EXPECT_FALSE(edge.beam.Combine(hits).hit);
  EXPECT_EQ(edge.beam.Combine(hits).label.kind, HitKind::kNothing);
  // One ring sub-ray on a surface, the others missing: the echo is at its
  // range and as weak as its share (the detection law then judges it).
  hits[4] = Hit(20.0, 2);
  const TrueHit echo = edge.beam.Combine(hits);
  ASSERT_TRUE(echo.hit);
  EXPECT_NEAR(echo.distance_m, 20.0, 1e-12);
  EXPECT_NEAR(echo.reflectivity, edge.s * 0.5, 1e-12);
}

// A tree 10 m ahead (crown radius 2 m, centre 4 m up, transmittance 0.4), a
// wall at 20 m behind it; horizontal beams at the crown's centre height within
// 8 degrees of it (its silhouette is asin(2 / 10) = 11.5 degrees wide), so
// that every sub-ray enters the crown. Each sub-ray takes its own foliage draw.
TEST(BeamDivergenceTest, EachSubrayTakesItsOwnFoliageDraw) {
  SceneConfig config;
  config.walls.push_back({.name = "", .from_m = {20.1, -30}, .to_m = {20.1, 30}, .height_m = 10});
  TreeConfig tree;  // id 3
  tree.center_m = {10, 0};
  tree.foliage_transmittance = 0.4;
  config.trees.push_back(tree);
  LaserScene scene(config);
  World world = testing::EmptyWorld(0.1);
  world.AdvanceTo(0.1);
  scene.Update(world, 0.0, 0.1, 0.0025, {});
  const BeamDivergence beam(0.003, 7, 0.75, kExponent);
  constexpr int kBeams = 4000;
  int stopped = 0, unanimous = 0, centre_agrees = 0;
  std::vector<TrueHit> hits(7);
  for (int i = 0; i < kBeams; ++i) {
    const double a = (-8.0 + 16.0 * i / kBeams) * std::numbers::pi / 180.0;
    SceneRay ray{.origin_W = {0, 0, 4}, .direction_W = {std::cos(a), std::sin(a), 0.0},
                 .t_s = 0.0, .max_distance_m = 120.0, .foliage_key = 77,
                 .index = static_cast<std::uint64_t>(i)};
    beam.CastSubrays(scene, ray, 78, hits);
    int on_crown = 0;
    for (const TrueHit& h : hits) {
      ASSERT_TRUE(h.hit);
      ASSERT_TRUE(h.label.id == 2 || h.label.id == 3) << h.label.id;
      on_crown += h.label.id == 3;
    }
    stopped += on_crown;
    unanimous += on_crown == 0 || on_crown == 7;
    // The undiverged ray of the same firing draws from the beam's own stream.
    centre_agrees += (scene.Cast(ray).label.id == 3) == (hits[0].label.id == 3);
  }
  std::printf("%d of %d sub-rays stopped; %d beams unanimous; sub-ray 0 agrees with the "
              "undiverged ray in %d\n", stopped, 7 * kBeams, unanimous, centre_agrees);
  // 28000 sub-rays, each stopped with p = 0.6: sd of the share 0.003; 0.015 is five.
  EXPECT_NEAR(static_cast<double>(stopped) / (7 * kBeams), 0.6, 0.015);
  // Independent draws agree on all seven with p = 0.4^7 + 0.6^7 = 0.030 (one
  // stream shared by the sub-rays would make it 1): sd 0.0027 over 4000 beams.
  EXPECT_NEAR(static_cast<double>(unanimous) / kBeams, 0.030, 0.015);
  // Sub-ray 0 and the undiverged ray agree with p = 0.4^2 + 0.6^2 = 0.52
  // (1 if they shared a stream): sd 0.008.
  EXPECT_NEAR(static_cast<double>(centre_agrees) / kBeams, 0.52, 0.04);
}

}  // namespace
}  // namespace footfall
