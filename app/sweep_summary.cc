#include "app/sweep_summary.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include <boost/math/distributions/students_t.hpp>

#include "base/atomic_file.h"
#include "base/number_text.h"
#include "render/line_plot.h"

namespace footfall {

namespace {

std::optional<double> AsNumber(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, v);
  if (error != std::errc() || stop != end) return std::nullopt;
  return v;
}

std::string StatsText(const MetricStats& m) {
  if (!m.mean) return "-";
  if (!m.low) return FixedText(*m.mean, 4);
  return FixedText(*m.mean, 4) + " [" + FixedText(*m.low, 4) + ", " + FixedText(*m.high, 4) + "]";
}

// File names from keys and metrics: dots and other signs become '_'.
std::string FileSafe(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  }
  return out;
}

}  // namespace

MetricStats Stats(const std::vector<double>& values) {
  MetricStats m;
  m.n = static_cast<int>(values.size());
  if (values.empty()) return m;
  double sum = 0;
  for (double v : values) sum += v;
  const double mean = sum / m.n;
  m.mean = mean;
  if (m.n < 2) return m;
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  const double sd = std::sqrt(squares / (m.n - 1));
  const boost::math::students_t t(m.n - 1);
  const double half = boost::math::quantile(t, 0.975) * sd / std::sqrt(static_cast<double>(m.n));
  m.low = mean - half;
  m.high = mean + half;
  return m;
}

std::vector<SettingSummary> Summarize(const SweepPlan& plan,
                                      const std::vector<SweepResult>& results) {
  std::vector<SettingSummary> out;
  std::map<std::vector<std::string>, std::size_t> index;
  std::vector<std::vector<std::vector<double>>> values;  // setting, metric, runs
  for (const SweepResult& r : results) {
    const auto [it, added] = index.emplace(r.run->values, out.size());
    if (added) {
      out.push_back({r.run->values, 0, {}});
      values.emplace_back(plan.metrics.size());
    }
    if (r.status != "done") continue;
    ++out[it->second].runs;
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
      if (r.metrics[m]) values[it->second][m].push_back(*r.metrics[m]);
    }
  }
  for (std::size_t s = 0; s < out.size(); ++s) {
    for (const auto& v : values[s]) out[s].metrics.push_back(Stats(v));
  }
  return out;
}

std::string FormatSummary(const SweepPlan& plan, const std::vector<SettingSummary>& summary) {
  std::vector<std::string> header = plan.keys;
  header.push_back("runs");
  for (const std::string& m : plan.metrics) header.push_back(m);
  std::vector<std::vector<std::string>> rows;
  for (const SettingSummary& s : summary) {
    std::vector<std::string> row = s.values;
    row.push_back(std::to_string(s.runs));
    for (const MetricStats& m : s.metrics) row.push_back(StatsText(m));
    rows.push_back(std::move(row));
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream out;
  out << "mean [95% interval over seeds] per setting\n";
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      out << std::left << std::setw(static_cast<int>(width[c]) + 2) << cells[c];
    }
    out << "\n";
  };
  line(header);
  for (const auto& row : rows) line(row);
  return out.str();
}

void WriteSummaryCsv(const SweepPlan& plan, const std::vector<SettingSummary>& summary,
                     const std::filesystem::path& file) {
  AtomicFile out(file);
  std::ostream& s = out.stream();
  for (const std::string& k : plan.keys) s << CsvCell(k) << ",";
  s << "runs";
  for (const std::string& m : plan.metrics) {
    s << "," << CsvCell(m + "_mean") << "," << CsvCell(m + "_low") << "," << CsvCell(m + "_high");
  }
  s << "\n";
  for (const SettingSummary& row : summary) {
    for (const std::string& v : row.values) s << CsvCell(v) << ",";
    s << row.runs;
    for (const MetricStats& m : row.metrics) {
      s << "," << Cell(m.mean) << "," << Cell(m.low) << "," << Cell(m.high);
    }
    s << "\n";
  }
  out.Commit();
}

std::vector<std::filesystem::path> WriteSummaryPlots(const SweepPlan& plan,
                                                     const std::vector<SettingSummary>& summary,
                                                     const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::filesystem::create_directories(folder);
  for (std::size_t k = 0; k < plan.keys.size(); ++k) {
    // The key's values in plan order; numeric when every one is a number.
    std::vector<std::string> ticks;
    for (const SettingSummary& s : summary) {
      if (std::find(ticks.begin(), ticks.end(), s.values[k]) == ticks.end()) {
        ticks.push_back(s.values[k]);
      }
    }
    if (ticks.size() < 2) continue;
    const bool numeric = std::all_of(ticks.begin(), ticks.end(),
                                     [](const std::string& t) { return AsNumber(t).has_value(); });
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
      LinePlot plot;
      plot.title = plan.metrics[m] + " against " + plan.keys[k] +
                   " (mean and 95% interval over seeds)";
      plot.x_label = plan.keys[k];
      plot.y_label = plan.metrics[m];
      if (!numeric) plot.x_ticks = ticks;
      plot.dodge = true;
      // One line per setting of the other keys.
      std::map<std::vector<std::string>, std::size_t> line_of;
      for (const SettingSummary& s : summary) {
        const MetricStats& stats = s.metrics[m];
        if (!stats.mean) continue;
        std::vector<std::string> others;
        std::string label;
        for (std::size_t o = 0; o < plan.keys.size(); ++o) {
          if (o == k) continue;
          others.push_back(s.values[o]);
          label += (label.empty() ? "" : ", ") + plan.keys[o] + "=" + s.values[o];
        }
        const auto [it, added] = line_of.emplace(others, plot.series.size());
        if (added) plot.series.push_back({label, {}});
        const double x = numeric ? *AsNumber(s.values[k])
                                 : static_cast<double>(std::find(ticks.begin(), ticks.end(),
                                                                 s.values[k]) - ticks.begin());
        plot.series[it->second].points.push_back(
            {x, *stats.mean, stats.low.value_or(*stats.mean), stats.high.value_or(*stats.mean)});
      }
      const std::filesystem::path file =
          folder / (FileSafe(plan.metrics[m]) + "_vs_" + FileSafe(plan.keys[k]) + ".png");
      WriteLinePlotPng(plot, file);
      files.push_back(file);
    }
  }
  return files;
}

}  // namespace footfall
