#include "trackers/cui/cui_laser_config.h"

namespace footfall {

void CuiLaserConfig::Serialize(Archive& a) {
  a.Visit("background_learning_s", &background_learning_s, Positive());
  a.Visit("background_margin_m", &background_margin_m, Positive());
  a.Visit("max_range_m", &max_range_m, Positive());
  a.Visit("leg_depth_offset_m", &leg_depth_offset_m, NonNegative());
  a.Visit("register_scanners", &register_scanners);
  a.Visit("registration_search_offset_m", &registration_search_offset_m, NonNegative());
  a.Visit("registration_search_yaw_deg", &registration_search_yaw_deg, Between(0, 45));
  a.Visit("registration_max_distance_m", &registration_max_distance_m, Positive());
  a.Visit("registration_final_distance_m", &registration_final_distance_m, Positive());
  a.Visit("registration_min_overlap", &registration_min_overlap, AboveUpTo(0, 1));
  a.Visit("frame_rate_hz", &frame_rate_hz, AboveUpTo(0, 1000));
  a.Visit("foot_radius_m", &foot_radius_m, Positive());
  a.Visit("min_points_per_foot", &min_points_per_foot, AtLeast(1));
  a.Visit("max_step_m", &max_step_m, Positive());
  a.Visit("seed_frames", &seed_frames, AtLeast(4));
  a.Visit("seed_overlap_m", &seed_overlap_m, Positive());
  a.Visit("seed_max_motion_change_mps", &seed_max_motion_change_mps, Positive());
  a.Visit("seed_min_speed_mps", &seed_min_speed_mps, NonNegative());
  a.Visit("seed_max_speed_mps", &seed_max_speed_mps, Positive());
  a.Visit("kf_accel_sigma_mps2", &kf_accel_sigma_mps2, Positive());
  a.Visit("kf_two_feet_sigma_m", &kf_two_feet_sigma_m, Positive());
  a.Visit("kf_one_foot_sigma_m", &kf_one_foot_sigma_m, Positive());
  a.Visit("kf_initial_velocity_sigma_mps", &kf_initial_velocity_sigma_mps, Positive());
  a.Visit("foot_gate_m", &foot_gate_m, Positive());
  a.Visit("max_coast_s", &max_coast_s, Positive());
  a.Require(registration_max_distance_m > registration_final_distance_m,
            "registration_max_distance_m must exceed registration_final_distance_m",
            {{"registration_max_distance_m", registration_max_distance_m},
             {"registration_final_distance_m", registration_final_distance_m}});
  a.Require(seed_max_speed_mps > seed_min_speed_mps,
            "seed_max_speed_mps must exceed seed_min_speed_mps",
            {{"seed_max_speed_mps", seed_max_speed_mps},
             {"seed_min_speed_mps", seed_min_speed_mps}});
}

}  // namespace footfall
