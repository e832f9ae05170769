// SDAT on the real HDL-32E capture beside the checkout (tests/real_data.h):
// no ground truth, so this checks that a recorded capture goes through the
// whole pipeline, that the moving share is plausible and that the result is
// reproducible.

#include <gtest/gtest.h>

#include "sensors/io/velodyne_pcap.h"
#include "tests/real_data.h"
#include "trackers/sdat/sdat_tracker.h"

namespace footfall {
namespace {

const std::string kCapture =
    RealData("velodyne_hdl32e_pcap/monterey-first-100-packets.pcap").string();

std::vector<Track> TrackCapture(SdatStats* stats) {
  SdatTracker tracker(SdatConfig{}, 3);
  for (const LaserSweep& s : ReadVelodynePcap(kCapture, VelodyneCalibration::Hdl32e())) {
    tracker.AddSweep(s);
  }
  std::vector<Track> tracks = tracker.Finish();
  *stats = tracker.stats();
  return tracks;
}

// Measured on this capture (1.5 s, 19 sweeps): 4.9% of the returns moving,
// 7 tracks (6 through `footfall track sdat`, whose shifted clock puts the
// window boundaries elsewhere). The bounds say only "some, not most": a static street scene has
// a few percent of its returns on moving things and on sparse foliage.
TEST(SdatPcapTest, RealHdl32eCaptureRunsAndRepeats) {
  FOOTFALL_REQUIRE_REAL_DATA(kCapture);
  SdatStats a_stats, b_stats;
  const std::vector<Track> a = TrackCapture(&a_stats), b = TrackCapture(&b_stats);
  EXPECT_GT(a_stats.sweeps, 10);
  EXPECT_GT(a_stats.moving_points, 0);
  EXPECT_LT(a_stats.moving_points, 0.2 * a_stats.returns);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].samples.size(), b[i].samples.size());
    for (std::size_t j = 0; j < a[i].samples.size(); ++j) {
      EXPECT_EQ(a[i].samples[j].p_W, b[i].samples[j].p_W);
    }
  }
  std::printf("%lld sweeps, %lld returns, %lld moving, %lld tracklets, %zu tracks\n",
              static_cast<long long>(a_stats.sweeps), static_cast<long long>(a_stats.returns),
              static_cast<long long>(a_stats.moving_points),
              static_cast<long long>(a_stats.tracklets), a.size());
}

}  // namespace
}  // namespace footfall
