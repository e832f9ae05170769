#include "trackers/sdat/association.h"

#include <gtest/gtest.h>

namespace footfall {
namespace {

Tracklet Piece(int window, Eigen::Vector2d begin, Eigen::Vector2d end, int inliers = 20) {
  Tracklet t{.window = window,
             .t_begin_s = 0.5 * window,
             .t_end_s = 0.5 * (window + 1),
             .begin_W = begin,
             .end_W = end,
             .delta_energy = -100,
             .inliers = {},
             .num_inliers = inliers,
             .track_id = 0};
  // Inliers on the segment.
  for (int i = 0; i < inliers; ++i) {
    const double u = (i + 0.5) / inliers;
    t.inliers.push_back({.p_W = begin + u * (end - begin), .t_s = t.t_begin_s + 0.5 * u});
  }
  return t;
}

// The end of a least-squares line through n points has a variance in 1/n:
// the better-seen tracklet moves less. 300 and 100 inliers, endpoints 0.4 m
// apart: the weighted one is 0.1 m from the first, 0.3 m from the second; the
// paper's middle is 0.2 m from each, and what equal tracklets get either way.
TEST(MergedEndpointTest, WeightsTheEndpointsByTheirInliers) {
  const Tracklet a = Piece(0, {0.0, 0.0}, {0.5, 0.0}, 300);
  const Tracklet b = Piece(1, {0.5, 0.4}, {1.0, 0.4}, 100);
  const Tracklet b_alike = Piece(1, {0.5, 0.4}, {1.0, 0.4}, 300);
  const SdatConfig weighted;
  SdatConfig midpoint;
  midpoint.endpoint_merge = "midpoint";
  EXPECT_TRUE(MergedEndpoint(a, b, weighted).isApprox(Eigen::Vector2d(0.5, 0.1)));
  EXPECT_TRUE(MergedEndpoint(a, b, midpoint).isApprox(Eigen::Vector2d(0.5, 0.2)));
  EXPECT_TRUE(MergedEndpoint(a, b_alike, weighted).isApprox(Eigen::Vector2d(0.5, 0.2)));
}

// Two people whose paths cross at the window boundary 0.1 m apart: one going
// north-east, one north-west. Continuing straight costs nothing but the
// midpoint merge of 5 cm; swapping them turns each by 90 degrees, a kink of
// about 1 m (lambda_rigid 150/m) against the 150 a link saves: the right
// pairing is the maximum-weight clique.
TEST(ConsecutiveLinkTest, CrossingPeopleKeepTheirDirections) {
  const Tracklet a1 = Piece(0, {0.0, 0.0}, {0.5, 0.5});
  const Tracklet a2 = Piece(0, {1.1, 0.0}, {0.6, 0.5});
  const Tracklet k1 = Piece(1, {0.6, 0.5}, {1.1, 1.0});  // a1 going on
  const Tracklet k2 = Piece(1, {0.5, 0.5}, {0.0, 1.0});  // a2 going on
  const SdatEnergy energy{SdatConfig{}};
  const std::vector<Link> candidates =
      ConsecutiveLinkCandidates({&a1, &a2}, {std::nullopt, std::nullopt}, {&k1, &k2}, energy);
  const std::vector<Link> chosen = SelectLinks(candidates);
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].from, 0);
  EXPECT_EQ(chosen[0].to, 0);
  EXPECT_EQ(chosen[1].from, 1);
  EXPECT_EQ(chosen[1].to, 1);
  EXPECT_LT(chosen[0].delta_energy, -140.0);  // -150 plus a few for the 5 cm merge
}

// Greedy would take the single best link (0 -> 1, -35) and leave 1 alone; the
// clique takes 0 -> 0 and 1 -> 1 (-60 together).
TEST(SelectLinksTest, MaximisesTheTotalNotTheBestSingleLink) {
  const std::vector<Link> candidates = {{0, 0, -30.0}, {0, 1, -35.0}, {1, 1, -30.0}};
  const std::vector<Link> chosen = SelectLinks(candidates);
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].to, 0);
  EXPECT_EQ(chosen[1].from, 1);
}

// 150 copies of the case above, for tracklets 2k, 2k + 1 of each window: the
// copies share no tracklet, so the best set is the best set of each, 300 links.
// As one graph (450 vertices, each compatible with all but two or three
// others) Cliquer's search does not end in reasonable time; searched one
// conflict component at a time it is immediate.
TEST(SelectLinksTest, SearchesIndependentGroupsOneByOne) {
  std::vector<Link> candidates;
  for (int k = 0; k < 150; ++k) {
    candidates.push_back({2 * k, 2 * k, -30.0});
    candidates.push_back({2 * k, 2 * k + 1, -35.0});
    candidates.push_back({2 * k + 1, 2 * k + 1, -30.0});
  }
  const std::vector<Link> chosen = SelectLinks(candidates);
  ASSERT_EQ(chosen.size(), 300u);
  for (const Link& l : chosen) EXPECT_EQ(l.from, l.to);
}

SdatTrajectory Straight(int first_window, int last_window, Eigen::Vector2d p0, Eigen::Vector2d v) {
  SdatTrajectory t{.t_s = {}, .p_W = {}, .tracklets = {}, .first_window = first_window,
               .last_window = last_window, .energy = -100};
  for (int c = first_window; c <= last_window + 1; ++c) {
    t.t_s.push_back(0.5 * c);
    t.p_W.push_back(p0 + (0.5 * (c - first_window)) * v);
  }
  return t;
}

// A walker lost in windows 4 and 5 (1 s): the straight link saves lambda_traj
// 150 and costs lambda_track * 1 s = 60 (no smoothness cost); a start 4 m
// away would need 4 m/s, faster than max_speed_mps.
TEST(GapLinkTest, BridgesAnOcclusionAtWalkingSpeedOnly) {
  const SdatTrajectory x = Straight(0, 3, {0, 0}, {1, 0});   // ends at t = 2 s, (2, 0)
  const SdatTrajectory y = Straight(6, 8, {3, 0}, {1, 0});   // starts at t = 3 s, (3, 0)
  const SdatTrajectory far = Straight(6, 8, {6, 0}, {1, 0});
  const SdatEnergy energy{SdatConfig{}};
  const std::vector<Link> links = GapLinkCandidates({&x}, {&y, &far}, energy);
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].to, 0);
  EXPECT_NEAR(links[0].delta_energy, -90.0, 1e-9);
}

}  // namespace
}  // namespace footfall
