#include "trackers/tracks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "base/check.h"

namespace footfall {

namespace {

struct Row {
  int frame;
  int id;
  Eigen::Vector2d p_W;
  Eigen::Vector2d v_W;
};

}  // namespace

void WriteTracksCsv(std::ostream& out, const std::vector<Track>& tracks, double rate_hz,
                    double duration_s) {
  FOOTFALL_CHECK(rate_hz > 0.0 && duration_s >= 0.0);
  // Same frame rule as gt.csv (app/run.cc): frames at k / rate, never accumulated.
  const int last_frame = static_cast<int>(std::floor(duration_s * rate_hz + 1e-9));
  std::vector<Row> rows;
  for (const Track& track : tracks) {
    const std::vector<TrackSample>& s = track.samples;
    if (s.empty()) continue;
    const int first = std::max(0, static_cast<int>(std::ceil(s.front().t_s * rate_hz - 1e-9)));
    const int last = std::min(last_frame, static_cast<int>(std::floor(s.back().t_s * rate_hz + 1e-9)));
    std::size_t segment = 0;
    for (int k = first; k <= last; ++k) {
      const double t_s = k / rate_hz;
      if (s.size() == 1) {
        rows.push_back({k, track.id, s[0].p_W, Eigen::Vector2d::Zero()});
        continue;
      }
      while (segment + 2 < s.size() && s[segment + 1].t_s < t_s) ++segment;
      const TrackSample& a = s[segment];
      const TrackSample& b = s[segment + 1];
      FOOTFALL_CHECK(b.t_s > a.t_s);
      const double f = std::clamp((t_s - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
      rows.push_back({k, track.id, a.p_W + f * (b.p_W - a.p_W), (b.p_W - a.p_W) / (b.t_s - a.t_s)});
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) {
    return std::tie(x.frame, x.id) < std::tie(y.frame, y.id);
  });
  out << "frame,t_s,id,x_m,y_m,vx_mps,vy_mps\n";
  char line[160];
  for (const Row& r : rows) {
    // The precision of gt.csv (sim/ground_truth.cc): 1 us, 0.1 mm.
    std::snprintf(line, sizeof line, "%d,%.6f,%d,%.4f,%.4f,%.4f,%.4f\n", r.frame,
                  r.frame / rate_hz, r.id, r.p_W.x(), r.p_W.y(), r.v_W.x(), r.v_W.y());
    out << line;
  }
}

}  // namespace footfall
