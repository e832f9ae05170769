#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "sensors/sim/hdl64e.h"
#include "sensors/sim/laser_scene.h"
#include "sensors/sim/lda.h"
#include "sensors/stream/laser_return.h"
#include "sensors/stream/mount_trajectory.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace footfall {

/// One simulated laser sensor of a scenario: an entry of `sensors:` of type
/// `lda` or `hdl64e`, its pose (world from sensor) and its model's keys. Its id
/// in the returns is its index in the list given to LaserSimulator.
struct LaserSensor {
  std::string name;
  /// The pose of a static mount. @pre identity when `trajectory` is given.
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  std::variant<LdaConfig, Hdl64eConfig> config;
  /// A moving mount (on a vehicle): X_WS(t). Empty: static at X_WS.
  MountTrajectory trajectory{};

  /// The sensor's pose at t_s, whichever the mount.
  Eigen::Isometry3d PoseAt(double t_s) const {
    return trajectory.empty() ? X_WS : trajectory.PoseAt(t_s);
  }
};

struct LaserSimulatorOptions {
  /// Threads that cast rays and pose bodies; 0 uses every core. The output is
  /// byte-identical whatever the number. @pre >= 0
  int num_threads{0};
  /// Longest time between two body poses Embree interpolates between
  /// (LaserScene). Bodies move smoothly except where a foot lifts or lands and
  /// a knee straightens (kinks in the motion), where linear interpolation is off
  /// by about the change of velocity times a quarter step: measured 9 mm at
  /// 10 ms, hence 2.5 ms, which keeps every hit within 5 mm of the exact pose.
  double motion_step_s{0.0025};
};

/// What Simulate produced: every scan and sweep completed in the interval, in
/// sensor order, then time order.
struct LaserOutput {
  std::vector<LaserScan> scans;    ///< LD-A
  std::vector<LaserSweep> sweeps;  ///< HDL-64E
};

/// All laser sensors of a scenario over one static scene. Drive it through
/// consecutive time intervals that cover the run:
///
///   LaserSimulator lasers(scenario.scene, sensors, scenario.seed, {});
///   for (int k = 1; k <= last_frame; ++k) {
///     world.AdvanceTo(k / rate_hz);
///     LaserOutput out = lasers.Simulate(world, (k - 1) / rate_hz, k / rate_hz);
///     ...  // write out.scans and out.sweeps
///     world.ForgetBefore(k / rate_hz);
///   }
///
/// Each call casts every firing of every sensor with time in [t_begin_s,
/// t_end_s) against the world as it is at that firing's own time (LaserScene),
/// from the sensor's pose at that time (a moving mount's sweep shows the
/// distortion a real one does: an HDL-64E at 10 Hz on a vehicle at 10 m/s
/// moves 1 m in a revolution; p_S is in the sensor frame at the firing's time,
/// p_W in the world; a frame's X_WS is the pose at its first firing), and
/// returns the scans and sweeps whose last firing lies in the interval;
/// firings of an unfinished scan or sweep wait inside for the next call (a
/// scan or sweep still unfinished when the run ends is never returned, as a
/// real driver drops a partial revolution).
///
/// Randomness: sensor NAME draws its range noise and dropouts from
/// DeriveRng(master_seed, "sensor/NAME/noise") and its foliage decisions from
/// "sensor/NAME/foliage" (the sub-rays of a divergent HDL-64E beam from
/// "sensor/NAME/foliage/subrays", BeamDivergence::CastSubrays), one
/// counter-based stream per firing or sub-ray (FiringRng), so the outputs are
/// byte-identical whatever num_threads. (Cutting the run into
/// other intervals moves the motion-blur time steps, and so hit points by far
/// less than a millimetre.)
class LaserSimulator {
 public:
  /// @throws InputError when a mesh or calibration file cannot be read.
  LaserSimulator(const SceneConfig& scene, std::vector<LaserSensor> sensors,
                 std::uint64_t master_seed, const LaserSimulatorOptions& options);
  ~LaserSimulator();
  LaserSimulator(const LaserSimulator&) = delete;
  LaserSimulator& operator=(const LaserSimulator&) = delete;

  /// @pre t_begin_s < t_end_s; t_begin_s equals the previous call's t_end_s
  /// (the first call may start anywhere: scans and sweeps begun before it are
  /// never returned); `world` can answer for [t_begin_s, t_end_s].
  LaserOutput Simulate(const World& world, double t_begin_s, double t_end_s);

  const std::vector<LaserSensor>& sensors() const { return sensors_; }
  /// The HDL-64E model of sensor `id` (for its calibration, to write with a
  /// pcap); nullptr for another type.
  const Hdl64eModel* hdl64e(int id) const;
  /// Firings cast so far, all sensors.
  std::int64_t firings() const { return firings_; }
  const LaserScene& scene() const { return scene_; }

 private:
  struct Unit;     // one sensor's model and unfinished frame
  struct Workers;  // the threads, kept from call to call
  struct Block;    // the firings of one sensor in part of a window
  struct Tile;     // firings cast together
  struct TileScratch;  // one thread's buffers for a tile
  void GatherFirings(double t_begin_s, double t_end_s);
  void AppendFirings(const Block& block, std::size_t begin, std::size_t end,
                     const LaserReturn* returns, LaserOutput* out);
  void AppendTile(const Tile& tile, const LaserReturn* returns, LaserOutput* out);
  void AppendColumn(Unit& unit, const LaserSensor& sensor, std::int64_t column,
                    const LaserReturn* by_laser, LaserOutput* out);
  TrueHit CastDivergent(const Unit& unit, const BeamDivergence& beam, const SceneRay& ray) const;
  void CastFirings(const Tile& tile, LaserReturn* returns) const;
  void CastPackets(const Unit& unit, TileScratch& scratch) const;
  void StaticFirstHits(const Unit& unit, std::span<const std::uint32_t> directions,
                       std::span<const SceneRay> rays, std::span<StaticFirstHit> first) const;
  static void PacketOrder(bool by_laser, TileScratch& scratch);
  LaserScene scene_;
  std::vector<LaserSensor> sensors_;
  std::vector<std::unique_ptr<Unit>> units_;
  LaserSimulatorOptions options_;
  bool started_{false};
  double next_begin_s_{0.0};
  std::int64_t firings_{0};
  std::vector<Tile> scratch_tiles_;
  std::vector<LaserReturn> scratch_returns_;  // the returns of the tiles in flight
  std::vector<RayCoverage> scratch_coverage_;  // by sensor
  std::vector<std::unique_ptr<Block>> blocks_;  // by sensor, then time
  std::unique_ptr<Workers> workers_;
};

}  // namespace footfall
