#include "render/hdl_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "base/pose_config.h"
#include "sensors/io/velodyne_calibration_io.h"
#include "sensors/io/velodyne_pcap.h"
#include "tests/render/render_test_util.h"

namespace footfall {
namespace {

using testing::RenderTestDir;

constexpr double kColumnS = 1.0 / (6.0 * 3472.0);  // HDL-64E S2, 10 Hz
constexpr double kT0 = 1.02;                       // inside video frame k = 11 (1.0, 1.1]

// A capture of 12 columns (2 packets) of the HDL-64E 1.8 m up at the origin,
// every laser returning at 10 m: lasers whose point lies in the drawn height
// band are labelled person 5, the others static 1 (they must not be drawn).
struct Capture {
  std::filesystem::path pcap, labels, yaml;
  Eigen::Isometry3d X_WS;
  std::vector<Eigen::Vector3d> in_band_W;  // expected drawn points (even columns)
};

Capture WriteCapture(const std::filesystem::path& dir) {
  Capture c{dir / "hdl_top.pcap",
            dir / "hdl_top.labels",
            dir / "hdl_top.yaml",
            PoseConfig{.position_m = {0, 0, 1.8}}.ToIsometry(),
            {}};
  const VelodyneCalibration cal = ReadVelodyneCalibration("sensors/data/hdl64e_s2.1_sztaki.yaml");
  LaserSweep sweep;
  sweep.num_lasers = 64;
  for (int column = 0; column < 12; ++column) {
    const double azimuth_deg = 90.0 + 0.17 * column;
    for (int k = 0; k < 64; ++k) {
      LaserReturn r;
      r.beam = k / 2 + 32 * (k % 2);  // the firing order
      r.t_s = kT0 + column * kColumnS;
      r.azimuth_deg = azimuth_deg;
      r.range_m = 10.0;
      r.has_return = true;
      const Eigen::Vector3d p_W = c.X_WS * cal.PointAt(r.beam, azimuth_deg, r.range_m);
      const bool in_band = p_W.z() >= kHdlMinHeightM && p_W.z() <= kHdlMaxHeightM;
      r.label = in_band ? HitLabel{HitKind::kPerson, 5} : HitLabel{HitKind::kStatic, 1};
      if (in_band && column % kHdlColumnStride == 0) c.in_band_W.push_back(p_W);
      sweep.returns.push_back(r);
    }
  }
  VelodynePcapWriter writer(c.pcap, c.labels, cal);
  writer.Write(sweep);
  writer.Commit();
  WriteVelodyneCalibrationYaml(cal, c.yaml);
  return c;
}

TEST(HdlPointsTest, KeepsTheHeightBandOfEveryOtherColumnWithLabels) {
  const Capture c = WriteCapture(RenderTestDir("hdl_points"));
  // The HDL-64E's lasers span +2 to -24.8 degrees: at 10 m from 1.8 m up
  // some points fall in the band (about 0.25 to 2 m), most below it.
  ASSERT_GT(c.in_band_W.size(), 6u * 5);
  ASSERT_LT(c.in_band_W.size(), 6u * 40);
  std::vector<LaserPoint> points;
  AppendHdlPoints(c.pcap, c.labels, c.yaml, c.X_WS, {}, &points);
  ASSERT_EQ(points.size(), c.in_band_W.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].kind, HitKind::kPerson) << i;  // static ones were out of the band
    EXPECT_EQ(points[i].id, 5);
    // The capture quantises the range to 2 mm.
    EXPECT_NEAR(points[i].x_m, c.in_band_W[i].x(), 0.005) << i;
    EXPECT_NEAR(points[i].y_m, c.in_band_W[i].y(), 0.005) << i;
    EXPECT_GE(points[i].t_s, kT0 - 1e-6);
    EXPECT_LT(points[i].t_s, kT0 + 12 * kColumnS);
  }
  // Without the label file the same points, unlabelled.
  std::vector<LaserPoint> unlabelled;
  AppendHdlPoints(c.pcap, {}, c.yaml, c.X_WS, {}, &unlabelled);
  ASSERT_EQ(unlabelled.size(), points.size());
  EXPECT_EQ(unlabelled[0].kind, HitKind::kUnknown);
}

TEST(HdlPointsTest, BirdsEyeVideoDrawsThem) {
  const auto dir = RenderTestDir("hdl_birdseye");
  const Capture c = WriteCapture(dir);
  RunPictureInputs in;
  in.duration_s = 1.5;
  in.roi = {{-12, -12}, {12, -12}, {12, 12}, {-12, 12}};
  AppendHdlPoints(c.pcap, c.labels, c.yaml, c.X_WS, {}, &in.laser);
  WriteBirdsEyeVideo(dir / "birdseye.mp4", in, 10.0);
  cv::VideoCapture video((dir / "birdseye.mp4").string());
  ASSERT_TRUE(video.isOpened());
  cv::Mat frame;
  for (int k = 0; k <= 11; ++k) ASSERT_TRUE(video.read(frame)) << k;  // frame 11: t = 1.1 s
  // Bounds: the region of interest plus 2 m, [-14, 14]^2, 800 / 28 px per
  // metre, north up. The brightest channel near a point and near the mirror
  // image of it (nothing there): dots are drawn in the person's colour on a
  // background of 20 (grid 40), blurred a little by the video codec.
  const double px_per_m = 800.0 / 28.0;
  auto brightest = [&](double x, double y) {
    const cv::Rect r(static_cast<int>((x + 14.0) * px_per_m) - 3,
                     static_cast<int>((14.0 - y) * px_per_m) - 3, 7, 7);
    double max_value = 0.0;
    cv::minMaxLoc(frame(r).reshape(1), nullptr, &max_value);
    return max_value;
  };
  const Eigen::Vector3d& p = c.in_band_W.front();
  EXPECT_GT(brightest(p.x(), p.y()), 120.0);
  EXPECT_LT(brightest(p.x(), -p.y()), 70.0);
}

}  // namespace
}  // namespace footfall
