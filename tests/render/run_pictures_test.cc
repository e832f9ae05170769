#include "render/run_pictures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/render/render_test_util.h"

namespace footfall {
namespace {

using testing::RenderTestDir;

// Two persons walking across a 10 m square for 4 s at 10 Hz, one track
// following the first.
RunPictureInputs TwoWalkers() {
  RunPictureInputs in;
  in.duration_s = 4.0;
  in.roi = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  in.scene.walls.push_back({.name = "w", .from_m = {-1, 11}, .to_m = {11, 11}});
  in.scene.pillars.push_back({.name = "p", .center_m = {5, 5}});
  for (int k = 0; k <= 40; ++k) {
    const double t = k * 0.1;
    in.ground_truth.push_back({t, 1, 1.0 + 1.3 * t, 2.0});
    in.ground_truth.push_back({t, 2, 8.0, 1.0 + 1.2 * t});
    in.tracks.push_back({t, 7, 1.05 + 1.3 * t, 2.1});
    // Returns on the first walker's legs and on the wall.
    in.laser.push_back({t, 1.0 + 1.3 * t, 2.1, HitKind::kPerson, 1});
    in.laser.push_back({t, 1.0 + 1.3 * t, 1.9, HitKind::kPerson, 1});
    in.laser.push_back({t, 0.25 * k - 1.0, 9.0, HitKind::kStatic, 2});
  }
  return in;
}

bool FfprobeReads(const std::filesystem::path& video) {
  return std::system(("ffprobe -v error -count_frames -i '" + video.string() + "' > /dev/null 2>&1")
                         .c_str()) == 0;
}

TEST(RunPicturesTest, WritesReadablePicturesAndVideos) {
  const auto dir = RenderTestDir("pictures");
  const RunPictureInputs in = TwoWalkers();
  WriteDensityMap(dir / "density.png", in);
  WriteSpaceTime(dir / "spacetime.png", in);
  WriteBirdsEyeVideo(dir / "birdseye.mp4", in, 10.0);
  WriteLaserDensityMap(dir / "density_laser.png", in);
  const cv::Mat laser = cv::imread((dir / "density_laser.png").string());
  ASSERT_FALSE(laser.empty());
  // The walker's trail is coloured, the returns at y = 9 m are static, not
  // moving points. Bounds: ground truth, tracks and the region of interest
  // plus 2 m, [-2, 12] x [-2, 12]: 800 / 14 px per metre, north up.
  const double px_per_m = 800.0 / 14.0;
  auto lit = [&](double x, double y) {  // lit pixels within 0.15 m of (x, y)
    const cv::Rect r(static_cast<int>((x + 2.0 - 0.15) * px_per_m),
                     static_cast<int>((12.0 - y - 0.15) * px_per_m),
                     static_cast<int>(0.3 * px_per_m), static_cast<int>(0.3 * px_per_m));
    cv::Mat grey;
    cv::cvtColor(laser(r), grey, cv::COLOR_BGR2GRAY);
    return cv::countNonZero(grey);
  };
  EXPECT_GT(lit(5.0, 2.0), 0);
  EXPECT_EQ(lit(5.0, 9.0), 0);
  const cv::Mat density = cv::imread((dir / "density.png").string());
  const cv::Mat spacetime = cv::imread((dir / "spacetime.png").string());
  ASSERT_FALSE(density.empty());
  ASSERT_FALSE(spacetime.empty());
  EXPECT_GE(std::max(density.cols, density.rows), 800);
  EXPECT_GT(std::filesystem::file_size(dir / "birdseye.mp4"), 1000u);
  if (std::system("ffprobe -version > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(FfprobeReads(dir / "birdseye.mp4"));
  }
}

TEST(RunPicturesTest, CameraVideoOfAnEmptyWorld) {
  const auto dir = RenderTestDir("camera_video");
  RunPictureInputs in = TwoWalkers();
  World world(World::Config{}, 1, in.duration_s, dir);
  CameraConfig config;
  const CameraCalibration camera = MakeCameraCalibration(config, AutomaticCameraPose(in, config));
  WriteCameraVideo(dir / "camera_auto.mp4", world, in, config, camera, "auto", 1);
  EXPECT_GT(std::filesystem::file_size(dir / "camera_auto.mp4"), 1000u);
  // The automatic camera sees the area's centre in the middle of its image.
  const auto centre = camera.Project({5, 5, 0});
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 319.5, 1.0);
  EXPECT_NEAR(centre->y(), 239.5, 1.0);
  // ... and the near edge of the area inside the image.
  const auto near_edge = camera.Project({5, -2, 0});
  ASSERT_TRUE(near_edge.has_value());
  EXPECT_LT(near_edge->y(), 479.5);
}

}  // namespace
}  // namespace footfall
