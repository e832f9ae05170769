#include "render/scene_mesh.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/check.h"
#include "base/input_error.h"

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

// Builds the static elements as RenderMesh triangles.
class Builder {
 public:
  explicit Builder(RenderMesh* mesh) : mesh_(mesh) {}

  void Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    mesh_->AddTriangle(a.cast<float>(), b.cast<float>(), c.cast<float>(), albedo_, label_);
  }
  void Quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
            const Eigen::Vector3d& d) {
    Triangle(a, b, c);
    Triangle(a, c, d);
  }
  void Set(const Eigen::Vector3d& albedo, HitLabel label) {
    albedo_ = albedo;
    label_ = label;
  }
  // A box: centre of its bottom face, unit axis u on the ground, half sizes
  // along u and across it, bottom and top heights.
  void Box(const Eigen::Vector2d& centre, const Eigen::Vector2d& u, double half_u, double half_w,
           double z0, double z1) {
    const Eigen::Vector2d w(-u.y(), u.x());
    std::array<Eigen::Vector3d, 8> v;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector2d p =
          centre + ((i & 1) ? half_u : -half_u) * u + ((i & 2) ? half_w : -half_w) * w;
      v[i] = {p.x(), p.y(), (i & 4) ? z1 : z0};
    }
    Quad(v[0], v[2], v[3], v[1]);
    Quad(v[4], v[5], v[7], v[6]);
    Quad(v[0], v[1], v[5], v[4]);
    Quad(v[1], v[3], v[7], v[5]);
    Quad(v[3], v[2], v[6], v[7]);
    Quad(v[2], v[0], v[4], v[6]);
  }
  // A vertical n-gon prism whose mean width equals the cylinder's diameter
  // (as the laser's, so both sensors see the same silhouette on average).
  void Prism(const Eigen::Vector2d& centre, double radius_m, int n, double z0, double z1) {
    const double R = radius_m * std::numbers::pi / (n * std::sin(std::numbers::pi / n));
    auto at = [&](int i, double z) {
      const double a = 2.0 * std::numbers::pi * (i % n) / n;
      return Eigen::Vector3d(centre.x() + R * std::cos(a), centre.y() + R * std::sin(a), z);
    };
    const Eigen::Vector3d top(centre.x(), centre.y(), z1);
    for (int i = 0; i < n; ++i) {
      Quad(at(i, z0), at(i + 1, z0), at(i + 1, z1), at(i, z1));
      Triangle(top, at(i, z1), at(i + 1, z1));
    }
  }
  void Ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& axes, int rings,
                 int segments) {
    auto at = [&](int r, int s) {
      const double phi = -std::numbers::pi / 2 + std::numbers::pi * r / rings;
      const double theta = 2.0 * std::numbers::pi * (s % segments) / segments;
      return Eigen::Vector3d(centre.x() + axes.x() * std::cos(phi) * std::cos(theta),
                             centre.y() + axes.y() * std::cos(phi) * std::sin(theta),
                             centre.z() + axes.z() * std::sin(phi));
    };
    for (int r = 0; r < rings; ++r) {
      for (int s = 0; s < segments; ++s) {
        if (r > 0) Triangle(at(r, s), at(r, s + 1), at(r + 1, s + 1));
        if (r < rings - 1) Triangle(at(r, s), at(r + 1, s + 1), at(r + 1, s));
      }
    }
  }

 private:
  RenderMesh* mesh_;
  Eigen::Vector3d albedo_{0, 0, 0};
  HitLabel label_;
};

void AddMeshFile(const MeshConfig& m, Builder* b) {
  const aiScene* ai =
      aiImportFile(m.file.string().c_str(), aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (ai == nullptr) {
    throw InputError(m.file.string() + ": cannot read the mesh (" + aiGetErrorString() +
                     "); expected a PLY or OBJ triangle mesh");
  }
  const Eigen::Isometry3d X_WM = m.pose.ToIsometry();
  int triangles = 0;
  for (unsigned k = 0; k < ai->mNumMeshes; ++k) {
    const aiMesh* mesh = ai->mMeshes[k];
    auto vertex = [&](unsigned i) {
      const aiVector3D& p = mesh->mVertices[i];
      return Eigen::Vector3d(X_WM * (m.scale * Eigen::Vector3d(p.x, p.y, p.z)));
    };
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the importer
      b->Triangle(vertex(face.mIndices[0]), vertex(face.mIndices[1]), vertex(face.mIndices[2]));
      ++triangles;
    }
  }
  aiReleaseImport(ai);
  if (triangles == 0) {
    throw InputError(m.file.string() +
                     ": the mesh has no triangles; expected a PLY or OBJ triangle mesh");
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
  RenderMesh mesh;
  Builder b(&mesh);
  int id = 1;  // static element ids in the documented order (StaticIds)
  auto next = [&](const Material& m) { b.Set(m.color_rgb, {HitKind::kStatic, id++}); };
  next(scene.ground.material);
  {
    const double half_m = 500.0;
    b.Quad({-half_m, -half_m, 0}, {half_m, -half_m, 0}, {half_m, half_m, 0}, {-half_m, half_m, 0});
  }
  for (const WallConfig& w : scene.walls) {
    next(w.material);
    const Eigen::Vector2d d = w.to_m - w.from_m;
    b.Box(0.5 * (w.from_m + w.to_m), d.normalized(), 0.5 * d.norm(), 0.5 * w.thickness_m, 0.0,
          w.height_m);
  }
  for (const BoxConfig& x : scene.boxes) {
    next(x.material);
    const double yaw = x.yaw_deg * std::numbers::pi / 180.0;
    b.Box(x.center_m, {std::cos(yaw), std::sin(yaw)}, 0.5 * x.size_m.x(), 0.5 * x.size_m.y(),
          x.elevation_m, x.elevation_m + x.size_m.z());
  }
  for (const PillarConfig& p : scene.pillars) {
    next(p.material);
    b.Prism(p.center_m, p.radius_m, 24, 0.0, p.height_m);
  }
  for (const FenceConfig& f : scene.fences) {
    next(f.material);
    const Eigen::Vector2d d = f.to_m - f.from_m;
    const double length_m = d.norm();
    const Eigen::Vector2d u = d / length_m;
    // Bars centred on the segment, bar_spacing_m apart (as the laser's fence).
    const int bars = static_cast<int>(std::floor(length_m / f.bar_spacing_m)) + 1;
    const double first_m = 0.5 * (length_m - (bars - 1) * f.bar_spacing_m);
    const double bar_top_m = f.height_m - f.rail_height_m;
    for (int i = 0; i < bars; ++i) {
      b.Prism(f.from_m + (first_m + i * f.bar_spacing_m) * u, 0.5 * f.bar_diameter_m, 6, 0.0,
              bar_top_m);
    }
    if (f.rail_height_m > 0.0) {
      b.Box(0.5 * (f.from_m + f.to_m), u, 0.5 * length_m, 0.5 * f.bar_diameter_m, bar_top_m,
            f.height_m);
    }
  }
  for (const TreeConfig& t : scene.trees) {
    // Trunk and crown are one element (one id), as in StaticIds.
    next(t.trunk_material);
    b.Prism(t.center_m, t.trunk_radius_m, 12, 0.0, t.trunk_height_m);
    b.Set(t.crown_material.color_rgb, {HitKind::kStatic, id - 1});
    b.Ellipsoid({t.center_m.x(), t.center_m.y(), t.trunk_height_m + 0.5 * t.crown_height_m},
                {t.crown_radius_m, t.crown_radius_m, 0.5 * t.crown_height_m}, 10, 20);
  }
  for (const MeshConfig& m : scene.meshes) {
    next(m.material);
    AddMeshFile(m, &b);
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
    Builder b(mesh);
    b.Set(kVehicleAlbedo, {HitKind::kVehicle, a.id});
    b.Box(a.p_W, {std::cos(a.heading_rad), std::sin(a.heading_rad)}, 0.5 * a.box_size_m.x(),
          0.5 * a.box_size_m.y(), 0.0, a.box_size_m.z());
  }
}

}  // namespace footfall
