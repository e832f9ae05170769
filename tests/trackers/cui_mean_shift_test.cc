#include "trackers/cui/mean_shift.h"

#include <gtest/gtest.h>

#include "cui_image_util.h"
#include "trackers/cui/body_region.h"

namespace footfall {
namespace {

using testing::PaintedPerson;
using testing::PaintImage;
using testing::TestCamera;

// A red-and-blue person at (1, 3), 9.5 m from the camera, beside a
// green-and-grey one at (-1.5, 3.5); the target model is the red person's
// body region.
struct Scene {
  CameraCalibration camera = TestCamera();
  Eigen::Vector2d person_W{1.0, 3.0};
  CameraImage image =
      PaintImage(camera,
                 {{.ground_W = {1.0, 3.0}},
                  {.ground_W = {-1.5, 3.5}, .shirt = {30, 160, 40}, .trousers = {90, 90, 90}}},
                 0.0);
  CuiFusionConfig config;
  ColourHistogram Target() const {
    return *ComputeColourHistogram(image, *UsableBodyRegion(camera, person_W, config));
  }
};

TEST(CuiMeanShiftTest, AtThePersonItStaysAndMatchesPerfectly) {
  const Scene s;
  const auto r = MeanShiftTrack(s.image, s.camera, s.Target(), s.person_W, s.config);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->score, 1.0, 1e-6);
  EXPECT_LT((r->ground_W - s.person_W).norm(), 0.02);
}

TEST(CuiMeanShiftTest, ConvergesOntoTheColouredBlobFromAnOffsetStart) {
  const Scene s;
  // 30 cm sideways (about 11 px) and 30 cm in depth: inside the body region
  // (50 cm wide), as a prediction one step off would be.
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.3, 0.0), Eigen::Vector2d(-0.3, 0.0),
                                        Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d(0.2, -0.3)}) {
    const auto r = MeanShiftTrack(s.image, s.camera, s.Target(), s.person_W + offset, s.config);
    ASSERT_TRUE(r.has_value()) << offset.transpose();
    // Sideways, a pixel is 2.7 cm at 9.5 m; in depth the ground point under
    // the region's centre moves about 15 cm per pixel at this view, and
    // mean-shift stops within its 0.5 px epsilon: 10 cm across, 20 cm along.
    const Eigen::Vector2d err = r->ground_W - s.person_W;
    EXPECT_LT(std::abs(err.x()), 0.10) << offset.transpose();
    EXPECT_LT(std::abs(err.y()), 0.20) << offset.transpose();
    EXPECT_GT(r->score, 0.9) << offset.transpose();
    EXPECT_GT(r->iterations, 0);
  }
}

TEST(CuiMeanShiftTest, AnotherPersonsModelMatchesBadly) {
  const Scene s;
  const Eigen::Vector2d other_W(-1.5, 3.5);
  const ColourHistogram green =
      *ComputeColourHistogram(s.image, *UsableBodyRegion(s.camera, other_W, s.config));
  const auto r = MeanShiftTrack(s.image, s.camera, green, s.person_W, s.config);
  ASSERT_TRUE(r.has_value());
  EXPECT_LT(r->score, 0.1);
}

TEST(CuiMeanShiftTest, NoResultWhereTheBodyRegionIsOutOfTheImage) {
  const Scene s;
  EXPECT_FALSE(MeanShiftTrack(s.image, s.camera, s.Target(), {30.0, 3.0}, s.config));
  EXPECT_FALSE(MeanShiftTrack(s.image, s.camera, s.Target(), {0.0, -7.0}, s.config));  // behind
}

}  // namespace
}  // namespace footfall
