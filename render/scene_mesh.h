#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "sensors/stream/laser_return.h"
#include "sim/body_mesh.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace footfall {

/// Triangles as the camera renderer draws them: unshared vertices (three per
/// triangle) so that every triangle carries its own flat colour, each with its
/// Lambert-shaded colour and its instance label.
///
/// Shading (chosen, simple): colour = albedo * (kAmbient + kDiffuse |n . l|)
/// with one distant light from the south-east, 60 degrees above the horizon;
/// |n . l| rather than max(0, n . l) so that both faces of a wall are lit. No
/// shadows, no specular, no gamma: albedos are treated as display values.
struct RenderMesh {
  std::vector<Eigen::Vector3f> positions_W;
  std::vector<std::array<std::uint8_t, 4>> colours;    ///< RGBA, per vertex.
  std::vector<std::array<std::uint8_t, 4>> instances;  ///< EncodeInstance bytes, per vertex.

  int num_triangles() const { return static_cast<int>(positions_W.size() / 3); }
  void Clear();
  /// One triangle, albedo RGB in [0, 1].
  void AddTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                   const Eigen::Vector3d& albedo_rgb, HitLabel label);
};

/// The 24-bit instance code of a label, as the RGB bytes of the instance pass:
/// kind in the top 3 bits, id in the lower 21 (ids up to 2,097,151; larger ids
/// are our bug). 0 is nothing (the sky).
std::uint32_t EncodeInstance(HitLabel label);
HitLabel DecodeInstance(std::uint32_t code);

/// The static scene of `scene`, labelled with the static element ids of
/// StaticIds(): the ground a 1 km square at z = 0; walls and boxes as boxes;
/// pillars (24-gons), fence bars (6-gons) and tree trunks (12-gons) as prisms;
/// a fence's top rail as a box; a tree's crown as an opaque ellipsoid (the
/// camera does not see through foliage); meshes from their PLY or OBJ file.
/// Built by BuildStaticMeshParts (sim/static_mesh.h) as the laser's scene is
/// (sensors/sim/laser_scene.h), with fewer sides per prism and a smaller
/// ground, as a camera resolves no finer.
/// @throws InputError when a mesh file cannot be read.
RenderMesh BuildStaticMesh(const SceneConfig& scene);

/// Appends the people and vehicles of `world` at `t_s`: every person's BodyMesh
/// posed at World::PersonPoseAt(id, t_s) with its per-part clothing colours,
/// every vehicle as its box.
/// @pre `world` can answer for t_s.
void AppendAgents(const World& world, double t_s, RenderMesh* mesh);

}  // namespace footfall
