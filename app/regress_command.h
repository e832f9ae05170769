#pragma once

#include <CLI/CLI.hpp>

namespace footfall {

/// `footfall regress [--expected FILE] [--only CASE] [--set K=V] [--update]`:
/// runs the fixed scenarios of scenarios/regression/ with their trackers and
/// compares MOTA, ID switches and IDF1 with the committed expectations
/// (docs/sweeps.md). Exit status 3, with a table, when any got worse.
void AddRegressCommand(CLI::App& app);

}  // namespace footfall
