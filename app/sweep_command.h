#pragma once

#include <CLI/CLI.hpp>

namespace footfall {

/// `footfall sweep FILE --out DIR [-j N | --slurm ...]` and its helpers `check`,
/// `collect` and `summary` (docs/sweeps.md). Exit status 3 when runs failed or
/// have not run yet, 130 when interrupted (the same command resumes).
void AddSweepCommand(CLI::App& app);

}  // namespace footfall
