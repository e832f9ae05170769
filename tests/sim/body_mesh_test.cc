#include "sim/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace footfall {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLaserHeight = 0.16;

Gait StandingGait(const BodyShape& body) {
  Gait gait(GaitConfig{}, body, 0.0);
  for (int k = 0; k <= 30; ++k) gait.Append(0.1 * k, {0.0, 0.0});
  gait.End();
  return gait;
}

Gait WalkingGait(const BodyShape& body, double speed_mps) {
  Gait gait(GaitConfig{}, body, 0.0);
  for (int k = 0; k <= 200; ++k) gait.Append(0.1 * k, {speed_mps * 0.1 * k, 0.0});
  gait.End();
  return gait;
}

struct CutPoint {
  Eigen::Vector2d p;
  BodyPart part;
};

// Where the plane z = height crosses the mesh's edges.
std::vector<CutPoint> Cut(const BodyMesh& mesh, const std::vector<Eigen::Vector3f>& v,
                          double height) {
  std::vector<CutPoint> points;
  for (int i = 0; i < mesh.num_triangles(); ++i) {
    const auto& tri = mesh.triangles()[i];
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d a = v[tri[e]].cast<double>();
      const Eigen::Vector3d b = v[tri[(e + 1) % 3]].cast<double>();
      if ((a.z() - height) * (b.z() - height) >= 0.0) continue;
      const double s = (height - a.z()) / (b.z() - a.z());
      points.push_back({(a + s * (b - a)).head<2>(), mesh.triangle_parts()[i]});
    }
  }
  return points;
}

// Area of the star-shaped loop through `points` around `centre`.
double LoopArea(std::vector<Eigen::Vector2d> points, const Eigen::Vector2d& centre) {
  std::sort(points.begin(), points.end(), [&](const auto& a, const auto& b) {
    return std::atan2(a.y() - centre.y(), a.x() - centre.x()) <
           std::atan2(b.y() - centre.y(), b.x() - centre.x());
  });
  double area = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d a = points[i] - centre;
    const Eigen::Vector2d b = points[(i + 1) % points.size()] - centre;
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  return area;
}

TEST(BodyMeshTest, TopologyIsFixedClosedAndConsistentlyOriented) {
  const BodyShape body = ProportionalBodyShape(1.70, 0.06);
  const BodyMesh mesh(body);
  EXPECT_GE(mesh.num_triangles(), 300);
  EXPECT_LE(mesh.num_triangles(), 3000);
  ASSERT_EQ(mesh.triangle_parts().size(), mesh.triangles().size());
  // The same topology for every body: a renderer can share index buffers.
  const BodyMesh other(ProportionalBodyShape(1.55, 0.05, Sex::kFemale));
  EXPECT_EQ(other.num_vertices(), mesh.num_vertices());
  EXPECT_EQ(other.triangles(), mesh.triangles());
  // Closed and consistently oriented: each directed edge once, and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles()) {
    for (int e = 0; e < 3; ++e) {
      ASSERT_LT(t[e], static_cast<std::uint32_t>(mesh.num_vertices()));
      ++directed[{t[e], t[(e + 1) % 3]}];
    }
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
}

TEST(BodyMeshTest, EveryShellFacesOutwardWhileWalking) {
  const BodyShape body = ProportionalBodyShape(1.70, 0.06);
  const BodyMesh mesh(body);
  const Gait gait = WalkingGait(body, 1.3);
  for (double t : {0.0, 3.3, 7.71, 12.05}) {
    const std::vector<Eigen::Vector3f> v = mesh.Pose(gait.PoseAt(t));
    // Shells: a hand shares its arm's tube, the hair its head's ellipsoid.
    auto shell = [](BodyPart p) {
      if (p == BodyPart::kLeftHand) return BodyPart::kLeftArm;
      if (p == BodyPart::kRightHand) return BodyPart::kRightArm;
      if (p == BodyPart::kHair) return BodyPart::kHead;
      return p;
    };
    std::map<BodyPart, double> volume;
    for (int i = 0; i < mesh.num_triangles(); ++i) {
      const auto& tri = mesh.triangles()[i];
      const Eigen::Vector3d a = v[tri[0]].cast<double>();
      const Eigen::Vector3d b = v[tri[1]].cast<double>();
      const Eigen::Vector3d c = v[tri[2]].cast<double>();
      volume[shell(mesh.triangle_parts()[i])] += a.dot(b.cross(c)) / 6.0;
    }
    double total = 0.0;
    for (const auto& [part, vol] : volume) {
      EXPECT_GT(vol, 0.0) << static_cast<int>(part) << " at " << t;
      total += vol;
    }
    // A 1.70 m adult displaces about 0.07 m^3; the shells overlap at the joints.
    EXPECT_GT(total, 0.04) << t;
    EXPECT_LT(total, 0.12) << t;
  }
}

TEST(BodyMeshTest, StandingBodyHasItsHeightAndStandsOnTheFloor) {
  const BodyShape body = ProportionalBodyShape(1.82, 0.06);
  const BodyMesh mesh(body);
  const std::vector<Eigen::Vector3f> v = mesh.Pose(StandingGait(body).PoseAt(1.0));
  float top = -1.0f;
  float bottom = 1.0f;
  for (const Eigen::Vector3f& p : v) {
    top = std::max(top, p.z());
    bottom = std::min(bottom, p.z());
  }
  // Soft knees lower the top of the head by 0.2% of the leg length (2 mm).
  EXPECT_NEAR(top, body.height_m, 0.005);
  EXPECT_NEAR(bottom, 0.0, 1e-6);  // float rounding of the soles
}

TEST(BodyMeshTest, LaserPlaneCutsTwoLegCirclesAroundTheAnkles) {
  for (const auto& [height_m, radius_m] :
       std::vector<std::pair<double, double>>{{1.50, 0.05}, {1.70, 0.06}, {1.92, 0.07}}) {
    const BodyShape body = ProportionalBodyShape(height_m, radius_m);
    const BodyMesh mesh(body);
    const GaitPose pose = StandingGait(body).PoseAt(1.0);
    const std::vector<Eigen::Vector3f> v = mesh.Pose(pose);
    const BodyJoints joints = mesh.JointsAt(pose);
    const std::vector<CutPoint> cut = Cut(mesh, v, kLaserHeight);
    for (int i = 0; i < 2; ++i) {
      const BodyPart leg = i == 0 ? BodyPart::kLeftLeg : BodyPart::kRightLeg;
      // The shank's axis at the laser height.
      const Eigen::Vector3d a = joints.ankle_W[i];
      const Eigen::Vector3d k = joints.knee_W[i];
      const Eigen::Vector2d axis =
          (a + (kLaserHeight - a.z()) / (k.z() - a.z()) * (k - a)).head<2>();
      std::vector<Eigen::Vector2d> points;
      for (const CutPoint& c : cut) {
        if (c.part == leg) points.push_back(c.p);
      }
      ASSERT_GE(points.size(), 12u);
      for (const Eigen::Vector2d& p : points) {
        // A 12-gon between its apothem and vertex radius: 0.989 r to 1.024 r; the
        // soft-kneed shank leans by 5.7 degrees, which stretches the cut by 0.5%
        // in one direction.
        const double r = (p - axis).norm();
        EXPECT_GT(r, 0.985 * radius_m) << height_m;
        EXPECT_LT(r, 1.030 * radius_m) << height_m;
      }
      // Same area as the circle (the mean-radius 12-gon has 1.0004 of it).
      EXPECT_NEAR(std::sqrt(LoopArea(points, axis) / kPi), radius_m, 0.005 * radius_m);
      // Around the planted ankle: at 16 cm the leaning shank is off by < 1 cm.
      EXPECT_LT((axis - pose.feet[i].p_W.head<2>()).norm(), 0.015) << height_m;
    }
    // Nothing else reaches the plane: the feet end at ankle height.
    for (const CutPoint& c : cut) {
      EXPECT_TRUE(c.part == BodyPart::kLeftLeg || c.part == BodyPart::kRightLeg);
    }
  }
}

TEST(BodyMeshTest, LegsKeepTheirLengthsAndBendForward) {
  const BodyShape body = ProportionalBodyShape(1.70, 0.06);
  const BodyMesh mesh(body);
  const Gait gait = WalkingGait(body, 1.3);
  double lowest = 10.0;
  double highest = 0.0;
  double max_stretch = 0.0;
  double max_heel_rise = 0.0;
  for (double t = 3.0; t < 15.0; t += 0.005) {
    const GaitPose pose = gait.PoseAt(t);
    const BodyJoints j = mesh.JointsAt(pose);
    lowest = std::min(lowest, j.pelvis_W.z());
    highest = std::max(highest, j.pelvis_W.z());
    for (int i = 0; i < 2; ++i) {
      // Soft IK scales both segments alike, never shortens them.
      const double thigh = (j.knee_W[i] - j.hip_W[i]).norm() / body.thigh_length_m;
      const double shank = (j.ankle_W[i] - j.knee_W[i]).norm() / body.shank_length_m;
      EXPECT_NEAR(thigh, shank, 1e-9);
      EXPECT_GE(thigh, 1.0 - 1e-9);
      max_stretch = std::max(max_stretch, thigh - 1.0);
      // The knee lies in front of the hip-ankle line.
      const Eigen::Vector3d forward(std::cos(pose.heading_rad), std::sin(pose.heading_rad), 0);
      EXPECT_GT((j.knee_W[i] - 0.5 * (j.hip_W[i] + j.ankle_W[i])).dot(forward), 0.0);
      // A flat foot is drawn at the gait's ankle.
      if (j.heel_rise_rad[i] == 0.0) {
        EXPECT_EQ(j.ankle_W[i], pose.feet[i].p_W);
      }
      max_heel_rise = std::max(max_heel_rise, j.heel_rise_rad[i]);
    }
  }
  // The vertical bob of walking, a few centimetres, here set by the leading leg's
  // reach (bounds: clearly moving, yet not crouching).
  EXPECT_GT(highest - lowest, 0.02);
  EXPECT_LT(highest - lowest, 0.08);
  // Heel rise lets the trailing leg reach its ankle instead of stretching.
  EXPECT_GT(max_heel_rise, 0.3);
  EXPECT_LE(max_heel_rise, 70.0 * kPi / 180.0);  // the documented limit
  EXPECT_LT(max_stretch, 0.01);
}

TEST(BodyMeshTest, VerticesMoveContinuously) {
  const BodyShape body = ProportionalBodyShape(1.70, 0.06);
  const BodyMesh mesh(body);
  const Gait gait = WalkingGait(body, 1.6);
  const double dt = 1e-4;
  std::vector<Eigen::Vector3f> previous = mesh.Pose(gait.PoseAt(2.0));
  for (double t = 2.0 + dt; t < 6.0; t += dt) {
    const std::vector<Eigen::Vector3f> v = mesh.Pose(gait.PoseAt(t));
    float largest = 0.0f;
    for (int i = 0; i < mesh.num_vertices(); ++i) {
      largest = std::max(largest, (v[i] - previous[i]).norm());
    }
    // The fastest vertices (toe of the swing foot, hands) move below 15 m/s.
    ASSERT_LT(largest, 1.5e-3f) << t;
    previous = v;
  }
}

TEST(BodyMeshTest, StaysWithinItsReachOfTheBodyCentre) {
  double farthest_m = 0.0;
  for (const double height_m : {1.50, 1.75, 2.10}) {
    const BodyShape body = ProportionalBodyShape(height_m, 0.06);
    const BodyMesh mesh(body);
    for (const double speed_mps : {0.0, 0.8, 1.4, 2.2}) {
      const Gait gait = WalkingGait(body, speed_mps);
      for (double t = 1.0; t < 6.0; t += 0.01) {
        const GaitPose pose = gait.PoseAt(t);
        for (const Eigen::Vector3f& v : mesh.Pose(pose)) {
          farthest_m = std::max(farthest_m, (v.head<2>().cast<double>() - pose.p_W).norm());
        }
      }
    }
  }
  EXPECT_LT(farthest_m, BodyMesh::kMaxReachM);
  EXPECT_GT(farthest_m, 0.5 * BodyMesh::kMaxReachM);  // the bound is not vacuous
}

TEST(BodyMeshTest, PartsTakeTheBodysColours) {
  BodyShape body = ProportionalBodyShape(1.70, 0.06);
  body.upper_colour = {200, 10, 10};
  body.lower_colour = {10, 10, 200};
  const BodyMesh mesh(body);
  EXPECT_EQ(mesh.colour(BodyPart::kTorso), body.upper_colour);
  EXPECT_EQ(mesh.colour(BodyPart::kLeftArm), body.upper_colour);
  EXPECT_EQ(mesh.colour(BodyPart::kRightLeg), body.lower_colour);
  EXPECT_EQ(mesh.colour(BodyPart::kLeftHand), body.skin_colour);
  EXPECT_EQ(mesh.colour(BodyPart::kHair), body.hair_colour);
  EXPECT_EQ(mesh.colour(BodyPart::kRightFoot), body.shoe_colour);
  // Every part has triangles.
  std::vector<int> count(kNumBodyParts, 0);
  for (BodyPart p : mesh.triangle_parts()) ++count[static_cast<int>(p)];
  for (int i = 0; i < kNumBodyParts; ++i) EXPECT_GT(count[i], 0) << i;
}

}  // namespace
}  // namespace footfall
