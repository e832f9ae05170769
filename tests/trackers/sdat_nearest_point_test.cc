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

// `count` sweeps at 10 Hz of one return each, at t = k / 10 + 0.05; in the sweeps
// listed in `present` the return lies at (5, 0, 1), range 5 m, in the others
// 100 m away (within no one's radius), at the same range or, in the sweeps of
// `in_front`, at 2 m (something between the scanner and (5, 0, 1)). Returns
// whether sweep `index`'s return is moving.
bool IsMoving(const std::set<int>& present, const NearestPointConfig& config, int index,
              int count, const std::set<int>& in_front = {}) {
  NearestPointDetector detector(config, 1000.0);
  std::vector<LabelledSweep> out;
  for (int k = 0; k < count; ++k) {
    LaserSweep s;
    s.index = k;
    s.num_lasers = 1;
    s.t_start_s = 0.1 * k;
    s.t_end_s = 0.1 * k + 0.099;
    LaserReturn r;
    r.t_s = 0.1 * k + 0.05;
    r.has_return = true;
    r.range_m = in_front.count(k) ? 2.0 : 5.0;
    r.p_W = present.count(k) ? Eigen::Vector3d(5, 0, 1) : Eigen::Vector3d(100 + k, 0, 1);
    s.returns.push_back(r);
    for (LabelledSweep& l : detector.Add(s)) out.push_back(std::move(l));
  }
  for (LabelledSweep& l : detector.Flush()) out.push_back(std::move(l));
  EXPECT_EQ(out.size(), static_cast<std::size_t>(count));
  EXPECT_EQ(out[index].sweep.index, index);
  return out[index].moving[0];
}

bool MiddleIsMoving(const std::set<int>& present,
                    const NearestPointConfig& config = PaperValues()) {
  return IsMoving(present, config, 10, 21);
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

// static_min_each_side, at the default sp (window 0.667-1.167 s), 31 sweeps,
// the return of sweep 15: a walker who follows another along the same path
// 0.7-0.8 s behind finds the leader's returns where they stand only before
// them; static surface is there on both sides. A half needs no neighbour
// where something stood in front of the return all through it, nor where the
// capture has not seen it whole (its first and last 1.167 s).
TEST(NearestPointDetectorTest, EachHalfOfTheWindowTellsAFollowerFromStaticSurface) {
  NearestPointConfig paper, one, two;
  paper.static_min_each_side = 0;
  two.static_min_each_side = 2;
  ASSERT_EQ(one.static_min_each_side, 1);
  std::set<int> all;
  for (int k = 0; k < 31; ++k) all.insert(k);
  const auto moving = [&](const std::set<int>& present, const NearestPointConfig& config,
                          int index = 15, const std::set<int>& in_front = {}) {
    return IsMoving(present, config, index, 31, in_front);
  };
  EXPECT_FALSE(moving({7, 8, 15}, paper)) << "the two halves together";
  EXPECT_TRUE(moving({7, 8, 15}, one)) << "a follower";
  EXPECT_TRUE(moving({15, 22, 23}, one)) << "a leader";
  EXPECT_FALSE(moving({7, 8, 15, 22, 23}, one));
  EXPECT_FALSE(moving(all, one));
  EXPECT_FALSE(moving({7, 15, 23}, one)) << "one neighbour a side";
  EXPECT_TRUE(moving({7, 15, 23}, two));
  // Sweeps 4-8 are the half before: with the point gone there it is moving;
  // with something in front of it there, the half after decides.
  std::set<int> hidden = all;
  for (int k = 4; k <= 8; ++k) hidden.erase(k);
  EXPECT_TRUE(moving(hidden, one));
  EXPECT_FALSE(moving(hidden, one, 15, {4, 5, 6, 7, 8}));
  EXPECT_TRUE(moving(hidden, one, 15, {4, 5, 6, 7})) << "seen in sweep 8, absent";
  EXPECT_FALSE(moving(all, one, 2)) << "the capture's start: the half after alone";
  EXPECT_TRUE(moving({0, 1, 2}, one, 2));
  EXPECT_FALSE(moving(all, one, 28)) << "the capture's end: the half before alone";
  EXPECT_TRUE(moving({28, 29, 30}, one, 28));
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
