#include "metrics/detection_rows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace footfall {
namespace {

Detection Row(std::int64_t frame, std::int64_t id, int line, double x_m) {
  Detection d;
  d.frame = frame;
  d.id = id;
  d.line = line;
  d.x_m = x_m;
  d.y_m = -x_m;
  d.returns = 2 * id;
  return d;
}

TEST(DetectionRowsTest, KeepsOnlyTheColumnsAsked) {
  DetectionRows rows;
  DetectionRows::Columns columns;
  columns.world = true;
  columns.returns = true;
  rows.Reserve(2, columns);
  Detection with_time = Row(3, 7, 2, 1.5);
  with_time.t_s = 0.3;  // not kept: no t_s column
  rows.Append(with_time, columns);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows.x_m.size(), 1u);
  EXPECT_TRUE(rows.t_s.empty());
  EXPECT_TRUE(rows.box.empty());
  const Detection d = rows[0];
  EXPECT_EQ(d.frame, 3);
  EXPECT_EQ(d.id, 7);
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.x_m, 1.5);
  EXPECT_EQ(d.y_m, -1.5);
  EXPECT_EQ(d.returns, 14);
  // The columns not kept read as Detection's defaults.
  const Detection defaults;
  EXPECT_TRUE(std::isnan(d.t_s));
  EXPECT_EQ(d.box.width_px, defaults.box.width_px);
  EXPECT_EQ(d.class_id, defaults.class_id);
  EXPECT_EQ(d.confidence, defaults.confidence);
  EXPECT_EQ(d.in_roi, defaults.in_roi);
  EXPECT_EQ(d.pixels, defaults.pixels);
  EXPECT_TRUE(std::isnan(d.visibility));
}

TEST(DetectionRowsTest, PermuteMovesWholeRowsAndIterationReadsThem) {
  DetectionRows rows;
  DetectionRows::Columns columns;
  columns.world = true;
  columns.returns = true;
  for (int k = 0; k < 3; ++k) rows.Append(Row(10 - k, k + 1, k + 2, 0.5 * k), columns);
  rows.Permute({2, 0, 1});
  std::vector<std::int64_t> ids;
  for (const Detection& d : rows) {
    ids.push_back(d.id);
    EXPECT_EQ(d.frame, 11 - d.id);
    EXPECT_EQ(d.line, d.id + 1);
    EXPECT_EQ(d.x_m, 0.5 * (d.id - 1));
    EXPECT_EQ(d.returns, 2 * d.id);
  }
  EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 1, 2}));
}

}  // namespace
}  // namespace footfall
