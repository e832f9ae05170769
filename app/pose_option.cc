#include "app/pose_option.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "base/input_error.h"
#include "base/pose_config.h"

namespace footfall {

Eigen::Isometry3d ParsePoseOption(const std::string& option, const std::string& text) {
  if (text.empty()) return Eigen::Isometry3d::Identity();
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string field = text.substr(start, comma - start);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || ec != std::errc() || ptr != field.data() + field.size() ||
        !std::isfinite(value)) {
      throw InputError(option + ": '" + field + "' in '" + text +
                       "' is not a number; expected X,Y,Z[,YAW_DEG] in metres and degrees");
    }
    v.push_back(value);
    start = comma + 1;
  }
  if (v.size() != 3 && v.size() != 4) {
    throw InputError(option + ": '" + text + "' has " + std::to_string(v.size()) +
                     " values; expected X,Y,Z[,YAW_DEG]");
  }
  PoseConfig pose{.position_m = {v[0], v[1], v[2]}, .yaw_deg = v.size() == 4 ? v[3] : 0.0};
  if (std::abs(pose.yaw_deg) > 360) {
    throw InputError(option + ": yaw " + std::to_string(pose.yaw_deg) +
                     " is out of range; expected in [-360, 360]");
  }
  return pose.ToIsometry();
}

}  // namespace footfall
