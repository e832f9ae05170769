#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/agent_state.h"

namespace footfall {

/// Writes gt.csv (docs/formats.md): one row per object present at each frame.
/// Numbers are printed with fixed precision (0.1 mm, 0.1 mm/s, 0.001 deg), so the
/// same run gives the same bytes.
class GroundTruthWriter {
 public:
  /// `roi` is the region of interest polygon; empty means the whole plane.
  /// `count_columns` name integer columns written after in_roi, one count per
  /// object each (the sensors' visibility: returns_SENSOR, pixels_CAMERA).
  /// Borrows `out`, which must outlive the writer.
  GroundTruthWriter(std::ostream* out, std::vector<Eigen::Vector2d> roi,
                    std::vector<std::string> count_columns = {});

  /// Counts by object id, one map per count column (an id not in a map counts 0).
  using Counts = std::vector<const std::map<int, int>*>;
  /// @pre frames are written in increasing order; `agents` sorted by id;
  /// counts.size() is the number of count columns.
  void WriteFrame(int frame, double t_s, const std::vector<AgentState>& agents,
                  const Counts& counts = {});
  std::size_t rows() const { return rows_; }

 private:
  std::ostream* out_;
  std::vector<Eigen::Vector2d> roi_;
  std::size_t num_counts_;
  std::size_t rows_{0};
};

}  // namespace footfall
