#include "trackers/cui/scan_registration.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/trackers/cui_test_util.h"

namespace footfall {
namespace {

using testing::AddBox;
using testing::CastScan;
using testing::Scanner;
using testing::Scene;
using testing::Wall;

constexpr double kDeg = std::numbers::pi / 180.0;

// A 20 m x 20 m hall with a booth in one corner and two desks: what two LD-As
// on the floor see of the exhibition_hall scenario, as segments.
Scene Hall(double noise_sigma_m = 0.0) {
  Scene scene;
  scene.noise_sigma_m = noise_sigma_m;
  AddBox(&scene, -0.1, -0.1, 20.1, 20.1);  // the hall's walls
  AddBox(&scene, 0.0, 0.0, 4.5, 4.5);      // the booth
  AddBox(&scene, 9.0, 14.0, 11.0, 15.0);   // desks
  AddBox(&scene, 15.0, 7.0, 16.0, 9.5);
  return scene;
}

Scanner South() { return {.id = 1, .p_W = {4.7, 1.0}, .yaw_deg = 60.0}; }
Scanner West() { return {.id = 2, .p_W = {1.0, 4.7}, .yaw_deg = 30.0}; }

std::vector<Eigen::Vector2d> Points(const LaserScan& scan, bool world) {
  std::vector<Eigen::Vector2d> out;
  for (const LaserReturn& r : scan.returns) {
    if (r.has_return) out.push_back((world ? r.p_W : r.p_S).head<2>());
  }
  return out;
}

Eigen::Isometry2d Pose(const Eigen::Vector2d& p, double yaw_deg) {
  return Eigen::Translation2d(p) * Eigen::Rotation2Dd(yaw_deg * kDeg);
}

double YawDeg(const Eigen::Isometry2d& x) {
  return YawRad(x) / kDeg;
}

ScanRegistration RegisterWest(const Scene& scene, const Eigen::Isometry2d& initial,
                              std::mt19937* rng = nullptr) {
  SurfacePoints reference;
  reference.AddScan(Points(CastScan(scene, South(), 0, rng), true), 0.5);
  return RegisterScan(reference, Points(CastScan(scene, West(), 0, rng), false), initial);
}

TEST(ScanRegistrationTest, FindsTheSecondScannersPoseFromAPoseOffByDecimetresAndDegrees) {
  const Scanner west = West();
  // Off by 36 cm and 4 degrees, as a pose measured by tape may be.
  const ScanRegistration r =
      RegisterWest(Hall(), Pose(west.p_W + Eigen::Vector2d(0.3, -0.2), west.yaw_deg + 4.0));
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.X_WS.translation() - west.p_W).norm(), 0.002);
  EXPECT_NEAR(YawDeg(r.X_WS), west.yaw_deg, 0.01);
  EXPECT_LT(r.rms_m, 0.001);
  // Both see the hall's walls and the desks, but most of the west scanner's
  // points lie on the booth's side beside it, which the south one cannot see.
  EXPECT_GT(r.matched_fraction, 0.2);
  EXPECT_LT(r.matched_fraction, 0.4);
  EXPECT_GT(r.weakest_constraint, 0.05);
}

// The basin of the matching in this hall (probed: every one of 8 directions
// converges up to 0.8 m with 5 degrees, about two in three with 10 degrees).
TEST(ScanRegistrationTest, ConvergesFromEveryDirectionWithinHalfAMetreAndFiveDegrees) {
  const Scanner west = West();
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4.0;
    const Eigen::Vector2d error = 0.5 * Eigen::Vector2d(std::cos(a), std::sin(a));
    const ScanRegistration r =
        RegisterWest(Hall(), Pose(west.p_W + error, west.yaw_deg + (k % 2 ? 5.0 : -5.0)));
    EXPECT_LT((r.X_WS.translation() - west.p_W).norm(), 0.002) << k;
    EXPECT_NEAR(YawDeg(r.X_WS), west.yaw_deg, 0.01) << k;
  }
}

TEST(ScanRegistrationTest, RangeNoiseOfTheLdaLeavesMillimetres) {
  std::mt19937 rng(7);
  const Scanner west = West();
  const ScanRegistration r = RegisterWest(
      Hall(0.03), Pose(west.p_W + Eigen::Vector2d(-0.25, 0.25), west.yaw_deg - 3.0), &rng);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.X_WS.translation() - west.p_W).norm(), 0.01);
  EXPECT_NEAR(YawDeg(r.X_WS), west.yaw_deg, 0.1);
  // The residuals are the two scans' noise along the walls' normals: at most
  // sqrt(2) x 3 cm, less where the beams meet the walls obliquely.
  EXPECT_LT(r.rms_m, std::sqrt(2.0) * 0.03);
  EXPECT_GT(r.rms_m, 0.5 * 0.03);
}

// scenarios/exhibition_hall at the scanners' height: the hall's walls 30 m
// apart, the booth's L of counters in the corner with a scanner on each side
// of it, and the booths' side panels beside them. Each scanner sees mostly its
// own side of the L; the two share the far walls.
Scene ExhibitionHall() {
  Scene scene;
  AddBox(&scene, 0.0, 0.0, 30.0, 30.0);
  AddBox(&scene, 3.95, 0.0, 4.45, 4.0);  // the booth's counters
  AddBox(&scene, 0.0, 3.95, 4.0, 4.45);
  for (double at : {6.5, 11.5, 13.5, 18.5}) {  // side panels, 5 cm thick
    AddBox(&scene, 0.0, at - 0.025, 2.5, at + 0.025);
    AddBox(&scene, at - 0.025, 0.0, at + 0.025, 2.5);
  }
  return scene;
}

TEST(ScanRegistrationTest, TheSearchFindsAPoseThatOneStartFromFiveDegreesOffMisses) {
  const Scene hall = ExhibitionHall();
  const Scanner west = West();
  SurfacePoints reference;
  reference.AddScan(Points(CastScan(hall, South(), 0), true), 0.5);
  const std::vector<Eigen::Vector2d> scan = Points(CastScan(hall, west, 0), false);
  const Eigen::Isometry2d off = Pose(west.p_W + Eigen::Vector2d(0.3, -0.3), west.yaw_deg + 5.0);
  // 5 degrees turn the far walls' points 2.6 m from where they belong.
  const ScanRegistration one = RegisterScan(reference, scan, off);
  EXPECT_GT((one.X_WS.translation() - west.p_W).norm(), 0.05);
  const ScanRegistration searched = SearchScanPose(reference, scan, off, PoseSearch{});
  EXPECT_TRUE(searched.converged);
  EXPECT_LT((searched.X_WS.translation() - west.p_W).norm(), 0.005);
  EXPECT_NEAR(YawDeg(searched.X_WS), west.yaw_deg, 0.02);
  // Without a search it is the one start.
  const ScanRegistration none =
      SearchScanPose(reference, scan, off, {.max_offset_m = 0, .max_yaw_deg = 0});
  EXPECT_EQ(none.X_WS.matrix(), one.X_WS.matrix());
}

TEST(ScanRegistrationTest, OneStraightWallLeavesThePoseFreeAlongIt) {
  Scene corridor;
  corridor.walls.push_back({{-30.0, 8.0}, {30.0, 8.0}});
  const Scanner west = West();
  const ScanRegistration r =
      RegisterWest(corridor, Pose(west.p_W + Eigen::Vector2d(0.3, 0.0), west.yaw_deg));
  EXPECT_GT(r.matched_fraction, 0.9);
  EXPECT_LT(r.weakest_constraint, 1e-3);
}

TEST(ScanRegistrationTest, NoCommonSurfaceMatchesNothing) {
  // The reference sees only a wall far to the east, the scan only one to the west.
  Scene east, west_only;
  east.walls.push_back({{30.0, -5.0}, {30.0, 15.0}});
  west_only.walls.push_back({{-20.0, -5.0}, {-20.0, 15.0}});
  SurfacePoints reference;
  reference.AddScan(Points(CastScan(east, South(), 0), true), 0.5);
  const Scanner west = West();
  const ScanRegistration r = RegisterScan(
      reference, Points(CastScan(west_only, west, 0), false), Pose(west.p_W, west.yaw_deg));
  EXPECT_EQ(r.matched_fraction, 0.0);
  EXPECT_FALSE(r.converged);
}

TEST(SurfacePointsTest, NormalsAreThoseOfTheWallsAndNoneAtLonePoints) {
  SurfacePoints s;
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 10; ++i) points.push_back({0.05 * i, 2.0});  // a wall along x
  points.push_back({5.0, 5.0});                                    // alone
  s.AddScan(points, 0.5);
  ASSERT_EQ(s.p.size(), 11u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(std::abs(s.n[i].y()), 1.0, 1e-12) << i;
  }
  EXPECT_TRUE(s.n[10].isZero());
}

}  // namespace
}  // namespace footfall
