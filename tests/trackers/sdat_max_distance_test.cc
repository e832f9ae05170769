#include "trackers/sdat/max_distance.h"

#include <gtest/gtest.h>

#include "sdat_synthetic_scene.h"

namespace footfall {
namespace {

LaserSweep OneReturn(int k, double range_m, double azimuth_deg = 10.0) {
  LaserSweep s;
  s.index = k;
  s.num_lasers = 1;
  s.t_start_s = 0.1 * k;
  s.t_end_s = 0.1 * k + 0.099;
  LaserReturn r;
  r.t_s = s.t_start_s;
  r.beam = 0;
  r.azimuth_deg = azimuth_deg;
  r.has_return = true;
  r.range_m = range_m;
  s.returns.push_back(r);
  return s;
}

// A return in front of the furthest range its laser saw in its azimuth bin
// (by more than the 0.3 m margin) is moving; the map looks 2 s ahead.
TEST(MaxDistanceDetectorTest, ReturnsInFrontOfTheFurthestRangeAreMoving) {
  MaxDistanceDetector detector(MaxDistanceConfig{}, 100.0);
  std::vector<LabelledSweep> out;
  const double ranges[] = {8.0, 10.0, 9.8, 9.6, 4.0};
  for (int k = 0; k < 5; ++k) {
    for (LabelledSweep& l : detector.Add(OneReturn(k, ranges[k]))) out.push_back(std::move(l));
  }
  EXPECT_TRUE(out.empty()) << "0.5 s of data: nothing has its 2 s look-ahead yet";
  for (LabelledSweep& l : detector.Flush()) out.push_back(std::move(l));
  ASSERT_EQ(out.size(), 5u);
  EXPECT_DOUBLE_EQ(detector.max_range_m(0, 10.1), 10.0);  // same 0.25-degree bin
  EXPECT_DOUBLE_EQ(detector.max_range_m(0, 10.3), 0.0);   // the next bin: nothing seen
  EXPECT_TRUE(out[0].moving[0]);   // 8 m, 2 m in front of the 10 m seen later
  EXPECT_FALSE(out[1].moving[0]);  // the furthest itself
  EXPECT_FALSE(out[2].moving[0]);  // 0.2 m in front: within the margin
  EXPECT_TRUE(out[3].moving[0]);   // 0.4 m in front
  EXPECT_TRUE(out[4].moving[0]);
}

// The synthetic scene, sweeps 10-29: walls static (nothing lies behind them);
// people and the car in front of the walls moving, all of them; the fence is
// the method's known failure (Sec. 4.1, "penetrable objects"): a ray passes
// it 60% of the time and finds the wall behind, so every fence return is
// labelled moving.
TEST(MaxDistanceDetectorTest, SyntheticSceneLabelsFencesMoving) {
  const std::vector<LaserSweep> sweeps = testing::SdatScene::Sweeps(40);
  MaxDistanceDetector detector(MaxDistanceConfig{}, 30.0);
  std::vector<LabelledSweep> out;
  for (const LaserSweep& s : sweeps) {
    for (LabelledSweep& l : detector.Add(s)) out.push_back(std::move(l));
  }
  const auto [n, moving] = testing::SdatScene::CountByKind(out, 10, 30);  // wall, fence, person, car
  ASSERT_GT(n[1], 100);
  EXPECT_EQ(moving[0], 0);
  EXPECT_EQ(moving[1], n[1]);
  EXPECT_EQ(moving[2], n[2]);
  EXPECT_EQ(moving[3], n[3]);
}

}  // namespace
}  // namespace footfall
