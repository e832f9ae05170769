// Compiled as C++17 (see ros_bag_messages.h): includes ROS 1 message headers.
#include "sensors/io/ros_bag_messages.h"

#include <geometry_msgs/PoseArray.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include <map>

#include "base/input_error.h"

namespace footfall::ros_bag {

namespace {

// rosbag reports a bad file by exceptions of its own (and boost's); they
// become the one kind of error that names the file.
template <class F>
auto Guarded(const std::string& file, F f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file + ": cannot read as a ROS 1 bag: " + e.what());
  }
}

template <class Msg, class Out, class Convert>
std::vector<Out> ReadTopic(const std::string& file, const std::string& topic, const char* type_name,
                           Convert convert) {
  return Guarded(file, [&] {
    rosbag::Bag bag(file, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    std::vector<Out> out;
    for (const rosbag::MessageInstance& m : view) {
      boost::shared_ptr<Msg> msg = m.instantiate<Msg>();
      if (!msg) {
        throw InputError(file + ": topic '" + topic + "' carries " + m.getDataType() +
                         "; expected " + type_name);
      }
      out.push_back(convert(*msg, m.getTime().toSec()));
    }
    return out;
  });
}

}  // namespace

std::vector<TopicInfo> ListTopics(const std::string& file) {
  return Guarded(file, [&] {
    rosbag::Bag bag(file, rosbag::bagmode::Read);
    rosbag::View view(bag);
    std::map<std::string, TopicInfo> topics;
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      topics[c->topic] = {c->topic, c->datatype, 0};
    }
    for (auto& [name, info] : topics) {
      info.messages = rosbag::View(bag, rosbag::TopicQuery(name)).size();
    }
    std::vector<TopicInfo> out;
    for (auto& [name, info] : topics) out.push_back(info);
    return out;
  });
}

std::vector<RawLaserScan> ReadLaserScans(const std::string& file, const std::string& topic) {
  return ReadTopic<sensor_msgs::LaserScan, RawLaserScan>(
      file, topic, "sensor_msgs/LaserScan", [](const sensor_msgs::LaserScan& s, double bag_s) {
        RawLaserScan r;
        r.stamp_s = s.header.stamp.toSec();
        r.bag_time_s = bag_s;
        r.frame_id = s.header.frame_id;
        r.angle_min_rad = s.angle_min;
        r.angle_increment_rad = s.angle_increment;
        r.time_increment_s = s.time_increment;
        r.scan_time_s = s.scan_time;
        r.range_min_m = s.range_min;
        r.range_max_m = s.range_max;
        r.ranges_m = s.ranges;
        r.intensities = s.intensities;
        return r;
      });
}

std::vector<RawPoseArray> ReadPoseArrays(const std::string& file, const std::string& topic) {
  return ReadTopic<geometry_msgs::PoseArray, RawPoseArray>(
      file, topic, "geometry_msgs/PoseArray", [](const geometry_msgs::PoseArray& a, double bag_s) {
        RawPoseArray r;
        r.stamp_s = a.header.stamp.toSec();
        r.bag_time_s = bag_s;
        r.frame_id = a.header.frame_id;
        for (const geometry_msgs::Pose& p : a.poses) {
          r.xyz.insert(r.xyz.end(), {p.position.x, p.position.y, p.position.z});
        }
        return r;
      });
}

}  // namespace footfall::ros_bag
