#include "sensors/io/ros_laser_bag.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <tuple>

#include "base/input_error.h"
#include "tests/real_data.h"
#include "tests/sensors/ros_bag_test_writer.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::filesystem::path kDir = RealData("leg_tracker_2d_laser");

// shared/data/real/SOURCES.md: /scan, 1265 scans over 126 s, 512 beams from -90
// degrees in 360/1024 degree steps, 0.1 s / 1024 = 97.66 us apart, range 0.02..5.6 m, 66.5 %
// of the values NaN (a Hokuyo URG-04LX looking at a room with people).
TEST(RosLaserBagTest, ReadsTheStationaryDemoBag) {
  const std::filesystem::path bag = kDir / "demo_stationary_simple_environment.bag";
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  const std::vector<LaserScan> scans = ReadRosLaserBag(bag);
  ASSERT_EQ(scans.size(), 1265u);
  std::size_t beams = 0, returns = 0;
  for (const LaserScan& s : scans) {
    ASSERT_EQ(s.returns.size(), 512u);
    EXPECT_EQ(s.sensor_name, "laser");
    EXPECT_NEAR(s.angle_min_deg, -90.0, 1e-4);
    EXPECT_NEAR(s.angle_increment_deg, 360.0 / 1024, 1e-6);
    EXPECT_NEAR(s.t_end_s - s.t_start_s, 511 * 0.1 / 1024, 1e-9);  // float32 in the message
    for (const LaserReturn& r : s.returns) {
      ++beams;
      if (!r.has_return) continue;
      ++returns;
      EXPECT_GE(r.range_m, 0.02);
      EXPECT_LE(r.range_m, 5.6);
      EXPECT_NEAR(r.p_S.head<2>().norm(), r.range_m, 1e-9);
      EXPECT_EQ(r.p_W, r.p_S);  // identity pose
      EXPECT_EQ(r.label.kind, HitKind::kUnknown);
    }
  }
  EXPECT_EQ(scans.front().t_start_s, 0.0);
  // 10 Hz: 1264 periods of 0.1 s, within the stamps' jitter.
  EXPECT_NEAR(scans.back().t_start_s, 126.4, 1.5);
  EXPECT_NEAR(1.0 - static_cast<double>(returns) / beams, 0.665, 0.005);
}

// positive_1.bag: right_scan, 400 scans at 7.5 Hz, 768 beams from -135 degrees,
// range 0.03..11 m, 11 % zeros (no return); one person walks in front.
TEST(RosLaserBagTest, ReadsAWideScannerAndMapsZerosToNoReturn) {
  const std::filesystem::path bag = kDir / "positive_1.bag";
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  RosLaserBagOptions options;
  options.topic = "right_scan";
  options.sensor_id = 3;
  options.X_WS = Eigen::Translation3d(1.0, 2.0, 0.3) * Eigen::Isometry3d::Identity();
  const std::vector<LaserScan> scans = ReadRosLaserBag(bag, options);
  ASSERT_EQ(scans.size(), 400u);
  std::size_t beams = 0, returns = 0;
  for (const LaserScan& s : scans) {
    ASSERT_EQ(s.returns.size(), 768u);
    EXPECT_EQ(s.sensor_id, 3);
    EXPECT_NEAR(s.angle_min_deg, -135.0, 1e-4);
    for (const LaserReturn& r : s.returns) {
      ++beams;
      returns += r.has_return;
      if (r.has_return) {
        EXPECT_NEAR((r.p_W - r.p_S - Eigen::Vector3d(1, 2, 0.3)).norm(), 0, 1e-12);
      }
    }
  }
  EXPECT_NEAR(scans.back().returns.back().azimuth_deg, -135.0 + 767 * 360.0 / 1024, 1e-4);
  // Counted independently in the bag's 307200 values: 34205 zeros, 16132 below
  // range_min (the URG's error codes, 1..20 mm) and 424 above range_max.
  EXPECT_EQ(beams - returns, 34205u + 16132u + 424u);
  EXPECT_NEAR(scans.back().t_start_s / 399, 1 / 7.5, 0.005);
}

// The extracted training bags label legs: PoseArrays of 1-3 leg centres in the
// laser frame, one per scan, header stamp 0.
TEST(RosLaserBagTest, ListsTopicsAndReadsLegLabels) {
  const std::filesystem::path bag = kDir / "positive_1_extracted.bag";
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  const std::vector<RosBagTopic> topics = ListRosBagTopics(bag);
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].name, "/leg_cluster_positions");
  EXPECT_EQ(topics[0].type, "geometry_msgs/PoseArray");
  EXPECT_EQ(topics[0].messages, 197u);
  EXPECT_EQ(topics[1].name, "/training_scan");
  EXPECT_EQ(topics[1].type, "sensor_msgs/LaserScan");
  EXPECT_EQ(ReadRosLaserBag(bag).size(), 197u);  // the only LaserScan topic
  const std::vector<RosPoseArray> legs = ReadRosPoseArrays(bag, "/leg_cluster_positions");
  ASSERT_EQ(legs.size(), 197u);
  for (const RosPoseArray& a : legs) {
    EXPECT_GE(a.p.size(), 1u);
    EXPECT_LE(a.p.size(), 3u);
    EXPECT_EQ(a.frame_id, "right_laser");
    for (const Eigen::Vector2d& p : a.p) EXPECT_LT(p.norm(), 5.5);  // labelled within 5 m
  }
}

TEST(RosLaserBagTest, BadInputIsOneLocatedError) {
  EXPECT_THAT([] { ReadRosLaserBag("no/such.bag"); },
              ThrowsMessage<InputError>(HasSubstr("no/such.bag: no such file")));
  EXPECT_THAT(
      [] { ReadRosLaserBag("tests/real_data.h"); },
      ThrowsMessage<InputError>(HasSubstr("tests/real_data.h: cannot read as a ROS 1 bag")));
  const std::filesystem::path bag = kDir / "positive_1_extracted.bag";
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  EXPECT_THAT([&] { ReadRosLaserBag(bag, {.topic = "/scan"}); },
              ThrowsMessage<InputError>(HasSubstr("no topic '/scan'; the bag has")));
  EXPECT_THAT([&] { ReadRosLaserBag(bag, {.topic = "/leg_cluster_positions"}); },
              ThrowsMessage<InputError>(HasSubstr("expected sensor_msgs/LaserScan")));
}

// Two scanners in one bag, their first scans 50 ms apart: one clock from the
// earlier one's first stamp, scans interleaved by their ends.
TEST(RosLaserBagTest, SeveralTopicsAreSeveralScannersOnOneClock) {
  const std::string name = "footfall_two_scanners_" + std::to_string(::getpid()) + ".bag";
  const std::filesystem::path bag = std::filesystem::temp_directory_path() / name;
  std::vector<testing::BagLaserScan> messages;
  for (int k = 0; k < 3; ++k) {
    for (const auto& [topic, frame, offset_s] :
         {std::tuple{"/front/scan", "front", 0.05}, std::tuple{"/rear/scan", "rear", 0.0}}) {
      messages.push_back({.topic = topic, .frame_id = frame, .stamp_s = 1000.0 + offset_s + 0.1 * k,
                          .angle_min_rad = -0.1, .angle_increment_rad = 0.1,
                          .time_increment_s = 0.001, .range_min_m = 0.1, .range_max_m = 20.0,
                          .ranges_m = {2.0f, 0.0f, 3.0f}});
    }
  }
  testing::WriteLaserScanBag(bag.string(), messages);
  const std::vector<LaserScan> scans = ReadRosLaserBagTopics(bag, {"/front/scan", "/rear/scan"});
  ASSERT_EQ(scans.size(), 6u);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    // rear (id 1) at 0, 0.1, 0.2 s; front (id 0) 50 ms after each.
    EXPECT_EQ(scans[i].sensor_id, i % 2 == 0 ? 1 : 0) << i;
    EXPECT_EQ(scans[i].sensor_name, i % 2 == 0 ? "rear" : "front") << i;
    EXPECT_NEAR(scans[i].t_start_s, 0.1 * (i / 2) + (i % 2 == 0 ? 0.0 : 0.05), 1e-6) << i;
    EXPECT_NEAR(scans[i].t_end_s - scans[i].t_start_s, 0.002, 1e-6) << i;
    ASSERT_EQ(scans[i].returns.size(), 3u);
    EXPECT_FALSE(scans[i].returns[1].has_return);  // 0 < range_min: no echo
    EXPECT_NEAR(scans[i].returns[2].p_S.x(), 3.0 * std::cos(0.1), 1e-6);
  }
  // Without a topic the bag's two are ambiguous.
  EXPECT_THAT([&] { ReadRosLaserBag(bag); },
              ThrowsMessage<InputError>(
                  HasSubstr("2 sensor_msgs/LaserScan topics; expected exactly one")));
  std::filesystem::remove(bag);
}

}  // namespace
}  // namespace footfall
