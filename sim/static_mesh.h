#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/scene.h"

namespace footfall {

/// An indexed triangle mesh in world coordinates, with the shapes the static
/// scene and the vehicles are made of. Built once here so that the laser
/// (Embree, sensors/sim/laser_scene.h) and the camera (OpenGL,
/// render/scene_mesh.h) see the same geometry, each at its own detail.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// Adds a vertex; returns its index.
  std::uint32_t Add(const Eigen::Vector3d& p);
  /// Two triangles (a, b, c) and (a, c, d).
  void Quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d);
  /// A closed box: centre of its bottom face, unit axis u on the ground, half
  /// sizes along u and across it, bottom and top heights.
  void Box(const Eigen::Vector2d& centre, const Eigen::Vector2d& u, double half_u, double half_w,
           double z0, double z1);
  /// A closed vertical prism standing for a cylinder of `radius_m`: a regular
  /// n-gon of circumradius R has mean width 2 n R sin(pi / n) / pi over all
  /// directions; R is set so that this equals the cylinder's diameter (a beam
  /// or a camera sees the configured diameter on average).
  void Prism(const Eigen::Vector2d& centre, double radius_m, int n, double z0, double z1);
  /// A closed ellipsoid on a `rings` x `segments` latitude-longitude grid.
  void Ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& axes, int rings,
                 int segments);
};

/// How finely the static scene is built: the ground's extent and the sides of
/// the prisms and the grid of the crowns. The laser wants more than a camera
/// resolves (sensors/sim/laser_scene.cc, render/scene_mesh.cc say why).
struct StaticMeshDetail {
  double ground_half_m{500.0};  ///< The ground is a square of twice this side at z = 0.
  int pillar_sides{24};
  int fence_bar_sides{6};
  int trunk_sides{12};
  int crown_rings{10};
  int crown_segments{20};
};

/// One part of the static scene: a whole element, or a tree's trunk or crown
/// (two parts of one element, as the laser sees foliage only in the crown).
struct StaticMeshPart {
  int id{0};  ///< Static element id, StaticIds() order (ground 1).
  /// The part's material, in the SceneConfig it was built from (a tree's
  /// trunk_material or crown_material).
  const Material* material{nullptr};
  /// The tree when this part is its crown, else null.
  const TreeConfig* crown_of{nullptr};
  TriangleMesh mesh;
};

/// The static scene of `scene` as parts, in StaticIds() order: the ground a
/// square at z = 0; walls and boxes as boxes; pillars, fence bars and tree
/// trunks as prisms; a fence's top rail as a box (one part with its bars); a
/// tree's crown as an ellipsoid from the trunk's top up to its crown height;
/// meshes from their PLY or OBJ file (Assimp) placed by pose and scale.
/// The parts point into `scene`, which must outlive them.
/// @throws InputError when a mesh file cannot be read or has no triangles.
std::vector<StaticMeshPart> BuildStaticMeshParts(const SceneConfig& scene,
                                                 const StaticMeshDetail& detail);

/// Centre and semi-axes of a tree's crown ellipsoid.
Eigen::Vector3d CrownCentre(const TreeConfig& tree);
Eigen::Vector3d CrownAxes(const TreeConfig& tree);

}  // namespace footfall
