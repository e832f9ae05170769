#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace footfall {

/// One run of a sweep: its folder name, master seed and the values of the varied
/// keys.
struct SweepRun {
  std::string name;                 ///< "r0007": its folder is OUT/runs/NAME.
  std::uint64_t seed{0};
  std::vector<std::string> values;  ///< One per SweepPlan::keys, as --set takes it.
  bool operator==(const SweepRun&) const = default;
};

/// A sweep expanded into its runs: everything needed to run, resume and collect
/// them. Written to OUT/plan.json when a sweep starts; a restart must expand to
/// the same plan, so that finished runs are never mixed with runs of other
/// settings.
struct SweepPlan {
  std::filesystem::path scenario;  ///< The base scenario, absolute.
  /// Digest of the base scenario file's bytes: a run refuses to start when the
  /// file changed after the sweep began.
  std::string scenario_digest;
  std::vector<std::string> set;      ///< "KEY=VALUE" overrides of every run.
  std::vector<std::string> keys;     ///< The varied keys, in the sweep file's order.
  std::vector<std::string> metrics;  ///< Names as KnownMetricNames() lists them.
  std::vector<SweepRun> runs;

  /// The --set overrides that make `run` from the base scenario.
  std::vector<std::string> Overrides(const SweepRun& run) const;
  /// The run named `name`, or nullptr.
  const SweepRun* Find(const std::string& name) const;
  bool operator==(const SweepPlan&) const = default;
};

/// Reads a sweep file (docs/sweeps.md) and expands it into its runs. Every run's
/// scenario is loaded and validated here, so a bad value fails before anything
/// runs.
/// @throws InputError naming the sweep file's line and column of the offending
/// value, the run, and what the scenario expected.
SweepPlan LoadSweep(const std::filesystem::path& file);

/// plan.json's text, and back. @throws InputError naming `file` when it is not a
/// plan footfall wrote.
std::string PlanJson(const SweepPlan& plan);
SweepPlan ReadPlan(const std::filesystem::path& file);

struct Scenario;
/// The overrides that stop `scenario`'s laser sensors writing their streams
/// (sensors.I.record=false): sweeps and regression runs need their scores, not
/// their gigabytes.
std::vector<std::string> StreamsOff(const Scenario& scenario);

/// A hex digest (64-bit FNV-1a) of a file's bytes. @throws InputError when
/// unreadable.
std::string FileDigest(const std::filesystem::path& file);

}  // namespace footfall
