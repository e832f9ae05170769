#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/sweep_results.h"

namespace footfall {

/// One metric over the seeds of one parameter setting.
struct MetricStats {
  int n{0};  ///< Runs with a value.
  std::optional<double> mean;
  /// Student-t 95% confidence interval of the mean; unset below two values.
  std::optional<double> low;
  std::optional<double> high;
};

/// The finished runs of one setting of the varied keys.
struct SettingSummary {
  std::vector<std::string> values;  ///< One per SweepPlan::keys.
  int runs{0};
  std::vector<MetricStats> metrics;  ///< One per SweepPlan::metrics.
};

/// Groups the done runs by setting (in plan order) and summarises each metric.
std::vector<SettingSummary> Summarize(const SweepPlan& plan,
                                      const std::vector<SweepResult>& results);

/// Mean and 95% interval of `values`.
MetricStats Stats(const std::vector<double>& values);

/// The table `footfall sweep summary` prints: one row per setting,
/// "mean [low, high]" per metric.
std::string FormatSummary(const SweepPlan& plan, const std::vector<SettingSummary>& summary);

/// summary.csv: `KEY...,runs,` then METRIC_mean, METRIC_low, METRIC_high per metric.
void WriteSummaryCsv(const SweepPlan& plan, const std::vector<SettingSummary>& summary,
                     const std::filesystem::path& file);

/// One PNG per metric and varied key with two or more values,
/// `METRIC_vs_KEY.png` in `folder`: the metric's mean and interval against the
/// key, one line per setting of the other keys.
/// @return the files written.
std::vector<std::filesystem::path> WriteSummaryPlots(const SweepPlan& plan,
                                                     const std::vector<SettingSummary>& summary,
                                                     const std::filesystem::path& folder);

}  // namespace footfall
