#include "sim/crowd_config.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "base/number_text.h"

namespace footfall {

std::vector<std::string> SplitNames(const std::string& names) {
  std::vector<std::string> out;
  std::istringstream stream(names);
  for (std::string name; stream >> name;) out.push_back(name);
  return out;
}

namespace {

std::string JoinNames(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none defined)" : out;
}

}  // namespace

void WalkingSpeedConfig::Serialize(Archive& a) {
  a.Visit("mean_mps", &mean_mps, AboveUpTo(0, 3));
  a.Visit("sd_mps", &sd_mps, Between(0, 3));
  a.Visit("min_mps", &min_mps, AboveUpTo(0, 3));
  a.Visit("max_mps", &max_mps, AboveUpTo(0, 3));
  a.Require(min_mps <= mean_mps && mean_mps <= max_mps,
            "walking speeds need min_mps <= mean_mps <= max_mps",
            {{"min_mps", min_mps}, {"mean_mps", mean_mps}, {"max_mps", max_mps}});
  // The truncated normal is drawn by redrawing outside [min, max]; a range that
  // holds almost none of the distribution would redraw (nearly) forever.
  if (sd_mps > 0) {
    const auto cdf = [&](double x) {
      return 0.5 * std::erfc(-(x - mean_mps) / (sd_mps * std::sqrt(2.0)));
    };
    a.Require(cdf(max_mps) - cdf(min_mps) >= 0.01,
              "[min_mps, max_mps] holds less than 1% of the normal distribution of "
              "mean_mps and sd_mps; widen the range or lower sd_mps");
  }
}

void GroupConfig::Serialize(Archive& a) {
  a.Visit("fraction", &fraction, Between(0, 1));
  a.Visit("spacing_m", &spacing_m, Between(0.3, 2));
}

void PersonalSpaceConfig::Serialize(Archive& a) {
  a.Visit("min_distance_m", &min_distance_m, Between(0, 2));
  a.Visit("horizon_s", &horizon_s, Between(0.1, 10));
  a.Visit("max_sidestep_mps", &max_sidestep_mps, AboveUpTo(0, 2));
  a.Visit("max_offset_m", &max_offset_m, AboveUpTo(0, 2));
  a.Visit("return_time_s", &return_time_s, AboveUpTo(0, 60));
}

void GateConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("edges", &edges);
  places.Read(a, {"edges"});
  a.Require(!name.empty(), "a gate needs a name");
  a.Require(!SplitNames(edges).empty(), "gate '" + name + "' needs at least one edge");
}

void StopConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("edge", &edge);
  a.Visit("start_pos_m", &start_pos_m, NonNegative());
  a.Visit("end_pos_m", &end_pos_m, Positive());
  a.Visit("capacity", &capacity, AtLeast(1));
  places.Read(a, {"edge", "end_pos_m"});
  a.Require(!name.empty(), "a stop needs a name");
  a.Require(SplitNames(edge).size() == 1, "stop '" + name + "' needs exactly one edge");
  a.Require(end_pos_m > start_pos_m, "stop '" + name + "' needs end_pos_m > start_pos_m",
            {{"end_pos_m", end_pos_m}, {"start_pos_m", start_pos_m}});
}

void PedestrianFlowConfig::Serialize(Archive& a) {
  a.Visit("from", &from);
  a.Visit("to", &to);
  a.Visit("rate_per_min", &rate_per_min, Between(0, 6000));
  a.Visit("begin_s", &begin_s, NonNegative());
  a.Visit("end_s", &end_s, Positive());
  a.Visit("visit", &visit);
  a.Visit("visit_fraction", &visit_fraction, Between(0, 1));
  a.Visit("dwell_min_s", &dwell_min_s, NonNegative());
  a.Visit("dwell_max_s", &dwell_max_s, NonNegative());
  places.Read(a, {"from"});
  a.Require(end_s > begin_s, "a flow needs end_s > begin_s",
            {{"end_s", end_s}, {"begin_s", begin_s}});
  a.Require(dwell_max_s >= dwell_min_s, "a flow needs dwell_max_s >= dwell_min_s",
            {{"dwell_max_s", dwell_max_s}, {"dwell_min_s", dwell_min_s}});
}

void PersonConfig::Serialize(Archive& a) {
  a.Visit("depart_s", &depart_s, NonNegative());
  a.Visit("edges", &edges);
  a.Visit("from", &from);
  a.Visit("to", &to);
  a.Visit("speed_mps", &speed_mps, AboveUpTo(0, 3));
  a.Visit("depart_pos_m", &depart_pos_m, NonNegative());
  a.Visit("arrival_pos_m", &arrival_pos_m, NonNegative());
  a.Visit("pair", &pair);
  places.Read(a, {"edges", "from", "to", "depart_pos_m", "arrival_pos_m"});
  const bool by_edges = !SplitNames(edges).empty();
  const bool by_ends = !from.empty() || !to.empty();
  a.Require(by_edges != by_ends, "a person needs either edges or from and to");
  a.Require(by_edges || (!from.empty() && !to.empty()),
            "a person routed by SUMO needs both from and to");
}

void VehicleFlowConfig::Serialize(Archive& a) {
  a.Visit("route", &route);
  a.Visit("rate_per_min", &rate_per_min, Between(0, 600));
  a.Visit("begin_s", &begin_s, NonNegative());
  a.Visit("end_s", &end_s, Positive());
  a.Visit("length_m", &length_m, AboveUpTo(0, 30));
  a.Visit("width_m", &width_m, AboveUpTo(0, 4));
  a.Visit("height_m", &height_m, AboveUpTo(0, 5));
  a.Visit("max_speed_mps", &max_speed_mps, AboveUpTo(0, 70));
  places.Read(a, {"route"});
  a.Require(!SplitNames(route).empty(), "a vehicle flow needs a route");
  a.Require(end_s > begin_s, "a vehicle flow needs end_s > begin_s",
            {{"end_s", end_s}, {"begin_s", begin_s}});
}

void CrowdConfig::Serialize(Archive& a) {
  // No network, no crowd: then the key stays out of written YAML, as an empty
  // file name does not read back.
  if (a.reading() || !network.empty()) a.VisitPath("network", &network);
  a.VisitChoice("pedestrian_model", &pedestrian_model, {"striping", "nonInteracting"});
  a.Visit("step_s", &step_s, Between(0.001, 1));
  a.Visit("dawdling", &dawdling, Between(0, 1));
  a.Visit("walkingarea_detail", &walkingarea_detail, Between(1, 64));
  a.Visit("jam_time_s", &jam_time_s, AboveUpTo(0, 3600));
  a.Visit("walking_speed", &walking_speed);
  a.Visit("groups", &groups);
  a.Visit("personal_space", &personal_space);
  a.Visit("gates", &gates);
  a.Visit("stops", &stops);
  a.Visit("pedestrian_flows", &pedestrian_flows);
  a.Visit("persons", &persons);
  a.Visit("vehicle_flows", &vehicle_flows);
  if (!a.reading()) return;

  // SUMO counts time in whole milliseconds (SUMOTime).
  const double step_ms = step_s * 1000.0;
  if (std::abs(step_ms - std::round(step_ms)) > 1e-6) {
    a.FailAt("step_s", "SUMO steps are whole milliseconds; got " + ShortestText(step_s) +
                           " s");
  }
  a.Require(!network.empty() || !HasDemand(),
            "the crowd has demand (flows or persons) but no network");

  std::set<std::string> gate_names;
  for (const GateConfig& g : gates) {
    a.Require(gate_names.insert(g.name).second, "gate name '" + g.name + "' is used twice");
  }
  std::set<std::string> stop_names;
  for (const StopConfig& s : stops) {
    a.Require(stop_names.insert(s.name).second, "stop name '" + s.name + "' is used twice");
  }
  for (std::size_t i = 0; i < pedestrian_flows.size(); ++i) {
    const PedestrianFlowConfig& f = pedestrian_flows[i];
    const std::string key = "pedestrian_flows." + std::to_string(i);
    for (const std::string* gate : {&f.from, &f.to}) {
      a.Require(gate_names.count(*gate) == 1, key + ": gate '" + *gate +
                                                  "' is not defined; expected one of: " +
                                                  JoinNames(gate_names));
    }
    if (f.from == f.to) {
      const auto it = std::find_if(gates.begin(), gates.end(),
                                   [&](const GateConfig& g) { return g.name == f.from; });
      a.Require(SplitNames(it->edges).size() >= 2,
                key + ": from and to are the same gate '" + f.from +
                    "', which has a single edge to enter and leave by");
    }
    for (const std::string& stop : SplitNames(f.visit)) {
      a.Require(stop_names.count(stop) == 1, key + ": stop '" + stop +
                                                 "' is not defined; expected one of: " +
                                                 JoinNames(stop_names));
    }
  }
}

void CrowdConfig::ValidateOrThrow() const {
  // One field list (Serialize) holds every rule: a round trip through YAML
  // applies exactly the checks a scenario file gets.
  ReadYamlText<CrowdConfig>(WriteYaml(*this), "<crowd config>");
}

bool CrowdConfig::HasDemand() const {
  return !pedestrian_flows.empty() || !persons.empty() || !vehicle_flows.empty();
}

}  // namespace footfall
