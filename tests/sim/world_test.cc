#include "sim/world.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "tests/sim/plaza_fixture.h"
#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

World::Config PlazaWorld(const std::string& flows) {
  World::Config config;
  config.crowd = PlazaCrowd(flows);
  return config;
}

const char* kFlows = R"(
pedestrian_flows:
  - {from: west, to: east, rate_per_min: 30}
  - {from: south, to: north, rate_per_min: 30}
)";

std::filesystem::path WorkDir(const std::string& name) {
  return ProcessTempDir("world_test", name);
}

// Samples every agent at the evaluation times k * dt for k = 0..n.
std::map<double, std::vector<AgentState>> Sample(World& world, double dt_s, int n) {
  std::map<double, std::vector<AgentState>> out;
  for (int k = 0; k <= n; ++k) {
    world.AdvanceTo(k * dt_s);
    out[k * dt_s] = world.StateAt(k * dt_s);
    world.ForgetBefore(k * dt_s);
  }
  return out;
}

TEST(WorldTest, SameSeedGivesIdenticalStatesDifferentSeedDoesNot) {
  auto run = [](std::uint64_t seed) {
    World world(PlazaWorld(kFlows), seed, 30.0, WorkDir("seed" + std::to_string(seed)));
    return Sample(world, 0.1, 300);
  };
  const auto a = run(5);
  const auto b = run(5);
  const auto c = run(6);
  ASSERT_EQ(a.size(), b.size());
  std::size_t rows = 0;
  bool any_difference = false;
  for (const auto& [t, states] : a) {
    ASSERT_EQ(states.size(), b.at(t).size()) << "t = " << t;
    for (std::size_t i = 0; i < states.size(); ++i) {
      EXPECT_EQ(states[i].id, b.at(t)[i].id);
      EXPECT_EQ(states[i].p_W, b.at(t)[i].p_W);  // bit for bit
      EXPECT_EQ(states[i].left_foot_W, b.at(t)[i].left_foot_W);
    }
    rows += states.size();
    const auto& other = c.at(t);
    if (other.size() != states.size() ||
        (!states.empty() && other[0].p_W != states[0].p_W)) {
      any_difference = true;
    }
  }
  EXPECT_GT(rows, 100u);  // people were there
  EXPECT_TRUE(any_difference);
}

TEST(WorldTest, PositionIsContinuousBetweenSumoSteps) {
  World world(PlazaWorld(kFlows), 3, 40.0, WorkDir("continuous"));
  // Query at 1 ms, far finer than SUMO's 0.1 s step: no jump anywhere, in
  // particular not at the step boundaries. A walker at <= 2.2 m/s (the speed
  // cap) moves at most 2.2 mm per ms; 5 mm allows for the interpolation's
  // overshoot between samples.
  std::map<int, Eigen::Vector2d> last;
  int checked = 0;
  for (int k = 0; k <= 30000; ++k) {
    const double t = k * 1e-3;
    world.AdvanceTo(t);
    for (const AgentState& s : world.StateAt(t)) {
      auto it = last.find(s.id);
      if (it != last.end()) {
        EXPECT_LT((s.p_W - it->second).norm(), 5e-3) << "id " << s.id << " at t = " << t;
        ++checked;
      }
      last[s.id] = s.p_W;
    }
    world.ForgetBefore(t);
  }
  EXPECT_GT(checked, 10000);
}

TEST(WorldTest, ForgettingHistoryDoesNotChangeAnswers) {
  auto run = [](bool forget) {
    World world(PlazaWorld(kFlows), 9, 20.0, WorkDir(forget ? "forget" : "keep"));
    std::vector<AgentState> all;
    for (int k = 0; k <= 200; ++k) {
      world.AdvanceTo(k * 0.1);
      for (const AgentState& s : world.StateAt(k * 0.1)) all.push_back(s);
      if (forget) world.ForgetBefore(k * 0.1);
    }
    return all;
  };
  const auto kept = run(false);
  const auto forgot = run(true);
  ASSERT_EQ(kept.size(), forgot.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].id, forgot[i].id);
    EXPECT_EQ(kept[i].p_W, forgot[i].p_W);
    EXPECT_EQ(kept[i].right_foot_W, forgot[i].right_foot_W);
  }
}

TEST(WorldTest, PersonsHaveBodiesMeshesAndFeetNearTheirCentre) {
  World world(PlazaWorld(kFlows), 4, 30.0, WorkDir("bodies"));
  world.AdvanceTo(30.0);
  const std::vector<int> ids = world.PersonsAt(30.0);
  ASSERT_FALSE(ids.empty());
  for (const AgentState& s : world.StateAt(30.0)) {
    ASSERT_EQ(s.cls, AgentClass::kPerson);
    const BodyShape& body = world.body(s.id);
    EXPECT_GT(body.height_m, 1.3);
    EXPECT_LT(body.height_m, 2.1);
    EXPECT_GT(world.mesh(s.id).num_triangles(), 300);
    // Feet stay within a leg's reach of the body centre (a step is < 1 m).
    EXPECT_LT((s.left_foot_W.head<2>() - s.p_W).norm(), 1.0);
    EXPECT_LT((s.right_foot_W.head<2>() - s.p_W).norm(), 1.0);
    EXPECT_EQ(world.PersonPoseAt(s.id, 30.0).p_W, s.p_W);
  }
}

TEST(WorldTest, NoNetworkMeansAnEmptyWorld) {
  World world(World::Config{}, 1, 10.0, WorkDir("empty"));
  world.AdvanceTo(10.0);
  EXPECT_TRUE(world.StateAt(5.0).empty());
  EXPECT_EQ(world.persons_seen(), 0);
}

}  // namespace
}  // namespace footfall
