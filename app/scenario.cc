#include "app/scenario.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <utility>

#include "base/number_text.h"
#include "base/polygon.h"

namespace footfall {

void MountWaypointConfig::Serialize(Archive& a) {
  if (a.reading()) {
    a.Require(a.Has("t_s"), "a trajectory waypoint needs t_s (its time, seconds)");
    a.Require(a.Has("position_m"), "a trajectory waypoint needs position_m: [x, y, z]");
  }
  a.Visit("t_s", &t_s);
  pose.Serialize(a);
}

namespace {

// The checks of a sensor's `trajectory:` that need the whole list.
void CheckTrajectory(const SensorSpec& spec, Archive& a) {
  if (!a.Has("trajectory")) return;
  if (spec.type == "camera") {
    a.FailAt("trajectory", "a camera is mounted static (pose); trajectory is for lda and "
                           "hdl64e sensors");
  }
  if (a.Has("pose")) {
    a.FailAt("trajectory", "give either pose (a static mount) or trajectory (a moving one), "
                           "not both");
  }
  const std::vector<MountWaypointConfig>& w = spec.trajectory;
  if (w.size() < 2) {
    a.FailAt("trajectory", "a trajectory has " + std::to_string(w.size()) +
                               " waypoints; expected at least two (a static mount is a pose)");
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i].t_s > w[i - 1].t_s) continue;
    a.FailAt("trajectory", "waypoint " + std::to_string(i) + " has t_s " +
                               ShortestText(w[i].t_s) + ", not after waypoint " +
                               std::to_string(i - 1) + "'s " + ShortestText(w[i - 1].t_s) +
                               "; expected strictly increasing times");
  }
}

}  // namespace

void SensorSpec::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.VisitChoice("type", &type, {"lda", "hdl64e", "camera"});
  // A Tsai-calibrated camera's pose is its calibration's (CameraConfig::tsai):
  // not written, and rejected when given. A moving mount has no static pose,
  // and a static one no trajectory: neither is written.
  const bool tsai_pose = type == "camera" && camera.tsai.has_value();
  if (a.reading() || (!tsai_pose && trajectory.empty())) a.Visit("pose", &pose);
  if (a.reading() || !trajectory.empty()) a.Visit("trajectory", &trajectory);
  if (a.reading()) CheckTrajectory(*this, a);
  a.Visit("record", &record);
  if (type == "lda") lda.Serialize(a);
  if (type == "hdl64e") hdl64e.Serialize(a);
  if (type == "camera") camera.Serialize(a);
  if (a.reading() && type == "camera" && camera.tsai && a.Has("pose")) {
    a.FailAt("pose", "a camera with a tsai block takes its pose from tsai's rx_rad, ry_rad, "
                     "rz_rad, tx_mm, ty_mm, tz_mm; remove the entry's pose");
  }
  a.Require(!name.empty(), "a sensor needs a name");
}

MountTrajectory SensorSpec::Trajectory() const {
  if (trajectory.empty()) return {};
  std::vector<TimedPose> waypoints;
  for (const MountWaypointConfig& w : trajectory) {
    waypoints.push_back({.t_s = w.t_s, .X_WS = w.pose.ToIsometry()});
  }
  return MountTrajectory(std::move(waypoints));
}

void TrackerSpec::Serialize(Archive& a) {
  a.VisitChoice("type", &type, {"none", "sdat", "cui_laser", "cui_fusion", "cui_vision"});
  a.Visit("sensors", &sensors);
  if (type == "sdat") sdat.Serialize(a);
  if (type == "cui_laser" || type == "cui_fusion" || type == "cui_vision") cui_laser.Serialize(a);
  if (type == "cui_fusion" || type == "cui_vision") cui_fusion.Serialize(a);
}

namespace {

// The sensor types a tracker reads.
std::vector<std::string> InputTypes(const std::string& tracker_type) {
  if (tracker_type == "sdat") return {"hdl64e"};
  if (tracker_type == "cui_fusion" || tracker_type == "cui_vision") return {"lda", "camera"};
  return {"lda"};
}

// The sensors `tracker` reads, by index in `sensors`; FailAt when a name is
// unknown, of the wrong type, SDAT does not get exactly one HDL-64E, or the
// fusion not one camera and an LD-A.
std::vector<int> TrackerInputs(const TrackerSpec& tracker, const std::vector<SensorSpec>& sensors,
                               Archive* a) {
  if (tracker.type == "none") return {};
  const std::vector<std::string> types = InputTypes(tracker.type);
  const auto wanted_type = [&](const std::string& type) {
    return std::find(types.begin(), types.end(), type) != types.end();
  };
  std::string wanted = types.front();
  for (std::size_t i = 1; i < types.size(); ++i) wanted += " and " + types[i];
  std::vector<int> inputs;
  std::istringstream names(tracker.sensors);
  std::string name;
  bool named = false;
  while (names >> name) {
    named = true;
    const auto it = std::find_if(sensors.begin(), sensors.end(),
                                 [&](const SensorSpec& s) { return s.name == name; });
    if (it == sensors.end()) {
      if (a) a->FailAt("tracker", "tracker.sensors names '" + name + "', which is not a sensor");
      continue;
    }
    if (!wanted_type(it->type)) {
      if (a) {
        a->FailAt("tracker", "tracker.sensors: '" + name + "' is a " + it->type + "; a " +
                                 tracker.type + " tracker reads " + wanted + " sensors");
      }
      continue;
    }
    inputs.push_back(static_cast<int>(it - sensors.begin()));
  }
  if (!named) {
    bool camera = false;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      if (!wanted_type(sensors[i].type)) continue;
      // The fusion reads one camera: the first.
      if (sensors[i].type == "camera" && std::exchange(camera, true)) continue;
      inputs.push_back(static_cast<int>(i));
    }
  }
  for (const std::string& type : types) {
    const auto n = std::count_if(inputs.begin(), inputs.end(),
                                 [&](int i) { return sensors[i].type == type; });
    if (a && n == 0) {
      a->FailAt("tracker", "a " + tracker.type + " tracker needs a sensor of type " + type);
    }
    if (a && type == "camera" && n > 1) {
      a->FailAt("tracker", "a " + tracker.type +
                               " tracker reads exactly one camera (name one in tracker.sensors)");
    }
  }
  if (a && tracker.type == "sdat" && inputs.size() != 1) {
    a->FailAt("tracker", "an sdat tracker reads exactly one hdl64e sensor (name it in "
                         "tracker.sensors)");
  }
  return inputs;
}

}  // namespace

std::vector<int> TrackerInputs(const Scenario& scenario) {
  return TrackerInputs(scenario.tracker, scenario.sensors, nullptr);
}

void Scenario::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("description", &description);
  a.Visit("duration_s", &duration_s, AboveUpTo(0, 86400));
  a.Visit("seed", &seed);
  a.Visit("crowd", &crowd);
  a.Visit("bodies", &bodies);
  a.Visit("gait", &gait);
  a.Visit("scene", &scene);
  a.Visit("roi", &roi);
  a.Visit("evaluation", &evaluation);
  a.Visit("sensors", &sensors);
  a.Visit("tracker", &tracker);
  if (!a.reading()) return;
  if (!roi.empty()) {
    if (roi.size() < 3) a.FailAt("roi", "a region of interest needs at least 3 points");
    if (std::abs(SignedArea(roi)) < 1e-6) a.FailAt("roi", "the region of interest has no area");
  }
  std::set<std::string> names;
  for (const SensorSpec& s : sensors) {
    if (!names.insert(s.name).second) a.FailAt("sensors", "two sensors are named '" + s.name + "'");
  }
  TrackerInputs(tracker, sensors, &a);
}

Scenario LoadScenario(const std::filesystem::path& file,
                      const std::vector<std::string>& overrides) {
  Scenario scenario = ReadYamlFile<Scenario>(file, overrides);
  if (scenario.name.empty()) {
    scenario.name = std::filesystem::absolute(file).parent_path().filename().string();
  }
  return scenario;
}

}  // namespace footfall
