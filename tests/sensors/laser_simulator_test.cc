#include "sensors/sim/laser_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "sensor_test_util.h"

namespace footfall {
namespace {

// People cross the plaza at 1.5 m/s; an HDL-64E stands in its middle, 1.2 m
// up, and an LD-A at its west edge, 16 cm up, facing east; a wall runs along
// the north edge, behind the people. Noise off, so that a return lies exactly
// where its beam met a surface (the HDL-64E's 2 mm quantisation remains).
struct Plaza {
  std::vector<LaserSensor> sensors;
  SceneConfig scene;
  explicit Plaza(double hdl_divergence_mrad) {
    scene.walls.push_back({.name = "north", .from_m = {-5, 21}, .to_m = {25, 21}});  // id 2
    Hdl64eConfig hdl;
    hdl.range_noise_sigma_m = 0.0;
    hdl.dropout_probability = 0.0;
    hdl.beam_divergence_mrad = hdl_divergence_mrad;
    sensors.push_back({.name = "hdl", .X_WS = PoseConfig{.position_m = {10, 6, 1.2}}.ToIsometry(),
                       .config = hdl});
    LdaConfig lda;
    lda.range_noise_sigma_m = 0.0;
    sensors.push_back({.name = "lda",
                       .X_WS = PoseConfig{.position_m = {-0.5, 10, 0.16}}.ToIsometry(),
                       .config = lda});
  }
};

// The plaza's lasers over [from_s, from_s + duration_s] (testing::RunPlazaCrowd).
template <class Check>
void RunPlaza(double from_s, double duration_s, int threads, Check check,
              double hdl_divergence_mrad = 0.0) {
  const Plaza plaza(hdl_divergence_mrad);
  testing::RunPlazaCrowd(plaza.scene, plaza.sensors, from_s, duration_s, threads,
                         "plaza" + std::to_string(threads), check);
}

std::vector<const LaserReturn*> AllReturns(const LaserOutput& out) {
  std::vector<const LaserReturn*> all;
  for (const LaserScan& s : out.scans) {
    for (const LaserReturn& r : s.returns) all.push_back(&r);
  }
  for (const LaserSweep& s : out.sweeps) {
    for (const LaserReturn& r : s.returns) all.push_back(&r);
  }
  return all;
}

// The proof of exact time: every return on a person lies on that
// person's surface posed at the ray's own firing time, within 5 mm. The bound
// covers the 2 mm range quantisation, float vertices and the motion blur's
// linear interpolation between 10 ms poses (under 1 mm, LaserScene). Posing
// the same people 50 ms off instead puts the points centimetres away (a body at
// 1.5 m/s moves 7.5 cm, a swinging foot more), so the check can fail.
TEST(LaserSimulatorTest, EveryPersonReturnLiesOnThePersonAtItsOwnTime) {
  std::size_t checked = 0, lda_checked = 0, off_checked = 0, off_by_cm = 0;
  double worst_m = 0.0;
  RunPlaza(20.0, 1.0, 0, [&](const World& world, const LaserSimulator&, const LaserOutput& out) {
    for (const LaserReturn* r : AllReturns(out)) {
      if (!r->has_return || r->label.kind != HitKind::kPerson) continue;
      const double d = testing::DistanceToPerson(world, r->label.id, r->t_s, r->p_W);
      worst_m = std::max(worst_m, d);
      EXPECT_LT(d, 0.005) << "person " << r->label.id << " at t = " << r->t_s;
      ++checked;
      lda_checked += std::abs(r->p_W.z() - 0.16) < 1e-6;  // the LD-A's plane
      if (checked % 20 != 0) continue;
      const std::vector<int> ids = world.PersonsAt(r->t_s - 0.05);
      if (std::binary_search(ids.begin(), ids.end(), r->label.id)) {
        ++off_checked;
        off_by_cm += testing::DistanceToPerson(world, r->label.id, r->t_s - 0.05, r->p_W) > 0.01;
      }
    }
  });
  std::printf("checked %zu person returns (%zu from the LD-A), worst %.2f mm\n", checked,
              lda_checked, worst_m * 1e3);
  EXPECT_GT(checked, 2000u);
  EXPECT_GT(lda_checked, 50u);
  EXPECT_GT(off_checked, 50u);
  EXPECT_GT(off_by_cm, off_checked / 2);  // most returns are > 1 cm off a 50 ms old pose
}

// Labels for people in front of a wall: a return labelled with a person lies on
// that person (above); a return labelled with the wall lies on its face
// (y = 20.9) and its beam, from its own origin, passes every person near it
// (checked against the person's triangles posed at the firing time, by hand).
TEST(LaserSimulatorTest, LabelsAreRightForPeopleInFrontOfAWall) {
  std::size_t wall_returns = 0, person_returns = 0, near_misses = 0;
  RunPlaza(20.0, 0.5, 0, [&](const World& world, const LaserSimulator& lasers,
                             const LaserOutput& out) {
    for (const LaserSweep& s : out.sweeps) {
      const VelodyneCalibration& cal = lasers.hdl64e(0)->calibration();
      for (const LaserReturn& r : s.returns) {
        if (!r.has_return) continue;
        person_returns += r.label.kind == HitKind::kPerson;
        if (r.label != HitLabel{HitKind::kStatic, 2}) continue;
        ++wall_returns;
        EXPECT_NEAR(r.p_W.y(), 20.9, 0.003);
        Eigen::Vector3d o_S, d_S;
        cal.BeamAt(r.beam, r.azimuth_deg, &o_S, &d_S);
        const Eigen::Vector3d o = s.X_WS * o_S, d = s.X_WS.linear() * d_S;
        for (const AgentState& a : world.StateAt(r.t_s)) {
          // People whose centre is within 1 m of the beam, in front of the wall.
          const Eigen::Vector2d c = a.p_W - o.head<2>();
          const Eigen::Vector2d dir = d.head<2>().normalized();
          const double along = c.dot(dir);
          if (along < 0 || std::abs(dir.x() * c.y() - dir.y() * c.x()) > 1.0) continue;
          ++near_misses;
          const BodyMesh& mesh = world.mesh(a.id);
          const std::vector<Eigen::Vector3f> v = mesh.Pose(world.PersonPoseAt(a.id, r.t_s));
          for (const auto& t : mesh.triangles()) {
            const double hit = testing::RayTriangle(o, d, v[t[0]].cast<double>(),
                                                    v[t[1]].cast<double>(), v[t[2]].cast<double>());
            ASSERT_FALSE(hit < r.range_m - 0.01)
                << "the wall return at t = " << r.t_s << " passes through person " << a.id;
          }
        }
      }
    }
  });
  EXPECT_GT(wall_returns, 1000u);
  EXPECT_GT(person_returns, 500u);
  EXPECT_GT(near_misses, 1000u);  // many wall beams passed close to someone
}

// All returns of the plaza over 0.3 s with `threads` threads.
std::vector<LaserReturn> PlazaReturns(int threads, double hdl_divergence_mrad) {
  std::vector<LaserReturn> all;
  RunPlaza(
      20.0, 0.3, threads,
      [&](const World&, const LaserSimulator&, const LaserOutput& out) {
        for (const LaserReturn* r : AllReturns(out)) all.push_back(*r);
      },
      hdl_divergence_mrad);
  return all;
}

// Byte-identical outputs whatever the number of threads.
void ExpectSameWhateverTheThreads(double hdl_divergence_mrad) {
  const std::vector<LaserReturn> one = PlazaReturns(1, hdl_divergence_mrad);
  const std::vector<LaserReturn> two = PlazaReturns(2, hdl_divergence_mrad);
  testing::ExpectSameReturns(one, two);
}

TEST(LaserSimulatorTest, OutputDoesNotDependOnThreads) { ExpectSameWhateverTheThreads(0.0); }

// With divergence, each sub-ray of each firing is cast by whichever thread
// casts its firing; people walk through the beams, so sub-rays meet them.
TEST(LaserSimulatorTest, DivergentOutputDoesNotDependOnThreads) {
  ExpectSameWhateverTheThreads(3.0);
}

// A static sensor keeps each direction's first static hit (StaticHitCache)
// and a moving one casts every ray afresh: the plaza's sensors, with a tree
// among the people, once static and once on "trajectories" whose waypoints lie
// after the run (held at the first: the same poses to the bit), give the same
// returns. Over 0.6 s, so that the HDL-64E's encoder steps come round again
// (they repeat every 3 revolutions at 10 Hz) and the LD-A's beams 18 times.
TEST(LaserSimulatorTest, KeptStaticHitsGiveWhatFreshCastsGive) {
  Plaza plaza(0.0);
  TreeConfig tree;
  tree.center_m = {14, 9};
  tree.foliage_transmittance = 0.4;
  plaza.scene.trees.push_back(tree);
  std::vector<LaserSensor> held = plaza.sensors;
  for (LaserSensor& sensor : held) {
    sensor.trajectory = MountTrajectory({{.t_s = 1000.0, .X_WS = sensor.X_WS},
                                         {.t_s = 1001.0, .X_WS = sensor.X_WS}});
    sensor.X_WS = Eigen::Isometry3d::Identity();
  }
  const auto returns = [&](const std::vector<LaserSensor>& sensors, const std::string& dir) {
    std::vector<LaserReturn> all;
    testing::RunPlazaCrowd(plaza.scene, sensors, 20.0, 0.6, 2, dir,
                           [&](const World&, const LaserSimulator&, const LaserOutput& out) {
                             for (const LaserReturn* r : AllReturns(out)) all.push_back(*r);
                           });
    return all;
  };
  const std::vector<LaserReturn> kept = returns(plaza.sensors, "plaza_static");
  const std::vector<LaserReturn> fresh = returns(held, "plaza_held");
  testing::ExpectSameReturns(kept, fresh);
  const auto foliage = std::count_if(kept.begin(), kept.end(), [&](const LaserReturn& r) {
    return r.label.kind == HitKind::kStatic && r.label.id == 3;
  });
  EXPECT_GT(foliage, 1000);
}

}  // namespace
}  // namespace footfall
