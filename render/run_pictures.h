#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "render/camera_config.h"
#include "sensors/stream/camera.h"
#include "sensors/stream/laser_return.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace footfall {

/// Pictures and videos of a finished run (`footfall render RUN_DIR`,
/// docs/camera.md): what ground truth and a tracker did, drawn from the run's
/// files and, for the camera, from the world re-created from its scenario.

/// One row of gt.csv or tracks.csv as the pictures need it.
struct TrackPoint {
  double t_s{0.0};
  long long id{0};
  double x_m{0.0};
  double y_m{0.0};
};

/// One laser return with its ground-truth label, world frame.
struct LaserPoint {
  double t_s{0.0};
  double x_m{0.0};
  double y_m{0.0};
  HitKind kind{HitKind::kNothing};
  int id{0};
};

/// What every picture draws: the scene's footprint, the region of interest,
/// ground truth, (possibly empty) tracks, each sorted by t_s then id, and
/// (possibly no) laser returns sorted by t_s.
struct RunPictureInputs {
  SceneConfig scene;
  std::vector<Eigen::Vector2d> roi;
  std::vector<TrackPoint> ground_truth;
  std::vector<TrackPoint> tracks;
  std::vector<LaserPoint> laser;
  double duration_s{0.0};
};

/// A top view MP4 at `fps` (frame k at t = k / fps): static scene footprints
/// in grey, the region of interest, the laser returns of the last 1 / fps
/// coloured by label (static grey, persons in their id colour, vehicles light
/// blue), each ground-truth person as a ring of 0.25 m radius in its
/// id colour with its last 3 s as a thin trail, each track as a thick curve of
/// its last 3 s in its id colour with a cross at its latest position.
/// 800 px across the bounding box of everything drawn, 1 m grid.
/// @throws InputError when the video cannot be written.
void WriteBirdsEyeVideo(const std::filesystem::path& file, const RunPictureInputs& in, double fps);

/// The moving-point density map (Xiao et al. 2016, Fig. 3) from ground truth:
/// how long persons stood on each 10 cm cell of the ground over the run
/// (seconds, summed over the rows of gt.csv at their sample interval), log
/// colour scale (OpenCV's TURBO colour map), scene footprints on top.
void WriteDensityMap(const std::filesystem::path& file, const RunPictureInputs& in);
/// The same map of the moving laser points, as Xiao et al. draw it: returns
/// whose ground-truth label is a person or a vehicle, counted per 10 cm cell
/// (the truly moving points, not a detector's guess).
void WriteLaserDensityMap(const std::filesystem::path& file, const RunPictureInputs& in);

/// A space-time view (Xiao et al. 2016, Figs. 4-5): trajectories as curves in
/// (x, y, t), drawn in an axonometric projection with t upwards; ground truth
/// thin grey, tracks in their id colours, moving laser points (ground-truth
/// label person or vehicle) as dots in pale id colours.
void WriteSpaceTime(const std::filesystem::path& file, const RunPictureInputs& in);

/// The camera's view of the run as MP4 (Cui et al. 2005, Figs. 3-5): every
/// frame rendered by CameraRenderer at t = k / fps over [0, duration_s], the
/// ground-truth body ellipses in thin white, and each track as a curve in its
/// id colour through the images of its ground positions so far (within the
/// last 10 s), with its body ellipse at its latest position. `world` must be
/// fresh (it is advanced here).
/// @throws InputError as CameraRenderer and the video writer do.
void WriteCameraVideo(const std::filesystem::path& file, World& world, const RunPictureInputs& in,
                      const CameraConfig& config, const CameraCalibration& calibration,
                      const std::string& name, std::uint64_t master_seed);

/// A camera that sees the whole run when the scenario has none: south of the
/// bounding box of the ground truth (or the scene), looking north and 35
/// degrees down at its centre, far and high enough for the near edge to be in
/// view.
Eigen::Isometry3d AutomaticCameraPose(const RunPictureInputs& in, const CameraConfig& config);

}  // namespace footfall
