#include "sim/static_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <utility>

#include "base/input_error.h"

namespace footfall {
namespace {

SceneConfig EveryKind() {
  SceneConfig scene;
  scene.walls.push_back({.name = "w", .from_m = {0, 0}, .to_m = {4, 3}});
  scene.boxes.push_back({.name = "b", .center_m = {2, 5}, .yaw_deg = 30});
  scene.pillars.push_back({.name = "p", .center_m = {-3, 1}, .radius_m = 0.3});
  scene.fences.push_back({.name = "f", .from_m = {-5, -5}, .to_m = {5, -5}});
  scene.trees.push_back({.name = "t", .center_m = {6, 6}});
  return scene;
}

// Every directed edge of a closed, consistently oriented surface appears
// once, and so does its reverse.
bool ClosedAndOriented(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : m.triangles) {
    for (int i = 0; i < 3; ++i) ++edges[{t[i], t[(i + 1) % 3]}];
  }
  for (const auto& [e, n] : edges) {
    const auto reverse = edges.find({e.second, e.first});
    if (n != 1 || reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

TEST(StaticMeshTest, PartsCarryTheStaticIdsInOrder) {
  const SceneConfig scene = EveryKind();
  const std::vector<StaticMeshPart> parts = BuildStaticMeshParts(scene, StaticMeshDetail{});
  // ground, wall, box, pillar, fence, then the tree's trunk and crown (one id).
  ASSERT_EQ(parts.size(), 7u);
  const std::vector<StaticElement> ids = StaticIds(scene);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(parts[i].id, ids[i].id) << i;
  EXPECT_EQ(parts[5].id, ids[5].id);
  EXPECT_EQ(parts[6].id, ids[5].id);
  EXPECT_EQ(parts[5].material, &scene.trees[0].trunk_material);
  EXPECT_EQ(parts[6].material, &scene.trees[0].crown_material);
  EXPECT_EQ(parts[6].crown_of, &scene.trees[0]);
  EXPECT_EQ(parts[5].crown_of, nullptr);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    EXPECT_TRUE(ClosedAndOriented(parts[i].mesh)) << "part " << i;
  }
}

TEST(StaticMeshTest, DetailSetsSidesAndGround) {
  const SceneConfig scene = EveryKind();
  const auto coarse = BuildStaticMeshParts(scene, {.ground_half_m = 10, .pillar_sides = 6});
  const auto fine = BuildStaticMeshParts(scene, {.ground_half_m = 20, .pillar_sides = 48});
  // A closed n-gon prism: n side quads and 2 n cap triangles, 4 n triangles.
  EXPECT_EQ(coarse[3].mesh.triangles.size(), 4u * 6);
  EXPECT_EQ(fine[3].mesh.triangles.size(), 4u * 48);
  EXPECT_EQ(coarse[0].mesh.vertices[0].x(), -10.0f);
  EXPECT_EQ(fine[0].mesh.vertices[0].x(), -20.0f);
  // The prism's mean width is the pillar's diameter: its circumradius is
  // r pi / (n sin(pi / n)).
  const Eigen::Vector3f v = coarse[3].mesh.vertices[0];
  EXPECT_NEAR(std::hypot(v.x() + 3.0, v.y() - 1.0),
              0.3 * std::numbers::pi / (6 * std::sin(std::numbers::pi / 6)), 1e-6);
}

TEST(StaticMeshTest, MeshFilesAreReadAndBadOnesRejected) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto obj = dir / ("footfall_static_mesh_test_" + std::to_string(::getpid()) + ".obj");
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                        "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  SceneConfig scene;
  MeshConfig tetra;
  tetra.name = "tetra";
  tetra.file = obj;
  tetra.pose.position_m = {5, 0, 0};
  tetra.scale = 2.0;
  scene.meshes.push_back(tetra);
  const auto parts = BuildStaticMeshParts(scene, {});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].mesh.triangles.size(), 4u);
  // Assimp's OBJ loader gives each face its own vertices: the first face's
  // second vertex is v3 = (0, 1, 0), scaled by 2, then placed 5 m east.
  ASSERT_EQ(parts[1].mesh.vertices.size(), 12u);
  EXPECT_EQ(parts[1].mesh.vertices[1], Eigen::Vector3f(5, 2, 0));
  std::ofstream(obj) << "v 0 0 0\n";
  EXPECT_THAT([&] { BuildStaticMeshParts(scene, {}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("expected a PLY or OBJ triangle mesh")));
  std::filesystem::remove(obj);
}

}  // namespace
}  // namespace footfall
