#include "app/sweep_metrics.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "metrics/report.h"

namespace footfall {

namespace {

using nlohmann::json;

// The numeric leaves of a score set ("clear_mot": {"mota": ...} -> "mota"),
// leaving out HOTA's per-alpha curves; names are unique across the groups.
void CollectLeaves(const json& node, const std::string& prefix,
                   std::vector<std::pair<std::string, const json*>>* out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it.key() == "per_alpha") continue;
    if (it->is_object()) {
      CollectLeaves(*it, prefix, out);
    } else if (it->is_number() || it->is_null()) {
      out->emplace_back(prefix + it.key(), &*it);
    }
  }
}

std::vector<std::pair<std::string, const json*>> Leaves(const json& report) {
  std::vector<std::pair<std::string, const json*>> leaves;
  const json& scores = report.at("scores");
  CollectLeaves(scores.at("all"), "", &leaves);
  if (scores.contains("observable")) CollectLeaves(scores.at("observable"), "observable.", &leaves);
  return leaves;
}

}  // namespace

const std::vector<std::string>& KnownMetricNames() {
  static const std::vector<std::string> names = [] {
    ScoreReport empty;
    empty.observable = ScoreSet{};
    const json report = json::parse(ScoreReportJson(empty));
    std::vector<std::string> out;
    for (const auto& [name, value] : Leaves(report)) out.push_back(name);
    return out;
  }();
  return names;
}

std::vector<std::string> DefaultSweepMetrics() {
  return {"mota", "motp", "id_switches", "idf1", "hota"};
}

std::vector<std::optional<double>> ReadRunMetrics(const std::filesystem::path& file,
                                                  const std::vector<std::string>& names) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read; expected a run's metrics.json");
  json report;
  try {
    report = json::parse(in);
    std::vector<std::optional<double>> values;
    const auto leaves = Leaves(report);
    for (const std::string& name : names) {
      std::optional<double> value;
      for (const auto& [leaf, node] : leaves) {
        if (leaf == name && node->is_number()) value = node->get<double>();
      }
      values.push_back(value);
    }
    return values;
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not a footfall score report (" + e.what() + ")");
  }
}

}  // namespace footfall
