#include "render/camera_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/scene_mesh.h"
#include "tests/render/render_test_util.h"

namespace footfall {
namespace {

using testing::AdvanceWorld;
using testing::PlazaCameraPose;
using testing::RenderPlaza;
using testing::RenderTestDir;

World EmptyWorld() { return World(World::Config{}, 1, 10.0, RenderTestDir("empty")); }

CameraCalibration Calibration(const CameraConfig& config, const Eigen::Isometry3d& X_WS) {
  return MakeCameraCalibration(config, X_WS);
}

// A small box (a marker) centred at p_W: the centre pixel of its image must
// show it.
SceneConfig MarkerScene(const Eigen::Vector3d& p_W, double size_m) {
  SceneConfig scene;
  scene.boxes.push_back({.name = "marker",
                         .center_m = p_W.head<2>(),
                         .size_m = {size_m, size_m, size_m},
                         .elevation_m = p_W.z() - 0.5 * size_m,
                         .material = {.color_rgb = {1.0, 0.0, 0.0}}});
  return scene;
}

// The pixels showing label (kind, id).
struct Blob {
  int count{0};
  double mean_u{0}, mean_v{0};
};
Blob Find(const CameraFrame& f, HitLabel label) {
  Blob b;
  for (int v = 0; v < f.image.height_px; ++v) {
    for (int u = 0; u < f.image.width_px; ++u) {
      if (f.label(u, v) != label) continue;
      ++b.count;
      b.mean_u += u;
      b.mean_v += v;
    }
  }
  if (b.count > 0) {
    b.mean_u /= b.count;
    b.mean_v /= b.count;
  }
  return b;
}

TEST(CameraRendererTest, MarkerIsDrawnWhereItProjects) {
  World world = EmptyWorld();
  const Eigen::Isometry3d X_WS = PoseConfig{.position_m = {0, 0, 2}, .pitch_deg = 20}.ToIsometry();
  CameraConfig config;
  const CameraCalibration camera = Calibration(config, X_WS);
  // Markers at several places across the image, one at a time.
  for (const Eigen::Vector3d& p_W : {Eigen::Vector3d(10, 0, 0.5), Eigen::Vector3d(8, 5, 1.5),
                                     Eigen::Vector3d(6, -4, 0.2), Eigen::Vector3d(12, 3.3, 2.7)}) {
    CameraRenderer renderer(MarkerScene(p_W, 0.1), config, camera, "cam", 1);
    const CameraFrame f = renderer.Render(world, 0, 0.0);
    const auto uv = camera.Project(p_W);
    ASSERT_TRUE(uv.has_value());
    const Blob blob = Find(f, {HitKind::kStatic, 2});
    ASSERT_GT(blob.count, 4) << p_W.transpose();
    // The blob's centroid is the image of the box's centre up to perspective
    // (a 10 cm box 10 m away spans about 3 px; its image is not symmetric
    // about the centre's image by less than 0.2 px here) and pixel coverage
    // (0.5 px).
    EXPECT_NEAR(blob.mean_u, uv->x(), 0.5) << p_W.transpose();
    EXPECT_NEAR(blob.mean_v, uv->y(), 0.5) << p_W.transpose();
    const int u = static_cast<int>(std::lround(uv->x())),
              v = static_cast<int>(std::lround(uv->y()));
    EXPECT_EQ(f.label(u, v), (HitLabel{HitKind::kStatic, 2}));
    const std::uint8_t* rgb = f.image.pixel(u, v);
    EXPECT_GT(rgb[0], 100);  // red marker
    EXPECT_EQ(rgb[1], 0);
    // Depth is the marker's z in the camera frame, within its half size.
    const double z_C = (camera.X_WC.inverse() * p_W).z();
    EXPECT_NEAR(f.depth_m[v * f.image.width_px + u], z_C, 0.06);
  }
}

TEST(CameraRendererTest, DistortedMarkerIsDrawnWhereItProjects) {
  World world = EmptyWorld();
  const Eigen::Isometry3d X_WS = PoseConfig{.position_m = {0, 0, 2}, .pitch_deg = 20}.ToIsometry();
  CameraConfig config;
  config.distortion = {.k1 = -0.28, .k2 = 0.07, .p1 = 0.001, .p2 = -0.0005, .k3 = 0.0};
  const CameraCalibration camera = Calibration(config, X_WS);
  for (const Eigen::Vector3d& p_W : {Eigen::Vector3d(10, 0, 0.5), Eigen::Vector3d(5, 4, 1.0),
                                     Eigen::Vector3d(5, -4, 0.3), Eigen::Vector3d(6, 5, 3.0)}) {
    CameraRenderer renderer(MarkerScene(p_W, 0.1), config, camera, "cam", 1);
    const CameraFrame f = renderer.Render(world, 0, 0.0);
    const auto uv = camera.Project(p_W);
    ASSERT_TRUE(uv.has_value());
    ASSERT_GE(uv->x(), 0);
    ASSERT_LT(uv->x(), 640);
    const Blob blob = Find(f, {HitKind::kStatic, 2});
    ASSERT_GT(blob.count, 2) << p_W.transpose();
    // As above; nearest-neighbour remapping adds up to half a pixel.
    EXPECT_NEAR(blob.mean_u, uv->x(), 0.75) << p_W.transpose();
    EXPECT_NEAR(blob.mean_v, uv->y(), 0.75) << p_W.transpose();
  }
}

TEST(CameraRendererTest, InstanceImageAgreesWithProjectedBodies) {
  World world(RenderPlaza(30), 3, 40.0, RenderTestDir("bodies"));
  const double t_s = 25.0;
  AdvanceWorld(world, t_s);
  CameraConfig config;
  const CameraCalibration camera = Calibration(config, PlazaCameraPose());
  CameraRenderer renderer(SceneConfig{}, config, camera, "cam", 1);
  const CameraFrame f = renderer.Render(world, 0, t_s);
  ASSERT_GE(f.persons.size(), 5u);
  int matched = 0;
  for (const PersonInImage& p : f.persons) {
    // The bounding box of the person's projected mesh vertices.
    const BodyMesh& mesh = world.mesh(p.id);
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    for (const Eigen::Vector3f& q : mesh.Pose(world.PersonPoseAt(p.id, t_s))) {
      const auto uv = camera.Project(q.cast<double>());
      ASSERT_TRUE(uv.has_value());
      u0 = std::min(u0, uv->x());
      v0 = std::min(v0, uv->y());
      u1 = std::max(u1, uv->x());
      v1 = std::max(v1, uv->y());
    }
    u0 = std::max(u0, -0.5);
    v0 = std::max(v0, -0.5);
    u1 = std::min(u1, 639.5);
    v1 = std::min(v1, 479.5);
    if (u1 <= u0 || v1 <= v0) {
      EXPECT_EQ(p.pixels, 0) << "id " << p.id << " is out of view";
      continue;
    }
    ASSERT_GT(p.pixels, 0) << "id " << p.id;
    // Visible pixels lie inside the projected silhouette's box (a pixel whose
    // centre a triangle covers; 0.5 px for the box drawn around pixel centres).
    EXPECT_GE(p.bb_left_px, u0 - 1.0) << p.id;
    EXPECT_GE(p.bb_top_px, v0 - 1.0) << p.id;
    EXPECT_LE(p.bb_left_px + p.bb_width_px, u1 + 1.0) << p.id;
    EXPECT_LE(p.bb_top_px + p.bb_height_px, v1 + 1.0) << p.id;
    // Unoccluded persons fill their box (within 1.5 px: thin wrists and toes
    // may cover no pixel centre).
    if (std::abs(p.bb_left_px - u0) < 1.5 && std::abs(p.bb_top_px - v0) < 1.5 &&
        std::abs(p.bb_left_px + p.bb_width_px - u1) < 1.5 &&
        std::abs(p.bb_top_px + p.bb_height_px - v1) < 1.5) {
      ++matched;
    }
  }
  // Most are not hidden behind anyone, from 5 m up.
  EXPECT_GE(matched, static_cast<int>(f.persons.size()) / 2);
}

TEST(CameraRendererTest, PersonBehindWallHasNoPixels) {
  World world(RenderPlaza(30), 3, 40.0, RenderTestDir("wall"));
  const double t_s = 25.0;
  AdvanceWorld(world, t_s);
  CameraConfig config;
  // At eye height south of the plaza: a 3 m wall 6 m in front hides it all.
  const Eigen::Isometry3d X_WS =
      PoseConfig{.position_m = {10, -8, 1.5}, .yaw_deg = 90}.ToIsometry();
  const CameraCalibration camera = Calibration(config, X_WS);
  SceneConfig walled;
  walled.walls.push_back({.name = "screen", .from_m = {-60, -2}, .to_m = {80, -2}, .height_m = 3});
  CameraRenderer open(SceneConfig{}, config, camera, "cam", 1);
  CameraRenderer hidden(walled, config, camera, "cam", 1);
  const CameraFrame seen = open.Render(world, 0, t_s);
  const CameraFrame blocked = hidden.Render(world, 0, t_s);
  ASSERT_EQ(seen.persons.size(), blocked.persons.size());
  int visible = 0;
  for (std::size_t i = 0; i < seen.persons.size(); ++i) {
    if (seen.persons[i].pixels > 0) ++visible;
    EXPECT_EQ(blocked.persons[i].pixels, 0) << "id " << blocked.persons[i].id;
    // The ellipse is geometry, not visibility: it is there either way.
    EXPECT_TRUE(blocked.persons[i].ellipse.has_value());
  }
  EXPECT_GE(visible, 3);
}

TEST(CameraRendererTest, SameSceneRendersByteIdenticalFrames) {
  auto render = [](std::uint64_t seed) {
    World world(RenderPlaza(30), 3, 40.0, RenderTestDir("identical" + std::to_string(seed)));
    AdvanceWorld(world, 20.0);
    CameraConfig config;
    config.noise_sigma = 3.0;
    config.motion_blur_subframes = 3;
    config.exposure_s = 0.02;
    config.distortion.k1 = -0.2;
    SceneConfig scene;
    scene.pillars.push_back({.name = "p", .center_m = {5, 5}});
    scene.trees.push_back({.name = "t", .center_m = {15, 25}});
    CameraRenderer renderer(scene, config, MakeCameraCalibration(config, PlazaCameraPose()), "cam",
                            seed);
    std::vector<CameraFrame> frames;
    for (int k = 0; k < 3; ++k) frames.push_back(renderer.Render(world, k, 20.0 - 0.1 * (2 - k)));
    return frames;
  };
  const auto a = render(7), b = render(7), c = render(8);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k].image.rgb, b[k].image.rgb) << "frame " << k;
    EXPECT_EQ(a[k].instance, b[k].instance) << "frame " << k;
    EXPECT_EQ(a[k].depth_m, b[k].depth_m) << "frame " << k;
  }
  // Another seed: other noise, same geometry.
  EXPECT_NE(a[0].image.rgb, c[0].image.rgb);
  EXPECT_EQ(a[0].instance, c[0].instance);
}

TEST(CameraRendererTest, NoiseHasTheConfiguredSigma) {
  World world = EmptyWorld();
  CameraConfig config;
  config.noise_sigma = 4.0;
  const Eigen::Isometry3d X_WS = PoseConfig{.position_m = {0, 0, 3}, .pitch_deg = 60}.ToIsometry();
  CameraRenderer clean(SceneConfig{}, CameraConfig{}, Calibration(config, X_WS), "cam", 1);
  CameraRenderer noisy(SceneConfig{}, config, Calibration(config, X_WS), "cam", 1);
  const CameraFrame a = clean.Render(world, 0, 0.0), b = noisy.Render(world, 0, 0.0);
  double sum = 0, sum2 = 0;
  const std::size_t n = a.image.rgb.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = double(b.image.rgb[i]) - a.image.rgb[i];
    sum += d;
    sum2 += d * d;
  }
  // 921,600 draws: the sample sigma is within 1% of 4 (rounding to integers
  // adds 1/12 to the variance: sqrt(16 + 1/12) = 4.01).
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n), 4.01, 0.05);
}

TEST(CameraRendererTest, GainScalesIntensity) {
  World world = EmptyWorld();
  const Eigen::Isometry3d X_WS = PoseConfig{.position_m = {0, 0, 3}, .pitch_deg = 60}.ToIsometry();
  CameraConfig half;
  half.gain = 0.5;
  CameraRenderer a(SceneConfig{}, CameraConfig{}, Calibration(half, X_WS), "cam", 1);
  CameraRenderer b(SceneConfig{}, half, Calibration(half, X_WS), "cam", 1);
  const CameraFrame fa = a.Render(world, 0, 0.0), fb = b.Render(world, 0, 0.0);
  const int centre = 240 * 640 + 320;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fb.image.rgb[3 * centre + c], 0.5 * fa.image.rgb[3 * centre + c], 0.5 + 1e-9);
  }
}

TEST(CameraRendererTest, MotionBlurSmearsMovingPeople) {
  World world(RenderPlaza(30), 3, 40.0, RenderTestDir("blur"));
  AdvanceWorld(world, 20.0);
  CameraConfig sharp, blurred;
  blurred.motion_blur_subframes = 8;
  blurred.exposure_s = 0.2;
  const CameraCalibration camera = Calibration(sharp, PlazaCameraPose());
  CameraRenderer a(SceneConfig{}, sharp, camera, "cam", 1);
  CameraRenderer b(SceneConfig{}, blurred, camera, "cam", 1);
  const CameraFrame fa = a.Render(world, 0, 20.0), fb = b.Render(world, 0, 20.0);
  // Ground truth is the frame's instant either way.
  EXPECT_EQ(fa.instance, fb.instance);
  // Blur changes the colour image only near people.
  int changed = 0, changed_off_people = 0;
  for (std::size_t i = 0; i < fa.instance.size(); ++i) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs |= fa.image.rgb[3 * i + c] != fb.image.rgb[3 * i + c];
    if (!differs) continue;
    ++changed;
    if (DecodeInstance(fa.instance[i]).kind != HitKind::kPerson) ++changed_off_people;
  }
  EXPECT_GT(changed, 100);
  EXPECT_GT(changed_off_people, 0);  // the trailing smear lies on the ground
}

}  // namespace
}  // namespace footfall
