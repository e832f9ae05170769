#include "app/sweep_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

namespace fs = std::filesystem;

TEST(SweepSummaryTest, IntervalIsStudentT) {
  // 1, 2, 3: mean 2, sample sd 1, t(0.975, 2 dof) = 4.302653 (tables), half
  // width 4.302653 / sqrt(3) = 2.484138.
  const MetricStats s = Stats({1, 2, 3});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(*s.mean, 2.0);
  EXPECT_NEAR(*s.low, 2.0 - 2.484138, 1e-6);
  EXPECT_NEAR(*s.high, 2.0 + 2.484138, 1e-6);
  const MetricStats one = Stats({0.5});
  EXPECT_DOUBLE_EQ(*one.mean, 0.5);
  EXPECT_FALSE(one.low.has_value());  // no interval from one value
  EXPECT_FALSE(Stats({}).mean.has_value());
}

class SweepSummaryFiles : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    plan_.keys = {"a", "b"};
    plan_.metrics = {"mota"};
    // a in {1, 2} x b in {x, y} x 2 seeds; mota = a / 10 + seed / 100; one run
    // failed (no value), one pending.
    int n = 0;
    for (const char* a : {"1", "2"}) {
      for (const char* b : {"x", "y"}) {
        for (int seed : {1, 2}) {
          plan_.runs.push_back({"r" + std::to_string(++n), static_cast<std::uint64_t>(seed), {a, b}});
        }
      }
    }
    for (const SweepRun& r : plan_.runs) {
      SweepResult result{&r, "done", {std::stod(r.values[0]) / 10 + r.seed / 100.0}, 1.0, 5.0, ""};
      if (r.name == "r8") result = {&r, "failed", {std::nullopt}, {}, {}, "boom"};
      results_.push_back(result);
    }
  }
  SweepPlan plan_;
  std::vector<SweepResult> results_;
};

TEST_F(SweepSummaryFiles, GroupsBySettingOverSeeds) {
  const std::vector<SettingSummary> s = Summarize(plan_, results_);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_THAT(s[0].values, ::testing::ElementsAre("1", "x"));
  EXPECT_EQ(s[0].runs, 2);
  EXPECT_NEAR(*s[0].metrics[0].mean, 0.115, 1e-12);
  EXPECT_EQ(s[3].runs, 1);  // its second seed failed
  EXPECT_NEAR(*s[3].metrics[0].mean, 0.21, 1e-12);
  EXPECT_FALSE(s[3].metrics[0].low.has_value());

  WriteSummaryCsv(plan_, s, root_ / "summary.csv");
  std::stringstream text;
  text << std::ifstream(root_ / "summary.csv").rdbuf();
  EXPECT_THAT(text.str(), ::testing::StartsWith("a,b,runs,mota_mean,mota_low,mota_high\n1,x,2,0.115,"));

  const auto plots = WriteSummaryPlots(plan_, s, root_ / "plots");
  ASSERT_EQ(plots.size(), 2u);  // mota against a, mota against b
  EXPECT_EQ(plots[0].filename(), "mota_vs_a.png");
  EXPECT_EQ(plots[1].filename(), "mota_vs_b.png");
  for (const auto& p : plots) EXPECT_GT(fs::file_size(p), 1000u);
}

}  // namespace
}  // namespace footfall
