// The laser-only Cui tracker on real 2D scans of walking people
// (shared/data/real/leg_tracker_2d_laser, SOURCES.md): a Hokuyo-class scanner
// standing still, people walking past; two training bags label leg centres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "base/assignment.h"
#include "sensors/io/ros_laser_bag.h"
#include "tests/real_data.h"
#include "trackers/cui/background_model.h"
#include "trackers/cui/cui_laser_tracker.h"
#include "trackers/cui/foot_candidates.h"

namespace footfall {
namespace {

const std::filesystem::path kDir = RealData("leg_tracker_2d_laser");

CuiLaserConfig ConfigFor(double rate_hz) {
  CuiLaserConfig c;
  c.frame_rate_hz = rate_hz;
  return c;
}

std::vector<Track> RunTracker(const std::vector<LaserScan>& scans, const CuiLaserConfig& c) {
  CuiLaserTracker tracker(c);
  for (const LaserScan& s : scans) tracker.AddScan(s);
  return tracker.Finish();
}

double Duration(const Track& t) { return t.samples.back().t_s - t.samples.front().t_s; }
double Travel(const Track& t) { return (t.samples.back().p_W - t.samples.front().p_W).norm(); }

std::optional<Eigen::Vector2d> At(const Track& track, double t_s) {
  const auto& s = track.samples;
  if (t_s < s.front().t_s || t_s > s.back().t_s) return std::nullopt;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (t_s <= s[i].t_s) {
      const double a = (t_s - s[i - 1].t_s) / (s[i].t_s - s[i - 1].t_s);
      return (1 - a) * s[i - 1].p_W + a * s[i].p_W;
    }
  }
  return s.back().p_W;
}

// 126 s of a room with people walking through (no labels). Measured with the
// defaults at the bag's 10 Hz: see docs/cui.md; the bounds below are loose
// around those figures.
TEST(CuiRealBagTest, TracksPeopleWalkingPastAStationaryScanner) {
  const std::filesystem::path bag = kDir / "demo_stationary_simple_environment.bag";
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  const std::vector<LaserScan> scans = ReadRosLaserBag(bag);
  const std::vector<Track> tracks = RunTracker(scans, ConfigFor(10.0));
  int walking = 0;
  double longest_s = 0.0;
  for (const Track& t : tracks) {
    longest_s = std::max(longest_s, Duration(t));
    walking += Duration(t) >= 2.0 && Travel(t) >= 1.5;
  }
  std::printf("demo bag: %zu tracks, %d walking (>= 2 s, >= 1.5 m), longest %.1f s\n",
              tracks.size(), walking, longest_s);
  // Measured: 28 tracks, 16 walking, the longest 57 s.
  EXPECT_GE(walking, 10);
  EXPECT_GT(longest_s, 10.0);
}

// Leg labels: per labelled scan, the PoseArray of leg-cluster centres (laser
// frame) marked inside -15..+15 degrees and within 5 m, paired with the scans
// by order. Scored: (a) foot candidates (background subtraction + clustering)
// inside that region against the labelled legs, matched within 15 cm (the foot
// radius); (b) tracks against the person, the labelled legs' mean, within 0.5 m.
struct Score {
  int labels{0}, detections{0}, matched{0};
  int persons{0}, persons_tracked{0};
  double person_error_sum_m{0.0};
};

bool InLabelledRegion(const Eigen::Vector2d& p) {
  return p.norm() <= 5.0 && std::abs(std::atan2(p.y(), p.x())) <= 15.0 * std::numbers::pi / 180;
}

Score ScoreBag(const std::vector<LaserScan>& scans, const std::vector<RosPoseArray>& legs,
               const std::vector<std::size_t>& scan_of_label, double rate_hz) {
  const CuiLaserConfig config = ConfigFor(rate_hz);
  const std::vector<Track> tracks = RunTracker(scans, config);
  ScannerBackground bg(config);
  std::vector<std::vector<FootCandidate>> feet(scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    feet[i] = ClusterFeet(bg.Subtract(scans[i]), config.foot_radius_m, config.min_points_per_foot);
  }
  Score s;
  MatchingWorkspace matching;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const std::size_t i = scan_of_label[k];
    if (!bg.learned() || scans[i].t_end_s <= config.background_learning_s) continue;
    std::vector<Eigen::Vector2d> det;
    for (const FootCandidate& f : feet[i]) {
      if (InLabelledRegion(f.p_W)) det.push_back(f.p_W);
    }
    std::vector<WeightedEdge> edges;
    for (std::size_t a = 0; a < legs[k].p.size(); ++a) {
      for (std::size_t b = 0; b < det.size(); ++b) {
        const double d = (legs[k].p[a] - det[b]).norm();
        if (d < config.foot_radius_m) {
          edges.push_back({static_cast<int>(a), static_cast<int>(b), d});
        }
      }
    }
    s.labels += static_cast<int>(legs[k].p.size());
    s.detections += static_cast<int>(det.size());
    s.matched += static_cast<int>(matching
                                      .MaxCardinalityMinCost(static_cast<int>(legs[k].p.size()),
                                                             static_cast<int>(det.size()), edges)
                                      .size());
    Eigen::Vector2d person(0, 0);
    for (const Eigen::Vector2d& p : legs[k].p) person += p / static_cast<double>(legs[k].p.size());
    ++s.persons;
    double best = 1e9;
    for (const Track& t : tracks) {
      if (auto p = At(t, scans[i].t_end_s)) best = std::min(best, (*p - person).norm());
    }
    if (best < 0.5) {
      ++s.persons_tracked;
      s.person_error_sum_m += best;
    }
  }
  std::printf(
      "  %zu tracks; legs: %d labelled, %d detected in the region, %d matched: "
      "recall %.3f, precision %.3f; persons: %d labelled, %d tracked within 0.5 m "
      "(%.3f), mean error %.3f m\n",
      tracks.size(), s.labels, s.detections, s.matched, static_cast<double>(s.matched) / s.labels,
      static_cast<double>(s.matched) / std::max(1, s.detections), s.persons, s.persons_tracked,
      static_cast<double>(s.persons_tracked) / s.persons,
      s.person_error_sum_m / std::max(1, s.persons_tracked));
  return s;
}

// positive_1_extracted.bag holds 197 of positive_1.bag's 400 scans with their
// labels: the tracker runs on the whole recording, and each labelled scan is
// found in it by its ranges.
TEST(CuiRealBagTest, ScoresAgainstTheLegLabelsOfPositive1) {
  const std::filesystem::path full = kDir / "positive_1.bag";
  const std::filesystem::path labelled = kDir / "positive_1_extracted.bag";
  FOOTFALL_REQUIRE_REAL_DATA(full);
  FOOTFALL_REQUIRE_REAL_DATA(labelled);
  const std::vector<LaserScan> scans = ReadRosLaserBag(full);
  const std::vector<LaserScan> extracted = ReadRosLaserBag(labelled);
  const std::vector<RosPoseArray> legs = ReadRosPoseArrays(labelled, "/leg_cluster_positions");
  ASSERT_EQ(extracted.size(), legs.size());
  std::vector<std::size_t> scan_of_label;
  std::size_t from = 0;
  for (const LaserScan& e : extracted) {
    auto same = [&](const LaserScan& s) {
      for (std::size_t j = 0; j < s.returns.size(); ++j) {
        if (s.returns[j].has_return != e.returns[j].has_return ||
            s.returns[j].range_m != e.returns[j].range_m) {
          return false;
        }
      }
      return true;
    };
    auto it = std::find_if(scans.begin() + static_cast<std::ptrdiff_t>(from), scans.end(), same);
    ASSERT_NE(it, scans.end()) << "labelled scan not in positive_1.bag";
    scan_of_label.push_back(static_cast<std::size_t>(it - scans.begin()));
    from = scan_of_label.back();
  }
  std::printf("positive_1 (400 scans, 7.5 Hz):\n");
  const Score s = ScoreBag(scans, legs, scan_of_label, 7.5);
  // Measured: leg recall 0.895 (272 of 304), precision 0.842; 145 of 184
  // persons tracked within 0.5 m (0.788), mean error 0.115 m.
  EXPECT_GT(s.matched, 0.85 * s.labels);
  EXPECT_GT(s.matched, 0.8 * s.detections);
  EXPECT_GT(s.persons_tracked, 0.7 * s.persons);
}

// positive_4_extracted.bag: only the labelled scans (gaps where the original
// had unlabelled ones), so the tracker sees a recording with holes.
TEST(CuiRealBagTest, ScoresAgainstTheLegLabelsOfPositive4) {
  const std::filesystem::path labelled = kDir / "positive_4_extracted.bag";
  FOOTFALL_REQUIRE_REAL_DATA(labelled);
  const std::vector<LaserScan> scans = ReadRosLaserBag(labelled);
  const std::vector<RosPoseArray> legs = ReadRosPoseArrays(labelled, "/leg_cluster_positions");
  ASSERT_EQ(scans.size(), legs.size());
  std::vector<std::size_t> scan_of_label(scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) scan_of_label[i] = i;
  std::printf("positive_4_extracted (%zu labelled scans, 7.5 Hz):\n", scans.size());
  const Score s = ScoreBag(scans, legs, scan_of_label, 7.5);
  // Measured: leg recall 0.824 (324 of 393), precision 0.798; 130 of 280
  // persons tracked within 0.5 m (0.464): the gaps break seeds (docs/cui.md).
  EXPECT_GT(s.matched, 0.78 * s.labels);
  EXPECT_GT(s.matched, 0.75 * s.detections);
  EXPECT_GT(s.persons_tracked, 0.4 * s.persons);
}

}  // namespace
}  // namespace footfall
