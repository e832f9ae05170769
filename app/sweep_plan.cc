#include "app/sweep_plan.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/scenario.h"
#include "app/sweep_file.h"
#include "app/sweep_metrics.h"
#include "base/input_error.h"

namespace footfall {

namespace {

using nlohmann::json;

constexpr const char* kPlanSchema = "footfall-sweep-plan-1";

std::uint64_t ParseSeed(const LocatedText& text) {
  std::uint64_t seed = 0;
  const char* end = text.text.data() + text.text.size();
  auto [stop, error] = std::from_chars(text.text.data(), end, seed);
  if (error != std::errc() || stop != end) {
    throw InputError(text.where + ": '" + text.text + "' is not a seed; expected a whole number >= 0");
  }
  return seed;
}

// Every combination of the parameters' values, the first parameter varying
// slowest, as index lists into each parameter's values.
std::vector<std::vector<std::size_t>> Combinations(const SweepFile& sweep) {
  std::vector<std::vector<std::size_t>> out{{}};
  if (sweep.combine == "zip") {
    const std::size_t n = sweep.parameters.empty() ? 0 : sweep.parameters[0].values.size();
    for (const SweepParameter& p : sweep.parameters) {
      if (p.values.size() != n) {
        throw InputError(p.values[0].where + ": combine: zip needs every parameter to have " +
                         std::to_string(n) + " values (as many as " + sweep.parameters[0].key +
                         "); " + p.key + " has " + std::to_string(p.values.size()));
      }
    }
    if (sweep.parameters.empty()) return out;
    out.clear();
    for (std::size_t i = 0; i < n; ++i) out.emplace_back(sweep.parameters.size(), i);
    return out;
  }
  for (const SweepParameter& p : sweep.parameters) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& prefix : out) {
      for (std::size_t i = 0; i < p.values.size(); ++i) {
        next.push_back(prefix);
        next.back().push_back(i);
      }
    }
    out = std::move(next);
  }
  return out;
}

// An override as given ("KEY=VALUE") with where the sweep file wrote it.
struct LocatedOverride {
  std::string text;
  std::string where;
};

// Loads one run's scenario; an error caused by one of its overrides is moved to
// where the sweep file wrote that override, and says which run it broke.
Scenario CheckRun(const SweepFile& sweep, const std::string& run_name,
                  const std::vector<LocatedOverride>& overrides) {
  std::vector<std::string> texts;
  for (const LocatedOverride& o : overrides) texts.push_back(o.text);
  try {
    return LoadScenario(sweep.scenario, texts);
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const LocatedOverride& o : overrides) {
      if (message.starts_with("--set " + o.text + ":")) {
        throw InputError(o.where + ": run " + run_name + ": " + message);
      }
    }
    throw InputError(sweep.scenario_where + ": the base scenario: " + message);
  }
}

}  // namespace

std::vector<std::string> SweepPlan::Overrides(const SweepRun& run) const {
  std::vector<std::string> out = set;
  for (std::size_t i = 0; i < keys.size(); ++i) out.push_back(keys[i] + "=" + run.values[i]);
  out.push_back("seed=" + std::to_string(run.seed));
  return out;
}

const SweepRun* SweepPlan::Find(const std::string& name) const {
  const auto it = std::find_if(runs.begin(), runs.end(),
                               [&](const SweepRun& r) { return r.name == name; });
  return it == runs.end() ? nullptr : &*it;
}

SweepPlan LoadSweep(const std::filesystem::path& file) {
  const SweepFile sweep = ReadYamlFile<SweepFile>(file);
  SweepPlan plan;
  plan.scenario = std::filesystem::absolute(sweep.scenario).lexically_normal();
  plan.scenario_digest = FileDigest(plan.scenario);

  std::vector<LocatedOverride> fixed;
  for (const LocatedText& s : sweep.set) {
    if (s.text.find('=') == std::string::npos) {
      throw InputError(s.where + ": '" + s.text + "' is not an override; expected KEY.PATH=VALUE");
    }
    fixed.push_back({s.text, s.where});
  }
  std::set<std::string> keys;
  for (const SweepParameter& p : sweep.parameters) {
    const std::string where = p.values.front().where;
    if (p.key == "seed") {
      throw InputError(where + ": the seed is not a parameter; list the seeds under 'seeds:'");
    }
    if (!keys.insert(p.key).second) {
      throw InputError(where + ": '" + p.key + "' is varied twice; expected each key once");
    }
    plan.keys.push_back(p.key);
  }
  if (sweep.metrics.empty()) plan.metrics = DefaultSweepMetrics();
  for (const LocatedText& m : sweep.metrics) {
    const auto& known = KnownMetricNames();
    if (std::find(known.begin(), known.end(), m.text) == known.end()) {
      std::ostringstream list;
      std::copy(known.begin(), known.end(), std::ostream_iterator<std::string>(list, ", "));
      throw InputError(m.where + ": '" + m.text + "' is not a metric; expected one of: " +
                       list.str().substr(0, list.str().size() - 2));
    }
    plan.metrics.push_back(m.text);
  }

  // The base scenario as every run starts from it: its own seed when the sweep
  // lists none, and which of its sensors would write streams.
  const Scenario base = CheckRun(sweep, "(base)", fixed);
  if (!sweep.keep_streams) {
    for (const std::string& o : StreamsOff(base)) fixed.push_back({o, sweep.scenario_where});
  }
  for (const LocatedOverride& o : fixed) plan.set.push_back(o.text);
  std::vector<std::uint64_t> seeds;
  for (const LocatedText& s : sweep.seeds) seeds.push_back(ParseSeed(s));
  if (seeds.empty()) seeds.push_back(base.seed);

  const auto combinations = Combinations(sweep);
  const std::size_t total = combinations.size() * seeds.size();
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total).size()));
  for (const auto& combination : combinations) {
    for (std::uint64_t seed : seeds) {
      std::ostringstream name;
      name << 'r' << std::setw(width) << std::setfill('0') << plan.runs.size() + 1;
      SweepRun run{name.str(), seed, {}};
      std::vector<LocatedOverride> overrides = fixed;
      for (std::size_t p = 0; p < combination.size(); ++p) {
        const LocatedText& value = sweep.parameters[p].values[combination[p]];
        run.values.push_back(value.text);
        overrides.push_back({sweep.parameters[p].key + "=" + value.text, value.where});
      }
      overrides.push_back({"seed=" + std::to_string(seed), sweep.scenario_where});
      const Scenario scenario = CheckRun(sweep, run.name, overrides);
      if (scenario.tracker.type == "none") {
        throw InputError(sweep.scenario_where + ": run " + run.name +
                         " has no tracker (tracker.type is none), so there is nothing to "
                         "score; expected a tracker in the scenario, in set: or as a parameter");
      }
      plan.runs.push_back(std::move(run));
    }
  }
  return plan;
}

std::vector<std::string> StreamsOff(const Scenario& scenario) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scenario.sensors.size(); ++i) {
    // A camera has no record key: it always writes its compressed video.
    if (scenario.sensors[i].type != "camera") {
      out.push_back("sensors." + std::to_string(i) + ".record=false");
    }
  }
  return out;
}

std::string PlanJson(const SweepPlan& plan) {
  json runs = json::array();
  for (const SweepRun& r : plan.runs) {
    runs.push_back({{"name", r.name}, {"seed", r.seed}, {"values", r.values}});
  }
  const json j = {{"schema", kPlanSchema},
                  {"scenario", plan.scenario.string()},
                  {"scenario_digest", plan.scenario_digest},
                  {"set", plan.set},
                  {"keys", plan.keys},
                  {"metrics", plan.metrics},
                  {"runs", runs}};
  return j.dump(2) + "\n";
}

SweepPlan ReadPlan(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError(file.string() + ": cannot be read; expected the plan.json of a sweep folder");
  }
  try {
    const json j = json::parse(in);
    if (j.at("schema") != kPlanSchema) {
      throw InputError(file.string() + ": schema " + j.at("schema").dump() + "; expected " +
                       kPlanSchema);
    }
    SweepPlan plan;
    plan.scenario = j.at("scenario").get<std::string>();
    plan.scenario_digest = j.at("scenario_digest").get<std::string>();
    plan.set = j.at("set").get<std::vector<std::string>>();
    plan.keys = j.at("keys").get<std::vector<std::string>>();
    plan.metrics = j.at("metrics").get<std::vector<std::string>>();
    for (const json& r : j.at("runs")) {
      plan.runs.push_back({r.at("name").get<std::string>(), r.at("seed").get<std::uint64_t>(),
                           r.at("values").get<std::vector<std::string>>()});
      if (plan.runs.back().values.size() != plan.keys.size()) {
        throw InputError(file.string() + ": run " + plan.runs.back().name + " has " +
                         std::to_string(plan.runs.back().values.size()) + " values; expected " +
                         std::to_string(plan.keys.size()));
      }
    }
    return plan;
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not a sweep plan footfall wrote (" + e.what() + ")");
  }
}

std::string FileDigest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read");
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    hash = (hash ^ static_cast<unsigned char>(*it)) * 1099511628211ull;
  }
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << hash;
  return hex.str();
}

}  // namespace footfall
