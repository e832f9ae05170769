#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "base/archive.h"
#include "base/pose_config.h"
#include "render/camera_config.h"
#include "sensors/sim/hdl64e.h"
#include "sensors/sim/lda.h"
#include "sensors/stream/mount_trajectory.h"
#include "sim/body_shape.h"
#include "sim/crowd_config.h"
#include "sim/gait.h"
#include "sim/scene.h"
#include "trackers/cui/cui_fusion_config.h"
#include "trackers/cui/cui_laser_config.h"
#include "trackers/sdat/sdat_config.h"

namespace footfall {

/// The `evaluation:` key: when ground truth (and tracks) are sampled.
struct EvaluationConfig {
  double rate_hz{10.0};  ///< Frames per second of gt.csv. @pre in (0, 1000]
  void Serialize(Archive& a) { a.Visit("rate_hz", &rate_hz, AboveUpTo(0, 1000)); }
};

/// One waypoint of a sensor's `trajectory:`, the pose of a moving mount at t_s:
/// `- {t_s: 0, position_m: [x, y, z], yaw_deg: 90}` (PoseConfig's keys beside
/// t_s; t_s and position_m required, the angles default to 0).
struct MountWaypointConfig {
  double t_s{0.0};
  PoseConfig pose;
  void Serialize(Archive& a);
};

/// One entry of `sensors:`: a named sensor of a type at a pose (X_WS), with the
/// keys of its type's model beside them (docs/sensors.md, docs/camera.md): an
/// `lda` entry takes LdaConfig's keys, an `hdl64e` entry Hdl64eConfig's, a
/// `camera` entry CameraConfig's; keys of another type are rejected as unknown.
struct SensorSpec {
  std::string name;
  std::string type{"lda"};
  /// X_WS. Absent for a camera with a `tsai:` block, whose calibration has it.
  PoseConfig pose;
  /// Laser sensors instead of `pose`: a mount moving through these waypoints,
  /// at least two, times strictly increasing (MountTrajectory: position linear,
  /// orientation by slerp, held at the ends). Empty: static at `pose`.
  std::vector<MountWaypointConfig> trajectory;
  /// Laser sensors: writes the sensor's stream into the run folder
  /// (docs/formats.md); false still simulates it for gt.csv's visibility and the
  /// trackers. An LD-A's scan log takes about 320 MB per minute, an HDL-64E's
  /// pcap and labels 580 MB. A camera always writes its (compressed) video.
  bool record{true};
  LdaConfig lda;        ///< Read and written when type is lda.
  Hdl64eConfig hdl64e;  ///< Read and written when type is hdl64e.
  CameraConfig camera;  ///< Read and written when type is camera.
  void Serialize(Archive& a);
  /// `trajectory` as the sensors use it (empty when static).
  MountTrajectory Trajectory() const;
};

/// The `tracker:` key: which tracker runs on the simulated streams during
/// `footfall run`, on which sensors, with its own keys beside (docs/sdat.md,
/// docs/cui.md). `none` runs no tracker.
struct TrackerSpec {
  /// none, sdat (HDL-64E), cui_laser (LD-A), cui_fusion (LD-A and one camera) or
  /// cui_vision (the same inputs, vision-only: CuiFusionSources::kVisionOnly).
  std::string type{"none"};
  /// Names of the sensors it reads, separated by spaces; empty: every sensor of
  /// its input type (SDAT: exactly one HDL-64E; cui_fusion and cui_vision: every
  /// LD-A and the first camera).
  std::string sensors;
  SdatConfig sdat;           ///< Read and written when type is sdat.
  CuiLaserConfig cui_laser;  ///< Read and written when type is cui_laser, cui_fusion, cui_vision.
  CuiFusionConfig cui_fusion;  ///< Read and written when type is cui_fusion or cui_vision.
  void Serialize(Archive& a);
};

/// A whole scenario file (docs/scenarios.md documents every key).
struct Scenario {
  std::string name;  ///< Defaults to the name of the scenario file's folder.
  std::string description;
  double duration_s{60.0};  ///< @pre in (0, 86400]
  std::uint64_t seed{1};    ///< Master seed; every random stream derives from it.
  CrowdConfig crowd;  ///< SUMO network and demand; no network, no crowd.
  BodyShapeDistribution bodies;
  GaitConfig gait;
  SceneConfig scene;
  /// Tracking area on the ground, a simple polygon of at least 3 points; empty
  /// means the whole plane.
  std::vector<Eigen::Vector2d> roi;
  EvaluationConfig evaluation;
  std::vector<SensorSpec> sensors;
  TrackerSpec tracker;

  void Serialize(Archive& a);
};

/// The indices in `scenario.sensors` of the sensors its tracker reads (empty
/// without a tracker). @pre the scenario was validated (LoadScenario).
std::vector<int> TrackerInputs(const Scenario& scenario);

/// Reads and validates a scenario file, applying `--set` overrides first.
/// @throws InputError naming file:line:column, the value and what was expected.
Scenario LoadScenario(const std::filesystem::path& file,
                      const std::vector<std::string>& overrides = {});

}  // namespace footfall
