#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace footfall {

/// A triangle mesh of fixed topology in motion over [t0_s, t1_s]: posed at
/// num_steps evenly spaced times t_k, each vertex moving linearly from one
/// pose to the next (what Embree's linear motion blur does), intersected with a
/// ray at the ray's own time.
///
/// Why not Embree's own motion-blur triangles: a person is met by a spinning
/// sensor's rays for a few milliseconds of each turn, so the scene changes its
/// bodies every window, and Embree's motion-blur BVH build costs about 0.4 ms
/// per 828-triangle body (measured, docs/benchmarks.md), far more than the
/// rays that meet it. Here the mesh is cut into chunks of kChunk consecutive
/// triangles (a body's triangles go round its limbs ring by ring, so a chunk
/// is a small patch), each with one box per time segment that holds the chunk
/// at both ends of the segment and so, moving linearly, in between. The scene
/// gives Embree one user primitive per chunk, bounded by the union of its
/// boxes (a cheap BVH build over boxes); a ray that reaches a chunk tests its
/// segment's box, then the chunk's triangles as posed at the ray's time.
/// Building costs one pass over the vertices.
///
/// Steps may be marked absent (the object not yet there, or gone): a ray in a
/// segment with an absent end meets nothing.
///
/// Rays meet front faces only (back-face culling halves the triangle tests):
/// the mesh must be made of closed surfaces with outward, counter-clockwise
/// triangles, as bodies and vehicle boxes are, and rays must start outside
/// them. The nearest hit of such a ray is where it enters some surface, a front
/// face, so culling changes no answer.
class MovingMesh {
 public:
  static constexpr int kChunk = 8;
  using Triangle = std::array<std::uint32_t, 3>;

  /// What every pose of one object shares: its triangles, cut into chunks, and
  /// the vertices each chunk uses.
  struct Topology {
    /// @pre every index < num_vertices.
    Topology(std::span<const Triangle> triangles, int num_vertices);
    int num_vertices;
    struct Chunk {
      std::vector<std::uint32_t> vertices;  ///< Mesh vertex indices, ascending.
      /// Corners as positions in `vertices`.
      std::vector<std::array<std::uint8_t, 3>> triangles;
    };
    std::vector<Chunk> chunks;
  };

  /// @pre num_steps >= 2, t0_s < t1_s; `topology` outlives the mesh.
  MovingMesh(const Topology& topology, int num_steps, double t0_s, double t1_s);

  double t0_s() const { return t0_s_; }
  double t1_s() const { return t1_s_; }
  int num_steps() const { return num_steps_; }
  /// Time of step k.
  double StepTime(int k) const;
  /// The vertices of step k, to fill (world frame).
  std::span<Eigen::Vector3f> Step(int k);
  void SetPresent(int k, bool present) { present_[k] = present; }
  bool present(int k) const { return present_[k]; }
  bool AnyPresent() const;

  /// Fills absent steps with the nearest present pose and builds the boxes of
  /// the chunks that reach into the heights [z_low_m, z_high_m] at some step
  /// (where rays can meet the mesh, RayCoverage::Heights); the others get an
  /// empty ChunkBounds and must not be intersected.
  /// @pre AnyPresent(); every present step filled.
  void Finish(float z_low_m = -std::numeric_limits<float>::infinity(),
              float z_high_m = std::numeric_limits<float>::infinity());
  int num_chunks() const { return num_chunks_; }
  /// Holds chunk c over the whole motion (empty if Finish left it out).
  /// @pre Finish() was called.
  const Eigen::AlignedBox3f& ChunkBounds(int c) const { return chunk_bounds_[c]; }

  struct Hit {
    float distance_m{0.0f};
    Eigen::Vector3f normal{0.0f, 0.0f, 1.0f};  ///< Unnormalised geometric normal.
  };
  /// A ray with what every chunk test needs of it, computed once.
  struct Ray {
    Ray() = default;
    Ray(const Eigen::Vector3f& origin_in, const Eigen::Vector3f& direction_in, double t_s_in)
        : origin(origin_in), direction(direction_in), inv_direction(direction_in.cwiseInverse()),
          t_s(t_s_in) {}
    Eigen::Vector3f origin{Eigen::Vector3f::Zero()};
    Eigen::Vector3f direction{Eigen::Vector3f::UnitX()};
    Eigen::Vector3f inv_direction{Eigen::Vector3f::UnitX()};
    double t_s{0.0};  ///< Firing time.
  };
  /// The nearest front-facing point of chunk c as posed at ray.t_s along
  /// origin + s * direction with tnear <= s < tfar, if any.
  /// @pre Finish() was called.
  bool IntersectChunk(int c, const Ray& ray, float tnear, float tfar, Hit* hit) const;

 private:
  const Topology* topology_;
  int num_vertices_;
  int num_steps_;
  double t0_s_;
  double t1_s_;
  double steps_per_s_;  // (num_steps - 1) / (t1 - t0)
  std::vector<Eigen::Vector3f> vertices_;  // num_steps * num_vertices
  std::vector<std::uint8_t> present_;
  int num_chunks_;
  std::vector<Eigen::AlignedBox3f> boxes_;  // (num_steps - 1) * num_chunks, by segment
  std::vector<Eigen::AlignedBox3f> chunk_bounds_;
};

}  // namespace footfall
