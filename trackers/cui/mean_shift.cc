#include "trackers/cui/mean_shift.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "trackers/cui/body_region.h"
#include "trackers/cui/image_roi.h"

namespace footfall {

std::optional<MeanShiftResult> MeanShiftTrack(const CameraImage& image,
                                              const CameraCalibration& camera,
                                              const ColourHistogram& target,
                                              const Eigen::Vector2d& start_W,
                                              const CuiFusionConfig& config) {
  std::optional<MeanShiftResult> best;
  Eigen::Vector2d ground_W = start_W;
  bool converged = false;
  // Iteration `it` scores the region at ground_W, then (unless the previous
  // step converged) takes one mean-shift step; so the final position is scored
  // too, with max_iterations steps at most.
  for (int it = 0; it <= config.mean_shift_max_iterations; ++it) {
    const std::optional<BodyEllipse> e = UsableBodyRegion(camera, ground_W, config);
    if (!e) break;
    const std::optional<EllipseRoi> roi = MakeEllipseRoi(image, *e);
    if (!roi) break;
    const std::optional<ColourHistogram> p = HistogramOfRoi(*roi, config.colour_bits);
    if (!p) break;
    const double score = MatchingScore(BhattacharyyaDistance(target, *p), config.matching_lambda);
    if (!best || score > best->score) best = MeanShiftResult{ground_W, score, it};
    if (converged || it == config.mean_shift_max_iterations) break;

    cv::Mat weights = cv::Mat::zeros(roi->box.size(), CV_32F);
    for (int v = 0; v < roi->box.height; ++v) {
      const std::uint8_t* m = roi->mask.ptr<std::uint8_t>(v);
      const cv::Vec3b* px = roi->pixels.ptr<cv::Vec3b>(v);
      float* w = weights.ptr<float>(v);
      for (int u = 0; u < roi->box.width; ++u) {
        if (!m[u]) continue;
        const int bin = ColourBin(px[u][0], px[u][1], px[u][2], config.colour_bits);
        // p_u > 0: this very pixel was counted in p under the same mask.
        w[u] = std::sqrt(target.bins[bin] / p->bins[bin]);
      }
    }
    const cv::Moments mo = cv::moments(weights);
    // None of the target's colours in the region: nothing to climb.
    if (mo.m00 <= 0) break;
    const Eigen::Vector2d centre_px(roi->box.x + mo.m10 / mo.m00, roi->box.y + mo.m01 / mo.m00);
    const std::optional<Eigen::Vector2d> next_W = GroundFromBodyRegion(camera, centre_px, config);
    if (!next_W) break;
    converged =
        (centre_px - Eigen::Vector2d(e->x_px, e->y_px)).norm() < config.mean_shift_epsilon_px;
    ground_W = *next_W;
  }
  return best;
}

}  // namespace footfall
