#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sensors/stream/laser_return.h"

namespace footfall {

/// Reading 2D laser scans out of ROS 1 bags (format 2.0), the format most
/// public 2D laser people data comes in, with Debian's rosbag_storage and no
/// ROS installation (docs/formats.md, "ROS 1 bags").

/// One topic of a bag.
struct RosBagTopic {
  std::string name;
  std::string type;  ///< ROS message type, e.g. "sensor_msgs/LaserScan"
  std::size_t messages{0};
};

/// The topics of `bag`, sorted by name.
/// @throws InputError when the file is missing or is not a ROS 1 bag.
std::vector<RosBagTopic> ListRosBagTopics(const std::filesystem::path& bag);

struct RosLaserBagOptions {
  /// The sensor_msgs/LaserScan topic; empty: the bag's only LaserScan topic.
  std::string topic;
  int sensor_id{0};
  /// The scanner's pose in the world (a bag's scans are in their own frame).
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
};

/// Every sensor_msgs/LaserScan on the topic, in bag order, as stream scans
/// (sensors/stream/laser_return.h), one LaserReturn per range value:
/// - clock: seconds since the first scan's header stamp (a stamp of 0, as some
///   tools write, falls back to the bag's record time); beam j fires at
///   t_start_s + j * time_increment, so t_end_s = t_start_s + (n - 1) *
///   time_increment;
/// - azimuth_deg = angle_min + j * angle_increment (ROS: counter-clockwise
///   from +x of the message's frame, as footfall's sensor frame);
/// - has_return only for a finite range within [range_min, range_max] (ROS
///   drivers mark "no echo" with 0, NaN, inf or a value outside the limits);
/// - p_S in the scan plane z = 0, p_W = X_WS * p_S; intensity the message's
///   value clamped to 0..255 (0 where it has none); label kUnknown;
///   sensor_name the message's frame_id; index the scan's number in the topic.
/// The whole topic is read into memory (bags of 2D scans are megabytes).
/// @throws InputError naming the file (and topic) when the file is missing or
/// not a bag, the topic is absent or not of that type, no topic was given and
/// the bag has no or several LaserScan topics, or a scan is malformed
/// (non-positive angle increment, intensities of another length).
std::vector<LaserScan> ReadRosLaserBag(const std::filesystem::path& bag,
                                       const RosLaserBagOptions& options = {});

/// The scans of several sensor_msgs/LaserScan topics of one bag, one scanner
/// per topic (a robot's front and rear scanners, say), as ReadRosLaserBag reads
/// each but on one clock: seconds since the earliest first stamp of all the
/// topics, so that the scanners' scans interleave as they were taken. Scanner i
/// is topics[i]: sensor_id i, X_WS identity; all scans sorted by t_end_s.
/// @throws InputError as ReadRosLaserBag, for any of the topics.
std::vector<LaserScan> ReadRosLaserBagTopics(const std::filesystem::path& bag,
                                             const std::vector<std::string>& topics);

/// One geometry_msgs/PoseArray message: the (x, y) of its poses, in its frame.
/// Leg tracker training bags label legs this way (shared/data/real/SOURCES.md).
struct RosPoseArray {
  double stamp_s{0.0};     ///< header stamp, seconds (may be 0)
  double bag_time_s{0.0};  ///< when the bag recorded it
  std::string frame_id;
  std::vector<Eigen::Vector2d> p;
};

/// Every geometry_msgs/PoseArray on `topic`, in bag order.
/// @throws InputError as ReadRosLaserBag.
std::vector<RosPoseArray> ReadRosPoseArrays(const std::filesystem::path& bag,
                                            const std::string& topic);

}  // namespace footfall
