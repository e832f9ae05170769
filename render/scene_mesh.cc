#include "render/scene_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/check.h"
#include "sim/static_mesh.h"

namespace footfall {

namespace {

constexpr double kAmbient = 0.4;
constexpr double kDiffuse = 0.6;
// Unit direction towards the light: azimuth south-east, elevation 60 degrees.
const Eigen::Vector3d kToLight =
    Eigen::Vector3d(std::cos(std::numbers::pi / 3) * std::cos(-std::numbers::pi / 4),
                    std::cos(std::numbers::pi / 3) * std::sin(-std::numbers::pi / 4),
                    std::sin(std::numbers::pi / 3));

const Eigen::Vector3d kVehicleAlbedo{0.35, 0.4, 0.5};

std::uint8_t Byte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * v), 0L, 255L));
}

Eigen::Vector3d Albedo(const Rgb& c) { return Eigen::Vector3d(c.r, c.g, c.b) / 255.0; }

// Appends `mesh`'s triangles, all of one albedo and label.
void AddMesh(const TriangleMesh& mesh, const Eigen::Vector3d& albedo, HitLabel label,
             RenderMesh* out) {
  for (const auto& t : mesh.triangles) {
    out->AddTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], albedo, label);
  }
}

}  // namespace

void RenderMesh::Clear() {
  positions_W.clear();
  colours.clear();
  instances.clear();
}

void RenderMesh::AddTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                             const Eigen::Vector3f& c, const Eigen::Vector3d& albedo_rgb,
                             HitLabel label) {
  const Eigen::Vector3d n = (b - a).cross(c - a).cast<double>();
  const double norm = n.norm();
  const double cos_light = norm > 0.0 ? std::abs(n.dot(kToLight)) / norm : 0.0;
  const Eigen::Vector3d rgb = albedo_rgb * (kAmbient + kDiffuse * cos_light);
  const std::array<std::uint8_t, 4> colour{Byte(rgb.x()), Byte(rgb.y()), Byte(rgb.z()), 255};
  const std::uint32_t code = EncodeInstance(label);
  const std::array<std::uint8_t, 4> instance{static_cast<std::uint8_t>(code >> 16),
                                             static_cast<std::uint8_t>(code >> 8),
                                             static_cast<std::uint8_t>(code), 255};
  for (const Eigen::Vector3f* p : {&a, &b, &c}) {
    positions_W.push_back(*p);
    colours.push_back(colour);
    instances.push_back(instance);
  }
}

std::uint32_t EncodeInstance(HitLabel label) {
  FOOTFALL_CHECK(label.id >= 0 && label.id < (1 << 21));
  return (static_cast<std::uint32_t>(label.kind) << 21) | static_cast<std::uint32_t>(label.id);
}

HitLabel DecodeInstance(std::uint32_t code) {
  return {static_cast<HitKind>(code >> 21), static_cast<int>(code & ((1u << 21) - 1))};
}

RenderMesh BuildStaticMesh(const SceneConfig& scene) {
  // Coarser than the laser's (sensors/sim/laser_scene.cc): at 640 x 480 a
  // 24-gon pillar strays from its circle by under a pixel unless the camera
  // stands within a few radii of it; the ground reaches to where it is a few
  // pixels from the horizon.
  const StaticMeshDetail detail{.ground_half_m = 500.0,
                                .pillar_sides = 24,
                                .fence_bar_sides = 6,
                                .trunk_sides = 12,
                                .crown_rings = 10,
                                .crown_segments = 20};
  RenderMesh mesh;
  for (const StaticMeshPart& part : BuildStaticMeshParts(scene, detail)) {
    AddMesh(part.mesh, part.material->color_rgb, {HitKind::kStatic, part.id}, &mesh);
  }
  return mesh;
}

void AppendAgents(const World& world, double t_s, RenderMesh* mesh) {
  std::vector<Eigen::Vector3f> posed;
  for (const AgentState& a : world.StateAt(t_s)) {
    if (a.cls == AgentClass::kPerson) {
      const BodyMesh& body = world.mesh(a.id);
      posed.resize(body.num_vertices());
      body.Pose(world.PersonPoseAt(a.id, t_s), posed);
      const auto& triangles = body.triangles();
      const auto& parts = body.triangle_parts();
      std::array<Eigen::Vector3d, kNumBodyParts> albedo;
      for (int p = 0; p < kNumBodyParts; ++p)
        albedo[p] = Albedo(body.colour(static_cast<BodyPart>(p)));
      for (std::size_t i = 0; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        mesh->AddTriangle(posed[t[0]], posed[t[1]], posed[t[2]], albedo[static_cast<int>(parts[i])],
                          {HitKind::kPerson, a.id});
      }
      continue;
    }
    TriangleMesh box;
    box.Box(a.p_W, {std::cos(a.heading_rad), std::sin(a.heading_rad)}, 0.5 * a.box_size_m.x(),
            0.5 * a.box_size_m.y(), 0.0, a.box_size_m.z());
    AddMesh(box, kVehicleAlbedo, {HitKind::kVehicle, a.id}, mesh);
  }
}

}  // namespace footfall
