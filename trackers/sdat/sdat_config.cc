#include "trackers/sdat/sdat_config.h"

namespace footfall {

void NearestPointConfig::Serialize(Archive& a) {
  a.Visit("pedestrian_size_m", &pedestrian_size_m, Positive());
  a.Visit("pedestrian_speed_mps", &pedestrian_speed_mps, Positive());
  a.Visit("min_gap_s", &min_gap_s, Positive());
  a.Visit("neighbour_radius_m", &neighbour_radius_m, Positive());
  a.Visit("static_min_neighbours", &static_min_neighbours, AtLeast(1));
  a.Visit("static_min_each_side", &static_min_each_side, AtLeast(0));
  a.Require(static_min_each_side <= static_min_neighbours,
            "static_min_each_side must not exceed static_min_neighbours",
            {{"static_min_each_side", static_min_each_side},
             {"static_min_neighbours", static_min_neighbours}});
}

void MaxDistanceConfig::Serialize(Archive& a) {
  a.Visit("azimuth_bin_deg", &azimuth_bin_deg, AboveUpTo(0, 10));
  a.Visit("range_margin_m", &range_margin_m, NonNegative());
  a.Visit("lookahead_s", &lookahead_s, NonNegative());
}

void SdatConfig::Serialize(Archive& a) {
  a.VisitChoice("detector", &detector, {"nearest_point", "max_distance"});
  a.Visit("nearest_point", &nearest_point);
  a.Visit("max_distance", &max_distance);
  a.Visit("max_range_m", &max_range_m, Positive());
  a.Visit("window_s", &window_s, Between(0.1, 5));
  a.Visit("r_in_m", &r_in_m, Positive());
  a.Visit("r_out_m", &r_out_m, Positive());
  a.Visit("max_point_energy", &max_point_energy, Positive());
  a.Visit("lambda_track_per_s", &lambda_track_per_s, NonNegative());
  a.Visit("lambda_traj", &lambda_traj, NonNegative());
  a.Visit("lambda_rigid_per_m", &lambda_rigid_per_m, NonNegative());
  a.Visit("max_speed_mps", &max_speed_mps, Positive());
  a.Visit("ransac_samples", &ransac_samples, AtLeast(1));
  a.Visit("ransac_max_tracklets", &ransac_max_tracklets, AtLeast(1));
  a.Visit("refine_iterations", &refine_iterations, AtLeast(0));
  a.Visit("ransac_swap_ends", &ransac_swap_ends);
  a.VisitChoice("endpoint_merge", &endpoint_merge, {"inlier_weighted", "midpoint", "least_energy"});
  a.Visit("max_link_distance_m", &max_link_distance_m, Positive());
  a.Visit("max_gap_windows", &max_gap_windows, AtLeast(0));
  a.Visit("gap_data_term", &gap_data_term);
  a.Visit("gap_data_bin_s", &gap_data_bin_s, Positive());
  a.Visit("gap_drop_last_tracklet", &gap_drop_last_tracklet);
  a.Visit("gap_drop_first_tracklet", &gap_drop_first_tracklet);
  a.Visit("gap_relink_consecutive", &gap_relink_consecutive);
  a.Visit("count_ending_energy", &count_ending_energy);
  a.Visit("count_starting_energy", &count_starting_energy);
  a.Visit("min_track_duration_s", &min_track_duration_s, NonNegative());
  a.Visit("min_track_displacement_m", &min_track_displacement_m, NonNegative());
  a.Visit("num_threads", &num_threads, AtLeast(0));
  a.Require(r_out_m > r_in_m, "r_out_m must exceed r_in_m (Eq. 5)",
            {{"r_out_m", r_out_m}, {"r_in_m", r_in_m}});
  a.Require(gap_data_bin_s <= window_s, "gap_data_bin_s must not exceed window_s",
            {{"gap_data_bin_s", gap_data_bin_s}, {"window_s", window_s}});
}

}  // namespace footfall
