#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>
#include <string>

#include "base/check.h"
#include "base/random.h"

namespace footfall {

struct World::Agent {
  AgentClass cls{AgentClass::kPerson};
  double first_s{0.0};
  bool ended{false};
  bool seen{false};  // in the latest SUMO step
  // Persons: the body and its gait (which owns the trajectory).
  BodyShape body;
  std::optional<Gait> gait;
  std::optional<BodyMesh> mesh;
  // Vehicles: the box centre's trajectory and SUMO's heading, unwrapped so that
  // interpolation never turns the long way round.
  Trajectory path;
  std::deque<std::pair<double, double>> headings;
  Eigen::Vector3d box_size_m{0.0, 0.0, 0.0};

  const Trajectory& trajectory() const { return gait ? gait->trajectory() : path; }

  // Present at t_s: between its first and (once it has left) its last sample.
  bool PresentAt(double t_s) const {
    const Trajectory& p = trajectory();
    return t_s >= first_s && (!ended || t_s <= p.last_sample_s());
  }

  double HeadingAt(double t_s) const {
    auto after = std::lower_bound(headings.begin(), headings.end(), t_s,
                                  [](const auto& h, double t) { return h.first < t; });
    if (after == headings.begin()) return after->second;
    if (after == headings.end()) return headings.back().second;
    const auto before = std::prev(after);
    const double w = (t_s - before->first) / (after->first - before->first);
    return before->second + w * (after->second - before->second);
  }
};

namespace {
double WrapPi(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}
}  // namespace

World::World(const Config& config, std::uint64_t master_seed, double duration_s,
             const std::filesystem::path& work_dir)
    : config_(config),
      seed_(master_seed),
      crowd_(config.crowd.network.empty()
                 ? nullptr
                 : std::make_unique<Crowd>(config.crowd, master_seed, duration_s, work_dir)) {
  // The gait's lookahead depends on its config only; one SUMO step more because
  // a trajectory is final up to one sample before its newest (Gait's contract).
  const Gait probe(config_.gait, ProportionalBodyShape(1.70, 0.06), 0.0);
  lookahead_s_ = probe.lookahead_s() + 2.0 * config.crowd.step_s;
}

World::~World() = default;

double World::lookahead_s() const { return lookahead_s_; }

void World::AdvanceTo(double t_s) {
  FOOTFALL_CHECK(t_s >= advanced_to_s_);
  while (crowd_ && crowd_->time_s() < t_s + lookahead_s_) {
    crowd_->Step();
    Ingest();
  }
  advanced_to_s_ = t_s;
}

void World::Ingest() {
  const double t_s = crowd_->time_s();
  for (auto& [id, agent] : agents_) agent->seen = false;
  for (const AgentSample& sample : crowd_->agents()) {
    auto [it, inserted] = agents_.try_emplace(sample.id);
    if (inserted) {
      it->second = std::make_unique<Agent>();
      Agent& a = *it->second;
      a.cls = sample.cls;
      a.first_s = t_s;
      if (sample.cls == AgentClass::kPerson) {
        // One random stream per person, so adding a person never changes another's body.
        std::mt19937_64 rng = DeriveRng(seed_, "body/" + std::to_string(sample.id));
        a.body = SampleBodyShape(config_.bodies, rng);
        const Side first_foot = std::bernoulli_distribution(0.5)(rng) ? Side::kLeft : Side::kRight;
        a.gait.emplace(config_.gait, a.body, sample.heading_rad, first_foot);
        a.mesh.emplace(a.body);
        ++persons_seen_;
      } else {
        a.box_size_m = sample.box_size_m;
        ++vehicles_seen_;
      }
    }
    Agent& a = *it->second;
    FOOTFALL_CHECK(!a.ended);  // Crowd never reuses an id
    a.seen = true;
    if (a.gait) {
      a.gait->Append(t_s, sample.p_W);
    } else {
      a.path.Append(t_s, sample.p_W);
      double heading = sample.heading_rad;
      if (!a.headings.empty()) {
        heading = a.headings.back().second + WrapPi(heading - a.headings.back().second);
      }
      a.headings.emplace_back(t_s, heading);
    }
  }
  for (auto& [id, agent] : agents_) {
    if (agent->seen || agent->ended) continue;
    agent->ended = true;
    if (agent->gait) {
      agent->gait->End();
    } else {
      agent->path.End();
    }
  }
}

std::vector<AgentState> World::StateAt(double t_s) const {
  FOOTFALL_CHECK(t_s <= advanced_to_s_);
  std::vector<AgentState> states;
  states.reserve(agents_.size());
  for (const auto& [id, agent] : agents_) {
    if (agent->PresentAt(t_s)) states.push_back(StateOf(id, *agent, t_s));
  }
  return states;
}

std::optional<AgentState> World::AgentAt(int id, double t_s) const {
  FOOTFALL_CHECK(t_s <= advanced_to_s_);
  auto it = agents_.find(id);
  if (it == agents_.end() || !it->second->PresentAt(t_s)) return std::nullopt;
  return StateOf(id, *it->second, t_s);
}

AgentState World::StateOf(int id, const Agent& a, double t_s) {
  AgentState s;
  s.id = id;
  s.cls = a.cls;
  if (a.gait) {
    FOOTFALL_CHECK(t_s <= a.gait->valid_until_s());
    const GaitPose pose = a.gait->PoseAt(t_s);
    s.p_W = pose.p_W;
    s.v_W = pose.v_W;
    s.heading_rad = pose.heading_rad;
    const FootState& left = pose.feet[static_cast<int>(Side::kLeft)];
    const FootState& right = pose.feet[static_cast<int>(Side::kRight)];
    s.left_foot_W = left.p_W;
    s.right_foot_W = right.p_W;
    s.left_stance = left.stance;
    s.right_stance = right.stance;
  } else {
    FOOTFALL_CHECK(t_s <= a.path.valid_until_s());
    s.p_W = a.path.PositionAt(t_s);
    s.v_W = a.path.VelocityAt(t_s);
    s.heading_rad = WrapPi(a.HeadingAt(t_s));
    s.box_size_m = a.box_size_m;
  }
  return s;
}

void World::ForgetBefore(double t_s) {
  for (auto it = agents_.begin(); it != agents_.end();) {
    Agent& a = *it->second;
    if (a.ended && a.trajectory().last_sample_s() < t_s) {
      it = agents_.erase(it);
      continue;
    }
    if (a.gait) {
      a.gait->ForgetBefore(std::min(t_s, a.gait->valid_until_s()));
    } else {
      a.path.ForgetBefore(std::min(t_s, a.path.valid_until_s()));
      while (a.headings.size() > 2 && a.headings[1].first <= t_s) a.headings.pop_front();
    }
    ++it;
  }
}

bool World::PresentAt(int id, double t_s) const {
  const auto it = agents_.find(id);
  return it != agents_.end() && it->second->PresentAt(t_s);
}

std::vector<int> World::PersonsAt(double t_s) const {
  std::vector<int> ids;
  for (const auto& [id, agent] : agents_) {
    if (agent->gait && agent->PresentAt(t_s)) ids.push_back(id);
  }
  return ids;
}

const World::Agent& World::person(int id) const {
  auto it = agents_.find(id);
  FOOTFALL_CHECK(it != agents_.end() && it->second->gait);
  return *it->second;
}

GaitPose World::PersonPoseAt(int id, double t_s) const {
  const Agent& a = person(id);
  FOOTFALL_CHECK(a.PresentAt(t_s) && t_s <= a.gait->valid_until_s() && t_s <= advanced_to_s_);
  return a.gait->PoseAt(t_s);
}

const BodyMesh& World::mesh(int id) const { return *person(id).mesh; }

const BodyShape& World::body(int id) const { return person(id).body; }

}  // namespace footfall
