#include "render/line_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "base/number_text.h"
#include "render/overlay.h"

namespace footfall {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.45;
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
// Ten well-separated colours (BGR), in the order matplotlib's default cycle
// uses them, so that plots look as researchers expect.
const cv::Scalar kPalette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127},
                               {34, 189, 188}, {207, 190, 23}};
constexpr int kMaxLegend = 10;

struct Span {
  double min;
  double max;
};

// Round-number ticks (1, 2 or 5 times a power of ten) covering `span`.
std::vector<double> Ticks(Span span) {
  const double raw = (span.max - span.min) / 6.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(span.min / step) * step; t <= span.max + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

std::string TickText(double v) {
  std::string text = ShortestText(std::round(v * 1e6) / 1e6);
  return text.size() > 9 ? text.substr(0, 9) : text;
}

Span Padded(double lo, double hi) {
  if (!(hi > lo)) {
    const double pad = std::max(std::abs(lo) * 0.1, 0.5);
    return {lo - pad, hi + pad};
  }
  const double pad = (hi - lo) * 0.08;
  return {lo - pad, hi + pad};
}

void CentredText(cv::Mat* image, const std::string& text, cv::Point centre, double scale,
                 int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  cv::putText(*image, text, centre + cv::Point(-size.width / 2, size.height / 2), kFont, scale,
              kBlack, thickness, cv::LINE_AA);
}

}  // namespace

void WriteLinePlotPng(const LinePlot& plot, const std::filesystem::path& file, int width,
                      int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(90, 50, width - 90 - 30, height - 50 - 70);

  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  double y_lo = x_lo, y_hi = -x_lo;
  for (const PlotSeries& s : plot.series) {
    for (const PlotPoint& p : s.points) {
      x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
      y_lo = std::min({y_lo, p.y, p.low}), y_hi = std::max({y_hi, p.y, p.high});
    }
  }
  const bool categorical = !plot.x_ticks.empty();
  if (categorical) x_lo = -0.5, x_hi = plot.x_ticks.size() - 0.5;
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // nothing to draw
  const Span xs = categorical ? Span{x_lo, x_hi} : Padded(x_lo, x_hi);
  const Span ys = Padded(y_lo, y_hi);
  const auto px = [&](double x) {
    return static_cast<int>(std::lround(area.x + (x - xs.min) / (xs.max - xs.min) * area.width));
  };
  const auto py = [&](double y) {
    return static_cast<int>(
        std::lround(area.y + area.height - (y - ys.min) / (ys.max - ys.min) * area.height));
  };

  for (double t : Ticks(ys)) {
    cv::line(image, {area.x, py(t)}, {area.x + area.width, py(t)}, kGrid, 1);
    int baseline = 0;
    const std::string text = TickText(t);
    const cv::Size size = cv::getTextSize(text, kFont, kTickScale, 1, &baseline);
    cv::putText(image, text, {area.x - 8 - size.width, py(t) + size.height / 2}, kFont, kTickScale,
                kBlack, 1, cv::LINE_AA);
  }
  std::vector<std::pair<double, std::string>> x_ticks;
  if (categorical) {
    for (std::size_t i = 0; i < plot.x_ticks.size(); ++i) x_ticks.emplace_back(i, plot.x_ticks[i]);
  } else {
    for (double t : Ticks(xs)) x_ticks.emplace_back(t, TickText(t));
  }
  for (const auto& [x, text] : x_ticks) {
    cv::line(image, {px(x), area.y}, {px(x), area.y + area.height}, kGrid, 1);
    CentredText(&image, text, {px(x), area.y + area.height + 16}, kTickScale);
  }
  cv::rectangle(image, area, kBlack, 1);

  const double n = static_cast<double>(plot.series.size());
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const cv::Scalar colour = kPalette[i % std::size(kPalette)];
    std::vector<PlotPoint> points = plot.series[i].points;
    if (plot.dodge && n > 1) {
      const double shift = (i / (n - 1) - 0.5) * 0.04 * (xs.max - xs.min);
      for (PlotPoint& p : points) p.x += shift;
    }
    std::sort(points.begin(), points.end(),
              [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
    for (std::size_t k = 0; k < points.size(); ++k) {
      const PlotPoint& p = points[k];
      if (k > 0) {
        cv::line(image, {px(points[k - 1].x), py(points[k - 1].y)}, {px(p.x), py(p.y)}, colour, 2,
                 cv::LINE_AA);
      }
      if (p.high > p.low) {
        cv::line(image, {px(p.x), py(p.low)}, {px(p.x), py(p.high)}, colour, 1, cv::LINE_AA);
        for (double end : {p.low, p.high}) {
          cv::line(image, {px(p.x) - 5, py(end)}, {px(p.x) + 5, py(end)}, colour, 1, cv::LINE_AA);
        }
      }
      cv::circle(image, {px(p.x), py(p.y)}, 4, colour, cv::FILLED, cv::LINE_AA);
    }
  }

  // Legend in the top-left corner of the plot area.
  int row = 0;
  for (std::size_t i = 0; i < plot.series.size() && row <= kMaxLegend; ++i) {
    if (plot.series[i].label.empty()) continue;
    const cv::Point at(area.x + 12, area.y + 18 + 18 * row);
    if (row == kMaxLegend) {
      cv::putText(image, "... (" + std::to_string(plot.series.size() - i) + " more)", at, kFont,
                  kTickScale, kBlack, 1, cv::LINE_AA);
      break;
    }
    const cv::Scalar colour = kPalette[i % std::size(kPalette)];
    cv::line(image, at + cv::Point(0, -4), at + cv::Point(22, -4), colour, 2, cv::LINE_AA);
    cv::putText(image, plot.series[i].label, at + cv::Point(30, 0), kFont, kTickScale, kBlack, 1,
                cv::LINE_AA);
    ++row;
  }

  CentredText(&image, plot.title, {width / 2, 24}, 0.6, 1);
  CentredText(&image, plot.x_label, {area.x + area.width / 2, height - 24}, 0.55);
  // The y label, drawn horizontally and turned a quarter to the left.
  int baseline = 0;
  const cv::Size size = cv::getTextSize(plot.y_label, kFont, 0.55, 1, &baseline);
  cv::Mat label(size.height + baseline + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, plot.y_label, {2, size.height + 2}, kFont, 0.55, kBlack, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = 8;
  const int y0 = std::max(0, area.y + area.height / 2 - label.rows / 2);
  if (x0 + label.cols <= width && y0 + label.rows <= height) {
    label.copyTo(image(cv::Rect(x0, y0, label.cols, label.rows)));
  }
  overlay::WritePng(file, image);
}

}  // namespace footfall
