#pragma once

#include <ostream>
#include <vector>

#include <Eigen/Core>

namespace footfall {

/// One estimated position of a track on the ground plane, world frame.
struct TrackSample {
  double t_s{0.0};
  Eigen::Vector2d p_W{0.0, 0.0};
};

/// What every tracker hands out: one object's trajectory, piecewise linear
/// between its samples. `id` >= 1, unique among a tracker's tracks.
/// @pre samples sorted by strictly increasing t_s.
struct Track {
  int id{0};
  std::vector<TrackSample> samples;
};

/// Writes `tracks.csv` (docs/formats.md, "Tracks"): header `frame,t_s,id,x_m,y_m,
/// vx_mps,vy_mps`, then one row per track and evaluation frame k (t_s = k /
/// rate_hz, k = 0 .. floor(duration_s * rate_hz)) that lies within the track's
/// first and last sample, the position interpolated linearly between the two
/// samples around t_s and the velocity that segment's slope (0 for a track of
/// one sample). Rows sorted by frame, then id; numbers with gt.csv's precision
/// (1 us, 0.1 mm), so the file is the same on every run.
/// @pre rate_hz > 0; duration_s >= 0.
void WriteTracksCsv(std::ostream& out, const std::vector<Track>& tracks, double rate_hz,
                    double duration_s);

}  // namespace footfall
