#include "render/ground_truth_images.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "render/camera_recorder.h"
#include "render/scene_mesh.h"
#include "tests/render/render_test_util.h"

namespace footfall {
namespace {

using testing::AdvanceWorld;
using testing::PlazaCameraPose;
using testing::RenderPlaza;
using testing::RenderTestDir;

// What the files say at pixel (u, v), read back as a user would.
struct GtPixel {
  HitLabel label;
  std::uint16_t depth_mm{0};
};
GtPixel At(const cv::Mat& instance_bgr, const cv::Mat& depth, int u, int v) {
  const cv::Vec3b& p = instance_bgr.at<cv::Vec3b>(v, u);  // B, G, R
  const std::uint32_t code = (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[1]} << 8) | p[0];
  return {DecodeInstance(code), depth.at<std::uint16_t>(v, u)};
}

// z_C of the point where the ray through pixel (u, v) meets the plane
// n . p = d (world frame): the exact depth of that pixel's centre.
double DepthOnPlane(const CameraCalibration& c, int u, int v, const Eigen::Vector3d& n, double d) {
  const Eigen::Vector3d ray = c.RayDirectionW({double(u), double(v)});
  const double s = (d - n.dot(c.position_W())) / n.dot(ray);
  return (c.X_WC.inverse() * (c.position_W() + s * ray)).z();
}

std::pair<int, int> Pixel(const CameraCalibration& c, const Eigen::Vector3d& p_W) {
  const auto uv = c.Project(p_W);
  EXPECT_TRUE(uv.has_value());
  return {static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y()))};
}

TEST(GroundTruthImagesTest, KnownSceneGivesExpectedIdsAndDepthsInTheFiles) {
  const auto dir = RenderTestDir("gt_images");
  World world(RenderPlaza(30), 3, 40.0, dir);
  const double t_s = 25.0;
  AdvanceWorld(world, t_s);
  // The plaza camera (10, -8, 5) m, looking north 30 degrees down, and a wall
  // (static element 2: the ground is 1) along y = 30 m, south face at 29.9 m.
  const CameraConfig config;
  const CameraCalibration camera = MakeCameraCalibration(config, PlazaCameraPose());
  SceneConfig scene;
  scene.walls.push_back(
      {.name = "north", .from_m = {-40, 30}, .to_m = {60, 30}, .height_m = 2, .thickness_m = 0.2});
  CameraRenderer renderer(scene, config, camera, "cam0", 1);
  const CameraFrame f = renderer.Render(world, 7, t_s);
  {
    GroundTruthImageWriter writer(dir, "cam0");
    writer.Write(f);
    EXPECT_FALSE(std::filesystem::exists(dir / "camera_cam0_gt"));  // not before Commit
    writer.Commit();
  }
  const cv::Mat instance =
      cv::imread((dir / "camera_cam0_gt/instance_000007.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth =
      cv::imread((dir / "camera_cam0_gt/depth_000007.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(instance.type(), CV_8UC3);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(instance.cols, 640);
  ASSERT_EQ(depth.rows, 480);

  // Sky: the top row looks 4.6 degrees above the horizon (30 degrees down,
  // half the vertical field atan(240 / 347.7) = 34.6 degrees): code 0, depth 0.
  const GtPixel sky = At(instance, depth, 320, 0);
  EXPECT_EQ(sky.label, (HitLabel{HitKind::kNothing, 0}));
  EXPECT_EQ(sky.depth_mm, 0);

  // Ground (static 1) at (10.5, -3, 0), between two southern gates where
  // nobody walks: 5 m ahead and 5 m below the camera, so
  // z_C = 5 cos 30 + 5 sin 30 = 6.830 m for the point itself; the pixel
  // centre's own ground point is checked to the rounding of 1 mm (plus 1 mm
  // for the depth buffer's float precision).
  {
    const auto [u, v] = Pixel(camera, {10.5, -3, 0});
    const GtPixel g = At(instance, depth, u, v);
    EXPECT_EQ(g.label, (HitLabel{HitKind::kStatic, 1}));
    const double z_m = DepthOnPlane(camera, u, v, Eigen::Vector3d::UnitZ(), 0.0);
    EXPECT_NEAR(z_m, 5 * std::cos(M_PI / 6) + 5 * std::sin(M_PI / 6), 0.02);  // half a pixel
    EXPECT_NEAR(g.depth_mm, 1000 * z_m, 2.0);
  }
  // Wall (static 2) at (10, 29.9, 1): 37.9 m ahead, 4 m below the camera,
  // z_C = 37.9 cos 30 + 4 sin 30 = 34.82 m; the sight line passes 2 m above
  // the plaza's far edge, over everyone's head.
  {
    const auto [u, v] = Pixel(camera, {10, 29.9, 1.0});
    const GtPixel w = At(instance, depth, u, v);
    EXPECT_EQ(w.label, (HitLabel{HitKind::kStatic, 2}));
    const double z_m = DepthOnPlane(camera, u, v, Eigen::Vector3d::UnitY(), 29.9);
    EXPECT_NEAR(z_m, 37.9 * std::cos(M_PI / 6) + 4 * std::sin(M_PI / 6), 0.1);  // half a pixel
    // The depth buffer's 24 bits resolve about 3 mm at 35 m (near 5 cm).
    EXPECT_NEAR(w.depth_mm, 1000 * z_m, 5.0);
  }
  // A person: the one with the most visible pixels (nearest, unoccluded),
  // at the image of the point 1 m above their ground point (the belly): their
  // id, at a depth within their body's half depth (0.2 m) of that point's.
  const auto nearest = std::max_element(
      f.persons.begin(), f.persons.end(),
      [](const PersonInImage& a, const PersonInImage& b) { return a.pixels < b.pixels; });
  ASSERT_NE(nearest, f.persons.end());
  ASSERT_GT(nearest->pixels, 200);
  {
    const Eigen::Vector2d ground = world.AgentAt(nearest->id, t_s)->p_W;
    const Eigen::Vector3d belly(ground.x(), ground.y(), 1.0);
    const auto [u, v] = Pixel(camera, belly);
    const GtPixel p = At(instance, depth, u, v);
    EXPECT_EQ(p.label, (HitLabel{HitKind::kPerson, nearest->id}));
    EXPECT_NEAR(p.depth_mm, 1000 * (camera.X_WC.inverse() * belly).z(), 200.0);
  }
  // And every pixel as the frame has it in memory: the files are lossless.
  int mismatches = 0, persons = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const GtPixel g = At(instance, depth, u, v);
      const std::size_t i = static_cast<std::size_t>(v) * 640 + u;
      mismatches += g.label != f.label(u, v) || g.depth_mm != DepthMillimetres(f.depth_m[i]);
      persons += g.label.kind == HitKind::kPerson;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(persons, 1000);
}

TEST(GroundTruthImagesTest, DepthEncoding) {
  EXPECT_EQ(DepthMillimetres(std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(DepthMillimetres(6.8304f), 6830);
  EXPECT_EQ(DepthMillimetres(0.0001f), 1);  // a surface is never the sky
  EXPECT_EQ(DepthMillimetres(65.5344f), 65534);
  EXPECT_EQ(DepthMillimetres(900.0f), 65535);  // 65.535 m and farther
}

TEST(GroundTruthImagesTest, RecorderWritesTheFolderOnlyWhenAskedAndOnlyAtFinish) {
  const auto dir = RenderTestDir("gt_recorder");
  World world(World::Config{}, 1, 5.0, dir);
  CameraConfig config;
  config.write_ground_truth_images = true;
  {
    CameraRecorder camera(SceneConfig{}, config, PlazaCameraPose() * CameraFromSensorFrame(),
                          "cam0", 3, dir);
    for (int k = 0; k < 3; ++k) {
      world.AdvanceTo(camera.FrameTime(k));
      camera.Frame(world, camera.FrameTime(k));
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "camera_cam0_gt"));
    camera.Finish();
  }
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "camera_cam0_gt")) {
    files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_THAT(files, ::testing::ElementsAre("depth_000000.png", "depth_000001.png",
                                            "depth_000002.png", "instance_000000.png",
                                            "instance_000001.png", "instance_000002.png"));
  // Abandoned (no Finish) or not asked for: no folder, no temporary left.
  const auto other = RenderTestDir("gt_recorder_abandoned");
  {
    CameraRecorder camera(SceneConfig{}, config, PlazaCameraPose() * CameraFromSensorFrame(),
                          "cam1", 3, other);
    camera.Frame(world, 0.0);
  }
  {
    CameraRecorder camera(SceneConfig{}, CameraConfig{},
                          PlazaCameraPose() * CameraFromSensorFrame(), "cam2", 3, other);
    camera.Frame(world, 0.0);
    camera.Finish();
  }
  for (const auto& e : std::filesystem::directory_iterator(other)) {
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(::testing::HasSubstr("_gt")));
  }
}

TEST(GroundTruthImagesTest, ScenarioKeyIsOffByDefault) {
  EXPECT_FALSE(CameraConfig{}.write_ground_truth_images);
  EXPECT_TRUE(
      ReadYamlText<CameraConfig>("write_ground_truth_images: true\n").write_ground_truth_images);
}

}  // namespace
}  // namespace footfall
