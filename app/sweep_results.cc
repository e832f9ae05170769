#include "app/sweep_results.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/sweep_metrics.h"
#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/number_text.h"

namespace footfall {

namespace {

std::optional<double> Number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j.at(key).is_number()) return std::nullopt;
  return j.at(key).get<double>();
}

}  // namespace

std::string Cell(const std::optional<double>& v) { return v ? ShortestText(*v) : ""; }

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<SweepResult> CollectResults(const SweepPlan& plan, const SweepDir& dir) {
  std::vector<SweepResult> results;
  for (const SweepRun& run : plan.runs) {
    SweepResult r;
    r.run = &run;
    r.metrics.assign(plan.metrics.size(), std::nullopt);
    if (dir.Done(run.name)) {
      r.status = "done";
      r.metrics = ReadRunMetrics(dir.run(run.name) / "metrics.json", plan.metrics);
      const std::filesystem::path timing = dir.run(run.name) / "timing.json";
      std::ifstream in(timing);
      try {
        const nlohmann::json j = nlohmann::json::parse(in);
        r.wall_s = Number(j, "wall_s");
        r.realtime_factor = Number(j, "realtime_factor");
      } catch (const nlohmann::json::exception& e) {
        throw InputError(timing.string() + ": not a run's timing.json (" + e.what() + ")");
      }
    } else if (std::ifstream failure{dir.failure(run.name)}) {
      r.status = "failed";
      std::getline(failure, r.error);
    } else {
      r.status = "pending";
    }
    results.push_back(std::move(r));
  }
  return results;
}

void WriteResultsCsv(const SweepPlan& plan, const std::vector<SweepResult>& results,
                     const std::filesystem::path& file) {
  AtomicFile out(file);
  std::ostream& s = out.stream();
  s << "run,status,seed";
  for (const std::string& k : plan.keys) s << "," << CsvCell(k);
  for (const std::string& m : plan.metrics) s << "," << CsvCell(m);
  s << ",wall_s,realtime_factor,error\n";
  for (const SweepResult& r : results) {
    s << r.run->name << "," << r.status << "," << r.run->seed;
    for (const std::string& v : r.run->values) s << "," << CsvCell(v);
    for (const auto& m : r.metrics) s << "," << Cell(m);
    s << "," << Cell(r.wall_s) << "," << Cell(r.realtime_factor) << "," << CsvCell(r.error)
      << "\n";
  }
  out.Commit();
}

std::string DescribeResults(const std::vector<SweepResult>& results) {
  int done = 0, failed = 0, pending = 0;
  for (const SweepResult& r : results) {
    done += r.status == "done";
    failed += r.status == "failed";
    pending += r.status == "pending";
  }
  std::ostringstream s;
  s << results.size() << " runs: " << done << " done, " << failed << " failed, " << pending
    << " pending";
  return s.str();
}

}  // namespace footfall
