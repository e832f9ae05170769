#include "sensors/sim/moving_mesh.h"

#include <gtest/gtest.h>

namespace footfall {
namespace {

// One triangle in the plane x = x0 + v t, spanning y, z in [0, 1], facing -x
// (counter-clockwise seen from there), posed at three steps over [0, 1] s.
MovingMesh MovingWall(const MovingMesh::Topology& topology, double speed_mps) {
  MovingMesh mesh(topology, 3, 0.0, 1.0);
  for (int k = 0; k < 3; ++k) {
    const float x = static_cast<float>(2.0 + speed_mps * mesh.StepTime(k));
    std::span<Eigen::Vector3f> v = mesh.Step(k);
    v[0] = {x, 0.0f, 0.0f};
    v[1] = {x, 0.0f, 1.0f};
    v[2] = {x, 1.0f, 0.0f};
    mesh.SetPresent(k, true);
  }
  return mesh;
}

const MovingMesh::Topology& OneTriangle() {
  static const MovingMesh::Topology topology(std::vector<MovingMesh::Triangle>{{0, 1, 2}}, 3);
  return topology;
}

TEST(MovingMeshTest, ARayMeetsTheSurfaceWhereItIsAtTheRaysTime) {
  MovingMesh mesh = MovingWall(OneTriangle(), 0.5);
  mesh.Finish();
  ASSERT_EQ(mesh.num_chunks(), 1);
  const Eigen::Vector3f origin(0.0f, 0.2f, 0.2f), direction(1.0f, 0.0f, 0.0f);
  for (const double t_s : {0.0, 0.3, 0.5, 0.77, 1.0}) {
    MovingMesh::Hit hit;
    ASSERT_TRUE(mesh.IntersectChunk(0, {origin, direction, t_s}, 0.0f, 100.0f, &hit)) << t_s;
    EXPECT_NEAR(hit.distance_m, 2.0 + 0.5 * t_s, 1e-5) << t_s;
    EXPECT_NEAR(std::abs(hit.normal.normalized().x()), 1.0, 1e-6);
  }
}

TEST(MovingMeshTest, NothingOutsideItsTimeOrReachOrBehindTheRay) {
  MovingMesh mesh = MovingWall(OneTriangle(), 0.5);
  mesh.Finish();
  MovingMesh::Hit hit;
  const Eigen::Vector3f direction(1.0f, 0.0f, 0.0f);
  EXPECT_FALSE(mesh.IntersectChunk(0, {{0.0f, 0.2f, 0.2f}, direction, 1.01}, 0.0f, 100.0f, &hit));
  EXPECT_FALSE(mesh.IntersectChunk(0, {{0.0f, 0.2f, 0.2f}, direction, 0.5}, 0.0f, 2.0f, &hit));
  EXPECT_FALSE(mesh.IntersectChunk(0, {{3.0f, 0.2f, 0.2f}, direction, 0.5}, 0.0f, 100.0f, &hit));
  EXPECT_FALSE(mesh.IntersectChunk(0, {{0.0f, 0.8f, 0.8f}, direction, 0.5}, 0.0f, 100.0f, &hit));
}

TEST(MovingMeshTest, ARayMeetsOnlyFrontFaces) {
  MovingMesh mesh = MovingWall(OneTriangle(), 0.0);
  mesh.Finish();
  MovingMesh::Hit hit;
  const Eigen::Vector3f backwards(-1.0f, 0.0f, 0.0f);
  EXPECT_FALSE(mesh.IntersectChunk(0, {{4.0f, 0.2f, 0.2f}, backwards, 0.5}, 0.0f, 100.0f, &hit));
  EXPECT_TRUE(mesh.IntersectChunk(0, {{0.0f, 0.2f, 0.2f}, -backwards, 0.5}, 0.0f, 100.0f, &hit));
}

TEST(MovingMeshTest, AnAbsentStepHidesItsSegments) {
  MovingMesh mesh = MovingWall(OneTriangle(), 0.5);
  mesh.SetPresent(2, false);  // gone by t = 1
  mesh.Finish();
  MovingMesh::Hit hit;
  const Eigen::Vector3f origin(0.0f, 0.2f, 0.2f), direction(1.0f, 0.0f, 0.0f);
  EXPECT_TRUE(mesh.IntersectChunk(0, {origin, direction, 0.25}, 0.0f, 100.0f, &hit));
  EXPECT_FALSE(mesh.IntersectChunk(0, {origin, direction, 0.75}, 0.0f, 100.0f, &hit));
}

TEST(MovingMeshTest, ChunksHoldTheirTrianglesThroughTheMotion) {
  std::vector<MovingMesh::Triangle> triangles;
  for (std::uint32_t i = 0; i < 20; ++i) triangles.push_back({i, i + 1, i + 2});
  const MovingMesh::Topology topology(triangles, 22);
  MovingMesh mesh(topology, 2, 0.0, 0.1);
  for (int k = 0; k < 2; ++k) {
    std::span<Eigen::Vector3f> v = mesh.Step(k);
    for (int i = 0; i < 22; ++i) v[i] = {static_cast<float>(i + k), 0.0f, static_cast<float>(i % 2)};
    mesh.SetPresent(k, true);
  }
  mesh.Finish();
  ASSERT_EQ(mesh.num_chunks(), (20 + MovingMesh::kChunk - 1) / MovingMesh::kChunk);
  for (int c = 0; c < mesh.num_chunks(); ++c) {
    const int first = c * MovingMesh::kChunk;
    const int last = std::min(20, first + MovingMesh::kChunk) - 1 + 2;  // its last vertex
    EXPECT_FLOAT_EQ(mesh.ChunkBounds(c).min().x(), static_cast<float>(first));
    EXPECT_FLOAT_EQ(mesh.ChunkBounds(c).max().x(), static_cast<float>(last + 1));
  }
}

}  // namespace
}  // namespace footfall
