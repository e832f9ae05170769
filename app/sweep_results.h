#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/sweep_dir.h"

namespace footfall {

/// One row of results.csv: a run of the plan and what became of it.
struct SweepResult {
  const SweepRun* run{nullptr};
  std::string status;  ///< done, failed or pending
  std::vector<std::optional<double>> metrics;  ///< One per SweepPlan::metrics.
  std::optional<double> wall_s;
  std::optional<double> realtime_factor;
  std::string error;  ///< First line of failed/NAME.txt.
};

/// Reads every run's state, metrics.json and timing.json from `dir`.
/// @throws InputError when a finished run's files are unreadable.
std::vector<SweepResult> CollectResults(const SweepPlan& plan, const SweepDir& dir);

/// Writes results.csv: header
/// `run,status,seed,KEY...,METRIC...,wall_s,realtime_factor,error`, one row per
/// run in plan order, empty cells for values a run does not have.
void WriteResultsCsv(const SweepPlan& plan, const std::vector<SweepResult>& results,
                     const std::filesystem::path& file);

/// "27 runs: 25 done, 1 failed, 1 pending".
std::string DescribeResults(const std::vector<SweepResult>& results);

/// A number's CSV cell: its shortest exact text, empty when unset.
std::string Cell(const std::optional<double>& v);

/// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string CsvCell(const std::string& text);

}  // namespace footfall
