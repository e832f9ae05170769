#include "render/camera_recorder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "base/input_error.h"
#include "sensors/io/camera_calibration_io.h"
#include "sensors/io/video_reader.h"
#include "tests/render/render_test_util.h"

namespace footfall {
namespace {

using testing::AdvanceWorld;
using testing::PlazaCameraPose;
using testing::RenderPlaza;
using testing::RenderTestDir;

std::string Read(const std::filesystem::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// The recorded camera: the defaults with a little sensor noise, so that
// every pixel of a lossless video matters; `codec` and `ellipses` as
// CameraConfig's video_codec and video_ellipses.
CameraConfig NoisyCamera(const std::string& codec = "h264", bool ellipses = true) {
  CameraConfig config;
  config.noise_sigma = 2.0;
  config.video_codec = codec;
  config.video_ellipses = ellipses;
  return config;
}

// Records `frames` frames from t = 10 s on (frame k at k / fps is the
// recorder's own clock, so the world starts 10 s early by advancing first);
// returns the rendered images.
std::vector<CameraImage> Record(const std::filesystem::path& dir, int frames,
                                const CameraConfig& config = NoisyCamera()) {
  World world(RenderPlaza(30), 3, 40.0, dir);
  const Eigen::Isometry3d X_WC = PlazaCameraPose() * CameraFromSensorFrame();
  CameraRecorder camera(SceneConfig{}, config, X_WC, "cam0", 3, dir);
  std::vector<CameraImage> images;
  for (std::int64_t k = 0; k < frames; ++k) {
    const double t_s = camera.FrameTime(k);
    world.AdvanceTo(t_s);
    camera.Frame(world, t_s);
    images.push_back(camera.latest().image);
    for (const PersonInImage& p : camera.latest().persons) {
      EXPECT_EQ(camera.Pixels(p.id), p.pixels);
    }
  }
  camera.Finish();
  return images;
}

TEST(CameraRecorderTest, WritesVideoCsvAndCalibration) {
  const auto dir = RenderTestDir("recorder");
  Record(dir, 150);  // 10 s at 15 fps: people enter the plaza
  const std::string csv = Read(dir / "camera_cam0.csv");
  EXPECT_THAT(csv, ::testing::StartsWith(std::string(kCameraCsvHeader) + "\n"));
  EXPECT_THAT(csv, ::testing::HasSubstr("\n149,9.933333333333334,"));
  const CameraCalibrationFile cal = ReadCameraCalibration(dir / "camera_cam0.yaml");
  EXPECT_TRUE(cal.has_pose);
  EXPECT_NEAR((cal.calibration.position_W() - Eigen::Vector3d(10, -8, 5)).norm(), 0, 1e-12);
  ASSERT_TRUE(std::filesystem::is_regular_file(dir / "camera_cam0.mp4"));
  EXPECT_GT(std::filesystem::file_size(dir / "camera_cam0.mp4"), 1000u);
  // No temporary files are left.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(::testing::HasSubstr(".tmp-")));
  }
}

TEST(CameraRecorderTest, FfprobeReadsTheVideo) {
  if (std::system("ffprobe -version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ffprobe is not installed (scripts/install-deps installs ffmpeg)";
  }
  const auto dir = RenderTestDir("ffprobe");
  Record(dir, 30);
  const std::string video = (dir / "camera_cam0.mp4").string();
  // ffprobe decodes every frame and counts them; any error fails the test.
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 "
      "-show_entries stream=nb_read_frames,width,height -of csv=p=0 '" +
      video + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  EXPECT_EQ(::pclose(pipe), 0) << out;
  EXPECT_EQ(out, "640,480,30\n");
}

TEST(CameraRecorderTest, SameRunGivesByteIdenticalFiles) {
  const auto a = RenderTestDir("same_a"), b = RenderTestDir("same_b");
  Record(a, 20);
  Record(b, 20);
  for (const char* file : {"camera_cam0.mp4", "camera_cam0.csv", "camera_cam0.yaml"}) {
    EXPECT_EQ(Read(a / file), Read(b / file)) << file;
  }
  // FFV1 in AVI too (Matroska would write a random segment id).
  const auto c = RenderTestDir("same_c"), d = RenderTestDir("same_d");
  Record(c, 5, NoisyCamera("ffv1"));
  Record(d, 5, NoisyCamera("ffv1"));
  EXPECT_EQ(Read(c / "camera_cam0.avi"), Read(d / "camera_cam0.avi"));
}

TEST(CameraRecorderTest, Ffv1VideoReadsBackBitIdentical) {
  const auto dir = RenderTestDir("ffv1");
  const std::vector<CameraImage> rendered = Record(dir, 15, NoisyCamera("ffv1", false));
  EXPECT_EQ(CameraVideoFile("cam0", NoisyCamera("ffv1")), "camera_cam0.avi");
  EXPECT_FALSE(std::filesystem::exists(dir / "camera_cam0.mp4"));
  // What `footfall track cui --video` reads: every frame exactly as the run's
  // trackers saw it (FFV1 is lossless; noise_sigma makes every pixel matter).
  VideoReader video(dir / "camera_cam0.avi", "cam0", {});
  EXPECT_EQ(video.fps(), 15.0);
  std::size_t k = 0;
  for (std::optional<CameraImage> image = video.Next(); image; image = video.Next(), ++k) {
    ASSERT_LT(k, rendered.size());
    EXPECT_EQ(image->t_s, rendered[k].t_s);
    EXPECT_TRUE(image->rgb == rendered[k].rgb) << "frame " << k;
  }
  EXPECT_EQ(k, rendered.size());
}

TEST(CameraRecorderTest, EllipsesAreDrawnByDefault) {
  const auto dir = RenderTestDir("ellipses");
  const std::vector<CameraImage> rendered = Record(dir, 30, NoisyCamera("ffv1"));
  VideoReader video(dir / "camera_cam0.avi", "cam0", {});
  int differing = 0;
  std::size_t k = 0;
  for (std::optional<CameraImage> image = video.Next(); image; image = video.Next(), ++k) {
    ASSERT_LT(k, rendered.size());
    differing += image->rgb != rendered[k].rgb;
  }
  // People walk into the plaza within the 2 s: their ellipses are in the video.
  EXPECT_GT(differing, 0);
}

TEST(CameraRecorderTest, WithoutFinishNothingIsLeft) {
  const auto dir = RenderTestDir("abandoned");
  {
    World world(World::Config{}, 1, 5.0, dir);
    CameraRecorder camera(SceneConfig{}, CameraConfig{},
                          PlazaCameraPose() * CameraFromSensorFrame(), "cam0", 3, dir);
    camera.Frame(world, 0.0);
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(::testing::HasSubstr("camera")));
  }
}

TEST(CameraConfigTest, DefaultsFollowThePaper) {
  const CameraConfig c;
  const double f = FocalLengthFromDiagonalFov(c.width_px, c.height_px, c.diagonal_fov_deg);
  // 400 px half diagonal / tan(49 deg).
  EXPECT_NEAR(f, 347.72, 0.01);
  EXPECT_EQ(c.fps, 15.0);
  EXPECT_TRUE(c.distortion.IsZero());
  const CameraCalibration cal = MakeCameraCalibration(c, Eigen::Isometry3d::Identity());
  EXPECT_EQ(cal.intrinsics.cx_px, 319.5);
}

TEST(CameraConfigTest, ReadsAndRejectsKeys) {
  const CameraConfig c = ReadYamlText<CameraConfig>("fps: 30\nk1: -0.2\nnoise_sigma: 2\n");
  EXPECT_EQ(c.fps, 30.0);
  EXPECT_EQ(c.distortion.k1, -0.2);
  EXPECT_THAT([] { ReadYamlText<CameraConfig>("fps: 0\n"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("fps")));
  EXPECT_THAT([] { ReadYamlText<CameraConfig>("motion_blur_subframes: 4\nexposure_s: 0\n"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("exposure_s > 0")));
  EXPECT_THAT([] { ReadYamlText<CameraConfig>("video_codec: vp9\n"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("video_codec")));
  EXPECT_THAT([] { ReadYamlText<CameraConfig>("fov_deg: 90\n"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("fov_deg")));
  // Written and read back unchanged (no empty calibration path is written).
  const CameraConfig back = ReadYamlText<CameraConfig>(WriteYaml(c));
  EXPECT_EQ(back.fps, 30.0);
  EXPECT_EQ(back.distortion.k1, -0.2);
}

}  // namespace
}  // namespace footfall
