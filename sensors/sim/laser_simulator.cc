#include "sensors/sim/laser_simulator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>

#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "base/check.h"
#include "base/random.h"
#include "sensors/sim/static_hit_cache.h"

namespace footfall {

struct LaserSimulator::Unit {
  int id{0};
  std::optional<LdaModel> lda;
  std::optional<Hdl64eModel> hdl;
  std::uint64_t noise_key{0};
  std::uint64_t foliage_key{0};
  std::uint64_t subray_foliage_key{0};  // divergent HDL-64E beams' sub-rays
  double max_distance_m{0.0};
  // A static mount's first static hits by direction (single-ray beams only):
  // filled as its rays are cast, hence mutable in the const casting.
  mutable std::optional<StaticHitCache> static_hits;
  // The frame being filled: a scan (LD-A) or a sweep (HDL-64E).
  std::optional<LaserScan> scan;
  std::optional<LaserSweep> sweep;
  bool sweep_whole{false};
  // HDL-64E: the column being filled (its lasers may straddle two intervals).
  std::int64_t column{-1};
  std::array<LaserReturn, 64> column_returns;
  int column_count{0};
};

// A task arena lives as long as the simulator: made afresh for every window, it
// would start and stop its threads each time.
struct LaserSimulator::Workers {
  explicit Workers(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

// Each sensor's window is cut into this many blocks per thread, generated and
// binned in parallel.
constexpr int kBlocksPerThread = 4;

struct LaserSimulator::Block {
  Block(int unit_in, const RayCoverage& empty) : unit(unit_in), coverage(empty) {}
  int unit;
  std::vector<Firing> firings;
  RayCoverage coverage;
};

// Tiles in flight (being cast, or cast and waiting to go into frames) per
// thread: each holds its returns in one of as many buffers.
constexpr std::size_t kLiveTilesPerThread = 4;

// Up to TileSize consecutive firings of one sensor, cast together (CastFirings),
// from firing `first` of block `block` on (through the blocks after it where
// it runs past the block's end).
struct LaserSimulator::Tile {
  std::size_t block;
  std::size_t first;
  std::size_t count;
};
namespace {
// An HDL-64E's tile is 16 columns, so that a packet is one laser over 16
// columns; an LD-A's 16 packets of consecutive beams, so that the two threads
// share a 1080-beam scan evenly.
constexpr std::size_t TileSize(bool hdl64e) {
  return hdl64e ? LaserScene::kPacket * 2 * Hdl64eModel::kLasersPerBlock
                : LaserScene::kPacket * 16;
}
constexpr std::size_t kMaxTileSize = std::max(TileSize(true), TileSize(false));
}  // namespace

LaserSimulator::LaserSimulator(const SceneConfig& scene, std::vector<LaserSensor> sensors,
                               std::uint64_t master_seed, const LaserSimulatorOptions& options)
    : scene_(scene), sensors_(std::move(sensors)), options_(options) {
  FOOTFALL_CHECK(options.num_threads >= 0 && options.motion_step_s > 0.0);
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    auto unit = std::make_unique<Unit>();
    unit->id = static_cast<int>(i);
    const std::string prefix = "sensor/" + sensors_[i].name + "/";
    unit->noise_key = DeriveRng(master_seed, prefix + "noise")();
    unit->foliage_key = DeriveRng(master_seed, prefix + "foliage")();
    unit->subray_foliage_key = DeriveRng(master_seed, prefix + "foliage/subrays")();
    if (const auto* lda = std::get_if<LdaConfig>(&sensors_[i].config)) {
      unit->lda.emplace(*lda);
      unit->max_distance_m = lda->max_range_m;
    } else {
      const auto& hdl = std::get<Hdl64eConfig>(sensors_[i].config);
      unit->hdl.emplace(hdl, LoadHdl64eCalibration(hdl));
      unit->max_distance_m = hdl.max_range_m;
    }
    if (sensors_[i].trajectory.empty() && !(unit->hdl && unit->hdl->divergence())) {
      unit->static_hits.emplace(unit->lda ? unit->lda->num_directions()
                                          : unit->hdl->num_directions());
    }
    units_.push_back(std::move(unit));
    FOOTFALL_CHECK(sensors_[i].trajectory.empty() ||
                   sensors_[i].X_WS.matrix() == Eigen::Matrix4d::Identity());
    // Centred afresh for every window (GatherFirings).
    scratch_coverage_.emplace_back(sensors_[i].PoseAt(0.0).translation().head<2>(),
                                   options_.motion_step_s);
  }
  const int threads =
      options.num_threads > 0 ? options.num_threads : tbb::this_task_arena::max_concurrency();
  workers_ = std::make_unique<Workers>(threads);
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    for (int b = 0; b < kBlocksPerThread * threads; ++b) {
      blocks_.push_back(std::make_unique<Block>(static_cast<int>(i), scratch_coverage_[i]));
    }
  }
}

LaserSimulator::~LaserSimulator() = default;

// A divergent HDL-64E beam as its sub-rays' echo.
TrueHit LaserSimulator::CastDivergent(const Unit& u, const BeamDivergence& beam,
                                      const SceneRay& ray) const {
  std::array<TrueHit, BeamDivergence::kMaxSubrays> hits;
  const auto n = static_cast<std::size_t>(beam.num_subrays());
  beam.CastSubrays(scene_, ray, u.subray_foliage_key, std::span(hits.data(), n));
  return beam.Combine(std::span<const TrueHit>(hits.data(), n));
}

// The scratch of one thread's tile, kept from tile to tile: a tile's rays,
// poses and hits are too large for a worker's stack. The rays are laid out in
// the order they are cast in (PacketOrder), so that a packet is a run of them,
// not a copy.
struct LaserSimulator::TileScratch {
  std::vector<const Firing*> firings;
  std::vector<std::uint32_t> slot;  // by firing: its ray's place in the casting order
  std::vector<Eigen::Isometry3d> moving_poses;  // by firing
  std::vector<SceneRay> rays;              // in the casting order, as the three below
  std::vector<std::uint32_t> directions;   // Firing::direction
  std::vector<int> beams;
  std::vector<TrueHit> hits;
};

// The first static hits of a packet of a static mount's rays: those of the
// directions kept, the others cast (as a packet of their own: a lane's answer
// does not depend on the packet) and kept.
void LaserSimulator::StaticFirstHits(const Unit& u, std::span<const std::uint32_t> directions,
                                     std::span<const SceneRay> rays,
                                     std::span<StaticFirstHit> first) const {
  constexpr std::size_t kPacket = LaserScene::kPacket;
  StaticHitCache& cache = *u.static_hits;
  std::array<std::size_t, kPacket> lane, direction;
  std::array<bool, kPacket> claimed;
  std::array<SceneRay, kPacket> missed;
  std::size_t n = 0;
  for (std::size_t j = 0; j < rays.size(); ++j) {
    const std::size_t d = directions[j];
    if (const StaticFirstHit* kept = cache.Find(d)) {
      first[j] = *kept;
      continue;
    }
    lane[n] = j;
    direction[n] = d;
    claimed[n] = cache.Claim(d);
    missed[n++] = rays[j];
  }
  if (n == 0) return;
  std::array<StaticFirstHit, kPacket> cast;
  scene_.CastStaticFirst(std::span(missed.data(), n), std::span(cast.data(), n));
  for (std::size_t q = 0; q < n; ++q) {
    first[lane[q]] = cast[q];
    if (claimed[q]) cache.Store(direction[q], cast[q]);
  }
}

// Casts and measures the tile's firings, all of one sensor, into `returns`
// (one per firing, in order): in packets (CastPackets), a divergent beam as
// its own packet of sub-rays.
void LaserSimulator::CastFirings(const Tile& tile, LaserReturn* returns) const {
  thread_local TileScratch t;
  const auto n = tile.count;
  t.firings.resize(n);
  for (std::size_t i = 0, b = tile.block, j = tile.first; i < n; ++i, ++j) {
    while (j == blocks_[b]->firings.size()) {
      ++b;
      j = 0;
    }
    t.firings[i] = &blocks_[b]->firings[j];
  }
  const Unit& u = *units_[static_cast<std::size_t>(blocks_[tile.block]->unit)];
  const LaserSensor& sensor = sensors_[static_cast<std::size_t>(u.id)];
  // Each firing's own pose on a moving mount; a static one's, shared.
  const bool moving = !sensor.trajectory.empty();
  if (moving) t.moving_poses.resize(n);
  const auto pose = [&](std::size_t i) -> const Eigen::Isometry3d& {
    return moving ? t.moving_poses[i] : sensor.X_WS;
  };
  const BeamDivergence* beam = u.hdl ? u.hdl->divergence() : nullptr;
  PacketOrder(u.hdl && !beam, t);
  t.rays.resize(n);
  t.directions.resize(n);
  t.beams.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Firing& f = *t.firings[i];
    if (moving) t.moving_poses[i] = sensor.trajectory.PoseAt(f.t_s);
    const std::uint32_t s = t.slot[i];
    SceneRay& ray = t.rays[s];
    ray.origin_W = pose(i) * f.origin_S;
    ray.direction_W = pose(i).linear() * f.direction_S;
    ray.t_s = f.t_s;
    ray.max_distance_m = u.max_distance_m;
    ray.foliage_key = u.foliage_key;
    ray.index = static_cast<std::uint64_t>(f.index);
    t.directions[s] = f.direction;
    t.beams[s] = f.beam;
  }
  t.hits.resize(n);
  if (beam) {
    for (std::size_t s = 0; s < n; ++s) t.hits[s] = CastDivergent(u, *beam, t.rays[s]);
  } else {
    CastPackets(u, t);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Firing& f = *t.firings[i];
    const FiringRng rng(u.noise_key, static_cast<std::uint64_t>(f.index));
    const TrueHit& hit = t.hits[t.slot[i]];
    LaserReturn& r = returns[i];
    r = u.lda ? u.lda->Measure(f, hit, rng) : u.hdl->Measure(f, hit, rng);
    if (r.has_return) r.p_W = pose(i) * r.p_S;
  }
}

// The order the tile's firings are cast in (t.slot): an HDL-64E's laser after
// laser, each in firing order, so that a packet is one laser over consecutive
// columns (0.17 degrees apart at 10 Hz); otherwise the firing order (an LD-A's
// consecutive beams, 0.25 degrees apart; a divergent beam is its own packet).
// One column's lasers fan out over 27 degrees of elevation and 19 of azimuth,
// and cast as packets they were slower on both scenes (docs/benchmarks.md).
void LaserSimulator::PacketOrder(bool by_laser, TileScratch& t) {
  const std::size_t n = t.firings.size();
  t.slot.resize(n);
  if (!by_laser) {
    for (std::size_t i = 0; i < n; ++i) t.slot[i] = static_cast<std::uint32_t>(i);
    return;
  }
  std::array<std::uint32_t, 2 * Hdl64eModel::kLasersPerBlock + 1> first{};
  for (std::size_t i = 0; i < n; ++i) ++first[static_cast<std::size_t>(t.firings[i]->beam) + 1];
  for (std::size_t l = 1; l < first.size(); ++l) first[l] += first[l - 1];
  for (std::size_t i = 0; i < n; ++i) {
    t.slot[i] = first[static_cast<std::size_t>(t.firings[i]->beam)]++;
  }
}

// Casts the tile's rays, static scene and visits, in packets: runs of up to
// kPacket rays of the casting order, of one laser for an HDL-64E. A lane's
// answer does not depend on the other lanes (LaserSceneTest), so neither does
// the output on how packets are formed.
void LaserSimulator::CastPackets(const Unit& u, TileScratch& t) const {
  constexpr std::size_t kPacket = LaserScene::kPacket;
  const std::size_t n = t.rays.size();
  std::array<StaticFirstHit, kPacket> first;
  for (std::size_t k = 0; k < n;) {
    std::size_t m = 1;
    while (m < kPacket && k + m < n && (!u.hdl || t.beams[k + m] == t.beams[k])) ++m;
    const std::span<const SceneRay> rays(t.rays.data() + k, m);
    const std::span<StaticFirstHit> firsts(first.data(), m);
    if (u.static_hits) {
      StaticFirstHits(u, std::span(t.directions.data() + k, m), rays, firsts);
    } else {
      scene_.CastStaticFirst(rays, firsts);
    }
    scene_.CastFrom(rays, firsts, std::span(t.hits.data() + k, m));
    k += m;
  }
}

const Hdl64eModel* LaserSimulator::hdl64e(int id) const {
  const Unit& u = *units_.at(static_cast<std::size_t>(id));
  return u.hdl ? &*u.hdl : nullptr;
}

// Appends column `column` of the unit, its returns by laser id, to its sweep
// in firing order (upper laser i fires with lower laser i + 32, then i + 1
// with i + 33, ...), and returns the sweep when the column was its
// revolution's last.
void LaserSimulator::AppendColumn(Unit& u, const LaserSensor& sensor, std::int64_t column,
                                  const LaserReturn* by_laser, LaserOutput* out) {
  const Hdl64eModel& m = *u.hdl;
  const std::int64_t sweep = m.SweepOfColumn(column);
  if (!u.sweep || u.sweep->index != sweep) {
    u.sweep.emplace();
    u.sweep->sensor_id = u.id;
    u.sweep->sensor_name = sensor.name;
    u.sweep->index = sweep;
    u.sweep->num_lasers = m.num_lasers();
    u.sweep->t_start_s = by_laser[0].t_s;
    u.sweep->X_WS = sensor.PoseAt(u.sweep->t_start_s);
    // One revolution's returns, with a column to spare: no reallocation.
    const double columns = 1.0 / (m.config().rotation_rate_hz * m.column_period_s());
    u.sweep->returns.reserve(static_cast<std::size_t>((std::ceil(columns) + 1) * m.num_lasers()));
    // Whole only if it starts with the revolution's first column.
    u.sweep_whole = column == 0 || m.SweepOfColumn(column - 1) != sweep;
  }
  for (int k = 0; k < Hdl64eModel::kLasersPerBlock; ++k) {
    u.sweep->returns.push_back(by_laser[k]);
    u.sweep->returns.push_back(by_laser[k + Hdl64eModel::kLasersPerBlock]);
  }
  u.sweep->t_end_s = u.sweep->returns.back().t_s;
  if (m.SweepOfColumn(column + 1) != sweep) {
    if (u.sweep_whole) out->sweeps.push_back(std::move(*u.sweep));
    u.sweep.reset();
  }
}

// Fills the blocks with every firing of the window, by sensor and then in
// firing order, and scratch_coverage_ with where and when
// each sensor's rays look (so that the scene poses only what they can meet).
// The blocks cut each sensor's window at times, so that together they hold
// its firings in order, and their coverages merge into the sensor's. Each
// ray is binned from the pose at its own time, about the mount's position in
// the middle of the window (which keeps a moving mount's spread smallest).
void LaserSimulator::GatherFirings(double t_begin_s, double t_end_s) {
  if (units_.empty()) return;
  const auto per_unit = blocks_.size() / units_.size();
  std::vector<Eigen::Vector2d> centres;  // by sensor
  for (const LaserSensor& sensor : sensors_) {
    centres.push_back(sensor.PoseAt(0.5 * (t_begin_s + t_end_s)).translation().head<2>());
  }
  tbb::parallel_for(std::size_t{0}, blocks_.size(), [&](std::size_t b) {
    Block& block = *blocks_[b];
    const Unit& u = *units_[static_cast<std::size_t>(block.unit)];
    const std::size_t k = b % per_unit;
    const double window_s = t_end_s - t_begin_s;
    const double t0_s = t_begin_s + window_s * static_cast<double>(k) / per_unit;
    const double t1_s =
        k + 1 == per_unit ? t_end_s : t_begin_s + window_s * static_cast<double>(k + 1) / per_unit;
    block.firings.clear();
    if (u.lda) {
      u.lda->FiringsIn(t0_s, t1_s, &block.firings);
    } else {
      u.hdl->FiringsIn(t0_s, t1_s, &block.firings);
    }
    block.coverage.Clear(centres[static_cast<std::size_t>(u.id)]);
    const LaserSensor& sensor = sensors_[static_cast<std::size_t>(u.id)];
    const BeamDivergence* beam = u.hdl ? u.hdl->divergence() : nullptr;
    BeamDivergence::Directions subrays;
    for (const Firing& f : block.firings) {
      const Eigen::Isometry3d X_WS = sensor.PoseAt(f.t_s);
      const Eigen::Vector3d origin_W = X_WS * f.origin_S;
      const Eigen::Vector3d direction_W = X_WS.linear() * f.direction_S;
      if (!beam) {
        block.coverage.Add(origin_W, direction_W, f.t_s);
        continue;
      }
      // Sub-rays reach beside their beam, where the scene must pose too.
      beam->SubrayDirections(direction_W, &subrays);
      for (int j = 0; j < beam->num_subrays(); ++j) {
        block.coverage.Add(origin_W, subrays[static_cast<std::size_t>(j)], f.t_s);
      }
    }
  });
  for (std::size_t i = 0; i < scratch_coverage_.size(); ++i) {
    scratch_coverage_[i].Clear(centres[i]);
  }
  for (const auto& block : blocks_) scratch_coverage_[block->unit].Merge(block->coverage);
}

// Appends the returns of firings [begin, end) of `block`, one sensor's in
// firing order (returns[0] that of firing `begin`), to that sensor's scan or
// sweep, and completed ones to `out`.
void LaserSimulator::AppendFirings(const Block& block, std::size_t begin, std::size_t end,
                                   const LaserReturn* returns, LaserOutput* out) {
  Unit& u = *units_[static_cast<std::size_t>(block.unit)];
  const LaserSensor& sensor = sensors_[u.id];
  const std::vector<Firing>& firings = block.firings;
  for (std::size_t i = begin; i < end; ++i) {
    const Firing& f = firings[i];
    if (u.lda) {
      const LdaConfig& c = u.lda->config();
      const std::int64_t scan = f.index / c.num_beams;
      if (!u.scan || u.scan->index != scan) {
        u.scan.emplace();
        u.scan->sensor_id = u.id;
        u.scan->sensor_name = sensor.name;
        u.scan->index = scan;
        u.scan->X_WS = sensor.PoseAt(f.t_s);
        u.scan->angle_min_deg = c.angle_min_deg();
        u.scan->angle_increment_deg = c.angle_increment_deg();
        u.scan->returns.reserve(c.num_beams);
      }
      if (u.scan->returns.empty()) u.scan->t_start_s = f.t_s;
      u.scan->returns.push_back(returns[i - begin]);
      // A scan begun before the first interval is short: only whole ones count.
      if (f.beam == c.num_beams - 1 && static_cast<int>(u.scan->returns.size()) == c.num_beams) {
        u.scan->t_end_s = f.t_s;
        out->scans.push_back(std::move(*u.scan));
        u.scan.reset();
      }
      continue;
    }
    // Hdl64eModel has 2 x kLasersPerBlock lasers: a shift, not a division.
    constexpr int kLasers = 2 * Hdl64eModel::kLasersPerBlock;
    const std::int64_t column = f.index / kLasers;
    // A whole column in the range goes to the sweep straight from it; one cut
    // by the range's edge is gathered firing by firing (one begun before the
    // first interval stays incomplete).
    if (f.beam == 0 && i + kLasers <= end &&
        firings[i + kLasers - 1].index == f.index + kLasers - 1) {
      u.column = column;
      u.column_count = 0;
      AppendColumn(u, sensor, column, &returns[i - begin], out);
      i += kLasers - 1;
      continue;
    }
    if (column != u.column) {
      u.column = column;
      u.column_count = 0;
    }
    u.column_returns[static_cast<std::size_t>(f.beam)] = returns[i - begin];
    if (++u.column_count == kLasers) {
      u.column_count = 0;
      AppendColumn(u, sensor, column, u.column_returns.data(), out);
    }
  }
}

// The tile's returns, one per firing, into frames (AppendFirings), block by
// block.
void LaserSimulator::AppendTile(const Tile& tile, const LaserReturn* returns, LaserOutput* out) {
  firings_ += static_cast<std::int64_t>(tile.count);
  for (std::size_t b = tile.block, j = tile.first, left = tile.count; left > 0; ++b, j = 0) {
    const Block& block = *blocks_[b];
    const std::size_t end = std::min(block.firings.size(), j + left);
    AppendFirings(block, j, end, returns, out);
    returns += end - j;
    left -= end - j;
  }
}

LaserOutput LaserSimulator::Simulate(const World& world, double t_begin_s, double t_end_s) {
  FOOTFALL_CHECK(t_begin_s < t_end_s && (!started_ || t_begin_s == next_begin_s_));
  started_ = true;
  next_begin_s_ = t_end_s;

  // Every firing of every sensor in the interval, then the tiles' pipeline.
  // Scratch kept across calls: fresh buffers of this size cost page faults.
  std::vector<Tile>& tiles = scratch_tiles_;
  LaserOutput out;
  workers_->arena.execute([&] {
    GatherFirings(t_begin_s, t_end_s);
    scene_.Update(world, t_begin_s, t_end_s, options_.motion_step_s, scratch_coverage_);
    // Tiles of one sensor's consecutive firings, cut every TileSize firings from
    // the sensor's first in the window, whatever the blocks (their number
    // follows the thread count): so are the packets within them.
    tiles.clear();
    int unit = -1;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const Block& block = *blocks_[b];
      const Unit& block_unit = *units_[static_cast<std::size_t>(block.unit)];
      const std::size_t size = TileSize(block_unit.hdl.has_value());
      for (std::size_t j = 0; j < block.firings.size(); ++j) {
        if (block.unit != unit || tiles.back().count == size) {
          tiles.push_back({.block = b, .first = j, .count = 0});
          unit = block.unit;
        }
        ++tiles.back().count;
      }
    }
    // Tiles are cast in parallel and go into frames in order (sensor, then
    // time) while later ones are cast: putting a window's returns into its
    // frames after the cast left all threads but one idle for a sixth of the
    // time. Tile k's returns live in buffer k % live until they are in their
    // frames: tile k + live enters only after k has left (at most `live`
    // tiles in flight, leaving in order). Buffers of a tile, not of a window:
    // its returns are still in cache when they are copied.
    const std::size_t live =
        kLiveTilesPerThread * static_cast<std::size_t>(workers_->arena.max_concurrency());
    scratch_returns_.resize(live * kMaxTileSize);
    const auto buffer = [&](std::size_t k) { return &scratch_returns_[k % live * kMaxTileSize]; };
    std::size_t next = 0;
    const auto take = [&](tbb::flow_control& control) -> std::size_t {
      if (next == tiles.size()) control.stop();
      return next++;
    };
    const auto cast = [&](std::size_t k) {
      CastFirings(tiles[k], buffer(k));
      return k;
    };
    const auto append = [&](std::size_t k) { AppendTile(tiles[k], buffer(k), &out); };
    tbb::parallel_pipeline(
        live, tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order, take) &
                  tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel, cast) &
                  tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order, append));
  });
  return out;
}

}  // namespace footfall
