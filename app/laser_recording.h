#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "sensors/sim/laser_simulator.h"
#include "sim/world.h"

namespace footfall {

/// The laser model of a scenario's sensor entry, or nothing for a camera.
std::optional<LaserSensor> ToLaserSensor(const SensorSpec& spec);

/// The laser sensors of a run (the scenario's `lda` and `hdl64e` entries):
/// simulates them interval by interval, writes their outputs into the run folder
/// (docs/formats.md, "Laser outputs": lda_NAME.csv; hdl_NAME.pcap, .labels,
/// .yaml; trajectory_NAME.csv for a moving mount), and counts each sensor's
/// returns on each object for the visibility columns of gt.csv.
///
///   LaserRecording lasers(scenario, staging_dir);
///   for each frame k >= 1:  // world advanced to t_k, nothing before t_{k-1} forgotten
///     const LaserOutput& out = lasers.Step(world, t_{k-1}, t_k);
///     ...  // gt frame k with lasers.counts()
///   lasers.Commit();
class LaserRecording {
 public:
  /// @throws InputError when a calibration or mesh file cannot be read or an
  /// output cannot be created.
  LaserRecording(const Scenario& scenario, const std::filesystem::path& dir);
  ~LaserRecording();
  LaserRecording(const LaserRecording&) = delete;
  LaserRecording& operator=(const LaserRecording&) = delete;

  bool empty() const { return !simulator_; }
  /// The main file of each recorded sensor, as named in the run folder.
  const std::vector<std::string>& files() const { return files_; }
  /// Names of the visibility columns, returns_NAME per laser sensor, in scenario order.
  const std::vector<std::string>& count_columns() const { return count_columns_; }

  /// Simulates [t_begin_s, t_end_s) and writes what completed; the result lives
  /// until the next call. @pre as LaserSimulator::Simulate.
  const LaserOutput& Step(const World& world, double t_begin_s, double t_end_s);
  /// Per laser sensor: returns on each object id in its latest complete scan or
  /// sweep (empty before the first).
  const std::vector<std::map<int, int>>& counts() const { return counts_; }
  /// Publishes every output file. @throws InputError if one cannot be written.
  void Commit();

  /// Scans and sweeps returned so far, and firings cast.
  std::int64_t frames() const { return frames_; }
  std::int64_t firings() const { return simulator_ ? simulator_->firings() : 0; }

 private:
  struct Writer;
  std::unique_ptr<LaserSimulator> simulator_;
  std::vector<std::unique_ptr<Writer>> writers_;  // by laser sensor id
  std::vector<std::string> count_columns_;
  std::vector<std::string> files_;
  std::vector<std::map<int, int>> counts_;
  LaserOutput last_;
  std::int64_t frames_{0};
};

}  // namespace footfall
