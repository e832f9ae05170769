#pragma once

#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sensors/stream/camera.h"
#include "sensors/stream/laser_return.h"
#include "trackers/cui/colour_histogram.h"
#include "trackers/cui/cui_fusion_config.h"
#include "trackers/cui/cui_laser_config.h"
#include "trackers/cui/cui_laser_tracker.h"
#include "trackers/cui/fusion_filter.h"
#include "trackers/tracks.h"

namespace footfall {

/// The laser + vision tracker of Cui, Zha, Zhao and Shibasaki (IROS 2005,
/// Fig. 1, Sec. IV and V): the laser subsystem (CuiLaserTracker) detects and
/// tracks feet trajectories; one calibrated camera adds each person's colour
/// appearance and a mean-shift track; a Kalman filter per object fuses both.
///
///   CuiFusionTracker tracker(laser_config, fusion_config, calibration);
///   // in time order per sensor; scans and images may interleave as they come:
///   tracker.AddScan(scan);    // every LD-A, sorted by t_end_s
///   tracker.AddImage(image);  // the camera's frames, increasing t_s
///   std::vector<Track> tracks = tracker.Finish();
///
/// The fusion steps at the camera's frames: frame t waits until the laser
/// subsystem has processed a frame at or after t, then uses the laser
/// trajectories of its newest frame at or before t (their positions moved on
/// to t with their velocities). Per step, for every object:
///   1. predict (FusionFilter, constant velocity);
///   2. observations: the laser trajectory linked to the object, when it
///      associated a foot since the previous step; the mean-shift result
///      (MeanShiftTrack) from the predicted position with the object's
///      appearance model, when its body region is usable in the image and the
///      result lies within vision_max_offset_m of the prediction;
///   3. fuse, then evaluate P_L, P_V, P*; a laser result in conflict with a
///      confident vision result (P_L < laser_conflict_confidence, P_V >=
///      match_min_score), while another laser trajectory is within
///      laser_conflict_neighbour_m of it, is unlinked and the object fused
///      again with vision alone (the paper's Situation II: "two trajectories
///      are too close", "we will trust visual tracking result more");
///   4. P* > accept_confidence: active, a sample of its track at the fused
///      position; else inactive ("still under tracking"); inactive longer
///      than inactive_timeout_s: dead.
/// Then every laser trajectory that no object holds (new, or just unlinked)
/// is matched by mean-shift, from its position, with the appearance models of
/// the objects without a laser trajectory within relink_gate_m: the best
/// match with P_M >= relink_min_score that converges within
/// relink_max_offset_m of the trajectory joins that object. A laser trajectory
/// that matches none starts a new object ("a new entered person"; also one
/// just unlinked for a conflict, which vision has said is someone else), whose
/// appearance model is the histogram of its body region then (or at the first
/// step its region is usable).
///
/// Footfall's re-linking beyond the paper (off with relink_memory_s 0): a
/// dead object with a model stays matchable for relink_memory_s, within a
/// gate that grows at relink_speed_mps from its last sample, and a match
/// revives it under its id.
///
/// Objects outside the camera's view go on with the laser alone, objects
/// without laser data with vision alone (the paper's Situation I). Beyond the
/// paper: an object that vision holds without a laser trajectory takes the
/// foot candidates near it that no trajectory took as its laser observation
/// (free_foot_gate_m), and the vision result's noise takes the image's shape
/// on the ground (vision_noise_from_image).
///
/// Tracks: one per object, id = object id (1, 2, ... in order of birth), one
/// sample per step in which it was active. Deterministic.
///
/// The vision-only variant (CuiFusionSources::kVisionOnly, tracker type
/// `cui_vision`), for comparison as the issue asks beside the paper's laser-only
/// baseline: the same objects, models and mean-shift, but the filter is
/// corrected by the visual result alone. Laser trajectories only announce people:
/// a new one starts an object when its body region is usable in the image (a
/// vision tracker sees no one outside its view), or re-joins an object by
/// appearance as above. So a person whom mean-shift loses (occlusion, a look-alike
/// passing) is lost until the laser announces them again, as a new object.
enum class CuiFusionSources {
  kLaserAndVision,  ///< the paper's fusion (tracker type `cui_fusion`)
  kVisionOnly,      ///< mean-shift corrects; the laser only detects (`cui_vision`)
};

class CuiFusionTracker {
 public:
  CuiFusionTracker(const CuiLaserConfig& laser, const CuiFusionConfig& fusion,
                   const CameraCalibration& camera,
                   CuiFusionSources sources = CuiFusionSources::kLaserAndVision);
  CuiFusionTracker(const CuiFusionTracker&) = delete;
  CuiFusionTracker& operator=(const CuiFusionTracker&) = delete;

  /// @throws InputError as CuiLaserTracker::AddScan.
  void AddScan(const LaserScan& scan);
  /// @throws InputError when the image's size is not the calibration's or its
  /// time does not increase.
  void AddImage(CameraImage image);
  /// Processes what is left, ends every object and returns all tracks with
  /// at least one sample, sorted by id. Call once.
  std::vector<Track> Finish();

  /// Objects re-linked to a later laser trajectory so far (for tests and
  /// diagnostics): how often appearance joined laser fragments.
  int relinks() const { return relinks_; }
  /// Laser trajectories unlinked for a conflict with vision so far.
  int conflicts() const { return conflicts_; }
  /// The laser subsystem's scanners placed by their backgrounds
  /// (CuiLaserConfig::register_scanners).
  const std::vector<ScannerPlacement::Placed>& placed_scanners() const {
    return laser_.placed_scanners();
  }

 private:
  struct Object {
    int id{0};
    FusionFilter filter;
    std::optional<ColourHistogram> model;
    int laser_id{0};  ///< 0: none.
    bool active{true};
    double inactive_since_s{0.0};
    Track track;
  };

  void ProcessReadyImages(bool finishing);
  void Step(const CameraImage& image, const LaserFrame& laser);
  std::optional<Eigen::Vector2d> FreeFeetNear(const std::vector<Eigen::Vector2d>& feet_W,
                                              const Eigen::Vector2d& p_W) const;
  Eigen::Matrix2d VisionNoiseShape(const Eigen::Vector2d& ground_W) const;
  void LinkLaserTrajectories(const CameraImage& image, const LaserFrame& laser, double t_s);

  CuiFusionConfig config_;
  CameraCalibration camera_;
  CuiFusionSources sources_;
  CuiLaserTracker laser_;
  std::deque<LaserFrame> laser_frames_;
  std::deque<CameraImage> images_;
  std::vector<Object> objects_;
  /// Dead objects with an appearance model, matchable for relink_memory_s.
  std::vector<Object> lost_;
  std::vector<Track> finished_;
  int next_id_{1};
  std::optional<double> last_step_s_;
  double step_period_s_{0.0};
  std::optional<double> last_image_s_;
  int relinks_{0};
  int conflicts_{0};
};

}  // namespace footfall
