#pragma once

#include <cstddef>
#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

#include "app/scenario.h"

namespace footfall {

struct RunOptions {
  std::filesystem::path out_dir;  ///< Replaced whole when the run succeeds.
};

/// What a finished run did; also written to run.json and timing.json.
struct RunSummary {
  std::filesystem::path out_dir;
  std::size_t frames{0};
  std::size_t gt_rows{0};
  int persons{0};          ///< Distinct persons seen during the run.
  int vehicles{0};         ///< Distinct vehicles seen during the run.
  int max_persons_at_once{0};
  double simulated_s{0.0};
  double wall_s{0.0};
  std::int64_t laser_frames{0};   ///< LD-A scans and HDL-64E sweeps written.
  std::int64_t laser_firings{0};  ///< Rays cast, all laser sensors.
  std::vector<std::string> outputs;  ///< The sensors' main files, as named in the folder.
  int tracks{0};      ///< Tracks the scenario's tracker made (none: 0).
  std::string score;  ///< Their MOTA, MOTP, IDF1 in one line; empty without a tracker.

  /// The closing lines `footfall run` prints: what was written and where.
  std::string Describe() const;
};

/// Runs `scenario` end to end into options.out_dir (docs/formats.md lists the
/// files). The folder appears whole on success; on failure nothing is left.
/// @throws InputError on bad input discovered while running (e.g. a SUMO network
/// that SUMO rejects).
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace footfall
