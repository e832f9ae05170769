// A pcap written by footfall and read back by footfall gives the same points:
// the HDL-64E simulator's sweeps through VelodynePcapWriter and
// ReadVelodynePcap, as a real capture would be read (through the calibration).

#include <unistd.h>

#include <cmath>

#include <gtest/gtest.h>

#include "sensor_test_util.h"
#include "sensors/io/velodyne_calibration_io.h"
#include "sensors/io/velodyne_pcap.h"

namespace footfall {
namespace {

// Writes 0.3 s of `sensor` in a walled yard and reads the capture back, placed
// in the world by the sensor's pose or trajectory.
void ExpectCaptureReadsBack(const LaserSensor& sensor, double p_W_tolerance_m) {
  SceneConfig scene;
  for (const auto& [from, to] : std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
           {{15, -15}, {15, 15}}, {{-15, -15}, {-15, 15}}, {{-15, 15}, {15, 15}},
           {{-15, -15}, {15, -15}}}) {
    scene.walls.push_back({.name = "", .from_m = from, .to_m = to, .height_m = 60});
  }
  scene.boxes.push_back({.name = "", .center_m = {4, 3}, .size_m = {1, 2, 1.5}});
  World world = testing::EmptyWorld(0.3);
  LaserSimulator lasers(scene, {sensor}, 3, {});
  const VelodyneCalibration& cal = lasers.hdl64e(0)->calibration();
  const auto dir = testing::TestDir("pcap");
  const auto pcap = dir / "hdl.pcap", labels = dir / "hdl.labels", yaml = dir / "hdl.yaml";
  std::vector<LaserReturn> written;
  {
    VelodynePcapWriter writer(pcap, labels, cal);
    testing::Drive(world, lasers, 0.3, 0.1, [&](const LaserOutput& out) {
      for (const LaserSweep& s : out.sweeps) {
        writer.Write(s);
        written.insert(written.end(), s.returns.begin(), s.returns.end());
      }
    });
    writer.Commit();
    // 2 sweeps of 2083-2084 columns, 6 columns a packet, a short last packet dropped.
    EXPECT_EQ(writer.packets(), static_cast<std::int64_t>(written.size() / 64 / 6));
  }
  WriteVelodyneCalibrationYaml(cal, yaml);
  const std::vector<LaserSweep> read =
      ReadVelodynePcap(pcap, ReadVelodyneCalibration(yaml),
                       {.labels_file = labels, .X_WS = sensor.X_WS,
                        .trajectory = sensor.trajectory});
  ASSERT_EQ(read.size(), 2u);  // the rotation wraps once
  EXPECT_EQ(read[0].returns.size(), 64u * read[0].num_columns());
  std::size_t i = 0, hits = 0;
  for (const LaserSweep& s : read) {
    for (const LaserReturn& b : s.returns) {
      ASSERT_LT(i, written.size());
      const LaserReturn& a = written[i++];
      ASSERT_EQ(a.has_return, b.has_return) << "firing " << i;
      EXPECT_EQ(a.beam, b.beam);
      EXPECT_EQ(a.azimuth_deg, b.azimuth_deg);
      EXPECT_EQ(a.intensity, b.intensity);
      EXPECT_EQ(a.label, b.label);
      // The packet's timestamp is whole microseconds.
      EXPECT_NEAR(a.t_s, b.t_s, 1e-6);
      if (!a.has_return) continue;
      ++hits;
      // The simulator already quantised ranges to the packet's 2 mm, so the
      // points agree to rounding (1 nm).
      EXPECT_NEAR(a.range_m, b.range_m, 1e-9);
      EXPECT_NEAR((a.p_S - b.p_S).norm(), 0.0, 1e-9);
      EXPECT_NEAR((a.p_W - b.p_W).norm(), 0.0, p_W_tolerance_m);
    }
  }
  EXPECT_GT(i, 4000u * 64u);
  EXPECT_GT(hits, i * 9 / 10);
  std::filesystem::remove_all(dir);
}

TEST(LaserPcapTest, WrittenCaptureReadsBackToTheSamePoints) {
  ExpectCaptureReadsBack({.name = "hdl",
                          .X_WS = PoseConfig{.position_m = {0, 0, 1.8}}.ToIsometry(),
                          .config = Hdl64eConfig{}},
                         1e-9);
}

// A capture holds sensor-frame points only; read with the mount's trajectory
// (trajectory_NAME.csv), they land where the simulator placed them, within the
// packet's whole-microsecond times (10 um at 10 m/s; 1e-4 m allowed).
TEST(LaserPcapTest, AMovingSensorsCaptureReadWithItsTrajectoryGivesTheSamePoints) {
  const auto at = [](double x_m, double yaw_deg) {
    return PoseConfig{.position_m = {x_m, 0, 1.8}, .yaw_deg = yaw_deg}.ToIsometry();
  };
  ExpectCaptureReadsBack({.name = "hdl",
                          .config = Hdl64eConfig{},
                          .trajectory = MountTrajectory({{.t_s = 0, .X_WS = at(-5, 0)},
                                                         {.t_s = 1, .X_WS = at(5, 30)}})},
                         1e-4);
}

}  // namespace
}  // namespace footfall
