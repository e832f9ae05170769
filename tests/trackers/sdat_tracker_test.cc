#include "trackers/sdat/sdat_tracker.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "sdat_synthetic_scene.h"

namespace footfall {
namespace {

using testing::SdatScene;

Eigen::Vector2d TrackAt(const Track& track, double t_s) {
  const auto& s = track.samples;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (t_s <= s[i].t_s) {
      const double u = (t_s - s[i - 1].t_s) / (s[i].t_s - s[i - 1].t_s);
      return s[i - 1].p_W + u * (s[i].p_W - s[i - 1].p_W);
    }
  }
  return s.back().p_W;
}

struct TrackerRun {
  std::vector<Track> tracks;
  std::vector<Tracklet> tracklets;
  SdatStats stats;
};

TrackerRun Track10s(const SdatConfig& config, std::uint64_t seed) {
  static const std::vector<LaserSweep> sweeps = SdatScene::Sweeps(100);
  SdatTracker tracker(config, seed);
  for (const LaserSweep& s : sweeps) tracker.AddSweep(s);
  TrackerRun run;
  run.tracks = tracker.Finish();
  run.tracklets = tracker.tracklets();
  run.stats = tracker.stats();
  return run;
}

// Which person a track follows: the one nearest its middle sample.
int PersonOf(const Track& track) {
  const TrackSample& mid = track.samples[track.samples.size() / 2];
  return (mid.p_W - SdatScene::SeenCentre(1, mid.t_s)).norm() <
                 (mid.p_W - SdatScene::SeenCentre(2, mid.t_s)).norm()
             ? 1
             : 2;
}

// Checks that `tracks` are the scene's two people, each followed for at
// least 8 of the 10 s, and returns the mean and largest distance from the
// seen centre (SdatScene::SeenCentre) over the control points.
void ExpectTheTwoPeople(const std::vector<Track>& tracks, double* mean_m, double* max_m) {
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_NE(PersonOf(tracks[0]), PersonOf(tracks[1]));
  double sum = 0.0;
  int n = 0;
  *max_m = 0.0;
  for (const Track& t : tracks) {
    EXPECT_GT(t.samples.back().t_s - t.samples.front().t_s, 8.0);
    const int person = PersonOf(t);
    for (const TrackSample& s : t.samples) {
      const double d = (s.p_W - SdatScene::SeenCentre(person, s.t_s)).norm();
      sum += d;
      ++n;
      *max_m = std::max(*max_m, d);
    }
  }
  *mean_m = sum / n;
}

// The full tracker on the synthetic scene: two tracks, one per person, and
// nothing on the car (10 m/s: above max_speed_mps) or the fence (sparse
// false detections, below lambda_track).
TEST(SdatTrackerTest, TracksTheTwoCrossingPeopleAndNotTheCar) {
  const TrackerRun run = Track10s(SdatConfig{}, 1);
  double mean_m = 0, max_m = 0;
  ExpectTheTwoPeople(run.tracks, &mean_m, &max_m);
  std::printf("nearest-point: %zu tracks, %zu tracklets, mean error %.3f m, max %.3f m\n",
              run.tracks.size(), run.tracklets.size(), mean_m, max_m);
  std::printf("detection %.2f s, ransac %.2f s, association %.3f s for 10 s of sweeps\n",
              run.stats.detection_s, run.stats.ransac_s, run.stats.association_s);
  EXPECT_LT(mean_m, 0.05);
  EXPECT_LT(max_m, 0.20);
  for (const Track& t : run.tracks) {
    for (double t_s = t.samples.front().t_s; t_s <= std::min(4.0, t.samples.back().t_s);
         t_s += 0.1) {
      EXPECT_GT((TrackAt(t, t_s) - SdatScene::Car(t_s)).norm(), 2.0) << "t = " << t_s;
    }
  }
}

// Max-Distance labels every fence return moving (Sec. 4.1: "false detections
// can be observed on penetrable objects"), a dense line of points that the
// energy explains as discs sliding along it: those tracks all lie on the
// fence (x = 6). The paper tracks with Nearest-point for this reason
// (Sec. 4.2); here the people still come out as with Nearest-point.
TEST(SdatTrackerTest, MaxDistanceDetectorGivesThePeoplePlusFenceTracks) {
  SdatConfig config;
  config.detector = "max_distance";
  const TrackerRun run = Track10s(config, 1);
  std::vector<Track> people;
  int on_fence = 0;
  for (const Track& t : run.tracks) {
    bool fence = true;
    for (const TrackSample& s : t.samples) fence = fence && std::abs(s.p_W.x() - 6.0) < 0.3;
    on_fence += fence;
    if (!fence) people.push_back(t);
  }
  double mean_m = 0, max_m = 0;
  ExpectTheTwoPeople(people, &mean_m, &max_m);
  std::printf("max-distance: %zu tracklets, %d fence tracks, mean error %.3f m, max %.3f m\n",
              run.tracklets.size(), on_fence, mean_m, max_m);
  EXPECT_LT(mean_m, 0.05);
}

// Checks that two runs gave exactly the same tracks and tracklets.
void ExpectSameRun(const TrackerRun& a, const TrackerRun& b) {
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    ASSERT_EQ(a.tracks[i].samples.size(), b.tracks[i].samples.size());
    for (std::size_t j = 0; j < a.tracks[i].samples.size(); ++j) {
      EXPECT_EQ(a.tracks[i].samples[j].t_s, b.tracks[i].samples[j].t_s);
      EXPECT_EQ(a.tracks[i].samples[j].p_W, b.tracks[i].samples[j].p_W);
    }
  }
  ASSERT_EQ(a.tracklets.size(), b.tracklets.size());
  for (std::size_t i = 0; i < a.tracklets.size(); ++i) {
    EXPECT_EQ(a.tracklets[i].window, b.tracklets[i].window);
    EXPECT_EQ(a.tracklets[i].begin_W, b.tracklets[i].begin_W);
    EXPECT_EQ(a.tracklets[i].end_W, b.tracklets[i].end_W);
    EXPECT_EQ(a.tracklets[i].delta_energy, b.tracklets[i].delta_energy);
    EXPECT_EQ(a.tracklets[i].num_inliers, b.tracklets[i].num_inliers);
    EXPECT_EQ(a.tracklets[i].track_id, b.tracklets[i].track_id);
  }
  EXPECT_EQ(a.stats.moving_points, b.stats.moving_points);
  EXPECT_EQ(a.stats.windows, b.stats.windows);
}

TEST(SdatTrackerTest, SameSeedSameTracks) {
  ExpectSameRun(Track10s(SdatConfig{}, 9), Track10s(SdatConfig{}, 9));
}

// Detection and RANSAC run in parallel; with one thread each window is
// extracted as soon as it is complete, with two in batches of two, so this
// fails if a window's random stream or its inputs depended on scheduling.
TEST(SdatTrackerTest, SameTracksWithOneAndTwoThreads) {
  SdatConfig one, two;
  one.num_threads = 1;
  two.num_threads = 2;
  const TrackerRun a = Track10s(one, 9), b = Track10s(two, 9);
  ASSERT_GE(a.tracks.size(), 2u);  // the two people: not a vacuous comparison
  ExpectSameRun(a, b);
}

TEST(SdatTrackerTest, TrackletsCsvNamesTheirTracks) {
  const TrackerRun run = Track10s(SdatConfig{}, 1);
  std::ostringstream out;
  WriteTrackletsCsv(out, run.tracklets);
  const std::string csv = out.str();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "window,t_begin_s,x_begin_m,y_begin_m,t_end_s,x_end_m,y_end_m,num_inliers,"
            "delta_energy,track_id");
  int in_tracks = 0;
  for (const Tracklet& t : run.tracklets) in_tracks += t.track_id != 0;
  EXPECT_GE(in_tracks, 32);  // two people over at least 8 s of 0.5 s windows
}

}  // namespace
}  // namespace footfall
