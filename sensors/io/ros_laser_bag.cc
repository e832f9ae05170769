#include "sensors/io/ros_laser_bag.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/input_error.h"
#include "sensors/io/ros_bag_messages.h"

namespace footfall {

namespace {

void RequireFile(const std::filesystem::path& bag) {
  if (!std::filesystem::is_regular_file(bag)) {
    throw InputError(bag.string() + ": no such file; expected a ROS 1 bag");
  }
}

std::string ResolveTopic(const std::filesystem::path& bag, const std::string& topic) {
  const std::vector<ros_bag::TopicInfo> topics = ros_bag::ListTopics(bag.string());
  std::vector<std::string> scans;
  std::string all;
  for (const ros_bag::TopicInfo& t : topics) {
    if (t.type == "sensor_msgs/LaserScan") scans.push_back(t.topic);
    all += (all.empty() ? "" : ", ") + t.topic + " (" + t.type + ")";
  }
  if (!topic.empty()) {
    for (const ros_bag::TopicInfo& t : topics) {
      if (t.topic == topic) return topic;
    }
    throw InputError(bag.string() + ": no topic '" + topic + "'; the bag has " +
                     (all.empty() ? std::string("no topics") : all));
  }
  if (scans.size() != 1) {
    throw InputError(bag.string() + ": " + std::to_string(scans.size()) +
                     " sensor_msgs/LaserScan topics; expected exactly one, or name it "
                     "(the bag has " +
                     (all.empty() ? std::string("no topics") : all) + ")");
  }
  return scans.front();
}

// One topic's messages, as the bag holds them.
struct RawTopic {
  std::string topic;
  std::vector<ros_bag::RawLaserScan> raw;
};

double Stamp(const ros_bag::RawLaserScan& m) { return m.stamp_s != 0.0 ? m.stamp_s : m.bag_time_s; }

RawTopic ReadRawTopic(const std::filesystem::path& bag, const std::string& topic) {
  RawTopic t;
  t.topic = ResolveTopic(bag, topic);
  t.raw = ros_bag::ReadLaserScans(bag.string(), t.topic);
  return t;
}

// Every scan of `t` as a stream scan whose clock starts at the stamp t0_s.
void ConvertTopic(const std::filesystem::path& bag, const RawTopic& t, double t0_s,
                  const RosLaserBagOptions& options, std::vector<LaserScan>* scans) {
  const double deg = 180.0 / std::numbers::pi;
  for (std::size_t n = 0; n < t.raw.size(); ++n) {
    const ros_bag::RawLaserScan& m = t.raw[n];
    const std::string where = bag.string() + ": topic " + t.topic + ", scan " + std::to_string(n);
    if (!(m.angle_increment_rad > 0)) {
      throw InputError(where + ": angle_increment " + std::to_string(m.angle_increment_rad) +
                       "; expected > 0");
    }
    if (!m.intensities.empty() && m.intensities.size() != m.ranges_m.size()) {
      throw InputError(where + ": " + std::to_string(m.intensities.size()) + " intensities for " +
                       std::to_string(m.ranges_m.size()) + " ranges; expected as many or none");
    }
    LaserScan s;
    s.sensor_id = options.sensor_id;
    s.sensor_name = m.frame_id;
    s.index = static_cast<std::int64_t>(n);
    s.X_WS = options.X_WS;
    s.t_start_s = Stamp(m) - t0_s;
    const std::size_t beams = m.ranges_m.size();
    s.t_end_s = s.t_start_s + (beams == 0 ? 0.0 : (beams - 1) * m.time_increment_s);
    s.angle_min_deg = m.angle_min_rad * deg;
    s.angle_increment_deg = m.angle_increment_rad * deg;
    s.returns.resize(beams);
    for (std::size_t j = 0; j < beams; ++j) {
      LaserReturn& r = s.returns[j];
      r.t_s = s.t_start_s + j * m.time_increment_s;
      r.beam = static_cast<int>(j);
      const double a_rad = m.angle_min_rad + j * m.angle_increment_rad;
      r.azimuth_deg = a_rad * deg;
      r.label = {HitKind::kUnknown, 0};
      const double range_m = m.ranges_m[j];
      r.has_return = std::isfinite(range_m) && range_m >= m.range_min_m && range_m <= m.range_max_m;
      if (!r.has_return) continue;
      r.range_m = range_m;
      if (!m.intensities.empty() && std::isfinite(m.intensities[j])) {
        r.intensity =
            static_cast<std::uint8_t>(std::clamp(std::lround(m.intensities[j]), 0L, 255L));
      }
      r.p_S = Eigen::Vector3d(range_m * std::cos(a_rad), range_m * std::sin(a_rad), 0.0);
      r.p_W = options.X_WS * r.p_S;
    }
    scans->push_back(std::move(s));
  }
}

}  // namespace

std::vector<RosBagTopic> ListRosBagTopics(const std::filesystem::path& bag) {
  RequireFile(bag);
  std::vector<RosBagTopic> out;
  for (const ros_bag::TopicInfo& t : ros_bag::ListTopics(bag.string())) {
    out.push_back({t.topic, t.type, t.messages});
  }
  return out;
}

std::vector<LaserScan> ReadRosLaserBag(const std::filesystem::path& bag,
                                       const RosLaserBagOptions& options) {
  RequireFile(bag);
  const RawTopic t = ReadRawTopic(bag, options.topic);
  std::vector<LaserScan> scans;
  scans.reserve(t.raw.size());
  ConvertTopic(bag, t, t.raw.empty() ? 0.0 : Stamp(t.raw.front()), options, &scans);
  return scans;
}

std::vector<LaserScan> ReadRosLaserBagTopics(const std::filesystem::path& bag,
                                             const std::vector<std::string>& topics) {
  RequireFile(bag);
  std::vector<RawTopic> read;
  double t0_s = std::numeric_limits<double>::infinity();
  for (const std::string& topic : topics) {
    read.push_back(ReadRawTopic(bag, topic));
    if (!read.back().raw.empty()) t0_s = std::min(t0_s, Stamp(read.back().raw.front()));
  }
  std::vector<LaserScan> scans;
  for (std::size_t i = 0; i < read.size(); ++i) {
    ConvertTopic(bag, read[i], t0_s, {.topic = read[i].topic, .sensor_id = static_cast<int>(i)},
                 &scans);
  }
  std::stable_sort(scans.begin(), scans.end(),
                   [](const LaserScan& a, const LaserScan& b) { return a.t_end_s < b.t_end_s; });
  return scans;
}

std::vector<RosPoseArray> ReadRosPoseArrays(const std::filesystem::path& bag,
                                            const std::string& topic) {
  RequireFile(bag);
  if (topic.empty()) throw InputError(bag.string() + ": no PoseArray topic given");
  ResolveTopic(bag, topic);
  std::vector<RosPoseArray> out;
  for (const ros_bag::RawPoseArray& m : ros_bag::ReadPoseArrays(bag.string(), topic)) {
    RosPoseArray a{
        .stamp_s = m.stamp_s, .bag_time_s = m.bag_time_s, .frame_id = m.frame_id, .p = {}};
    for (std::size_t i = 0; i + 2 < m.xyz.size(); i += 3) a.p.emplace_back(m.xyz[i], m.xyz[i + 1]);
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace footfall
