#include "sim/personal_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace footfall {
namespace {

constexpr double kStep_s = 0.1;

// A person as SUMO would move it: straight from `start_W` at `speed_mps`
// along `heading_rad`, standing still when the speed is 0.
struct SumoWalker {
  int id;
  Eigen::Vector2d start_W;
  double heading_rad;
  double speed_mps;
  int partner_id{0};

  AgentSample At(double t_s) const {
    const Eigen::Vector2d direction(std::cos(heading_rad), std::sin(heading_rad));
    return AgentSample{.id = id,
                       .cls = AgentClass::kPerson,
                       .p_W = start_W + speed_mps * t_s * direction,
                       .heading_rad = heading_rad,
                       .speed_mps = speed_mps,
                       .partner_id = partner_id,
                       .sumo_id = "p" + std::to_string(id)};
  }
};

// Every step's corrected samples, as Crowd would report them.
std::vector<std::vector<AgentSample>> Simulate(const PersonalSpaceConfig& config,
                                          const std::vector<SumoWalker>& walkers,
                                          double duration_s) {
  PersonalSpace space(config, kStep_s);
  std::vector<std::vector<AgentSample>> steps;
  for (int k = 1; k * kStep_s <= duration_s + 1e-9; ++k) {
    std::vector<AgentSample> agents;
    for (const SumoWalker& w : walkers) agents.push_back(w.At(k * kStep_s));
    space.Apply(agents);
    steps.push_back(agents);
  }
  return steps;
}

double ClosestApproach_m(const std::vector<std::vector<AgentSample>>& steps) {
  double closest_m = std::numeric_limits<double>::infinity();
  for (const auto& agents : steps) closest_m = std::min(closest_m, (agents[0].p_W - agents[1].p_W).norm());
  return closest_m;
}

// How far the correction moved agent `index` from SUMO's position.
double Offset_m(const std::vector<SumoWalker>& walkers,
                const std::vector<std::vector<AgentSample>>& steps, std::size_t k,
                std::size_t index) {
  return (steps[k][index].p_W - walkers[index].At((k + 1) * kStep_s).p_W).norm();
}

TEST(PersonalSpaceTest, TwoPersonsMeetingHeadOnEachStepToTheirRightAndPassAtTheDistance) {
  const PersonalSpaceConfig config;  // min_distance_m 0.5
  // SUMO walks them through each other at t = 5 s, on the line y = 0.
  const std::vector<SumoWalker> walkers = {{1, {-6.5, 0.0}, 0.0, 1.3},
                                           {2, {6.5, 0.0}, std::numbers::pi, 1.3}};
  const auto steps = Simulate(config, walkers, 12.0);
  EXPECT_GE(ClosestApproach_m(steps), config.min_distance_m - 0.01);
  // At the pass, the one walking east is south of the line, the other north.
  const std::size_t pass = 49;  // t = 5 s
  EXPECT_LT(steps[pass][0].p_W.y(), -0.2);
  EXPECT_GT(steps[pass][1].p_W.y(), 0.2);
  // Continuous: a step never moves a person more than its walk plus the
  // fastest sidestep.
  for (std::size_t k = 1; k < steps.size(); ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      const double moved_m = (steps[k][i].p_W - steps[k - 1][i].p_W).norm();
      EXPECT_LE(moved_m, (1.3 + config.max_sidestep_mps) * kStep_s + 1e-9) << k;
    }
  }
  // Back on SUMO's path 5 return times after the pass.
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(Offset_m(walkers, steps, steps.size() - 1, i), 0.01);
  // And nobody moved before the pass came within the horizon.
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(Offset_m(walkers, steps, 0, i), 0.0);
}

TEST(PersonalSpaceTest, PathsCrossingSquareAtTheSameTimeStayApart) {
  const PersonalSpaceConfig config;
  const std::vector<SumoWalker> walkers = {{1, {-5.0, 0.0}, 0.0, 1.2},
                                           {2, {0.0, -5.0}, std::numbers::pi / 2, 1.2}};
  EXPECT_GE(ClosestApproach_m(Simulate(config, walkers, 10.0)), config.min_distance_m - 0.01);
}

TEST(PersonalSpaceTest, AWalkerAndAPersonStandingInItsWayBothGiveRoom) {
  const PersonalSpaceConfig config;
  const std::vector<SumoWalker> walkers = {{1, {-5.0, 0.0}, 0.0, 1.4},
                                           {2, {0.0, 0.0}, std::numbers::pi / 2, 0.0}};
  const auto steps = Simulate(config, walkers, 8.0);
  EXPECT_GE(ClosestApproach_m(steps), config.min_distance_m - 0.01);
  double stander_moved_m = 0.0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    stander_moved_m = std::max(stander_moved_m, Offset_m(walkers, steps, k, 1));
  }
  EXPECT_GT(stander_moved_m, 0.1);
  EXPECT_LE(stander_moved_m, config.max_offset_m + 1e-12);
}

TEST(PersonalSpaceTest, LeavesAPairAbreastAndPersonsFarApartAlone) {
  const PersonalSpaceConfig config;
  const std::vector<SumoWalker> walkers = {
      {1, {0.0, 0.2}, 0.0, 1.3, 2},  // a pair 0.4 m apart, closer than min_distance_m
      {2, {0.0, -0.2}, 0.0, 1.3, 1},
      {3, {0.0, 5.0}, 0.0, 1.3},  // 4.8 m to their left, walking the same way
  };
  const auto steps = Simulate(config, walkers, 5.0);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    for (std::size_t i = 0; i < walkers.size(); ++i) EXPECT_EQ(Offset_m(walkers, steps, k, i), 0.0);
  }
}

TEST(PersonalSpaceTest, ZeroDistanceAndVehiclesAreLeftAsSumoGives) {
  PersonalSpaceConfig off;
  off.min_distance_m = 0.0;
  const std::vector<SumoWalker> walkers = {{1, {-6.5, 0.0}, 0.0, 1.3},
                                           {2, {6.5, 0.0}, std::numbers::pi, 1.3}};
  EXPECT_LT(ClosestApproach_m(Simulate(off, walkers, 12.0)), 0.14);

  PersonalSpace space(PersonalSpaceConfig{}, kStep_s);
  std::vector<AgentSample> agents = {walkers[0].At(5.0), walkers[1].At(5.0)};
  agents[1].cls = AgentClass::kVehicle;
  const std::vector<AgentSample> before = agents;
  space.Apply(agents);
  EXPECT_EQ(agents[0].p_W, before[0].p_W);
  EXPECT_EQ(agents[1].p_W, before[1].p_W);
}

TEST(PersonalSpaceTest, SameInputGivesIdenticalPositions) {
  const std::vector<SumoWalker> walkers = {{1, {-5.0, 0.1}, 0.0, 1.2},
                                           {2, {0.0, -5.0}, 1.5, 1.3},
                                           {3, {4.0, 4.0}, -2.3, 1.1}};
  const auto a = Simulate(PersonalSpaceConfig{}, walkers, 10.0);
  const auto b = Simulate(PersonalSpaceConfig{}, walkers, 10.0);
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < walkers.size(); ++i) ASSERT_EQ(a[k][i].p_W, b[k][i].p_W);
  }
}

}  // namespace
}  // namespace footfall
