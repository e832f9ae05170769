#include "sim/static_mesh.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "base/input_error.h"

namespace footfall {

std::uint32_t TriangleMesh::Add(const Eigen::Vector3d& p) {
  vertices.push_back(p.cast<float>());
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

void TriangleMesh::Quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  triangles.push_back({a, b, c});
  triangles.push_back({a, c, d});
}

void TriangleMesh::Box(const Eigen::Vector2d& centre, const Eigen::Vector2d& u, double half_u,
                       double half_w, double z0, double z1) {
  const Eigen::Vector2d w(-u.y(), u.x());
  std::array<std::uint32_t, 8> v;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d p =
        centre + ((i & 1) ? half_u : -half_u) * u + ((i & 2) ? half_w : -half_w) * w;
    v[i] = Add({p.x(), p.y(), (i & 4) ? z1 : z0});
  }
  Quad(v[0], v[2], v[3], v[1]);  // bottom
  Quad(v[4], v[5], v[7], v[6]);  // top
  Quad(v[0], v[1], v[5], v[4]);
  Quad(v[1], v[3], v[7], v[5]);
  Quad(v[3], v[2], v[6], v[7]);
  Quad(v[2], v[0], v[4], v[6]);
}

void TriangleMesh::Prism(const Eigen::Vector2d& centre, double radius_m, int n, double z0,
                         double z1) {
  const double R = radius_m * std::numbers::pi / (n * std::sin(std::numbers::pi / n));
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const Eigen::Vector2d p = centre + R * Eigen::Vector2d(std::cos(a), std::sin(a));
    Add({p.x(), p.y(), z0});
    Add({p.x(), p.y(), z1});
  }
  const std::uint32_t bottom = Add({centre.x(), centre.y(), z0});
  const std::uint32_t top = Add({centre.x(), centre.y(), z1});
  for (int i = 0; i < n; ++i) {
    const std::uint32_t a0 = first + 2 * i, a1 = a0 + 1;
    const std::uint32_t b0 = first + 2 * ((i + 1) % n), b1 = b0 + 1;
    Quad(a0, b0, b1, a1);
    triangles.push_back({bottom, b0, a0});
    triangles.push_back({top, a1, b1});
  }
}

void TriangleMesh::Ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& axes, int rings,
                             int segments) {
  const std::uint32_t south = Add(centre - Eigen::Vector3d(0, 0, axes.z()));
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int r = 1; r < rings; ++r) {
    const double phi = -std::numbers::pi / 2 + std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double theta = 2.0 * std::numbers::pi * s / segments;
      Add(centre + Eigen::Vector3d(axes.x() * std::cos(phi) * std::cos(theta),
                                   axes.y() * std::cos(phi) * std::sin(theta),
                                   axes.z() * std::sin(phi)));
    }
  }
  const std::uint32_t north = Add(centre + Eigen::Vector3d(0, 0, axes.z()));
  auto at = [&](int r, int s) {
    return first + static_cast<std::uint32_t>((r - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) {
    triangles.push_back({south, at(1, s + 1), at(1, s)});
    triangles.push_back({north, at(rings - 1, s), at(rings - 1, s + 1)});
    for (int r = 1; r < rings - 1; ++r) {
      Quad(at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
    }
  }
}

Eigen::Vector3d CrownCentre(const TreeConfig& t) {
  return {t.center_m.x(), t.center_m.y(), t.trunk_height_m + 0.5 * t.crown_height_m};
}

Eigen::Vector3d CrownAxes(const TreeConfig& t) {
  return {t.crown_radius_m, t.crown_radius_m, 0.5 * t.crown_height_m};
}

namespace {

TriangleMesh ReadMeshFile(const MeshConfig& m) {
  const aiScene* ai =
      aiImportFile(m.file.string().c_str(), aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (ai == nullptr) {
    throw InputError(m.file.string() + ": cannot read the mesh (" + aiGetErrorString() +
                     "); expected a PLY or OBJ triangle mesh");
  }
  TriangleMesh out;
  const Eigen::Isometry3d X_WM = m.pose.ToIsometry();
  for (unsigned k = 0; k < ai->mNumMeshes; ++k) {
    const aiMesh* mesh = ai->mMeshes[k];
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.Add(X_WM * (m.scale * Eigen::Vector3d(p.x, p.y, p.z)));
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the importer
      out.triangles.push_back(
          {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  aiReleaseImport(ai);
  if (out.triangles.empty()) {
    throw InputError(m.file.string() +
                     ": the mesh has no triangles; expected a PLY or OBJ triangle mesh");
  }
  return out;
}

}  // namespace

std::vector<StaticMeshPart> BuildStaticMeshParts(const SceneConfig& scene,
                                                 const StaticMeshDetail& detail) {
  std::vector<StaticMeshPart> parts;
  int id = 1;  // static element ids in the documented order (StaticIds)
  auto part = [&](const Material& m) -> TriangleMesh& {
    StaticMeshPart p;
    p.id = id;
    p.material = &m;
    parts.push_back(std::move(p));
    return parts.back().mesh;
  };
  {
    TriangleMesh& ground = part(scene.ground.material);
    const double h = detail.ground_half_m;
    ground.Quad(ground.Add({-h, -h, 0}), ground.Add({h, -h, 0}), ground.Add({h, h, 0}),
                ground.Add({-h, h, 0}));
    ++id;
  }
  for (const WallConfig& w : scene.walls) {
    const Eigen::Vector2d d = w.to_m - w.from_m;
    part(w.material)
        .Box(0.5 * (w.from_m + w.to_m), d.normalized(), 0.5 * d.norm(), 0.5 * w.thickness_m, 0.0,
             w.height_m);
    ++id;
  }
  for (const BoxConfig& b : scene.boxes) {
    const double yaw = b.yaw_deg * std::numbers::pi / 180.0;
    part(b.material)
        .Box(b.center_m, {std::cos(yaw), std::sin(yaw)}, 0.5 * b.size_m.x(), 0.5 * b.size_m.y(),
             b.elevation_m, b.elevation_m + b.size_m.z());
    ++id;
  }
  for (const PillarConfig& p : scene.pillars) {
    part(p.material).Prism(p.center_m, p.radius_m, detail.pillar_sides, 0.0, p.height_m);
    ++id;
  }
  for (const FenceConfig& f : scene.fences) {
    TriangleMesh& mesh = part(f.material);
    const Eigen::Vector2d d = f.to_m - f.from_m;
    const double length_m = d.norm();
    const Eigen::Vector2d u = d / length_m;
    // Bars centred on the segment, bar_spacing_m apart.
    const int bars = static_cast<int>(std::floor(length_m / f.bar_spacing_m)) + 1;
    const double first_m = 0.5 * (length_m - (bars - 1) * f.bar_spacing_m);
    const double bar_top_m = f.height_m - f.rail_height_m;
    for (int i = 0; i < bars; ++i) {
      mesh.Prism(f.from_m + (first_m + i * f.bar_spacing_m) * u, 0.5 * f.bar_diameter_m,
                 detail.fence_bar_sides, 0.0, bar_top_m);
    }
    if (f.rail_height_m > 0.0) {
      mesh.Box(0.5 * (f.from_m + f.to_m), u, 0.5 * length_m, 0.5 * f.bar_diameter_m, bar_top_m,
               f.height_m);
    }
    ++id;
  }
  for (const TreeConfig& t : scene.trees) {
    part(t.trunk_material)
        .Prism(t.center_m, t.trunk_radius_m, detail.trunk_sides, 0.0, t.trunk_height_m);
    part(t.crown_material)
        .Ellipsoid(CrownCentre(t), CrownAxes(t), detail.crown_rings, detail.crown_segments);
    parts.back().crown_of = &t;
    ++id;
  }
  for (const MeshConfig& m : scene.meshes) {
    part(m.material) = ReadMeshFile(m);
    ++id;
  }
  return parts;
}

}  // namespace footfall
