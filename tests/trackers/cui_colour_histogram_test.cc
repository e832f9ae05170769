#include "trackers/cui/colour_histogram.h"

#include <gtest/gtest.h>

#include <numeric>

namespace footfall {
namespace {

// An 8 x 8 image: columns 0-3 pure red (bin 15 * 256 = 3840), columns 4-7
// (0, 16, 32), which falls in bin 0 * 256 + 1 * 16 + 2 = 18.
CameraImage TwoColourImage() {
  CameraImage image{
      .camera = "test", .frame = 0, .t_s = 0, .width_px = 8, .height_px = 8, .rgb = {}};
  for (int v = 0; v < 8; ++v) {
    for (int u = 0; u < 8; ++u) {
      const bool left = u < 4;
      image.rgb.push_back(left ? 255 : 0);
      image.rgb.push_back(left ? 0 : 16);
      image.rgb.push_back(left ? 0 : 32);
    }
  }
  return image;
}

TEST(CuiColourHistogramTest, FourBitsPerChannelGive4096Bins) {
  EXPECT_EQ(kColourBins, 4096);  // paper: N = 2^(4x3)
  EXPECT_EQ(ColourBin(255, 0, 0), 3840);
  EXPECT_EQ(ColourBin(0, 16, 32), 18);
  EXPECT_EQ(ColourBin(15, 15, 15), 0);  // the low 4 bits are dropped
  EXPECT_EQ(ColourBin(255, 255, 255), 4095);
}

TEST(CuiColourHistogramTest, CoarserQuantizationUsesTheFirstBinsOnly) {
  // 2 bits per channel: 4 levels, 64 bins; the low 6 bits are dropped.
  EXPECT_EQ(ColourBin(255, 0, 0, 2), 3 * 16);
  EXPECT_EQ(ColourBin(0, 16, 32, 2), 0);
  EXPECT_EQ(ColourBin(0, 64, 128, 2), 1 * 4 + 2);
  EXPECT_EQ(ColourBin(255, 255, 255, 2), 63);
  const CameraImage image = TwoColourImage();
  const auto all = ComputeColourHistogram(
      image, {.x_px = 3.5, .y_px = 3.5, .w_px = 100, .h_px = 100}, /*bits=*/2);
  ASSERT_TRUE(all.has_value());
  EXPECT_FLOAT_EQ(all->bins[48], 0.5f);
  EXPECT_FLOAT_EQ(all->bins[0], 0.5f);
  EXPECT_NEAR(std::accumulate(all->bins.begin(), all->bins.begin() + 64, 0.0), 1.0, 1e-6);
}

TEST(CuiColourHistogramTest, CountsThePixelsInsideTheEllipseNormalised) {
  const CameraImage image = TwoColourImage();
  // An ellipse over the whole image: half the pixels in each colour's bin.
  const auto all =
      ComputeColourHistogram(image, {.x_px = 3.5, .y_px = 3.5, .w_px = 100, .h_px = 100});
  ASSERT_TRUE(all.has_value());
  EXPECT_FLOAT_EQ(all->bins[3840], 0.5f);
  EXPECT_FLOAT_EQ(all->bins[18], 0.5f);
  EXPECT_NEAR(std::accumulate(all->bins.begin(), all->bins.end(), 0.0), 1.0, 1e-6);
  // A narrow ellipse over columns 0.25 .. 2.75 sees red only, whichever of
  // its border pixels the rasteriser includes (none lies right of column 3).
  const auto left =
      ComputeColourHistogram(image, {.x_px = 1.5, .y_px = 3.5, .w_px = 2.5, .h_px = 7});
  ASSERT_TRUE(left.has_value());
  EXPECT_FLOAT_EQ(left->bins[3840], 1.0f);
  // Off the image: no histogram.
  EXPECT_FALSE(ComputeColourHistogram(image, {.x_px = 50, .y_px = 50, .w_px = 4, .h_px = 4}));
}

TEST(CuiColourHistogramTest, BhattacharyyaDistanceAndMatchingScoreAsThePaperDefinesThem) {
  ColourHistogram one_bin, two_bins, other;
  one_bin.bins[0] = 1.0f;
  two_bins.bins[0] = two_bins.bins[1] = 0.5f;
  other.bins[7] = 1.0f;
  // Same: D = 0, P_M = 1. Disjoint: D = 1, P_M = exp(-10).
  EXPECT_NEAR(BhattacharyyaDistance(one_bin, one_bin), 0.0, 1e-6);
  EXPECT_NEAR(BhattacharyyaDistance(one_bin, other), 1.0, 1e-6);
  EXPECT_NEAR(MatchingScore(1.0, 10.0), 4.5399929762e-05, 1e-15);
  // Half overlap: BC = sqrt(1 * 0.5) = 0.70711, D = sqrt(1 - BC) = 0.54120,
  // P_M = exp(-10 D^2) = exp(-2.92893) = 0.053454 (float histograms: 1e-6).
  const double d = BhattacharyyaDistance(one_bin, two_bins);
  EXPECT_NEAR(d, 0.5411961, 1e-6);
  EXPECT_NEAR(MatchingScore(d, 10.0), 0.0534541, 1e-6);
}

}  // namespace
}  // namespace footfall
