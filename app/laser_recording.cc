#include "app/laser_recording.h"

#include <optional>

#include "sensors/io/mount_trajectory_csv.h"
#include "sensors/io/scan_log.h"
#include "sensors/io/velodyne_pcap.h"

namespace footfall {

namespace {

// Returns on each person or vehicle in one scan or sweep.
std::map<int, int> CountReturns(const std::vector<LaserReturn>& returns) {
  std::map<int, int> counts;
  for (const LaserReturn& r : returns) {
    if (r.has_return && (r.label.kind == HitKind::kPerson || r.label.kind == HitKind::kVehicle)) {
      ++counts[r.label.id];
    }
  }
  return counts;
}

}  // namespace

std::optional<LaserSensor> ToLaserSensor(const SensorSpec& spec) {
  if (spec.type != "lda" && spec.type != "hdl64e") return std::nullopt;
  LaserSensor sensor{.name = spec.name, .config = spec.lda, .trajectory = spec.Trajectory()};
  if (spec.type == "hdl64e") sensor.config = spec.hdl64e;
  if (sensor.trajectory.empty()) sensor.X_WS = spec.pose.ToIsometry();
  return sensor;
}

struct LaserRecording::Writer {
  std::optional<ScanLogWriter> scans;
  std::optional<VelodynePcapWriter> sweeps;
};

LaserRecording::LaserRecording(const Scenario& scenario, const std::filesystem::path& dir) {
  std::vector<LaserSensor> lasers;
  std::vector<bool> record;
  for (const SensorSpec& spec : scenario.sensors) {
    if (std::optional<LaserSensor> laser = ToLaserSensor(spec)) {
      lasers.push_back(*std::move(laser));
      record.push_back(spec.record);
    }
  }
  if (lasers.empty()) return;
  simulator_ = std::make_unique<LaserSimulator>(scenario.scene, lasers, scenario.seed,
                                                LaserSimulatorOptions{});
  for (std::size_t id = 0; id < lasers.size(); ++id) {
    const LaserSensor& sensor = lasers[id];
    auto writer = std::make_unique<Writer>();
    if (!record[id]) {
      // Simulated for visibility and trackers only.
    } else if (const Hdl64eModel* hdl = simulator_->hdl64e(static_cast<int>(id))) {
      const std::string stem = "hdl_" + sensor.name;
      writer->sweeps.emplace(dir / (stem + ".pcap"), dir / (stem + ".labels"), hdl->calibration());
      WriteVelodyneCalibrationYaml(hdl->calibration(), dir / (stem + ".yaml"));
      files_.push_back(stem + ".pcap");
    } else {
      files_.push_back("lda_" + sensor.name + ".csv");
      writer->scans.emplace(dir / files_.back());
    }
    // A capture or scan log of a moving sensor needs the mount's path too.
    if (record[id] && !sensor.trajectory.empty()) {
      WriteMountTrajectoryCsv(sensor.trajectory, dir / ("trajectory_" + sensor.name + ".csv"));
    }
    writers_.push_back(std::move(writer));
    count_columns_.push_back("returns_" + sensor.name);
  }
  counts_.resize(lasers.size());
}

LaserRecording::~LaserRecording() = default;

const LaserOutput& LaserRecording::Step(const World& world, double t_begin_s, double t_end_s) {
  last_ = simulator_->Simulate(world, t_begin_s, t_end_s);
  for (const LaserScan& scan : last_.scans) {
    if (auto& w = writers_[scan.sensor_id]->scans) w->Write(scan);
    counts_[scan.sensor_id] = CountReturns(scan.returns);
  }
  for (const LaserSweep& sweep : last_.sweeps) {
    if (auto& w = writers_[sweep.sensor_id]->sweeps) w->Write(sweep);
    counts_[sweep.sensor_id] = CountReturns(sweep.returns);
  }
  frames_ += static_cast<std::int64_t>(last_.scans.size() + last_.sweeps.size());
  return last_;
}

void LaserRecording::Commit() {
  for (const auto& w : writers_) {
    if (w->scans) w->scans->Commit();
    if (w->sweeps) w->sweeps->Commit();
  }
}

}  // namespace footfall
