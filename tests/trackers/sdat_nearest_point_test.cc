#include "trackers/sdat/nearest_point.h"

#include <set>

#include <gtest/gtest.h>

#include "sdat_synthetic_scene.h"

namespace footfall {
namespace {

// The paper's Eq. 1 values (sp 1.5 m/s; our default is 0.75, sdat_config.h).
NearestPointConfig PaperValues() {
  NearestPointConfig config;
  config.pedestrian_speed_mps = 1.5;
  return config;
}

// 21 sweeps at 10 Hz of one return each, at t = k / 10 + 0.05; in the sweeps
// listed in `present` the return lies at (5, 0, 1), in the others 100 m away
// (within no one's radius). Returns whether sweep 10's return is moving.
bool MiddleIsMoving(const std::set<int>& present, const NearestPointConfig& config = PaperValues()) {
  NearestPointDetector detector(config, 1000.0);
  std::vector<LabelledSweep> out;
  for (int k = 0; k <= 20; ++k) {
    LaserSweep s;
    s.index = k;
    s.num_lasers = 1;
    s.t_start_s = 0.1 * k;
    s.t_end_s = 0.1 * k + 0.099;
    LaserReturn r;
    r.t_s = 0.1 * k + 0.05;
    r.has_return = true;
    r.range_m = 5.0;
    r.p_W = present.count(k) ? Eigen::Vector3d(5, 0, 1) : Eigen::Vector3d(100 + k, 0, 1);
    s.returns.push_back(r);
    for (LabelledSweep& l : detector.Add(s)) out.push_back(std::move(l));
  }
  for (LabelledSweep& l : detector.Flush()) out.push_back(std::move(l));
  EXPECT_EQ(out.size(), 21u);
  EXPECT_EQ(out[10].sweep.index, 10);
  return out[10].moving[0];
}

// Eq. 1 at the paper's values: neighbours count only when sz / sp = 0.333 s
// < |T - t| < 0.833 s; two are needed to be static (static_min_neighbours).
TEST(NearestPointDetectorTest, CountsNeighboursOnlyInTheWindowOfEquationOne) {
  std::set<int> all;
  for (int k = 0; k <= 20; ++k) all.insert(k);
  EXPECT_FALSE(MiddleIsMoving(all)) << "scanned again and again: static";
  // Present only within 0.3 s of itself: an object overlapping its own volume.
  EXPECT_TRUE(MiddleIsMoving({7, 8, 9, 10, 11, 12, 13}));
  // Present again only after 0.9 s (> 0.833 s): the space was re-occupied.
  EXPECT_TRUE(MiddleIsMoving({1, 10, 19}));
  // 0.4 s before and 0.5 s after: two neighbours in the window.
  EXPECT_FALSE(MiddleIsMoving({6, 10, 15}));
  // One neighbour (0.8 s after) is not enough.
  EXPECT_TRUE(MiddleIsMoving({10, 18}));
  // The default sp 0.75 m/s: 0.667 s < |T - t| < 1.167 s. Present 0.4 and 0.5
  // s away is now within the object's own volume: moving; 0.7 and 0.8 s
  // before: static.
  EXPECT_TRUE(MiddleIsMoving({6, 10, 15}, NearestPointConfig{}));
  EXPECT_FALSE(MiddleIsMoving({2, 3, 10}, NearestPointConfig{}));
}

TEST(NearestPointDetectorTest, HandsBackEverySweepInOrderOnceItsWindowHasArrived) {
  const std::vector<LaserSweep> sweeps = testing::SdatScene::Sweeps(12);
  NearestPointDetector detector(PaperValues(), 30.0);
  std::vector<std::int64_t> order;
  for (int k = 0; k < 12; ++k) {
    for (const LabelledSweep& l : detector.Add(sweeps[k])) {
      // Sweep i needs every sweep up to 0.833 s after its end: 9 more.
      EXPECT_GE(k, l.sweep.index + 9);
      order.push_back(l.sweep.index);
    }
  }
  for (const LabelledSweep& l : detector.Flush()) order.push_back(l.sweep.index);
  ASSERT_EQ(order.size(), 12u);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(order[k], k);
}

// The synthetic scene (sdat_synthetic_scene.h), sweeps 10-29 scored with the
// scene's exact labels. Thresholds, with the reason for each:
// - walls: the same ray hits the same spot (+-1 cm noise) every sweep: all static;
// - the fence is hit by 40% of its rays, so a fence return has on average 4 of
//   10 window sweeps as neighbours; fewer than 2 has probability 0.6^10 +
//   10 * 0.4 * 0.6^9 = 4.6%: at most 10% false moving;
// - people walk 1.13 m/s: after sz/sp = 0.667 s the seen arc has moved 0.75 m,
//   more than the 0.2 m radius: nearly all moving (at least 90%);
// - the car's side stays under the same ray for 0.4 s, less than sz/sp, so it
//   overlaps none of its own returns in the window (at the paper's 0.333 s a
//   return near the end of that overlapped one 0.35-0.4 s later): most (at
//   least 60%) moving.
TEST(NearestPointDetectorTest, SyntheticSceneLabels) {
  const std::vector<LaserSweep> sweeps = testing::SdatScene::Sweeps(40);
  NearestPointDetector detector(NearestPointConfig{}, 30.0);
  std::vector<LabelledSweep> out;
  for (const LaserSweep& s : sweeps) {
    for (LabelledSweep& l : detector.Add(s)) out.push_back(std::move(l));
  }
  const auto [n, moving] = testing::SdatScene::CountByKind(out, 10, 30);  // wall, fence, person, car
  ASSERT_GT(n[0], 1000);
  ASSERT_GT(n[1], 100);
  ASSERT_GT(n[2], 500);
  ASSERT_GT(n[3], 100);
  EXPECT_EQ(moving[0], 0);
  EXPECT_LT(moving[1], 0.10 * n[1]);
  EXPECT_GT(moving[2], 0.90 * n[2]);
  EXPECT_GT(moving[3], 0.60 * n[3]);
  std::printf("moving: wall %d/%d fence %d/%d person %d/%d car %d/%d\n", moving[0], n[0],
              moving[1], n[1], moving[2], n[2], moving[3], n[3]);
}

}  // namespace
}  // namespace footfall
