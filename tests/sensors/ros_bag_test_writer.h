#pragma once

// Writes small ROS 1 bags of sensor_msgs/LaserScan for the tests (the bags in
// shared/data/real hold one scanner each). Compiled as C++17, as the reader's
// ros_bag_messages.cc, since ROS's message headers need it; this header holds
// plain types only.

#include <string>
#include <vector>

namespace footfall::testing {

/// One sensor_msgs/LaserScan message on `topic` (ROS units: radians, metres).
struct BagLaserScan {
  std::string topic;
  std::string frame_id;
  double stamp_s{0.0};
  double angle_min_rad{0.0};
  double angle_increment_rad{0.0};
  double time_increment_s{0.0};
  double range_min_m{0.0};
  double range_max_m{0.0};
  std::vector<float> ranges_m;
};

/// Writes `scans` in order into a new bag `file` (recorded at their stamps).
void WriteLaserScanBag(const std::string& file, const std::vector<BagLaserScan>& scans);

}  // namespace footfall::testing
