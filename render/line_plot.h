#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace footfall {

/// A point of a line plot with its interval (low == high == y: none).
struct PlotPoint {
  double x{0.0};
  double y{0.0};
  double low{0.0};
  double high{0.0};
};

struct PlotSeries {
  std::string label;  ///< Shown in the legend; empty: no legend entry.
  std::vector<PlotPoint> points;
};

/// A line plot of a few series with error bars, e.g. a metric against a
/// parameter. With `x_ticks`, x is categorical: the point at x = i is labelled
/// x_ticks[i]; otherwise x is numeric with round-number ticks.
struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> x_ticks;
  std::vector<PlotSeries> series;
  /// Shifts the series sideways by up to 2% of the x axis, in series order, so
  /// that error bars at one x do not hide each other.
  bool dodge{false};
};

/// Draws `plot` on white, `width` x `height` pixels, into the PNG `file`
/// (written whole or not at all). @throws InputError when it cannot be written.
void WriteLinePlotPng(const LinePlot& plot, const std::filesystem::path& file, int width = 900,
                      int height = 600);

}  // namespace footfall
