#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/archive.h"

namespace footfall {

/// How far a metric may move before it counts as worse (or better).
struct RegressionTolerance {
  double mota{0.01};
  double id_switches{0.0};
  double idf1{0.01};
  void Serialize(Archive& a);
};

/// One regression case: a scenario of the regression folder run with one
/// tracker, and the metrics it is expected to reach.
struct RegressionCase {
  std::string scenario;  ///< A folder beside the expectations file with scenario.yaml.
  std::string tracker;   ///< tracker.type the scenario is run with.
  double mota{0.0};
  double id_switches{0.0};
  double idf1{0.0};
  void Serialize(Archive& a);
  /// "scenario/tracker", as the table and --only name it.
  std::string Name() const { return scenario + "/" + tracker; }
};

/// scenarios/regression/expected.yaml.
struct RegressionFile {
  RegressionTolerance tolerance;
  std::vector<RegressionCase> cases;
  void Serialize(Archive& a);
};

/// A case's measured metrics beside the expected ones.
struct RegressionOutcome {
  RegressionCase expected;
  RegressionCase measured;
  /// "mota", ... for each metric beyond its tolerance in the bad direction.
  std::vector<std::string> worse;
  std::vector<std::string> better;
};

/// Compares the three metrics: MOTA and IDF1 are worse when lower by more than
/// their tolerance, ID switches when more by more than theirs.
RegressionOutcome Compare(const RegressionCase& expected, const RegressionCase& measured,
                          const RegressionTolerance& tolerance);

/// The table `footfall regress` prints: one line per case and metric.
std::string FormatRegressionTable(const std::vector<RegressionOutcome>& outcomes,
                                  const RegressionTolerance& tolerance);

/// The expectations file's text for `file`, with the leading comment block
/// `header` (lines starting with '#') kept: what --update writes.
std::string RegressionFileText(const RegressionFile& file, const std::string& header);

/// The leading comment lines of the file at `path`.
std::string LeadingComments(const std::filesystem::path& path);

}  // namespace footfall
