#include "sensors/sim/moving_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "base/check.h"

namespace footfall {

namespace {

// The slab test: does the ray enter the box within [tnear, tfar)?
bool RayMeetsBox(const Eigen::Vector3f& origin, const Eigen::Vector3f& inv_direction, float tnear,
                 float tfar, const Eigen::AlignedBox3f& box) {
  for (int i = 0; i < 3; ++i) {
    float a = (box.min()[i] - origin[i]) * inv_direction[i];
    float b = (box.max()[i] - origin[i]) * inv_direction[i];
    if (a > b) std::swap(a, b);
    // A NaN from 0 * inf (a ray in the box's plane) leaves the bounds as they are.
    if (a > tnear) tnear = a;
    if (b < tfar) tfar = b;
    if (tnear > tfar) return false;
  }
  return true;
}

// Moeller and Trumbore (1997), "Fast, minimum storage ray-triangle
// intersection", culling back faces: the distance along the ray to the
// counter-clockwise triangle abc facing it, or a negative value for none.
float RayTriangle(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                  const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                  Eigen::Vector3f* normal) {
  const Eigen::Vector3f e1 = b - a, e2 = c - a;
  const Eigen::Vector3f p = direction.cross(e2);
  // det = -direction . (e1 x e2): positive when the ray runs against the normal.
  const float det = e1.dot(p);
  if (det < 1e-12f) return -1.0f;
  const float inv = 1.0f / det;
  const Eigen::Vector3f s = origin - a;
  const float u = s.dot(p) * inv;
  if (u < 0.0f || u > 1.0f) return -1.0f;
  const Eigen::Vector3f q = s.cross(e1);
  const float v = direction.dot(q) * inv;
  if (v < 0.0f || u + v > 1.0f) return -1.0f;
  *normal = e1.cross(e2);
  return e2.dot(q) * inv;
}

}  // namespace

MovingMesh::Topology::Topology(std::span<const Triangle> triangles, int num_vertices_in)
    : num_vertices(num_vertices_in) {
  for (std::size_t first = 0; first < triangles.size(); first += kChunk) {
    const std::span<const Triangle> mine =
        triangles.subspan(first, std::min<std::size_t>(kChunk, triangles.size() - first));
    Chunk& chunk = chunks.emplace_back();
    for (const Triangle& t : mine) {
      for (std::uint32_t index : t) {
        FOOTFALL_CHECK(index < static_cast<std::uint32_t>(num_vertices));
        chunk.vertices.push_back(index);
      }
    }
    std::sort(chunk.vertices.begin(), chunk.vertices.end());
    chunk.vertices.erase(std::unique(chunk.vertices.begin(), chunk.vertices.end()),
                         chunk.vertices.end());
    for (const Triangle& t : mine) {
      std::array<std::uint8_t, 3>& local = chunk.triangles.emplace_back();
      for (int j = 0; j < 3; ++j) {
        local[j] = static_cast<std::uint8_t>(
            std::lower_bound(chunk.vertices.begin(), chunk.vertices.end(), t[j]) -
            chunk.vertices.begin());
      }
    }
  }
}

MovingMesh::MovingMesh(const Topology& topology, int num_steps, double t0_s, double t1_s)
    : topology_(&topology),
      num_vertices_(topology.num_vertices),
      num_steps_(num_steps),
      t0_s_(t0_s),
      t1_s_(t1_s),
      steps_per_s_((num_steps - 1) / (t1_s - t0_s)),
      vertices_(static_cast<std::size_t>(num_steps) * num_vertices_),
      present_(num_steps, 0),
      num_chunks_(static_cast<int>(topology.chunks.size())) {
  FOOTFALL_CHECK(num_steps >= 2 && t0_s < t1_s);
}

double MovingMesh::StepTime(int k) const {
  return k == num_steps_ - 1 ? t1_s_ : t0_s_ + (t1_s_ - t0_s_) * k / (num_steps_ - 1);
}

std::span<Eigen::Vector3f> MovingMesh::Step(int k) {
  return {vertices_.data() + static_cast<std::size_t>(k) * num_vertices_,
          static_cast<std::size_t>(num_vertices_)};
}

bool MovingMesh::AnyPresent() const {
  return std::any_of(present_.begin(), present_.end(), [](std::uint8_t p) { return p != 0; });
}

void MovingMesh::Finish(float z_low_m, float z_high_m) {
  FOOTFALL_CHECK(AnyPresent());
  for (int k = 0; k < num_steps_; ++k) {
    if (present_[k]) continue;
    int nearest = -1;
    for (int j = 0; j < num_steps_; ++j) {
      if (present_[j] && (nearest < 0 || std::abs(j - k) < std::abs(nearest - k))) nearest = j;
    }
    std::span<Eigen::Vector3f> from = Step(nearest);
    std::copy(from.begin(), from.end(), Step(k).begin());
  }
  boxes_.assign(static_cast<std::size_t>(num_steps_ - 1) * num_chunks_, Eigen::AlignedBox3f());
  chunk_bounds_.assign(num_chunks_, Eigen::AlignedBox3f());
  const auto box_at = [&](int k, const std::vector<std::uint32_t>& vertices) {
    const Eigen::Vector3f* v = vertices_.data() + static_cast<std::size_t>(k) * num_vertices_;
    Eigen::AlignedBox3f box;
    for (std::uint32_t index : vertices) box.extend(v[index]);
    return box;
  };
  for (int c = 0; c < num_chunks_; ++c) {
    const std::vector<std::uint32_t>& vertices = topology_->chunks[c].vertices;
    // The heights first (one coordinate): most chunks of a body lie wholly
    // above a horizontal scanner's plane.
    float low_m = std::numeric_limits<float>::infinity(), high_m = -low_m;
    for (int k = 0; k < num_steps_; ++k) {
      const Eigen::Vector3f* v = vertices_.data() + static_cast<std::size_t>(k) * num_vertices_;
      for (std::uint32_t index : vertices) {
        low_m = std::min(low_m, v[index].z());
        high_m = std::max(high_m, v[index].z());
      }
    }
    if (high_m < z_low_m || low_m > z_high_m) continue;
    // Per segment the union of the boxes at its two ends.
    Eigen::AlignedBox3f previous = box_at(0, vertices);
    for (int k = 0; k + 1 < num_steps_; ++k) {
      const Eigen::AlignedBox3f next = box_at(k + 1, vertices);
      Eigen::AlignedBox3f& box = boxes_[k * num_chunks_ + c];
      box = previous.merged(next);
      chunk_bounds_[c].extend(box);
      previous = next;
    }
  }
}

bool MovingMesh::IntersectChunk(int c, const Ray& ray, float tnear, float tfar, Hit* hit) const {
  if (ray.t_s < t0_s_ || ray.t_s > t1_s_) return false;
  const double f = (ray.t_s - t0_s_) * steps_per_s_;
  const int k = std::clamp(static_cast<int>(f), 0, num_steps_ - 2);
  if (!present_[k] || !present_[k + 1]) return false;
  if (!RayMeetsBox(ray.origin, ray.inv_direction, tnear, tfar, boxes_[k * num_chunks_ + c])) {
    return false;
  }
  // The chunk's vertices as posed at t_s, then its triangles.
  const float w = static_cast<float>(f - k);
  const Eigen::Vector3f* v0 = vertices_.data() + static_cast<std::size_t>(k) * num_vertices_;
  const Eigen::Vector3f* v1 = v0 + num_vertices_;
  const Topology::Chunk& chunk = topology_->chunks[c];
  std::array<Eigen::Vector3f, 3 * kChunk> posed;
  for (std::size_t i = 0; i < chunk.vertices.size(); ++i) {
    const std::uint32_t index = chunk.vertices[i];
    posed[i] = v0[index] + w * (v1[index] - v0[index]);
  }
  bool found = false;
  for (const auto& t : chunk.triangles) {
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();
    const float s =
        RayTriangle(ray.origin, ray.direction, posed[t[0]], posed[t[1]], posed[t[2]], &normal);
    if (s >= tnear && s < tfar) {
      tfar = s;
      hit->distance_m = s;
      hit->normal = normal;
      found = true;
    }
  }
  return found;
}

}  // namespace footfall
