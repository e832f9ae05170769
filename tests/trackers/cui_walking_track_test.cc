#include <gtest/gtest.h>

#include "cui_test_util.h"
#include "trackers/cui/walking_track.h"

namespace footfall {
namespace {

using testing::Walker;

constexpr double kRateHz = 30.0;

// A seed of `w` over frames first..first+3, as SeedFinder makes it.
Seed SeedOf(const Walker& w, int first, int swing) {
  Seed seed;
  for (int k = first; k < first + 4; ++k) {
    seed.t_s.push_back(k / kRateHz);
    seed.mid_W.push_back(w.Body(k / kRateHz));
  }
  seed.feet_W[0] = w.Foot(0, seed.t_s.back());
  seed.feet_W[1] = w.Foot(1, seed.t_s.back());
  seed.swing = swing;
  return seed;
}

TEST(WalkingTrackTest, FollowsAWalkerFromBothFeet) {
  const Walker w{.start_W = {0, 2}, .velocity_W = {1.3, 0.2}};
  WalkingTrack track(5, SeedOf(w, 0, 1), CuiLaserConfig{});
  EXPECT_EQ(track.id(), 5);
  double worst_m = 0.0;
  for (int k = 4; k < 90; ++k) {
    const double t = k / kRateHz;
    track.Predict(t);
    track.Update(w.Foot(0, t), w.Foot(1, t));
    worst_m = std::max(worst_m, (track.position_W() - w.Body(t)).norm());
  }
  // The measured midpoint is exact; the filter lags it by little since the
  // ideal walker's midpoint moves at exactly constant velocity.
  EXPECT_LT(worst_m, 0.01);
  EXPECT_NEAR((track.velocity_W() - w.velocity_W).norm(), 0.0, 0.05);
  const Track out = track.TakeTrack();
  EXPECT_EQ(out.samples.size(), 90u);  // 4 seed samples + 86 updates
  EXPECT_EQ(out.samples.front().t_s, 0.0);
}

TEST(WalkingTrackTest, WalkingModelKeepsTheStanceFootAndMovesTheSwingFoot) {
  const Walker w{.start_W = {0, 2}, .velocity_W = {1.3, 0}};
  WalkingTrack track(1, SeedOf(w, 0, 1), CuiLaserConfig{});
  const double t = 4 / kRateHz, dt = 1 / kRateHz;
  track.Predict(t);
  // Foot 0 stands during [0, 0.35 s): its prediction is where it was seen; the
  // swing foot is predicted 2 v dt ahead (the body moves v dt).
  EXPECT_EQ(track.predicted_foot_W(0), w.Foot(0, 3 / kRateHz));
  EXPECT_NEAR((track.predicted_foot_W(1) - w.Foot(1, t)).norm(), 0.0, 0.02);
  EXPECT_NEAR(track.predicted_foot_W(1).x() - w.Foot(1, 3 / kRateHz).x(), 2 * 1.3 * dt, 0.02);
}

TEST(WalkingTrackTest, OneFootSeenOrNoneStillFollows) {
  const Walker w{.start_W = {0, 2}, .velocity_W = {1.3, 0}};
  WalkingTrack track(1, SeedOf(w, 0, 1), CuiLaserConfig{});
  int k = 4;
  // Foot 1 hidden for 0.9 s: foot 0 and the walking model. Whenever the hidden
  // foot's prediction comes within the 0.3 m gate of foot 0, the two are taken
  // to be together, and the midpoint is off by up to half the feet's
  // separation, 0.455 / 2 m for this walker, plus the filter's lag.
  for (; k < 30; ++k) {
    const double t = k / kRateHz;
    track.Predict(t);
    track.Update(w.Foot(0, t), std::nullopt);
    EXPECT_LT((track.position_W() - w.Body(t)).norm(), 0.25) << "t = " << t;
  }
  for (; k < 39; ++k) {  // both hidden for 0.3 s: coasting at constant velocity
    const double t = k / kRateHz;
    track.Predict(t);
    track.Update(std::nullopt, std::nullopt);
    EXPECT_LT((track.position_W() - w.Body(t)).norm(), 0.25) << "t = " << t;
  }
  EXPECT_DOUBLE_EQ(track.last_seen_s(), 29 / kRateHz);
  for (; k < 60; ++k) {  // seen again
    const double t = k / kRateHz;
    track.Predict(t);
    track.Update(w.Foot(0, t), w.Foot(1, t));
  }
  EXPECT_LT((track.position_W() - w.Body(59 / kRateHz)).norm(), 0.03);
  EXPECT_EQ(track.TakeTrack().samples.size(), 4u + 26u + 21u);  // no samples while coasting
}

}  // namespace
}  // namespace footfall
