#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sensors/sim/firing.h"
#include "sensors/sim/ray_coverage.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace footfall {

/// One ray to cast, world frame.
struct SceneRay {
  Eigen::Vector3d origin_W{0.0, 0.0, 0.0};
  Eigen::Vector3d direction_W{1.0, 0.0, 0.0};  ///< Unit.
  double t_s{0.0};             ///< Firing time: the world is seen as it is then.
  double max_distance_m{0.0};  ///< Nothing farther is reported.
  /// The ray's own random stream for foliage, FiringRng(foliage_key, index).
  std::uint64_t foliage_key{0};
  std::uint64_t index{0};
};

/// The first static surface a ray meets, before any foliage draw: the same
/// every time a static sensor fires in the same direction (StaticHitCache).
struct StaticFirstHit {  // 16 bytes, kept for every direction of a sensor
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  float distance_m;        ///< Along the ray, as Embree found it.
  std::uint32_t geometry;  ///< The static geometry met; kNone: nothing within reach.
  double cos_incidence;    ///< There, as TrueHit::cos_incidence.
};

/// The world as Embree sees it: the static scene (built once) and the people and
/// vehicles of one time window [t_begin_s, t_end_s] (rebuilt by Update), each
/// ray cast against the world as it is at the ray's own time.
///
/// Static scene. Every element of the SceneConfig becomes triangles
/// (BuildStaticMeshParts, sim/static_mesh.h, which builds the camera's too)
/// with its static element id as label and its material's reflectivity: the ground a
/// 4 km square at z = 0; walls and boxes as boxes; pillars, fence bars and tree
/// trunks as prisms whose polygons have the cylinder's mean width (so a beam
/// sees the configured diameter on average over directions); a fence's top rail
/// as a box; a tree's crown as an ellipsoid of foliage; meshes from their PLY or
/// OBJ file (read with Assimp) placed by their pose and scale.
///
/// Foliage. Entering a crown stops the ray with probability
/// 1 - foliage_transmittance, drawn from the ray's own stream; the return is on
/// the crown's surface where it entered. A ray that passes goes on through the
/// crown and out without a second draw, so the share of rays that cross a crown
/// is its transmittance.
///
/// Exact time. Update gives each person and vehicle of the window one
/// MovingMesh per visit: a time interval during which some ray may meet it
/// (RayCoverage: a spinning sensor looks at a person for a few milliseconds of
/// each turn); rays at other times pass it by. A visit is posed (the person's
/// articulated BodyMesh at World::PersonPoseAt, a vehicle's box) at K evenly
/// spaced times t_k from its first to its last time, K - 1 = ceil(duration /
/// max_step_s), and a ray meets the mesh interpolated linearly between the two
/// poses around its own time. Embree sees the visits as user primitives, one
/// per chunk of triangles (MovingMesh explains why), in a scene of their own:
/// a ray is cast against the static scene first, then against the visits up to
/// where it stopped. A chunk that lies wholly above or below every height the
/// rays of its visit can pass at (RayCoverage::Heights: for a horizontal LD-A,
/// all but the feet and ankles) is left out.
/// Where the motion is smooth the error against the exact pose at t
/// is at most a * step^2 / 8 for a surface accelerating at a (a swinging foot,
/// about 50 m/s^2: 0.04 mm at a 2.5 ms step); at the kinks of the body model (a
/// foot lifting or landing, a knee straightening) it is about the change of
/// velocity times step / 4 (measured up to 9 mm at 10 ms and 3.2 mm at 2.5 ms,
/// LaserSimulatorTest).
/// An object absent at some t_k (departing or arriving) is held there at its
/// nearest present pose and ignored by rays in steps where it is absent at
/// either end.
///
/// Threads. Update is not thread-safe and must not run during a Cast; Cast and
/// CastStatic may run concurrently (Embree: modify, commit, then trace).
///
/// The Embree device and scenes are owned here (one RAII owner); no Embree
/// header is visible to users. Not copyable.
class LaserScene {
 public:
  /// @throws InputError when a mesh file cannot be read.
  explicit LaserScene(const SceneConfig& scene);
  ~LaserScene();
  LaserScene(const LaserScene&) = delete;
  LaserScene& operator=(const LaserScene&) = delete;

  /// Poses the people and vehicles of [t_begin_s, t_end_s] for the rays that
  /// `coverage` describes (one per sensor; rays cast later must be among them).
  /// @pre t_begin_s < t_end_s; `world` can answer for that interval
  /// (advanced to t_end_s, nothing before t_begin_s forgotten); max_step_s > 0.
  void Update(const World& world, double t_begin_s, double t_end_s, double max_step_s,
              const std::vector<RayCoverage>& coverage);

  /// The nearest surface along `ray` at the ray's time, with its label.
  /// @pre Update was called and ray.t_s lies in its window.
  TrueHit Cast(const SceneRay& ray) const;

  /// Rays cast together by CastPacket: Embree's widest packet.
  static constexpr int kPacket = 16;
  /// Cast of each of `rays`, their first casts against the static scene made
  /// as one Embree packet (rtcIntersect16), and their casts against the
  /// moving bodies as another: coherent rays, such as one HDL-64E laser's
  /// firings over consecutive columns, traverse the static scene so about 2.8
  /// times as fast as one by one (40 M against 14 M rays/s on one core,
  /// lasers_bench), and share their way through the bodies' chunks. The same
  /// surfaces, labels and foliage draws as Cast, the distances to the rounding
  /// of Embree's packet kernels, whatever the other rays of the packet
  /// (LaserSceneTest); callers form packets the same way whatever their
  /// thread count, so that outputs stay byte-identical.
  /// @pre rays.size() == hits.size() <= kPacket; as Cast.
  void CastPacket(std::span<const SceneRay> rays, std::span<TrueHit> hits) const;
  /// CastPacket in two halves. The first: each ray's first static surface
  /// (one rtcIntersect16), each lane's answer whatever the other lanes.
  /// @pre rays.size() == first.size() <= kPacket.
  void CastStaticFirst(std::span<const SceneRay> rays, std::span<StaticFirstHit> first) const;
  /// The second: from the rays' first static surfaces through the foliage
  /// they pass, then the visits as one packet. CastPacket(rays, hits) is
  /// CastStaticFirst(rays, first) then this.
  /// @pre rays.size() == first.size() == hits.size() <= kPacket; as Cast.
  void CastFrom(std::span<const SceneRay> rays, std::span<const StaticFirstHit> first,
                std::span<TrueHit> hits) const;
  /// The distance to the nearest static triangle (infinity if none), with
  /// nothing else done: plain Embree casting, the baseline of the benchmarks.
  double CastStatic(const SceneRay& ray) const;
  /// CastStatic of each of `rays` as one packet (rtcIntersect16), nothing else.
  /// @pre rays.size() == distances_m.size() <= kPacket.
  void CastStaticPacket(std::span<const SceneRay> rays, std::span<double> distances_m) const;

  int num_static_triangles() const;
  /// People and vehicles in the current window.
  int num_dynamic_objects() const;
  /// Their visits in the current window, and the poses of all visits.
  int num_visits() const;
  int num_poses() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall
