#include "trackers/cui/cui_fusion_config.h"

#include <string>
#include <utility>

namespace footfall {

void CuiFusionConfig::Serialize(Archive& a) {
  a.Visit("body_height_m", &body_height_m, Positive());
  a.Visit("body_width_m", &body_width_m, Positive());
  a.Visit("min_ellipse_in_image", &min_ellipse_in_image, AboveUpTo(0, 1));
  a.Visit("min_ellipse_height_px", &min_ellipse_height_px, AtLeast(2));
  a.Visit("colour_bits", &colour_bits, Between(1, 4));
  a.Visit("matching_lambda", &matching_lambda, Positive());
  a.Visit("match_min_score", &match_min_score, Between(0, 1));
  a.Visit("relink_min_score", &relink_min_score, Between(0, 1));
  a.Visit("mean_shift_max_iterations", &mean_shift_max_iterations, AtLeast(1));
  a.Visit("mean_shift_epsilon_px", &mean_shift_epsilon_px, Positive());
  a.Visit("vision_max_offset_m", &vision_max_offset_m, Positive());
  a.Visit("free_foot_gate_m", &free_foot_gate_m, NonNegative());
  a.Visit("prediction_confidence", &prediction_confidence, Between(0, 1));
  a.Visit("laser_confidence", &laser_confidence, Between(0, 1));
  a.Visit("vision_noise_from_image", &vision_noise_from_image);
  a.Visit("laser_confidence_sigma_m", &laser_confidence_sigma_m, Positive());
  a.Visit("accept_confidence", &accept_confidence, Between(0, 1));
  a.Visit("inactive_timeout_s", &inactive_timeout_s, Positive());
  a.Visit("laser_conflict_confidence", &laser_conflict_confidence, Between(0, 1));
  a.Visit("laser_conflict_neighbour_m", &laser_conflict_neighbour_m, NonNegative());
  a.Visit("relink_gate_m", &relink_gate_m, Positive());
  a.Visit("relink_max_offset_m", &relink_max_offset_m, Positive());
  a.Visit("relink_memory_s", &relink_memory_s, NonNegative());
  a.Visit("relink_speed_mps", &relink_speed_mps, NonNegative());
  // -ln P must be a finite, positive noise intensity, and thresholds of 0 or
  // 1 would accept or reject everything.
  for (const auto& [key, p] : {std::pair{"match_min_score", match_min_score},
                               {"relink_min_score", relink_min_score},
                               {"prediction_confidence", prediction_confidence},
                               {"laser_confidence", laser_confidence},
                               {"accept_confidence", accept_confidence},
                               {"laser_conflict_confidence", laser_conflict_confidence}}) {
    a.Require(p > 0 && p < 1, std::string(key) + " must lie strictly between 0 and 1",
              {{key, p}});
  }
}

}  // namespace footfall
