#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/archive.h"

namespace footfall {

/// `range:` of a sweep parameter: numbers from `from` to `to` (inclusive), either
/// `count` of them evenly spaced or every `step`. Exactly one of count and step.
struct SweepRange {
  double from{0.0};
  double to{0.0};
  int count{0};      ///< 0: not given.
  double step{0.0};  ///< 0: not given.
  void Serialize(Archive& a);
  /// The values as their shortest decimal text.
  std::vector<std::string> Values() const;
};

/// One entry of `parameters:`: a scenario key (as `footfall run --set` takes it,
/// e.g. tracker.cui_laser.gate_m or sensors.0.pose.yaw_deg) and its values, as a
/// list (`values:`) or a numeric range (`range:`).
struct SweepParameter {
  std::string key;
  /// After reading, also a range's values (located at the range).
  std::vector<LocatedText> values;
  SweepRange range;
  void Serialize(Archive& a);
};

/// A sweep file (docs/sweeps.md documents every key).
struct SweepFile {
  std::filesystem::path scenario;  ///< The base scenario, relative to the sweep file.
  std::vector<LocatedText> set;    ///< Fixed overrides "KEY=VALUE" for every run.
  std::vector<SweepParameter> parameters;
  /// grid: every combination of the parameters' values; zip: the i-th values of
  /// every parameter together (all lists of one length).
  std::string combine{"grid"};
  std::vector<LocatedText> seeds;    ///< Master seeds; every setting runs with each.
  std::vector<LocatedText> metrics;  ///< Names of the metrics to collect.
  /// Writes the laser sensors' streams into every run folder; off by default,
  /// since a sweep needs their scores, not their gigabytes.
  bool keep_streams{false};
  std::string scenario_where;  ///< Where `scenario:` was written (not a key).
  void Serialize(Archive& a);
};

}  // namespace footfall
