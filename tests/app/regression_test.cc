#include "app/regression.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace footfall {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

RegressionCase Case(double mota, double id_switches, double idf1) {
  RegressionCase c;
  c.scenario = "crossing";
  c.tracker = "cui_laser";
  c.mota = mota;
  c.id_switches = id_switches;
  c.idf1 = idf1;
  return c;
}

TEST(RegressionTest, WorseAndBetterBeyondTheTolerance) {
  RegressionTolerance t;
  t.mota = 0.01, t.id_switches = 1, t.idf1 = 0.01;
  const RegressionCase expected = Case(0.7, 3, 0.6);
  // Within tolerance (inclusive) either way: ok.
  RegressionOutcome o = Compare(expected, Case(0.69, 4, 0.61), t);
  EXPECT_THAT(o.worse, IsEmpty());
  EXPECT_THAT(o.better, IsEmpty());
  // MOTA and IDF1 lower, switches higher: worse.
  o = Compare(expected, Case(0.6899, 5, 0.58), t);
  EXPECT_THAT(o.worse, ElementsAre("mota", "id_switches", "idf1"));
  // Fewer switches are better.
  o = Compare(expected, Case(0.7, 1, 0.6), t);
  EXPECT_THAT(o.better, ElementsAre("id_switches"));
  EXPECT_THAT(FormatRegressionTable({o}, t), ::testing::HasSubstr("crossing/cui_laser"));
}

TEST(RegressionTest, UpdatedFileReadsBackWithItsHeader) {
  RegressionFile file;
  file.tolerance.mota = 0.02;
  file.cases = {Case(0.681818, 3, 0.563912)};
  const std::string text = RegressionFileText(file, "# header\n");
  EXPECT_EQ(text,
            "# header\ntolerance: {mota: 0.02, id_switches: 0, idf1: 0.01}\ncases:\n"
            "  - {scenario: crossing, tracker: cui_laser, mota: 0.6818, id_switches: 3, "
            "idf1: 0.5639}\n");
  const RegressionFile back = ReadYamlText<RegressionFile>(text);
  ASSERT_EQ(back.cases.size(), 1u);
  EXPECT_DOUBLE_EQ(back.cases[0].mota, 0.6818);
  EXPECT_DOUBLE_EQ(back.tolerance.mota, 0.02);
}

}  // namespace
}  // namespace footfall
