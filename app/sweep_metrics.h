#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace footfall {

/// The metrics a sweep or a regression check can collect from a run's
/// metrics.json: the numbers of its "all" score set by their own names (mota,
/// motp, id_switches, idf1, hota, fragmentations, ...; docs/metrics.md), and
/// "observable.NAME" for the same in the observable set. Taken from the scorer's
/// own report, so the list cannot fall behind it.
const std::vector<std::string>& KnownMetricNames();

/// What a sweep collects when its file names none.
std::vector<std::string> DefaultSweepMetrics();

/// The values of `names` in the metrics.json at `file`; an undefined value (null,
/// e.g. a ratio without ground truth) or a missing observable set is nullopt.
/// @throws InputError when the file is missing or not a footfall score report.
std::vector<std::optional<double>> ReadRunMetrics(const std::filesystem::path& file,
                                                  const std::vector<std::string>& names);

}  // namespace footfall
