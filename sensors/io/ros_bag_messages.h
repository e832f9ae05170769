#pragma once

// Internal to sensors_io: the part of the ROS 1 bag reader that includes ROS's
// message headers. Those headers use std::allocator<void>::rebind, which C++20
// removed, so ros_bag_messages.cc alone is compiled as C++17 and this header
// holds only C++17 and plain types. Users call sensors/io/ros_laser_bag.h.

#include <cstddef>
#include <string>
#include <vector>

namespace footfall::ros_bag {

struct TopicInfo {
  std::string topic;
  std::string type;  ///< e.g. "sensor_msgs/LaserScan"
  std::size_t messages{0};
};

/// A sensor_msgs/LaserScan as it is in the bag (ROS units: radians, metres).
struct RawLaserScan {
  double stamp_s{0.0};     ///< header.stamp
  double bag_time_s{0.0};  ///< when the bag recorded it
  std::string frame_id;
  double angle_min_rad{0.0};
  double angle_increment_rad{0.0};
  double time_increment_s{0.0};
  double scan_time_s{0.0};
  double range_min_m{0.0};
  double range_max_m{0.0};
  std::vector<float> ranges_m;
  std::vector<float> intensities;
};

/// A geometry_msgs/PoseArray, positions only.
struct RawPoseArray {
  double stamp_s{0.0};
  double bag_time_s{0.0};
  std::string frame_id;
  std::vector<double> xyz;  ///< x, y, z of each pose in turn
};

/// @throws InputError (base/input_error.h) when the file is not a readable bag.
std::vector<TopicInfo> ListTopics(const std::string& file);
/// Every message on `topic` in bag order. @throws InputError as above, or when a
/// message on the topic is not of the type asked for.
std::vector<RawLaserScan> ReadLaserScans(const std::string& file, const std::string& topic);
std::vector<RawPoseArray> ReadPoseArrays(const std::string& file, const std::string& topic);

}  // namespace footfall::ros_bag
