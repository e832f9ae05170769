#include "sensors/sim/laser_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include "base/check.h"
#include "base/input_error.h"
#include "sensors/sim/moving_mesh.h"
#include "sensors/sim/ray_coverage.h"
#include "sim/static_mesh.h"

namespace footfall {

namespace {

// Embree reports misuse (our bug, never bad input) through this callback.
void OnEmbreeError(void* /*user*/, RTCError code, const char* message) {
  std::fprintf(stderr, "footfall bug: Embree error %d: %s\n", static_cast<int>(code),
               message ? message : "");
  std::abort();
}

struct StaticInfo {
  HitLabel label;
  double reflectivity{0.0};
  bool foliage{false};
  double transmittance{0.0};
  Eigen::Vector3d crown_centre{0.0, 0.0, 0.0};
  Eigen::Vector3d crown_inv_axes2{0.0, 0.0, 0.0};  // 1 / semi-axis^2
};

// One person or vehicle as the rays of one visit see it: its mesh in motion
// over the visit's time interval.
struct Visit {
  int id{0};
  AgentClass cls{AgentClass::kPerson};
  HitLabel label;
  double reflectivity{0.0};
  // Where rays may meet it (RayCoverage::Heights): chunks wholly above or
  // below are left out of the scene.
  float z_low_m{0.0f};
  float z_high_m{0.0f};
  MovingMesh mesh;
};

// Reflectivity of people (chosen: clothing at 905 nm is typically 0.2-0.6,
// Wojtanowski et al. 2014, "Comparison of 905 nm and 1550 nm semiconductor laser
// rangefinders' performance deterioration due to adverse environmental
// conditions", Opto-Electron. Rev. 22:183) and of vehicles (painted metal).
constexpr double kPersonReflectivity = 0.4;
constexpr double kVehicleReflectivity = 0.6;

// Widening of each visit beyond its first and last ray.
constexpr double kVisitMarginS = 1e-6;
// Spacing of the states that bound where each object is during a window.
constexpr double kExtentSampleS = 0.025;
// Widening of the heights rays may meet an object at, for the rounding of
// rays and meshes to float.
constexpr double kHeightMarginM = 1e-3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Rounded outwards to float (infinities stay).
float NextDown(double x) {
  const auto f = static_cast<float>(x);
  return f <= x ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}
float NextUp(double x) {
  const auto f = static_cast<float>(x);
  return f >= x ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

void VehicleBox(const AgentState& s, std::span<Eigen::Vector3f> out) {
  const Eigen::Vector2d u(std::cos(s.heading_rad), std::sin(s.heading_rad));
  TriangleMesh box;
  box.Box(s.p_W, u, 0.5 * s.box_size_m.x(), 0.5 * s.box_size_m.y(), 0.0, s.box_size_m.z());
  std::copy(box.vertices.begin(), box.vertices.end(), out.begin());
}

// Embree's intersect context with the rays as the visits need them, their
// exact times among it (the context may be extended so, Embree's
// rtcInitIntersectContext documentation): lane i of a packet is rays[i].
struct CastContext {
  RTCIntersectContext embree;
  const MovingMesh::Ray* rays;
};

// A ray that passes foliage starts again just behind where it entered; each
// pass moves at least 0.1 mm, so a bounded number of static casts suffices.
constexpr int kMaxStaticCasts = 64;

RTCRayHit NewRayHit(const SceneRay& ray, float time) {
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(ray.origin_W.x());
  rh.ray.org_y = static_cast<float>(ray.origin_W.y());
  rh.ray.org_z = static_cast<float>(ray.origin_W.z());
  rh.ray.dir_x = static_cast<float>(ray.direction_W.x());
  rh.ray.dir_y = static_cast<float>(ray.direction_W.y());
  rh.ray.dir_z = static_cast<float>(ray.direction_W.z());
  rh.ray.time = time;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(ray.max_distance_m);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

static_assert(StaticFirstHit::kNone == RTC_INVALID_GEOMETRY_ID);
// |cos| of the angle between a beam and the surface it meets.
double CosIncidence(const Eigen::Vector3d& normal, const Eigen::Vector3d& direction) {
  return std::abs(normal.normalized().dot(direction));
}

StaticFirstHit FirstHitOf(const RTCRayHit& rh, const Eigen::Vector3d& direction_W) {
  const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  return {.distance_m = rh.ray.tfar,
          .geometry = rh.hit.geomID,
          .cos_incidence =
              hit ? CosIncidence({rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, direction_W) : 0.0};
}

const MovingMesh::Topology& BoxTopology() {
  static const MovingMesh::Topology topology = [] {
    TriangleMesh box;
    box.Box({0, 0}, {1, 0}, 1, 1, 0, 1);
    return MovingMesh::Topology(box.triangles, 8);
  }();
  return topology;
}

}  // namespace

struct LaserScene::Impl {
  RTCDevice device{nullptr};
  RTCScene static_scene{nullptr};
  RTCScene dynamic_scene{nullptr};
  std::vector<StaticInfo> static_info;  // by static geometry id
  int static_triangles{0};
  RTCGeometry visit_geometry{nullptr};  // one user primitive per chunk of a visit
  std::vector<Visit> visits;
  struct Chunk {
    std::uint32_t visit;
    std::uint32_t chunk;
  };
  std::vector<Chunk> chunks;  // by primitive id
  // The union of the visits' time intervals, sorted and disjoint: a ray fired
  // outside all of them meets no visit and skips the dynamic scene.
  std::vector<TimeInterval> visit_times;
  // Each person's mesh topology, kept while the person is in the scene.
  std::map<int, std::unique_ptr<MovingMesh::Topology>> topologies;
  int num_objects{0};         // people and vehicles in the window
  int num_poses{0};           // poses of the window, all visits
  double t_begin_s{0.0};
  double t_end_s{0.0};

  ~Impl() {
    if (visit_geometry) rtcReleaseGeometry(visit_geometry);
    if (dynamic_scene) rtcReleaseScene(dynamic_scene);
    if (static_scene) rtcReleaseScene(static_scene);
    if (device) rtcReleaseDevice(device);
  }

  void AddStatic(const TriangleMesh& soup, const StaticInfo& info) {
    if (soup.triangles.empty()) return;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), soup.vertices.size()));
    for (std::size_t i = 0; i < soup.vertices.size(); ++i) {
      for (int j = 0; j < 3; ++j) v[3 * i + j] = soup.vertices[i][j];
    }
    auto* t = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(std::uint32_t), soup.triangles.size()));
    for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
      for (int j = 0; j < 3; ++j) t[3 * i + j] = soup.triangles[i][j];
    }
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(static_scene, g);
    rtcReleaseGeometry(g);
    FOOTFALL_CHECK(id == static_info.size());
    static_info.push_back(info);
    static_triangles += static_cast<int>(soup.triangles.size());
  }

  // Poses visit `v` at each of its steps (called concurrently for different
  // visits).
  static void Pose(const World& world, Visit& v) {
    for (int k = 0; k < v.mesh.num_steps(); ++k) {
      const double t_s = v.mesh.StepTime(k);
      v.mesh.SetPresent(k, world.PresentAt(v.id, t_s));
      if (!v.mesh.present(k)) continue;
      const std::span<Eigen::Vector3f> out = v.mesh.Step(k);
      if (v.cls == AgentClass::kVehicle) {
        VehicleBox(*world.AgentAt(v.id, t_s), out);
      } else {
        world.mesh(v.id).Pose(world.PersonPoseAt(v.id, t_s), out);
      }
    }
    if (v.mesh.AnyPresent()) v.mesh.Finish(v.z_low_m, v.z_high_m);
  }

  // Embree's side of the visits: a user geometry whose primitive i is visit i.
  static void VisitBounds(const RTCBoundsFunctionArguments* args) {
    const Impl& s = *static_cast<const Impl*>(args->geometryUserPtr);
    const Chunk& c = s.chunks[args->primID];
    const Eigen::AlignedBox3f& b = s.visits[c.visit].mesh.ChunkBounds(c.chunk);
    *args->bounds_o = {b.min().x(), b.min().y(), b.min().z(), 0.0f,
                       b.max().x(), b.max().y(), b.max().z(), 0.0f};
  }
  static void VisitIntersect(const RTCIntersectFunctionNArguments* args) {
    const Impl& s = *static_cast<const Impl*>(args->geometryUserPtr);
    const MovingMesh::Ray* rays = reinterpret_cast<const CastContext*>(args->context)->rays;
    const Chunk& c = s.chunks[args->primID];
    const unsigned n = args->N;
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
    for (unsigned i = 0; i < n; ++i) {
      if (!args->valid[i]) continue;
      MovingMesh::Hit h;
      if (!s.visits[c.visit].mesh.IntersectChunk(c.chunk, rays[i], RTCRayN_tnear(ray, n, i),
                                                  RTCRayN_tfar(ray, n, i), &h)) {
        continue;
      }
      RTCRayN_tfar(ray, n, i) = h.distance_m;
      RTCHitN_Ng_x(hit, n, i) = h.normal.x();
      RTCHitN_Ng_y(hit, n, i) = h.normal.y();
      RTCHitN_Ng_z(hit, n, i) = h.normal.z();
      RTCHitN_u(hit, n, i) = 0.0f;
      RTCHitN_v(hit, n, i) = 0.0f;
      RTCHitN_primID(hit, n, i) = args->primID;
      RTCHitN_geomID(hit, n, i) = args->geomID;
    }
  }

  // Goes on from `first`, the ray's first cast against the static scene,
  // through the foliage it passes to where it stops.
  TrueHit StaticHit(const SceneRay& ray, StaticFirstHit first) const {
    TrueHit hit;
    // Most rays stop at their first surface: the foliage's stream and a
    // context for casting on are made only for those that do not.
    std::optional<FiringRng> foliage_rng;
    for (int cast = 1; first.geometry != StaticFirstHit::kNone; ++cast) {
      const double distance_m = first.distance_m;
      const StaticInfo& info = static_info[first.geometry];
      bool stop = true;
      if (info.foliage) {
        // Entering when the ray runs against the ellipsoid's outward gradient.
        const Eigen::Vector3d p = ray.origin_W + distance_m * ray.direction_W;
        const Eigen::Vector3d gradient =
            (p - info.crown_centre).cwiseProduct(info.crown_inv_axes2);
        const bool entering = gradient.dot(ray.direction_W) < 0.0;
        if (entering && !foliage_rng) foliage_rng.emplace(ray.foliage_key, ray.index);
        stop = entering && foliage_rng->Uniform() >= info.transmittance;
      }
      if (stop) {
        hit.hit = true;
        hit.distance_m = distance_m;
        hit.cos_incidence = first.cos_incidence;
        hit.label = info.label;
        hit.reflectivity = info.reflectivity;
        break;
      }
      if (cast == kMaxStaticCasts) break;
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      RTCRayHit rh = NewRayHit(ray, 0.0f);
      rh.ray.tnear = static_cast<float>(distance_m + 1e-4);
      rtcIntersect1(static_scene, &context, &rh);
      first = FirstHitOf(rh, ray.direction_W);
    }
    return hit;
  }

  // Embree's time of a ray: a fraction of the window (STYLE.md, 4: convert at
  // the boundary); the visits read the exact time from the context.
  float EmbreeTime(double t_s) const {
    return static_cast<float>(std::clamp((t_s - t_begin_s) / (t_end_s - t_begin_s), 0.0, 1.0));
  }

  bool DuringAVisit(double t_s) const {
    const auto after = std::upper_bound(
        visit_times.begin(), visit_times.end(), t_s,
        [](double t, const TimeInterval& interval) { return t < interval.first; });
    return after != visit_times.begin() && t_s <= std::prev(after)->second;
  }

  // `hit` (the static answer) becomes the nearest visit in front of it, if
  // any, one ray alone.
  void CastVisits(const SceneRay& ray, TrueHit* hit) const;
  // A visit met at the end of `rh` (if any) as the answer for `ray`.
  void TakeVisitHit(const SceneRay& ray, const RTCRayHit& rh, TrueHit* hit) const;
};

LaserScene::LaserScene(const SceneConfig& scene) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.device = rtcNewDevice(nullptr);
  FOOTFALL_CHECK(s.device != nullptr);
  rtcSetDeviceErrorFunction(s.device, OnEmbreeError, nullptr);
  s.static_scene = rtcNewScene(s.device);
  rtcSetSceneBuildQuality(s.static_scene, RTC_BUILD_QUALITY_HIGH);

  // Finer than the camera's (render/scene_mesh.cc): a 48-gon pillar strays
  // from its circle by 0.2% of the radius, below a beam's range noise at any
  // range it is seen at; the ground reaches past every sensor's range.
  const StaticMeshDetail detail{.ground_half_m = 2000.0,
                                .pillar_sides = 48,
                                .fence_bar_sides = 12,
                                .trunk_sides = 16,
                                .crown_rings = 16,
                                .crown_segments = 32};
  for (const StaticMeshPart& part : BuildStaticMeshParts(scene, detail)) {
    StaticInfo i;
    i.label = {HitKind::kStatic, part.id};
    i.reflectivity = part.material->reflectivity;
    if (part.crown_of != nullptr) {
      const Eigen::Vector3d axes = CrownAxes(*part.crown_of);
      i.foliage = true;
      i.transmittance = part.crown_of->foliage_transmittance;
      i.crown_centre = CrownCentre(*part.crown_of);
      i.crown_inv_axes2 = axes.cwiseProduct(axes).cwiseInverse();
    }
    s.AddStatic(part.mesh, i);
  }
  rtcCommitScene(s.static_scene);

  s.dynamic_scene = rtcNewScene(s.device);
  // Rebuilt every window over thousands of chunk boxes, with the fast (Morton)
  // builder. The SAH builder (medium) makes a tighter tree, 2.6 chunk tests per
  // ray instead of 7.4 with 200 persons around an HDL-64E, but its build costs
  // what that saves there and makes an LD-A's windows a quarter slower
  // (lasers_bench, measured).
  rtcSetSceneFlags(s.dynamic_scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(s.dynamic_scene, RTC_BUILD_QUALITY_LOW);
  s.visit_geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(s.visit_geometry, 0);
  rtcSetGeometryUserData(s.visit_geometry, &s);
  rtcSetGeometryBoundsFunction(s.visit_geometry, Impl::VisitBounds, nullptr);
  rtcSetGeometryIntersectFunction(s.visit_geometry, Impl::VisitIntersect);
  rtcCommitGeometry(s.visit_geometry);
  rtcAttachGeometry(s.dynamic_scene, s.visit_geometry);
  rtcCommitScene(s.dynamic_scene);
}

LaserScene::~LaserScene() = default;

void LaserScene::Update(const World& world, double t_begin_s, double t_end_s,
                        double max_step_s, const std::vector<RayCoverage>& coverage) {
  FOOTFALL_CHECK(t_begin_s < t_end_s && max_step_s > 0.0);
  Impl& s = *impl_;
  s.t_begin_s = t_begin_s;
  s.t_end_s = t_end_s;
  const double window_s = t_end_s - t_begin_s;

  // Who is in the window and where: the disc that holds each object's
  // horizontal extent over the window, from states kExtentSampleS apart (the
  // object moves at most its speed times that between two of them; nobody
  // comes and goes within one window, so the samples see everyone present).
  struct Extent {
    AgentClass cls{AgentClass::kPerson};
    Eigen::AlignedBox2d centres;
    double reach_m{0.0};
    double speed_mps{0.0};
  };
  std::map<int, Extent> extents;
  const int samples =
      std::max(2, static_cast<int>(std::ceil(window_s / kExtentSampleS - 1e-9)) + 1);
  const double sample_s = window_s / (samples - 1);
  for (int k = 0; k < samples; ++k) {
    const double t_s = k == samples - 1 ? t_end_s : t_begin_s + sample_s * k;
    for (const AgentState& a : world.StateAt(t_s)) {
      Extent& e = extents[a.id];
      e.cls = a.cls;
      e.centres.extend(a.p_W);
      e.speed_mps = std::max(e.speed_mps, a.v_W.norm());
      e.reach_m = a.cls == AgentClass::kPerson
                      ? BodyMesh::kMaxReachM
                      : 0.5 * std::hypot(a.box_size_m.x(), a.box_size_m.y());
    }
  }

  // Visits: the times some ray may meet each object.
  std::vector<Visit> visits;
  std::vector<TimeInterval> intervals;
  for (const auto& [id, e] : extents) {
    const double radius_m =
        e.reach_m + 0.5 * e.centres.diagonal().norm() + e.speed_mps * sample_s;
    intervals.clear();
    double z_low_m = kInfinity, z_high_m = -kInfinity;
    for (const RayCoverage& c : coverage) {
      c.Intervals(e.centres.center(), radius_m, &intervals);
      const auto [low_m, high_m] = c.Heights(e.centres.center(), radius_m);
      z_low_m = std::min(z_low_m, low_m);
      z_high_m = std::max(z_high_m, high_m);
    }
    // Visits closer than one step apart cost less as one.
    MergeIntervals(&intervals, max_step_s);
    const bool person = e.cls == AgentClass::kPerson;
    if (person && !s.topologies.contains(id)) {
      const BodyMesh& mesh = world.mesh(id);
      s.topologies[id] =
          std::make_unique<MovingMesh::Topology>(mesh.triangles(), mesh.num_vertices());
    }
    const MovingMesh::Topology& topology = person ? *s.topologies[id] : BoxTopology();
    for (const auto& [first_s, last_s] : intervals) {
      // A little wider than the rays' times, so that the first and last ray
      // lie inside whatever the rounding of Embree's float ray time.
      const double t0_s = std::max(t_begin_s, first_s - kVisitMarginS);
      const double t1_s = std::min(t_end_s, last_s + kVisitMarginS);
      const int steps = std::max(2, static_cast<int>(std::ceil((t1_s - t0_s) / max_step_s - 1e-9)) + 1);
      visits.push_back({.id = id,
                        .cls = e.cls,
                        .label = {person ? HitKind::kPerson : HitKind::kVehicle, id},
                        .reflectivity = person ? kPersonReflectivity : kVehicleReflectivity,
                        .z_low_m = NextDown(z_low_m - kHeightMarginM),
                        .z_high_m = NextUp(z_high_m + kHeightMarginM),
                        .mesh = MovingMesh(topology, steps, t0_s, t1_s)});
    }
  }
  // BodyMesh::Pose and World's const queries may run concurrently.
  tbb::parallel_for(std::size_t{0}, visits.size(),
                    [&](std::size_t i) { Impl::Pose(world, visits[i]); });
  s.visits.clear();
  s.chunks.clear();
  s.visit_times.clear();
  s.num_poses = 0;
  for (Visit& v : visits) {
    if (!v.mesh.AnyPresent()) continue;
    s.num_poses += v.mesh.num_steps();
    const auto visit = static_cast<std::uint32_t>(s.visits.size());
    for (int c = 0; c < v.mesh.num_chunks(); ++c) {
      if (v.mesh.ChunkBounds(c).isEmpty()) continue;  // out of the rays' heights
      s.chunks.push_back({visit, static_cast<std::uint32_t>(c)});
    }
    // MovingMesh meets rays of [t0_s, t1_s] only.
    s.visit_times.emplace_back(v.mesh.t0_s(), v.mesh.t1_s());
    s.visits.push_back(std::move(v));
  }
  MergeIntervals(&s.visit_times, 0.0);
  s.num_objects = static_cast<int>(extents.size());
  std::erase_if(s.topologies, [&](const auto& t) { return !extents.contains(t.first); });
  rtcSetGeometryUserPrimitiveCount(s.visit_geometry, static_cast<unsigned>(s.chunks.size()));
  rtcCommitGeometry(s.visit_geometry);
  rtcCommitScene(s.dynamic_scene);
}

namespace {

// Lane i of a packet, as NewRayHit would make it of the same ray.
void SetLane(RTCRayHit16& p, int i, const RTCRayHit& rh) {
  p.ray.org_x[i] = rh.ray.org_x;
  p.ray.org_y[i] = rh.ray.org_y;
  p.ray.org_z[i] = rh.ray.org_z;
  p.ray.dir_x[i] = rh.ray.dir_x;
  p.ray.dir_y[i] = rh.ray.dir_y;
  p.ray.dir_z[i] = rh.ray.dir_z;
  p.ray.time[i] = rh.ray.time;
  p.ray.mask[i] = rh.ray.mask;
  p.ray.id[i] = rh.ray.id;
  p.ray.flags[i] = rh.ray.flags;
  p.ray.tnear[i] = rh.ray.tnear;
  p.ray.tfar[i] = rh.ray.tfar;
  p.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  p.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

// Lane i of a packet, ray and hit, as rtcIntersect1 would have left it.
RTCRayHit Lane(const RTCRayHit16& p, int i) {
  RTCRayHit rh;
  rh.ray.org_x = p.ray.org_x[i];
  rh.ray.org_y = p.ray.org_y[i];
  rh.ray.org_z = p.ray.org_z[i];
  rh.ray.dir_x = p.ray.dir_x[i];
  rh.ray.dir_y = p.ray.dir_y[i];
  rh.ray.dir_z = p.ray.dir_z[i];
  rh.ray.time = p.ray.time[i];
  rh.ray.mask = p.ray.mask[i];
  rh.ray.id = p.ray.id[i];
  rh.ray.flags = p.ray.flags[i];
  rh.ray.tnear = p.ray.tnear[i];
  rh.ray.tfar = p.ray.tfar[i];
  rh.hit.geomID = p.hit.geomID[i];
  rh.hit.primID = p.hit.primID[i];
  rh.hit.instID[0] = p.hit.instID[0][i];
  rh.hit.Ng_x = p.hit.Ng_x[i];
  rh.hit.Ng_y = p.hit.Ng_y[i];
  rh.hit.Ng_z = p.hit.Ng_z[i];
  rh.hit.u = p.hit.u[i];
  rh.hit.v = p.hit.v[i];
  return rh;
}

// The rays' casts against the static scene as one packet, into `packet`.
void CastStaticLanes(RTCScene scene, std::span<const SceneRay> rays, RTCRayHit16* packet) {
  alignas(64) std::array<int, LaserScene::kPacket> valid{};
  for (std::size_t i = 0; i < rays.size(); ++i) {
    valid[i] = -1;
    SetLane(*packet, static_cast<int>(i), NewRayHit(rays[i], 0.0f));
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid.data(), scene, &context, packet);
}

MovingMesh::Ray VisitRay(const RTCRayHit& rh, double t_s) {
  return MovingMesh::Ray({rh.ray.org_x, rh.ray.org_y, rh.ray.org_z},
                         {rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z}, t_s);
}

// The ray's cast against the visits: up to the static answer, at its own time.
RTCRayHit VisitRayHit(const SceneRay& ray, float embree_time, const TrueHit& hit) {
  RTCRayHit rh = NewRayHit(ray, embree_time);
  if (hit.hit) rh.ray.tfar = static_cast<float>(hit.distance_m);
  return rh;
}

}  // namespace

void LaserScene::Impl::CastVisits(const SceneRay& ray, TrueHit* hit) const {
  RTCRayHit rh = VisitRayHit(ray, EmbreeTime(ray.t_s), *hit);
  const MovingMesh::Ray visit_ray = VisitRay(rh, ray.t_s);
  CastContext context{.embree = {}, .rays = &visit_ray};
  rtcInitIntersectContext(&context.embree);
  rtcIntersect1(dynamic_scene, &context.embree, &rh);
  TakeVisitHit(ray, rh, hit);
}

void LaserScene::Impl::TakeVisitHit(const SceneRay& ray, const RTCRayHit& rh,
                                    TrueHit* hit) const {
  // Absent objects were passed by inside VisitIntersect.
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
  const Visit& v = visits[chunks[rh.hit.primID].visit];
  hit->hit = true;
  hit->distance_m = rh.ray.tfar;
  hit->cos_incidence = CosIncidence({rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, ray.direction_W);
  hit->label = v.label;
  hit->reflectivity = v.reflectivity;
}

// The static scene first, foliage passes and all, then the visits up to where
// the ray stopped: the two are separate Embree scenes, since most rays meet no
// person and a ray that does needs the static answer only as its reach. The
// result is the one a single scene would give: a body in front of a crown wins
// whatever the foliage draw there, and each crown the ray reaches takes one
// draw from the ray's stream in order either way.
TrueHit LaserScene::Cast(const SceneRay& ray) const {
  const Impl& s = *impl_;
  RTCIntersectContext static_context;
  rtcInitIntersectContext(&static_context);
  RTCRayHit rh = NewRayHit(ray, 0.0f);
  rtcIntersect1(s.static_scene, &static_context, &rh);
  TrueHit hit = s.StaticHit(ray, FirstHitOf(rh, ray.direction_W));
  if (s.DuringAVisit(ray.t_s)) s.CastVisits(ray, &hit);
  return hit;
}

// Cast of each ray: the first static cast of all of them together as one
// packet, foliage passes (few rays reach a crown) one by one, then the visits
// of those fired during one as another packet.
void LaserScene::CastPacket(std::span<const SceneRay> rays, std::span<TrueHit> hits) const {
  std::array<StaticFirstHit, kPacket> first;
  CastStaticFirst(rays, std::span(first.data(), rays.size()));
  CastFrom(rays, std::span(first.data(), rays.size()), hits);
}

void LaserScene::CastStaticFirst(std::span<const SceneRay> rays,
                                 std::span<StaticFirstHit> first) const {
  FOOTFALL_CHECK(rays.size() == first.size() && rays.size() <= kPacket);
  alignas(64) RTCRayHit16 packet;
  CastStaticLanes(impl_->static_scene, rays, &packet);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    first[i] = FirstHitOf(Lane(packet, static_cast<int>(i)), rays[i].direction_W);
  }
}

void LaserScene::CastFrom(std::span<const SceneRay> rays, std::span<const StaticFirstHit> first,
                          std::span<TrueHit> hits) const {
  FOOTFALL_CHECK(rays.size() == first.size() && rays.size() == hits.size() &&
                 rays.size() <= kPacket);
  const Impl& s = *impl_;
  for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = s.StaticHit(rays[i], first[i]);
  alignas(64) RTCRayHit16 packet;
  alignas(64) std::array<int, kPacket> valid{};
  std::array<MovingMesh::Ray, kPacket> visit_rays;
  bool any = false;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!s.DuringAVisit(rays[i].t_s)) continue;
    const RTCRayHit rh = VisitRayHit(rays[i], s.EmbreeTime(rays[i].t_s), hits[i]);
    SetLane(packet, static_cast<int>(i), rh);
    visit_rays[i] = VisitRay(rh, rays[i].t_s);
    valid[i] = -1;
    any = true;
  }
  if (!any) return;
  CastContext context{.embree = {}, .rays = visit_rays.data()};
  rtcInitIntersectContext(&context.embree);
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid.data(), s.dynamic_scene, &context.embree, &packet);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (valid[i]) s.TakeVisitHit(rays[i], Lane(packet, static_cast<int>(i)), &hits[i]);
  }
}

double LaserScene::CastStatic(const SceneRay& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = NewRayHit(ray, 0.0f);
  rtcIntersect1(impl_->static_scene, &context, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<double>::infinity()
                                                  : rh.ray.tfar;
}

void LaserScene::CastStaticPacket(std::span<const SceneRay> rays,
                                  std::span<double> distances_m) const {
  FOOTFALL_CHECK(rays.size() == distances_m.size() && rays.size() <= kPacket);
  alignas(64) RTCRayHit16 packet;
  CastStaticLanes(impl_->static_scene, rays, &packet);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    distances_m[i] = packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID
                         ? std::numeric_limits<double>::infinity()
                         : packet.ray.tfar[i];
  }
}

int LaserScene::num_static_triangles() const { return impl_->static_triangles; }
int LaserScene::num_dynamic_objects() const { return impl_->num_objects; }
int LaserScene::num_visits() const { return static_cast<int>(impl_->visits.size()); }
int LaserScene::num_poses() const { return impl_->num_poses; }

}  // namespace footfall
