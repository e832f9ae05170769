#pragma once

#include <optional>

#include <Eigen/Core>

#include "sensors/stream/camera.h"
#include "trackers/cui/colour_histogram.h"
#include "trackers/cui/cui_fusion_config.h"

namespace footfall {

/// Where mean-shift found a person and how well it matched.
struct MeanShiftResult {
  Eigen::Vector2d ground_W{0.0, 0.0};  ///< Feet position of the body region found.
  double score{0.0};                   ///< P_M there (MatchingScore, matching_lambda).
  int iterations{0};                   ///< Mean-shift steps taken to reach it.
};

/// Mean-shift tracking of a body region (Comaniciu, Ramesh and Meer, "Kernel
/// based object tracking", PAMI 25(5), 2003; Cui et al. 2005, Sec. IV.B) from
/// the feet position `start_W`: the region is the body ellipse of the current
/// feet position (UsableBodyRegion; only the position is free, as the paper
/// says, the ellipse's size and tilt follow from it), and each iteration
///   1. computes the candidate histogram p at the current region,
///   2. weights each pixel x_i in it by w_i = sqrt(q_u / p_u) of its bin u,
///   3. moves the region's centre to the weighted mean of its pixels (the
///      mean-shift step of Comaniciu's Epanechnikov kernel, whose profile
///      derivative is flat over the region), and the feet to the ground point
///      under that centre (GroundFromBodyRegion),
/// until the centre moves less than mean_shift_epsilon_px or after
/// mean_shift_max_iterations. The result is the visited position of the
/// highest matching score (Comaniciu's step can overshoot; this keeps the
/// best).
///
/// Written here rather than with cv::meanShift, which climbs a fixed weight
/// image under a fixed axis-aligned window: Comaniciu's weights depend on the
/// candidate histogram at every position, and the body region changes size and
/// tilt with its position in the image. The weight image is built as float
/// (cv::calcBackProject would saturate the ratios to 8 bits) and its centroid
/// taken with cv::moments.
///
/// nullopt when the body region at `start_W` is not usable.
std::optional<MeanShiftResult> MeanShiftTrack(const CameraImage& image,
                                              const CameraCalibration& camera,
                                              const ColourHistogram& target,
                                              const Eigen::Vector2d& start_W,
                                              const CuiFusionConfig& config);

}  // namespace footfall
