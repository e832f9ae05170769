#include "sim/crowd.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include <fcntl.h>
#include <unistd.h>

#include <libsumo/libsumo.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/number_text.h"
#include "base/random.h"
#include "sim/personal_space.h"

namespace footfall {
namespace {

// libsumo keeps one simulation per process.
std::atomic<bool> g_crowd_alive{false};

// Debian's sumo package keeps SUMO's data (XML schemas, type maps) here;
// without SUMO_HOME, SUMO warns on every start.
constexpr char kDebianSumoHome[] = "/usr/share/sumo";

double WrapAngle(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return angle_rad <= -std::numbers::pi ? angle_rad + 2.0 * std::numbers::pi : angle_rad;
}

// SUMO's angle is a compass heading: degrees clockwise from north (+y).
double HeadingFromCompass(double compass_deg) {
  return WrapAngle((90.0 - compass_deg) * std::numbers::pi / 180.0);
}

Eigen::Vector2d Direction(double heading_rad) {
  return {std::cos(heading_rad), std::sin(heading_rad)};
}

// The "Error: ..." lines SUMO wrote to its log, for messages that say why.
std::string SumoErrors(const std::filesystem::path& log_file) {
  std::ifstream in(log_file);
  std::string errors;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Error: ", 0) == 0) errors += (errors.empty() ? "" : "; ") + line.substr(7);
  }
  return errors;
}

// What the config may name in the network: edges with the lane pedestrians walk
// on, and edges cars may drive.
struct NetworkIndex {
  std::map<std::string, std::string> pedestrian_lane;  // edge -> lane id
  std::map<std::string, double> pedestrian_lane_length_m;
  std::set<std::string> edges;
  std::set<std::string> car_edges;
};

bool Allows(const std::string& lane, const std::string& vclass) {
  const std::vector<std::string> allowed = libsumo::Lane::getAllowed(lane);
  if (!allowed.empty()) {
    return std::find(allowed.begin(), allowed.end(), vclass) != allowed.end();
  }
  const std::vector<std::string> disallowed = libsumo::Lane::getDisallowed(lane);
  return std::find(disallowed.begin(), disallowed.end(), vclass) == disallowed.end();
}

NetworkIndex IndexNetwork() {
  NetworkIndex index;
  for (const std::string& edge : libsumo::Edge::getIDList()) {
    if (edge.starts_with(":")) continue;  // junction-internal: walking areas, crossings
    index.edges.insert(edge);
    const int lanes = libsumo::Edge::getLaneNumber(edge);
    for (int i = 0; i < lanes; ++i) {
      const std::string lane = edge + "_" + std::to_string(i);
      if (Allows(lane, "pedestrian") && !index.pedestrian_lane.contains(edge)) {
        index.pedestrian_lane[edge] = lane;
        index.pedestrian_lane_length_m[edge] = libsumo::Lane::getLength(lane);
      }
      if (Allows(lane, "passenger")) index.car_edges.insert(edge);
    }
  }
  return index;
}

// Each message starts with where its key was read: "FILE:L:C: crowd.KEY".
void CheckNetworkNames(const CrowdConfig& config, const NetworkIndex& net) {
  const std::string in_net = " (network " + config.network.string() + ")";
  const auto check_walkable = [&](const std::string& where, const std::string& edge) {
    if (!net.edges.contains(edge)) {
      throw InputError(where + ": edge '" + edge + "' is not in the network" + in_net);
    }
    if (!net.pedestrian_lane.contains(edge)) {
      throw InputError(where + ": edge '" + edge + "' has no lane that allows pedestrians" +
                       in_net);
    }
  };
  // SUMO would silently move a person or stop beyond its edge to the end.
  const auto check_pos = [&](const std::string& where, double pos_m, const std::string& edge) {
    const double length_m = net.pedestrian_lane_length_m.at(edge);
    if (pos_m > length_m) {
      throw InputError(where + ": " + ShortestText(pos_m) + " is beyond the end of edge '" +
                       edge + "'; expected <= " + ShortestText(length_m) + in_net);
    }
  };
  for (std::size_t i = 0; i < config.gates.size(); ++i) {
    const GateConfig& g = config.gates[i];
    const std::string where = g.places.Of("edges", "crowd.gates." + std::to_string(i) + ".edges");
    for (const std::string& e : SplitNames(g.edges)) check_walkable(where, e);
  }
  for (std::size_t i = 0; i < config.stops.size(); ++i) {
    const StopConfig& s = config.stops[i];
    const std::string key = "crowd.stops." + std::to_string(i) + ".";
    check_walkable(s.places.Of("edge", key + "edge"), s.edge);
    check_pos(s.places.Of("end_pos_m", key + "end_pos_m"), s.end_pos_m, s.edge);
  }
  for (std::size_t i = 0; i < config.persons.size(); ++i) {
    const PersonConfig& p = config.persons[i];
    const std::string key = "crowd.persons." + std::to_string(i) + ".";
    const auto where = [&](const std::string& field) { return p.places.Of(field, key + field); };
    const std::vector<std::string> edges = SplitNames(p.edges);
    for (const std::string& e : edges) check_walkable(where("edges"), e);
    if (!p.from.empty()) check_walkable(where("from"), p.from);
    if (!p.to.empty()) check_walkable(where("to"), p.to);
    check_pos(where("depart_pos_m"), p.depart_pos_m, edges.empty() ? p.from : edges.front());
    check_pos(where("arrival_pos_m"), p.arrival_pos_m, edges.empty() ? p.to : edges.back());
  }
  for (std::size_t i = 0; i < config.vehicle_flows.size(); ++i) {
    const VehicleFlowConfig& v = config.vehicle_flows[i];
    const std::string where =
        v.places.Of("route", "crowd.vehicle_flows." + std::to_string(i) + ".route");
    for (const std::string& e : SplitNames(v.route)) {
      if (!net.edges.contains(e)) {
        throw InputError(where + ": edge '" + e + "' is not in the network" + in_net);
      }
      if (!net.car_edges.contains(e)) {
        throw InputError(where + ": edge '" + e + "' has no lane that allows passenger cars" +
                         in_net);
      }
    }
  }
}

// Where the demand of `source` (PersonTrip::source) was read, for messages: a
// person's route (edges, or from), a flow's origin.
std::string SourcePlace(const CrowdConfig& config, int source) {
  if (source >= 0) {
    return config.pedestrian_flows[static_cast<std::size_t>(source)].places.Of(
        "from", "crowd.pedestrian_flows." + std::to_string(source) + ".from");
  }
  const PersonConfig& p = config.persons[static_cast<std::size_t>(-1 - source)];
  const std::string field = SplitNames(p.edges).empty() ? "from" : "edges";
  return p.places.Of(field, "crowd.persons." + std::to_string(-1 - source) + "." + field);
}

// SUMO routes a person when it departs, and would fail mid-run on a
// destination it cannot reach: ask its router up front, once per pair of edges.
void CheckRoutes(const CrowdConfig& config, const Demand& demand) {
  const std::string in_net = " (network " + config.network.string() + ")";
  std::map<std::string, std::string> stop_edge;
  for (const StopConfig& s : config.stops) stop_edge[s.name] = s.edge;
  std::set<std::pair<std::string, std::string>> walkable;
  const auto check_walk = [&](int source, const std::string& from, const std::string& to) {
    if (walkable.contains({from, to})) return;
    if (libsumo::Simulation::findIntermodalRoute(from, to).empty()) {
      throw InputError(SourcePlace(config, source) + ": there is no walking route from edge '" +
                       from + "' to edge '" + to + "'" + in_net);
    }
    walkable.insert({from, to});
  };
  for (const PersonTrip& t : demand.persons) {
    if (!t.edges.empty()) {
      for (std::size_t i = 0; i + 1 < t.edges.size(); ++i) {
        check_walk(t.source, t.edges[i], t.edges[i + 1]);
      }
    } else if (t.stop.empty()) {
      check_walk(t.source, t.from_edge, t.to_edge);
    } else {
      check_walk(t.source, t.from_edge, stop_edge.at(t.stop));
      check_walk(t.source, stop_edge.at(t.stop), t.to_edge);
    }
  }
  for (std::size_t i = 0; i < config.vehicle_flows.size(); ++i) {
    const std::vector<std::string> route = SplitNames(config.vehicle_flows[i].route);
    for (std::size_t k = 0; k + 1 < route.size(); ++k) {
      const std::vector<std::string> direct{route[k], route[k + 1]};
      if (libsumo::Simulation::findRoute(route[k], route[k + 1]).edges != direct) {
        throw InputError(config.vehicle_flows[i].places.Of(
                             "route", "crowd.vehicle_flows." + std::to_string(i) + ".route") +
                         ": edge '" + route[k] + "' does not lead on to edge '" + route[k + 1] +
                         "'" + in_net);
      }
    }
  }
}

// While alive, sends the process's stderr to the end of `file`. SUMO prints
// errors found while loading (e.g. a malformed network) on stderr only, not
// to its --error-log, and libsumo's exception then just says "Process Error".
class StderrToFile {
 public:
  explicit StderrToFile(const std::filesystem::path& file) {
    std::cerr.flush();
    std::fflush(stderr);
    const int log_fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (log_fd < 0) return;  // Then SUMO's reasons stay on stderr.
    saved_fd_ = ::dup(STDERR_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::close(log_fd);
  }
  ~StderrToFile() {
    std::cerr.flush();
    std::fflush(stderr);
    if (saved_fd_ < 0) return;
    ::dup2(saved_fd_, STDERR_FILENO);
    ::close(saved_fd_);
  }
  StderrToFile(const StderrToFile&) = delete;
  StderrToFile& operator=(const StderrToFile&) = delete;

 private:
  int saved_fd_{-1};
};

void WriteFile(const std::filesystem::path& file, const std::string& text) {
  AtomicFile out(file);
  out.stream() << text;
  out.Commit();
}

}  // namespace

struct Crowd::Impl {
  CrowdConfig config;
  std::filesystem::path log_file;
  Demand demand;
  bool sumo_loaded{false};
  std::int64_t steps{0};
  int next_id{1};

  // One SUMO person or vehicle that has appeared.
  struct Tracked {
    int id{0};          // a pair: the left person; the right one is id + 1
    bool pair{false};
    Eigen::Vector3d box_size_m{0.0, 0.0, 0.0};
    double length_m{0.0};  // SUMO's, for the front -> centre shift
    // The last centre SUMO gave and the displacement still to fade out
    // (kJumpTolerance_m, kJumpFade_s).
    Eigen::Vector2d sumo_centre_W{0.0, 0.0};
    Eigen::Vector2d jump_W{0.0, 0.0};
    double pair_heading_rad{0.0};
    Eigen::Vector2d left_W{0.0, 0.0};  // a pair's last positions, for their speeds
    Eigen::Vector2d right_W{0.0, 0.0};
    std::int64_t seen_at_step{0};
  };
  std::unordered_map<std::string, Tracked> tracked;
  std::unordered_map<std::string, const PersonTrip*> person_trip;
  std::vector<AgentSample> agents;
  std::optional<PersonalSpace> personal_space;  // set with the config

  std::vector<std::string> SumoArgs(std::uint64_t master_seed) const {
    return {"--net-file", config.network.string(),
            "--seed", std::to_string(DeriveSeed31(master_seed, "crowd/sumo")),
            "--begin", "0",
            "--step-length", ShortestText(config.step_s),
            "--pedestrian.model", config.pedestrian_model,
            "--pedestrian.striping.dawdling", ShortestText(config.dawdling),
            "--pedestrian.striping.walkingarea-detail",
            std::to_string(config.walkingarea_detail),
            "--pedestrian.striping.jamtime", ShortestText(config.jam_time_s),
            // A stuck vehicle waits instead of jumping ahead: ground truth
            // must stay continuous.
            "--time-to-teleport", "-1",
            // Warnings and errors to the log; --log would also turn on
            // verbose console output, so it is not used.
            "--message-log", log_file.string(),
            "--error-log", log_file.string(),
            "--no-warnings", "true",
            "--no-step-log", "true",
            "--duration-log.disable", "true"};
  }

  // Ends the SUMO run after `e` and throws what SUMO said about it.
  [[noreturn]] void FailFromSumo(const std::string& what, const std::exception& e) {
    try {
      libsumo::Simulation::close();
    } catch (const std::exception&) {
      // Nothing was running any more.
    }
    sumo_loaded = false;
    std::string why = SumoErrors(log_file);
    if (why.empty()) why = e.what();
    throw InputError("crowd: SUMO " + what + " (network " + config.network.string() +
                     "): " + why + " [log: " + log_file.string() + "]");
  }

  void Refresh();
  void AddNewcomers(const std::vector<std::string>& person_ids,
                    const std::vector<std::string>& vehicle_ids);
};

Crowd::Crowd(const CrowdConfig& config, std::uint64_t master_seed, double duration_s,
             const std::filesystem::path& work_dir)
    : impl_(std::make_unique<Impl>()) {
  if (g_crowd_alive.exchange(true)) {
    throw std::logic_error(
        "Crowd: another Crowd is alive; libsumo runs one simulation per process");
  }
  try {
    config.ValidateOrThrow();
    if (config.network.empty()) throw InputError("crowd.network: a crowd needs a network");
    Impl& s = *impl_;
    s.config = config;
    s.personal_space.emplace(config.personal_space, config.step_s);
    std::filesystem::create_directories(work_dir);
    s.log_file = work_dir / "sumo.log";
    setenv("SUMO_HOME", kDebianSumoHome, /*overwrite=*/0);

    std::vector<std::string> args = s.SumoArgs(master_seed);
    args.insert(args.begin(), "sumo");
    try {
      const StderrToFile quiet(s.log_file);
      libsumo::Simulation::start(args);
      s.sumo_loaded = true;
    } catch (const std::exception& e) {
      s.FailFromSumo("could not load the network", e);
    }
    const NetworkIndex net = IndexNetwork();
    CheckNetworkNames(config, net);

    s.demand = SampleDemand(config, master_seed, duration_s);
    CheckRoutes(config, s.demand);
    for (const PersonTrip& t : s.demand.persons) s.person_trip[t.sumo_id] = &t;
    const std::filesystem::path routes = work_dir / "crowd.rou.xml";
    WriteFile(routes, SumoRoutesXml(s.demand, config));
    args = s.SumoArgs(master_seed);
    args.insert(args.end(), {"--route-files", routes.string()});
    if (!config.stops.empty()) {
      const std::filesystem::path stops = work_dir / "crowd.add.xml";
      WriteFile(stops, SumoStopsXml(config, net.pedestrian_lane));
      args.insert(args.end(), {"--additional-files", stops.string()});
    }
    try {
      const StderrToFile quiet(s.log_file);
      libsumo::Simulation::load(args);
    } catch (const std::exception& e) {
      s.FailFromSumo("refused the demand in " + routes.string(), e);
    }
  } catch (...) {
    if (impl_->sumo_loaded) {
      try {
        libsumo::Simulation::close();
      } catch (const std::exception&) {
        // Already failing; the first error is the one to report.
      }
    }
    g_crowd_alive = false;
    throw;
  }
}

Crowd::~Crowd() {
  try {
    libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Nothing left to report to: a destructor must not throw, and the run's
    // outputs are already complete when the crowd goes away.
  }
  g_crowd_alive = false;
}

void Crowd::Step() {
  try {
    libsumo::Simulation::step();
  } catch (const std::exception& e) {
    impl_->FailFromSumo("failed at t = " + ShortestText(time_s()) + " s", e);
  }
  ++impl_->steps;
  impl_->Refresh();
}

void Crowd::Impl::AddNewcomers(const std::vector<std::string>& person_ids,
                               const std::vector<std::string>& vehicle_ids) {
  // Newcomers of one step get their ids in demand order (the number in the
  // SUMO id), not in SUMO's (alphabetical) list order.
  std::vector<std::pair<long, const std::string*>> newcomers;
  for (const auto* ids : {&person_ids, &vehicle_ids}) {
    for (const std::string& id : *ids) {
      if (!tracked.contains(id)) newcomers.emplace_back(std::stol(id.substr(1)), &id);
    }
  }
  std::sort(newcomers.begin(), newcomers.end());
  for (const auto& [order, id] : newcomers) {
    Tracked t;
    t.id = next_id;
    if (id->front() == 'v') {
      t.length_m = libsumo::Vehicle::getLength(*id);
      t.box_size_m = {t.length_m, libsumo::Vehicle::getWidth(*id),
                      libsumo::Vehicle::getHeight(*id)};
    } else {
      t.length_m = libsumo::Person::getLength(*id);
      t.pair = person_trip.at(*id)->pair;
      t.pair_heading_rad = HeadingFromCompass(libsumo::Person::getAngle(*id));
    }
    next_id += t.pair ? 2 : 1;
    tracked.emplace(*id, t);
  }
}

void Crowd::Impl::Refresh() {
  const std::vector<std::string> person_ids = libsumo::Person::getIDList();
  const std::vector<std::string> vehicle_ids = libsumo::Vehicle::getIDList();
  AddNewcomers(person_ids, vehicle_ids);
  const double turn = 1.0 - std::exp(-config.step_s / kPairTurnTime_s);
  const double fade = std::exp(-config.step_s / kJumpFade_s);

  agents.clear();
  for (const std::string& id : person_ids) {
    Tracked& t = tracked.at(id);
    const libsumo::TraCIPosition front = libsumo::Person::getPosition(id);
    const double heading_rad = HeadingFromCompass(libsumo::Person::getAngle(id));
    const Eigen::Vector2d sumo_centre_W =
        Eigen::Vector2d(front.x, front.y) - 0.5 * t.length_m * Direction(heading_rad);
    const double speed_mps = libsumo::Person::getSpeed(id);
    const bool first = t.seen_at_step == 0;
    if (!first) {
      // What SUMO moved the person beyond its own step is a jump: keep all
      // but kJumpTolerance_m of it as an offset that fades.
      const Eigen::Vector2d jump_W = sumo_centre_W - t.sumo_centre_W -
                                     speed_mps * config.step_s * Direction(heading_rad);
      const double jump_m = jump_W.norm();
      if (jump_m > kJumpTolerance_m) t.jump_W -= (1.0 - kJumpTolerance_m / jump_m) * jump_W;
      t.jump_W *= fade;
    }
    t.sumo_centre_W = sumo_centre_W;
    const Eigen::Vector2d centre_W = sumo_centre_W + t.jump_W;
    if (!t.pair) {
      agents.push_back(AgentSample{.id = t.id,
                                   .cls = AgentClass::kPerson,
                                   .p_W = centre_W,
                                   .heading_rad = heading_rad,
                                   .speed_mps = speed_mps,
                                   .sumo_id = id});
      t.seen_at_step = steps;
      continue;
    }
    if (!first) {
      t.pair_heading_rad = WrapAngle(t.pair_heading_rad +
                                     turn * WrapAngle(heading_rad - t.pair_heading_rad));
    }
    const Eigen::Vector2d left_W(-std::sin(t.pair_heading_rad), std::cos(t.pair_heading_rad));
    const Eigen::Vector2d half_W = 0.5 * config.groups.spacing_m * left_W;
    const Eigen::Vector2d p_left_W = centre_W + half_W;
    const Eigen::Vector2d p_right_W = centre_W - half_W;
    const double left_speed_mps =
        first ? speed_mps : (p_left_W - t.left_W).norm() / config.step_s;
    const double right_speed_mps =
        first ? speed_mps : (p_right_W - t.right_W).norm() / config.step_s;
    agents.push_back(AgentSample{.id = t.id,
                                 .cls = AgentClass::kPerson,
                                 .p_W = p_left_W,
                                 .heading_rad = t.pair_heading_rad,
                                 .speed_mps = left_speed_mps,
                                 .partner_id = t.id + 1,
                                 .sumo_id = id + ".left"});
    agents.push_back(AgentSample{.id = t.id + 1,
                                 .cls = AgentClass::kPerson,
                                 .p_W = p_right_W,
                                 .heading_rad = t.pair_heading_rad,
                                 .speed_mps = right_speed_mps,
                                 .partner_id = t.id,
                                 .sumo_id = id + ".right"});
    t.left_W = p_left_W;
    t.right_W = p_right_W;
    t.seen_at_step = steps;
  }
  for (const std::string& id : vehicle_ids) {
    Tracked& t = tracked.at(id);
    const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(id);
    const double heading_rad = HeadingFromCompass(libsumo::Vehicle::getAngle(id));
    agents.push_back(AgentSample{
        .id = t.id,
        .cls = AgentClass::kVehicle,
        .p_W = Eigen::Vector2d(front.x, front.y) - 0.5 * t.length_m * Direction(heading_rad),
        .heading_rad = heading_rad,
        .speed_mps = libsumo::Vehicle::getSpeed(id),
        .box_size_m = t.box_size_m,
        .sumo_id = id});
    t.seen_at_step = steps;
  }
  // Whoever was not listed this step has arrived; SUMO ids are never reused.
  std::erase_if(tracked, [&](const auto& entry) { return entry.second.seen_at_step != steps; });
  std::sort(agents.begin(), agents.end(),
            [](const AgentSample& a, const AgentSample& b) { return a.id < b.id; });
  personal_space->Apply(agents);
}

double Crowd::time_s() const { return static_cast<double>(impl_->steps) * impl_->config.step_s; }
double Crowd::step_s() const { return impl_->config.step_s; }
std::int64_t Crowd::steps() const { return impl_->steps; }
const std::vector<AgentSample>& Crowd::agents() const { return impl_->agents; }
const Demand& Crowd::demand() const { return impl_->demand; }
int Crowd::agents_seen() const { return impl_->next_id - 1; }
const std::filesystem::path& Crowd::log_file() const { return impl_->log_file; }

}  // namespace footfall
