#include "sensors/sim/hdl64e.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/real_data.h"

#include "base/input_error.h"
#include "base/random.h"
#include "sensor_test_util.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The measuring's inline rounding is std::round's: halves away from zero, and
// the double just below a half (where floor(x + 0.5) rounds up) down.
TEST(RoundPositiveTest, RoundsAsTheLibraryDoes) {
  EXPECT_EQ(RoundPositive(0.0), 0);
  EXPECT_EQ(RoundPositive(0.5), 1);
  EXPECT_EQ(RoundPositive(std::nextafter(0.5, 0.0)), 0);
  EXPECT_EQ(RoundPositive(2.5), 3);
  EXPECT_EQ(RoundPositive(std::nextafter(2.5, 0.0)), 2);
  EXPECT_EQ(RoundPositive(65534.5), 65535);
  std::mt19937_64 rng = DeriveRng(7, "round");
  std::uniform_real_distribution<double> units(0.0, 70000.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = units(rng);
    ASSERT_EQ(RoundPositive(x), std::llround(x)) << x;
  }
}

TEST(Hdl64eConfigTest, DefaultsAreValidAndLoadTheShippedTable) {
  const Hdl64eConfig c = ReadYamlText<Hdl64eConfig>("{}");
  EXPECT_EQ(c.rotation_rate_hz, 10.0);
  EXPECT_EQ(c.calibration, "default");
  const VelodyneCalibration cal = LoadHdl64eCalibration(c);
  ASSERT_EQ(cal.num_lasers(), 64);
  // sensors/data/hdl64e_s2.1_sztaki.yaml, laser 0.
  EXPECT_DOUBLE_EQ(cal.lasers[0].vert_correction_rad, -0.15304134919741974);
  EXPECT_DOUBLE_EQ(cal.lasers[0].vert_offset_m, 0.19548199);
}

TEST(Hdl64eConfigTest, RejectsBadValuesByName) {
  EXPECT_THAT([] { ReadYamlText<Hdl64eConfig>("rotation_rate_hz: 25"); },
              ThrowsMessage<InputError>(HasSubstr("rotation_rate_hz")));
  EXPECT_THAT([] { ReadYamlText<Hdl64eConfig>("calibration: no_such.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("file 'no_such.yaml' does not exist")));
  EXPECT_THAT([] { ReadYamlText<Hdl64eConfig>("range_at_80pct_m: 40"); },
              ThrowsMessage<InputError>(HasSubstr("range_at_80pct_m must exceed")));
  EXPECT_THAT([] { ReadYamlText<Hdl64eConfig>("beam_divergence_mrad: 25"); },
              ThrowsMessage<InputError>(
                  HasSubstr("<text>:1:23: beam_divergence_mrad: 25 is out of range")));
  EXPECT_THAT([] { ReadYamlText<Hdl64eConfig>("beam_subrays: 8"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:1:15: beam_subrays: 8 is not a sub-ray count of the pattern; "
                  "expected 7, 19, 37 or 61")));
  EXPECT_THAT([] { ReadYamlText<Hdl64eConfig>("range_resolution_m: 0"); },
              ThrowsMessage<InputError>(HasSubstr("range_resolution_m: 0 is out of range")));
}

TEST(Hdl64eConfigTest, DivergenceIsOffByDefault) {
  const Hdl64eConfig c = ReadYamlText<Hdl64eConfig>("{}");
  EXPECT_EQ(c.beam_divergence_mrad, 0.0);
  EXPECT_EQ(c.beam_subrays, 7);
  EXPECT_EQ(c.range_resolution_m, 0.75);  // c x 5 ns / 2
  EXPECT_EQ(Hdl64eModel(c, LoadHdl64eCalibration(c)).divergence(), nullptr);
  const Hdl64eConfig on =
      ReadYamlText<Hdl64eConfig>("{beam_divergence_mrad: 3, beam_subrays: 19}");
  const Hdl64eModel m(on, LoadHdl64eCalibration(on));
  ASSERT_NE(m.divergence(), nullptr);
  EXPECT_EQ(m.divergence()->num_subrays(), 19);
}

TEST(Hdl64eConfigTest, LoadsARealDbXmlTable) {
  Hdl64eConfig c;
  c.calibration = RealData("velodyne_hdl64e_calibration/veloview_HDL-64.xml").string();
  FOOTFALL_REQUIRE_REAL_DATA(c.calibration);
  EXPECT_EQ(LoadHdl64eCalibration(c).num_lasers(), 64);
}

TEST(Hdl64eModelTest, TimingFollowsThePacketRate) {
  const Hdl64eModel m({}, LoadHdl64eCalibration({}));
  // 1 / (6 * 3472) s per column; 0.1728 degrees per column at 10 Hz.
  EXPECT_NEAR(m.column_period_s(), 48.0e-6, 0.01e-6);
  EXPECT_NEAR(m.ColumnRotationDeg(1), 0.17, 1e-9);   // 0.1728 truncated to 0.01
  EXPECT_NEAR(m.ColumnRotationDeg(10), 1.72, 1e-9);  // 1.728
  EXPECT_EQ(m.SweepOfColumn(2083), 0);  // 2083 * 0.1728 = 359.94 degrees
  EXPECT_EQ(m.SweepOfColumn(2084), 1);
  std::vector<Firing> firings;
  m.FiringsIn(0.0, 0.001, &firings);
  // Columns at 0, 48 us, ..., 960 us: 20 whole ones, and of the 21st (at
  // 960 us) the lasers that fire before 1 ms, i.e. 960 + 1.5 k < 1000 us for
  // k = 0..26, in both blocks.
  ASSERT_EQ(firings.size(), 20u * 64u + 2u * 27u);
  for (const Firing& f : firings) {
    const std::int64_t column = f.index / 64;
    EXPECT_EQ(f.beam, f.index % 64);
    // Upper (0-31) and lower (32-63) lasers fire together, 1.5 us apart in a block.
    EXPECT_NEAR(f.t_s, column * m.column_period_s() + (f.beam % 32) * m.column_period_s() / 32,
                1e-12);
    EXPECT_NEAR(f.direction_S.norm(), 1.0, 1e-12);
  }
}

// A sweep inside a room: the sensor 8 m up in the middle of four walls 15 m
// away (faces at 14.9 m), 60 m tall, so that every laser, down to -24.85
// degrees (14.9 tan 24.85 = 6.9 m below the sensor), meets the walls. Noise and dropouts off: what remains is the geometry and the packet's
// 2 mm quantisation.
struct Room {
  SceneConfig scene;
  Room() {
    for (const auto& [from, to] : std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
             {{15, -15}, {15, 15}}, {{-15, -15}, {-15, 15}}, {{-15, 15}, {15, 15}},
             {{-15, -15}, {15, -15}}}) {
      scene.walls.push_back({.name = "", .from_m = from, .to_m = to, .height_m = 60});
    }
  }
};

Hdl64eConfig Noiseless() {
  Hdl64eConfig c;
  c.range_noise_sigma_m = 0.0;
  c.dropout_probability = 0.0;
  return c;
}

// The sweeps completed in [0, duration_s] of sensor "hdl" at X_WS, seed 11;
// the first ends 46 us after 0.1 s.
std::vector<LaserSweep> SweepsIn(const SceneConfig& scene, const Eigen::Isometry3d& X_WS,
                                 const Hdl64eConfig& config, double duration_s) {
  LaserSensor sensor{.name = "hdl", .X_WS = X_WS, .config = config};
  World world = testing::EmptyWorld(duration_s);
  LaserSimulator lasers(scene, {sensor}, 11, {});
  std::vector<LaserSweep> sweeps;
  testing::Drive(world, lasers, duration_s, 0.05, [&](const LaserOutput& out) {
    for (const LaserSweep& s : out.sweeps) sweeps.push_back(s);
  });
  return sweeps;
}

std::vector<LaserSweep> SweepsInRoom(const Hdl64eConfig& config, double duration_s) {
  return SweepsIn(Room().scene, PoseConfig{.position_m = {0, 0, 8}}.ToIsometry(), config,
                  duration_s);
}

// The detection law rho / d^k >= 0.1 / R10^k (k from the data sheet's 50 m at
// 10 % and 120 m at 80 %) and the intensity 255 rho (R / max(d, R))^k with
// the reference range R = 10 m, on both sides of R: bright and dim targets
// near (among them one dim enough to be lost at 8 m), and bright ones far.
TEST(Hdl64eModelTest, DetectionAndIntensityFollowTheRangeLaw) {
  Hdl64eConfig config;
  config.range_noise_sigma_m = 0.0;
  config.dropout_probability = 0.0;
  const Hdl64eModel m(config, LoadHdl64eCalibration(config));
  const double k = std::log(0.8 / 0.1) / std::log(120.0 / 50.0);
  struct Case {
    double d_m, rho;
  };
  for (const Case c : {Case{5.0, 0.4}, Case{8.0, 0.01}, Case{8.0, 0.0015}, Case{8.0, 0.001},
                       Case{10.0, 0.4}, Case{30.0, 0.4}, Case{49.0, 0.1}, Case{52.0, 0.1},
                       Case{100.0, 0.8}}) {
    Firing f;
    TrueHit hit{.hit = true, .distance_m = c.d_m, .reflectivity = c.rho, .cos_incidence = 1.0,
                .label = {}};
    const LaserReturn r = m.Measure(f, hit, FiringRng(1, 0));
    const bool seen = c.rho / std::pow(c.d_m, k) >= 0.1 / std::pow(50.0, k);
    ASSERT_EQ(r.has_return, seen) << c.d_m << " m, " << c.rho;
    if (!seen) continue;
    EXPECT_NEAR(r.range_m, c.d_m, 0.002) << c.d_m << " m, " << c.rho;
    const double falloff = std::pow(10.0 / std::max(c.d_m, 10.0), k);
    const long expected = std::clamp(std::lround(255.0 * c.rho * falloff), 1L, 255L);
    EXPECT_EQ(r.intensity, expected) << c.d_m << " m, " << c.rho;
  }
}

TEST(Hdl64eSimulationTest, EachRingsElevationMatchesTheCalibration) {
  const std::vector<LaserSweep> sweeps = SweepsInRoom(Noiseless(), 0.15);
  ASSERT_EQ(sweeps.size(), 1u);
  const VelodyneCalibration cal = LoadHdl64eCalibration({});
  // For each laser, its firing nearest to pointing straight at the wall x = 14.9
  // (encoder rotation = the laser's rotational correction). By hand from the
  // manual's geometry with rotation 0 after correction: the beam leaves from
  // (-vo sin v, ho, vo cos v) along (cos v, 0, sin v), so it meets the face at
  // z = vo cos v + (14.9 + vo sin v) tan v (+ 8 m of mounting), and its
  // elevation seen from its own origin is v.
  int checked = 0;
  for (int laser = 0; laser < 64; ++laser) {
    const VelodyneLaser& l = cal.lasers[laser];
    double target_deg = l.rot_correction_rad / kDegToRad;
    if (target_deg < 0) target_deg += 360.0;
    const LaserReturn* best = nullptr;
    for (const LaserReturn& r : sweeps[0].returns) {
      if (r.beam != laser) continue;
      const double off = std::remainder(r.azimuth_deg - target_deg, 360.0);
      if (!best || std::abs(off) < std::abs(std::remainder(best->azimuth_deg - target_deg, 360.0))) {
        best = &r;
      }
    }
    ASSERT_NE(best, nullptr);
    const double v = l.vert_correction_rad, vo = l.vert_offset_m;
    const double z_expected = vo * std::cos(v) + (14.9 + vo * std::sin(v)) * std::tan(v);
    ASSERT_TRUE(best->has_return) << "laser " << laser;
    EXPECT_EQ(best->label.kind, HitKind::kStatic);
    // The rotation is off by up to half a column (0.086 degree), which changes
    // the distance to the face by a factor 1 / cos, < 2e-6 of 15 m; the range is
    // quantised to 2 mm and cast in float. 5 mm covers all three.
    EXPECT_NEAR(best->p_S.x(), 14.9, 0.005) << "laser " << laser;
    EXPECT_NEAR(best->p_S.z(), z_expected, 0.005) << "laser " << laser;
    const double elevation = std::atan2(best->p_S.z() - vo * std::cos(v),
                                        best->p_S.x() + vo * std::sin(v));
    EXPECT_NEAR(elevation, v, 0.0005) << "laser " << laser;  // 5 mm at 15 m is 0.3 mrad
    ++checked;
  }
  EXPECT_EQ(checked, 64);
}

TEST(Hdl64eSimulationTest, TimesAreMonotoneAndSpanOneRevolution) {
  const std::vector<LaserSweep> sweeps = SweepsInRoom(Hdl64eConfig{}, 0.35);
  ASSERT_EQ(sweeps.size(), 3u);  // the fourth revolution is unfinished at 0.35 s
  const double period_s = 1.0 / (6 * 3472.0);
  for (const LaserSweep& s : sweeps) {
    EXPECT_EQ(s.num_lasers, 64);
    // 360 / 0.1728 = 2083.3 columns per revolution.
    EXPECT_TRUE(s.num_columns() == 2083 || s.num_columns() == 2084) << s.num_columns();
    for (std::size_t i = 1; i < s.returns.size(); ++i) {
      ASSERT_GE(s.returns[i].t_s, s.returns[i - 1].t_s) << "firing " << i;
    }
    // One revolution: from the first column to the last laser of the last one.
    EXPECT_NEAR(s.t_end_s - s.t_start_s, (s.num_columns() - 1) * period_s + 31 * period_s / 32,
                1e-9);
    EXPECT_NEAR(s.t_end_s - s.t_start_s, 0.1, period_s * 2);
    EXPECT_LT(s.returns.front().azimuth_deg, 0.18);
    EXPECT_GT(s.returns.back().azimuth_deg, 359.8);
    EXPECT_NEAR(s.t_start_s, s.index * 0.1, period_s);
  }
}

TEST(Hdl64eSimulationTest, RangeNoiseMatchesTheConfiguredSigma) {
  Hdl64eConfig c;
  c.dropout_probability = 0.0;
  const std::vector<LaserSweep> sweeps = SweepsInRoom(c, 0.15);
  ASSERT_EQ(sweeps.size(), 1u);
  const VelodyneCalibration cal = LoadHdl64eCalibration({});
  // Returns on the wall x = 14.9 near its normal: the true distance along each
  // beam by hand, from the beam's own origin.
  std::vector<double> errors_m;
  for (const LaserReturn& r : sweeps[0].returns) {
    if (!r.has_return || r.label.id != 2 || std::abs(r.p_S.y()) > 3.0) continue;
    Eigen::Vector3d o, d;
    cal.BeamAt(r.beam, r.azimuth_deg, &o, &d);
    errors_m.push_back(r.range_m - (14.9 - o.x()) / d.x());
  }
  const testing::Stats s = testing::StatsOf(errors_m);
  ASSERT_GT(s.n, 5000u);
  // sigma 2 cm; quantisation adds 2 mm / sqrt(12) in quadrature (0.1% of the sd).
  EXPECT_LT(std::abs(s.mean), 0.005);
  EXPECT_NEAR(s.sd, 0.02, 0.02 * 0.05);
}

TEST(Hdl64eSimulationTest, ReachFollowsReflectivity) {
  // Two dark walls (10% reflective) straight ahead: one at 45 m, within the
  // data sheet's 50 m, and one behind the sensor at 55 m, beyond it.
  SceneConfig scene;
  scene.walls.push_back({.name = "", .from_m = {45.1, -5}, .to_m = {45.1, 5}, .height_m = 60,
                         .material = {.reflectivity = 0.1}});
  scene.walls.push_back({.name = "", .from_m = {-55.1, -5}, .to_m = {-55.1, 5}, .height_m = 60,
                         .material = {.reflectivity = 0.1}});
  LaserSensor sensor{.name = "hdl", .X_WS = PoseConfig{.position_m = {0, 0, 1.8}}.ToIsometry(),
                     .config = Noiseless()};
  World world = testing::EmptyWorld(0.15);
  LaserSimulator lasers(scene, {sensor}, 11, {});
  int near_returns = 0, near_hits = 0, far_returns = 0, far_hits = 0;
  // The first sweep ends 46 us after 0.1 s (its last column's last lasers).
  testing::Drive(world, lasers, 0.15, 0.05, [&](const LaserOutput& out) {
    for (const LaserSweep& s : out.sweeps) {
      for (const LaserReturn& r : s.returns) {
        // Beams within 3 degrees of the walls' normals (cos > 0.998).
        const double off = std::remainder(r.azimuth_deg, 180.0);
        if (std::abs(off) > 3.0) continue;
        if (r.label.id == 2) {
          ++near_hits;
          near_returns += r.has_return;
        }
        if (r.label.id == 3) {
          ++far_hits;
          far_returns += r.has_return;
        }
      }
    }
  });
  EXPECT_GT(near_hits, 100);
  EXPECT_EQ(near_returns, near_hits);
  EXPECT_GT(far_hits, 100);
  EXPECT_EQ(far_returns, 0);
}

// Without divergence each firing is one ray, as before the divergence keys
// existed: every return equals, byte for byte, the single-ray law applied by
// hand to its firing (LaserScene::Cast of the beam from its own origin with
// the "sensor/hdl/foliage" stream, then Measure with the "sensor/hdl/noise"
// stream), whatever beam_subrays and range_resolution_m say. A tree in the
// room makes the foliage draws matter; noise and dropouts are on. The same
// check on a divergent run finds differences, so it can fail.
TEST(Hdl64eSimulationTest, WithoutDivergenceEachFiringIsOneRayAsBefore) {
  Room room;
  TreeConfig tree;  // id 6, after the four walls
  tree.center_m = {8, 0};
  room.scene.trees.push_back(tree);
  const Eigen::Isometry3d X_WS = PoseConfig{.position_m = {0, 0, 8}}.ToIsometry();
  LaserScene scene(room.scene);
  World world = testing::EmptyWorld(0.15);
  world.AdvanceTo(0.15);
  scene.Update(world, 0.0, 0.15, 0.0025, {});
  const std::uint64_t noise_key = DeriveRng(11, "sensor/hdl/noise")();
  const std::uint64_t foliage_key = DeriveRng(11, "sensor/hdl/foliage")();
  // Returns that differ from the single-ray law, and returns on the crown.
  auto compare = [&](const Hdl64eConfig& c, int* on_crown) {
    const std::vector<LaserSweep> sweeps = SweepsIn(room.scene, X_WS, c, 0.15);
    EXPECT_EQ(sweeps.size(), 1u);
    const Hdl64eModel model(c, LoadHdl64eCalibration(c));
    std::vector<Firing> firings;
    model.FiringsIn(sweeps[0].t_start_s, sweeps[0].t_end_s + 1e-9, &firings);
    // A sweep lists a column's lasers as they fire, 0, 32, 1, 33, ...
    std::stable_sort(firings.begin(), firings.end(), [](const Firing& a, const Firing& b) {
      return a.t_s < b.t_s || (a.t_s == b.t_s && a.beam < b.beam);
    });
    EXPECT_EQ(firings.size(), sweeps[0].returns.size());
    int differ = 0;
    for (std::size_t i = 0; i < std::min(firings.size(), sweeps[0].returns.size()); ++i) {
      const Firing& f = firings[i];
      const SceneRay ray{.origin_W = X_WS * f.origin_S,
                         .direction_W = X_WS.linear() * f.direction_S,
                         .t_s = f.t_s,
                         .max_distance_m = c.max_range_m,
                         .foliage_key = foliage_key,
                         .index = static_cast<std::uint64_t>(f.index)};
      const FiringRng rng(noise_key, static_cast<std::uint64_t>(f.index));
      const LaserReturn e = model.Measure(f, scene.Cast(ray), rng);
      const LaserReturn& r = sweeps[0].returns[i];
      *on_crown += r.label.id == 6 && r.has_return;
      differ += !(r.t_s == e.t_s && r.beam == e.beam && r.has_return == e.has_return &&
                  r.range_m == e.range_m && r.intensity == e.intensity && r.label == e.label &&
                  r.p_S == e.p_S);
    }
    return differ;
  };
  Hdl64eConfig off;
  off.beam_subrays = 19;          // both ignored without divergence
  off.range_resolution_m = 3.0;
  int on_crown = 0;
  EXPECT_EQ(compare(off, &on_crown), 0);
  EXPECT_GT(on_crown, 200);
  Hdl64eConfig on = off;
  on.beam_divergence_mrad = 3.0;
  int unused = 0;
  EXPECT_GT(compare(on, &unused), 200);
}

// A box's vertical edge in front of a wall. The sensor 8 m up at x = -0.5; the
// box's front face at y = 8 for x < 0 (reflectivity 0.4, id 3), the wall's
// face at y = 9.6 (0.5, id 2), both 60 m tall, so that every laser meets one of
// them. Seen from x = -0.5 the box's side face x = 0 looks away from the sensor:
// a ray passing right of the edge runs on to the wall. With a 10 mrad beam (w
// = 5 mrad, 7 sub-rays), sub-ray j meets the front plane at x8 - t alpha_j h /
// d_y (alpha_j its horizontal offset, |alpha_j| <= w; t the beam's range to the
// plane, h / d_y = 1 / cos of its horizontal angle to the plane's normal; by
// hand from the sub-ray's side vector z x d, vertical offsets do not move it
// in x), with x8 where the beam's axis meets it. So a firing farther than
// 1.1 w t h / d_y from the edge has all its sub-rays on one surface and returns
// its range; nearer than 0.9 w t, the ring straddles the edge. The wall lies
// 1.6 / d_y = 1.6 to 1.8 m behind the box along the beam.
TEST(Hdl64eSimulationTest, DivergentBeamsMixReturnsOnEdgesWithinTheRangeResolution) {
  SceneConfig scene;
  scene.walls.push_back(
      {.name = "", .from_m = {-30, 9.7}, .to_m = {30, 9.7}, .height_m = 60});  // id 2
  scene.boxes.push_back(
      {.name = "", .center_m = {-10, 8.5}, .size_m = {20, 1, 60}});  // id 3
  const Eigen::Isometry3d X_WS = PoseConfig{.position_m = {-0.5, 0, 8}}.ToIsometry();
  const VelodyneCalibration cal = LoadHdl64eCalibration({});
  constexpr double kW = 0.005;
  struct Counts {
    int far = 0, far_between = 0, mixed = 0, mixed_between = 0, mixed_box = 0, mixed_wall = 0;
  };
  auto run = [&](double range_resolution_m) {
    Hdl64eConfig c = Noiseless();
    c.beam_divergence_mrad = 2 * kW * 1e3;
    c.range_resolution_m = range_resolution_m;
    const std::vector<LaserSweep> sweeps = SweepsIn(scene, X_WS, c, 0.15);
    EXPECT_EQ(sweeps.size(), 1u);
    Counts n;
    for (const LaserReturn& r : sweeps[0].returns) {
      Eigen::Vector3d o_S, d;
      cal.BeamAt(r.beam, r.azimuth_deg, &o_S, &d);
      const Eigen::Vector3d o = X_WS * o_S;
      if (d.y() < 0.5) continue;
      const double t_box = (8.0 - o.y()) / d.y(), t_wall = (9.6 - o.y()) / d.y();
      const double x8 = o.x() + t_box * d.x();
      const double reach = kW * t_box * std::hypot(d.x(), d.y()) / d.y();
      if (std::abs(x8) > 1.0 || std::abs(std::abs(x8) - reach) < 0.1 * reach) continue;
      EXPECT_TRUE(r.has_return) << "laser " << r.beam << " at " << r.azimuth_deg;
      // 2 mm quantisation; and sub-rays on one side of the edge only may lie
      // up to w t d_x / d_y = 3 mm nearer or farther than the axis on average.
      const bool on_box = std::abs(r.range_m - t_box) < 0.006;
      const bool on_wall = std::abs(r.range_m - t_wall) < 0.006;
      const bool between = r.range_m > t_box + 0.02 && r.range_m < t_wall - 0.02;
      EXPECT_TRUE(on_box || on_wall || between) << r.range_m << " for " << t_box << ", " << t_wall;
      if (std::abs(x8) > reach) {
        // Far from the edge: the surface the whole beam meets, range and label.
        ++n.far;
        n.far_between += between;
        EXPECT_TRUE(x8 < 0 ? on_box : on_wall) << "x8 " << x8 << " range " << r.range_m;
        EXPECT_EQ(r.label.id, x8 < 0 ? 3 : 2);
        continue;
      }
      ++n.mixed;
      n.mixed_between += between;
      n.mixed_box += on_box;
      n.mixed_wall += on_wall;
      // The strongest or merged echo's label is one of the two surfaces; one
      // at a surface's own range is that surface's.
      EXPECT_TRUE(r.label.id == 2 || r.label.id == 3);
      if (on_box || on_wall) {
        EXPECT_EQ(r.label.id, on_box ? 3 : 2);
      }
    }
    return n;
  };
  // 0.75 m (the default, c x 5 ns / 2): box and wall lie farther apart, so
  // near the edge the strongest echo wins, at its own range: never between.
  const Counts apart = run(0.75);
  EXPECT_GT(apart.far, 5000);
  EXPECT_EQ(apart.far_between, 0);
  EXPECT_GT(apart.mixed, 100);  // about 3 columns within the footprint for each laser
  EXPECT_EQ(apart.mixed_between, 0);
  EXPECT_GT(apart.mixed_box, 20);
  EXPECT_GT(apart.mixed_wall, 20);
  // 2.5 m: the two lie within the range resolution, and every firing whose ring
  // straddles the edge returns a mixed range between them (the smallest share
  // across, a ring sub-ray, 7.5% of the energy, moves it 0.1 m off either).
  const Counts merged = run(2.5);
  std::printf("far %d; within the footprint %d (0.75 m: %d on the box, %d on the wall; "
              "2.5 m: %d between)\n",
              apart.far, apart.mixed, apart.mixed_box, apart.mixed_wall, merged.mixed_between);
  EXPECT_EQ(merged.far, apart.far);
  EXPECT_EQ(merged.far_between, 0);
  EXPECT_EQ(merged.mixed_between, merged.mixed);
  EXPECT_GT(merged.mixed, 100);
}

}  // namespace
}  // namespace footfall
