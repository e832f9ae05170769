// Sensors on a moving mount (LaserSensor::trajectory): every firing is cast
// from the mount's pose at that firing's own time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sensor_test_util.h"

namespace footfall {
namespace {

constexpr double kSpeedMps = 10.0;
constexpr double kWallFaceX = 19.9;  // the wall at x = 20, 0.2 m thick

// A mount driving east at 10 m/s from x = 0 at t = 0 (a second, 10 m).
MountTrajectory DriveEast(double height_m, double pitch_deg = 0.0) {
  const auto at = [&](double x_m) {
    return PoseConfig{.position_m = {x_m, 0, height_m}, .pitch_deg = pitch_deg}.ToIsometry();
  };
  return MountTrajectory({{.t_s = 0.0, .X_WS = at(0.0)}, {.t_s = 1.0, .X_WS = at(kSpeedMps)}});
}

// Noise and dropouts off: a return lies where its beam met the wall (the
// HDL-64E's 2 mm quantisation remains).
std::vector<LaserSensor> DrivingSensors(const MountTrajectory& hdl, const MountTrajectory& lda) {
  Hdl64eConfig h;
  h.range_noise_sigma_m = 0.0;
  h.dropout_probability = 0.0;
  LdaConfig l;
  l.range_noise_sigma_m = 0.0;
  return {{.name = "hdl", .config = h, .trajectory = hdl},
          {.name = "lda", .config = l, .trajectory = lda}};
}

// The beam of return `r` of sensor `id`, world frame, from the mount's pose
// at the return's own time (by hand: the calibration's beam, or the LD-A's
// mirror angle in its scan plane from its origin).
void BeamOf(const LaserSimulator& lasers, int id, const LaserReturn& r, Eigen::Vector3d* o_W,
            Eigen::Vector3d* d_W) {
  Eigen::Vector3d o_S = Eigen::Vector3d::Zero(), d_S;
  if (const Hdl64eModel* hdl = lasers.hdl64e(id)) {
    hdl->calibration().BeamAt(r.beam, r.azimuth_deg, &o_S, &d_S);
  } else {
    const double a = r.azimuth_deg * std::numbers::pi / 180.0;
    d_S = {std::cos(a), std::sin(a), 0.0};
  }
  const Eigen::Isometry3d X_WS = lasers.sensors()[static_cast<std::size_t>(id)].PoseAt(r.t_s);
  *o_W = X_WS * o_S;
  *d_W = X_WS.linear() * d_S;
}

// The frames of both sensors over [0, 0.3 s] driving at the wall.
LaserOutput DriveAtTheWall(LaserSimulator& lasers) {
  World world = testing::EmptyWorld(1.0);
  LaserOutput all;
  testing::Drive(world, lasers, 0.3, 0.1, [&](LaserOutput&& out) {
    for (LaserScan& s : out.scans) all.scans.push_back(std::move(s));
    for (LaserSweep& s : out.sweeps) all.sweeps.push_back(std::move(s));
  });
  return all;
}

SceneConfig WallAhead() {
  SceneConfig scene;
  scene.walls.push_back({.name = "ahead", .from_m = {20, -30}, .to_m = {20, 30}});  // id 2
  return scene;
}

// Each wall return's range is the distance along its beam from where the
// mount was at that firing's time to the wall's face, x = 19.9 (by hand:
// (19.9 - o_x) / d_x), within 5 mm (2 mm quantisation, float rays); the
// pose at the frame's first firing instead is off by up to the distance
// driven in a frame (25 cm in an LD-A scan, 1 m in an HDL-64E revolution).
TEST(MovingMountTest, EachRangeIsFromTheMountsPoseAtItsOwnFiringTime) {
  LaserSimulator lasers(WallAhead(), DrivingSensors(DriveEast(1.8), DriveEast(0.5)), 1, {});
  const LaserOutput out = DriveAtTheWall(lasers);
  ASSERT_GE(out.sweeps.size(), 2u);
  ASSERT_GE(out.scans.size(), 7u);
  std::size_t checked = 0, off_from_frame_pose = 0;
  const auto check = [&](int id, const Eigen::Isometry3d& X_WS_frame, const LaserReturn& r) {
    if (!r.has_return || r.label != HitLabel{HitKind::kStatic, 2}) return;
    Eigen::Vector3d o, d;
    BeamOf(lasers, id, r, &o, &d);
    EXPECT_NEAR(r.range_m, (kWallFaceX - o.x()) / d.x(), 0.005)
        << "sensor " << id << " t " << r.t_s;
    EXPECT_NEAR(r.p_W.x(), kWallFaceX, 0.005);
    // Where the point would be, cast from the frame's pose.
    off_from_frame_pose += std::abs((X_WS_frame * r.p_S).x() - kWallFaceX) > 0.02;
    ++checked;
  };
  for (const LaserSweep& s : out.sweeps) {
    EXPECT_TRUE(s.X_WS.isApprox(lasers.sensors()[0].PoseAt(s.t_start_s)));
    for (const LaserReturn& r : s.returns) check(0, s.X_WS, r);
  }
  for (const LaserScan& s : out.scans) {
    for (const LaserReturn& r : s.returns) check(1, s.X_WS, r);
  }
  EXPECT_GT(checked, 20000u);
  EXPECT_GT(off_from_frame_pose, checked / 2);
}

// The HDL-64E at 10 Hz on a vehicle at 10 m/s: its revolution's last column
// sees the wall ahead about 1 m nearer than its first (10 m/s x 2083 columns x
// 48 us = 0.9998 m). In the sensor frame the wall is at x_S = 19.9 - 10 t, so
// per laser the first column's x_S minus the last's is 10 m/s times the time
// between them, within 5 mm (twice the 2 mm quantisation).
TEST(MovingMountTest, Hdl64eRevolutionShowsTheMetreDrivenOnAWallAhead) {
  LaserSimulator lasers(WallAhead(), DrivingSensors(DriveEast(1.8), DriveEast(0.5)), 1, {});
  const LaserOutput out = DriveAtTheWall(lasers);
  ASSERT_FALSE(out.sweeps.empty());
  const LaserSweep& s = out.sweeps.front();
  const int n = s.num_lasers;
  const std::size_t last = static_cast<std::size_t>((s.num_columns() - 1) * n);
  int lasers_checked = 0;
  for (int k = 0; k < n; ++k) {
    const LaserReturn& first = s.returns[static_cast<std::size_t>(k)];
    const LaserReturn& end = s.returns[last + static_cast<std::size_t>(k)];
    ASSERT_EQ(first.beam, end.beam);
    if (!first.has_return || !end.has_return || first.label.kind != HitKind::kStatic ||
        first.label.id != 2 || end.label != first.label) {
      continue;
    }
    const double shift_m = first.p_S.x() - end.p_S.x();
    EXPECT_NEAR(shift_m, kSpeedMps * (end.t_s - first.t_s), 0.005) << "laser " << first.beam;
    EXPECT_GT(shift_m, 0.99);
    ++lasers_checked;
  }
  // The lasers between -5.1 and +3.4 degrees meet the 3 m wall 20 m away from
  // 1.8 m up: 17 of the table's 64.
  EXPECT_GE(lasers_checked, 15);
}

// People walk across the plaza at 1.5 m/s while an HDL-64E (2.5 m up, above
// their heads) and an LD-A (2.5 m up, pitched 10 degrees down) drive through
// it at 10 m/s, passing people within a metre. Labels are right and nobody is
// missed: a return on a person lies on that person posed at its own time
// (5 mm, as LaserSimulatorTest), and every other beam, cast by hand from the
// mount's pose at its time, passes every person whose centre is within 1 m of
// it (checked against the person's triangles at that time).
struct DrivingPlaza {
  std::vector<LaserSensor> sensors;
  DrivingPlaza() {
    const auto drive = [](double pitch_deg) {
      const auto at = [&](double x_m) {
        return PoseConfig{.position_m = {x_m, 9.0, 2.5}, .pitch_deg = pitch_deg}.ToIsometry();
      };
      return MountTrajectory(
          {{.t_s = 20.0, .X_WS = at(-2.0)}, {.t_s = 22.0, .X_WS = at(-2.0 + 2 * kSpeedMps)}});
    };
    sensors = DrivingSensors(drive(0.0), drive(10.0));
  }
};

template <class Check>
void RunDrivingPlaza(double duration_s, int threads, Check check) {
  testing::RunPlazaCrowd(SceneConfig{}, DrivingPlaza().sensors, 20.0, duration_s, threads,
                         "driving" + std::to_string(threads), check);
}

// The nearest hit of the beam on any person whose centre lies within 1 m of
// its horizontal line ahead of it, by hand; counts the people tried.
double NearestPersonHit(const World& world, double t_s, const Eigen::Vector3d& o,
                        const Eigen::Vector3d& d, double reach_m, std::size_t* tried) {
  double nearest = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d dir = d.head<2>().normalized();
  const double along_max_m = reach_m * d.head<2>().norm() + 1.0;
  for (const AgentState& a : world.StateAt(t_s)) {
    const Eigen::Vector2d c = a.p_W - o.head<2>();
    const double along_m = c.dot(dir);
    if (c.norm() > 1.0 && (along_m < 0 || along_m > along_max_m ||
                           std::abs(dir.x() * c.y() - dir.y() * c.x()) > 1.0)) {
      continue;
    }
    ++*tried;
    const BodyMesh& mesh = world.mesh(a.id);
    const std::vector<Eigen::Vector3f> v = mesh.Pose(world.PersonPoseAt(a.id, t_s));
    for (const auto& t : mesh.triangles()) {
      nearest =
          std::min(nearest, testing::RayTriangle(o, d, v[t[0]].cast<double>(),
                                                 v[t[1]].cast<double>(), v[t[2]].cast<double>()));
    }
  }
  return nearest;
}

TEST(MovingMountTest, PeopleNearAMovingSensorAreHitAndLabelledRight) {
  std::size_t on_people = 0, near_people = 0, beams_tried = 0, people_tried = 0;
  RunDrivingPlaza(
      1.0, 0, [&](const World& world, const LaserSimulator& lasers, const LaserOutput& out) {
        const auto check = [&](int id, const LaserReturn& r) {
          Eigen::Vector3d o, d;
          BeamOf(lasers, id, r, &o, &d);
          if (r.label.kind == HitKind::kPerson) {
            if (!r.has_return) return;
            EXPECT_LT(testing::DistanceToPerson(world, r.label.id, r.t_s, r.p_W), 0.005)
                << "sensor " << id << " person " << r.label.id << " t " << r.t_s;
            ++on_people;
            near_people += (r.p_W - o).head<2>().norm() < 3.0;
            return;
          }
          // Every 7th other beam (all of them would take minutes by hand).
          if (!r.has_return && r.label.kind != HitKind::kNothing) return;
          if ((beams_tried++) % 7 != 0) return;
          const double reach_m = r.has_return ? r.range_m - 0.01 : 130.0;
          ASSERT_FALSE(NearestPersonHit(world, r.t_s, o, d, reach_m, &people_tried) < reach_m)
              << "sensor " << id << " beam " << r.beam << " at t = " << r.t_s
              << " passes through a person";
        };
        for (const LaserSweep& s : out.sweeps) {
          for (const LaserReturn& r : s.returns) check(s.sensor_id, r);
        }
        for (const LaserScan& s : out.scans) {
          for (const LaserReturn& r : s.returns) check(s.sensor_id, r);
        }
      });
  std::printf("%zu returns on people (%zu within 3 m), %zu people tried against beams\n", on_people,
              near_people, people_tried);
  EXPECT_GT(on_people, 2000u);
  EXPECT_GT(near_people, 100u);
  EXPECT_GT(people_tried, 10000u);
}

// Byte-identical whatever the thread count, on the move too.
TEST(MovingMountTest, OutputDoesNotDependOnThreads) {
  const auto returns = [](int threads) {
    std::vector<LaserReturn> all;
    RunDrivingPlaza(0.3, threads, [&](const World&, const LaserSimulator&, const LaserOutput& out) {
      for (const LaserSweep& s : out.sweeps) {
        all.insert(all.end(), s.returns.begin(), s.returns.end());
      }
      for (const LaserScan& s : out.scans) {
        all.insert(all.end(), s.returns.begin(), s.returns.end());
      }
    });
    return all;
  };
  testing::ExpectSameReturns(returns(1), returns(2));
}

}  // namespace
}  // namespace footfall
