// Compiled as C++17 (see ros_bag_test_writer.h): includes ROS 1 message headers.
#include "tests/sensors/ros_bag_test_writer.h"

#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

namespace footfall::testing {

void WriteLaserScanBag(const std::string& file, const std::vector<BagLaserScan>& scans) {
  rosbag::Bag bag(file, rosbag::bagmode::Write);
  for (const BagLaserScan& s : scans) {
    sensor_msgs::LaserScan m;
    m.header.stamp = ros::Time(s.stamp_s);
    m.header.frame_id = s.frame_id;
    m.angle_min = static_cast<float>(s.angle_min_rad);
    m.angle_increment = static_cast<float>(s.angle_increment_rad);
    m.angle_max = static_cast<float>(s.angle_min_rad +
                                     s.angle_increment_rad * (s.ranges_m.size() - 1));
    m.time_increment = static_cast<float>(s.time_increment_s);
    m.range_min = static_cast<float>(s.range_min_m);
    m.range_max = static_cast<float>(s.range_max_m);
    m.ranges = s.ranges_m;
    bag.write(s.topic, m.header.stamp, m);
  }
  bag.close();
}

}  // namespace footfall::testing
