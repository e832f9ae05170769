#include "trackers/sdat/association.h"

#include <map>
#include <string>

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
  SdatConfig weighted;
  weighted.endpoint_merge = "inlier_weighted";
  SdatConfig midpoint;
  midpoint.endpoint_merge = "midpoint";
  EXPECT_TRUE(MergedEndpoint(a, b, weighted).isApprox(Eigen::Vector2d(0.5, 0.1)));
  EXPECT_TRUE(MergedEndpoint(a, b, midpoint).isApprox(Eigen::Vector2d(0.5, 0.2)));
  EXPECT_TRUE(MergedEndpoint(a, b_alike, weighted).isApprox(Eigen::Vector2d(0.5, 0.2)));
}

// "least_energy" tries points along x_b x_k and keeps the lowest change of
// Eq. 6. Endpoints 0.8 m apart, a seen with 300 points and b with 100 (a
// half-hidden person): the weighted point (0.2 m from x_b) gives -26, the
// middle -17, and the best point lies between them.
TEST(ConsecutiveLinkTest, LeastEnergyMergeFindsACheaperSharedPoint) {
  const Tracklet a = Piece(0, {0.0, 0.0}, {0.5, 0.0}, 300);
  const Tracklet b = Piece(1, {0.5, 0.8}, {1.0, 0.8}, 100);
  std::map<std::string, Link> link;
  for (const char* merge : {"inlier_weighted", "midpoint", "least_energy"}) {
    SdatConfig config;
    config.endpoint_merge = merge;
    const std::vector<Link> links =
        ConsecutiveLinkCandidates({&a}, {std::nullopt}, {&b}, SdatEnergy{config});
    ASSERT_EQ(links.size(), 1u) << merge;
    link[merge] = links[0];
  }
  EXPECT_TRUE(link["inlier_weighted"].merged_W.isApprox(Eigen::Vector2d(0.5, 0.2)));
  EXPECT_TRUE(link["midpoint"].merged_W.isApprox(Eigen::Vector2d(0.5, 0.4)));
  const Link& best = link["least_energy"];
  EXPECT_LT(best.delta_energy, link["inlier_weighted"].delta_energy - 1.0);
  EXPECT_LT(best.delta_energy, link["midpoint"].delta_energy - 1.0);
  EXPECT_NEAR(best.merged_W.x(), 0.5, 1e-12);
  EXPECT_GT(best.merged_W.y(), 0.2);
  EXPECT_LT(best.merged_W.y(), 0.4);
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

// A walker under-detected for 2 s (windows 4 to 7): with lambda_track 90/s the
// straight link costs -150 + 90 * 2 = +30 and is no candidate; 60 moving
// points on the straight piece in the gap, that no tracklet took, are
// explained by it (E = 0 each, so -60 in Eq. 6; 3 per 0.1 s, under the bound
// of lambda_track * gap_data_bin_s = 9 per bin): -30, a candidate. The same
// points 1 m off the piece (beyond r_out), or on it but before the gap, add
// nothing; 60 in one burst of 0.1 s (a passing car's returns) count 9, so
// +21; with gap_data_term off they are not counted.
TEST(GapLinkTest, CountsTheUnexplainedPointsOfTheGap) {
  const SdatTrajectory x = Straight(0, 3, {0, 0}, {1, 0});  // ends at t = 2 s, (2, 0)
  const SdatTrajectory y = Straight(8, 10, {4, 0}, {1, 0});  // starts at t = 4 s, (4, 0)
  SdatConfig config;
  config.lambda_track_per_s = 90;
  std::vector<SpaceTimePoint> on, off, before, burst;
  for (int i = 0; i < 60; ++i) {
    const double t_s = 2.0 + (i + 0.5) * 2.0 / 60;
    on.push_back({.p_W = {t_s, 0.0}, .t_s = t_s});
    off.push_back({.p_W = {t_s, 1.0}, .t_s = t_s});
    before.push_back({.p_W = {t_s - 2.0, 0.0}, .t_s = t_s - 2.0});
    const double t_burst_s = 3.0 + (i + 0.5) * 0.1 / 60;
    burst.push_back({.p_W = {t_burst_s, 0.0}, .t_s = t_burst_s});
  }
  const SdatEnergy energy{config};
  EXPECT_TRUE(GapLinkCandidates({&x}, {&y}, energy).empty());
  EXPECT_TRUE(GapLinkCandidates({&x}, {&y}, energy, off).empty());
  EXPECT_TRUE(GapLinkCandidates({&x}, {&y}, energy, before).empty());
  EXPECT_TRUE(GapLinkCandidates({&x}, {&y}, energy, burst).empty());
  const std::vector<Link> links = GapLinkCandidates({&x}, {&y}, energy, on);
  ASSERT_EQ(links.size(), 1u);
  EXPECT_NEAR(links[0].delta_energy, -30.0, 1e-9);
  config.gap_data_term = false;
  EXPECT_TRUE(GapLinkCandidates({&x}, {&y}, SdatEnergy{config}, on).empty());
}

// Tracklet 0 ends a person's track (energy -200), tracklet 1 is a spurious
// one beside it (energy +30: alone it is dropped); both can continue into
// tracklet 0 of the next window, the spurious one more cheaply (-50 against
// -40). By dE alone the spurious one takes it and the person's track ends
// there; counting that the spurious trajectory is dropped without a link,
// its link gains only -50 + 30 = -20, and the person's track continues. The
// chosen link keeps its own dE.
TEST(SelectLinksTest, ALinkFromATrajectoryThatWouldBeDroppedGainsLess) {
  const std::vector<Link> candidates = {{0, 0, -40.0}, {1, 0, -50.0}};
  ASSERT_EQ(SelectLinks(candidates).size(), 1u);
  EXPECT_EQ(SelectLinks(candidates)[0].from, 1);
  const std::vector<Link> chosen = SelectLinks(candidates, {-200.0, 30.0});
  ASSERT_EQ(chosen.size(), 1u);
  EXPECT_EQ(chosen[0].from, 0);
  EXPECT_DOUBLE_EQ(chosen[0].delta_energy, -40.0);
  // A link that gains nothing over dropping its trajectory is not made.
  EXPECT_TRUE(SelectLinks({{1, 0, -50.0}}, {-200.0, 60.0}).empty());
}

// A person's track can continue into their own tracklet of the next window
// (0: 430 points, energy -210 on its own) or into a fragment of 46 points
// their tracklet left beside it (1: energy +145 on its own, dropped unless
// linked); the person sped up, so the link to the fragment is the smoother
// (-116 against -43). By dE the fragment wins and the person's tracklet
// begins a new track; counting that the fragment is dropped without the
// link, it gains -116 + 145 > 0 and the person's track takes their
// tracklet. A fragment that is the one continuation keeps its link.
TEST(SelectLinksTest, ALinkToAFragmentGainsLessWhenThereIsAnAlternative) {
  const std::vector<Link> candidates = {{0, 0, -43.0}, {0, 1, -116.0}};
  ASSERT_EQ(SelectLinks(candidates, {-300.0}).at(0).to, 1);
  const std::vector<Link> chosen = SelectLinks(candidates, {-300.0}, {-210.0, 145.0});
  ASSERT_EQ(chosen.size(), 1u);
  EXPECT_EQ(chosen[0].to, 0);
  EXPECT_DOUBLE_EQ(chosen[0].delta_energy, -43.0);
  const std::vector<Link> alone = SelectLinks({{0, 1, -116.0}}, {-300.0}, {-210.0, 145.0});
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_EQ(alone[0].to, 1);
}

// A trajectory from tracklets in order: control points at their ends, the
// first at the first's start (consecutive tracklets share their ends).
SdatTrajectory Joined(const std::vector<const Tracklet*>& pieces) {
  SdatTrajectory x{.t_s = {pieces[0]->t_begin_s},
                   .p_W = {pieces[0]->begin_W},
                   .tracklets = {},
                   .first_window = pieces[0]->window,
                   .last_window = pieces.back()->window,
                   .energy = -100.0};
  for (const Tracklet* t : pieces) {
    x.t_s.push_back(t->t_end_s);
    x.p_W.push_back(t->end_W);
    x.tracklets.push_back(t->window);
  }
  return x;
}

// A walker at 1.2 m/s along y = 0 whose last tracklet (window 2) swerves off at
// 2.6 m/s towards (2.2, 0.8), as when a neighbour's returns pull it; lost in
// window 3, tracked again from window 4 on the line. The straight piece from
// the swerved end kinks twice, 75 * (3.6 + 1.8) m/s = 402 of smoothness: no
// gap link. Without its last tracklet the trajectory ends at (1.2, 0) at 1 s
// and the piece to (2.4, 0) at 2 s runs straight on: -150 of lambda_traj, +60
// of density over the 1 s gap, and dropping the tracklet gives up its dE (+100)
// and the smoothness at its start (150 * 0.89 = -134); its inliers near the
// straight piece count as the gap's. Off: nothing.
TEST(SemiGlobalTest, DropsASwervingLastTrackletToBridgeAGap) {
  const Tracklet t0 = Piece(0, {0.0, 0.0}, {0.6, 0.0});
  const Tracklet t1 = Piece(1, {0.6, 0.0}, {1.2, 0.0});
  const Tracklet swerve = Piece(2, {1.2, 0.0}, {2.2, 0.8});
  const Tracklet y0 = Piece(4, {2.4, 0.0}, {3.0, 0.0});
  const Tracklet y1 = Piece(5, {3.0, 0.0}, {3.6, 0.0});
  const SdatTrajectory x = Joined({&t0, &t1, &swerve});
  const SdatTrajectory y = Joined({&y0, &y1});
  const std::vector<OpenTrajectory> ends = {{.trajectory = &x, .last = &swerve, .before_last = &t1}};
  const std::vector<OpenTrajectory> starts = {{.trajectory = &y, .first = &y0}};
  SdatConfig config;
  const std::vector<Link> links = SemiGlobalCandidates(5, ends, starts, SdatEnergy{config}, {});
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].kind, LinkKind::kGapDroppingLast);
  EXPECT_LT(links[0].delta_energy, -124.0);
  EXPECT_GT(links[0].delta_energy, -150.0);
  config.gap_drop_last_tracklet = false;
  EXPECT_TRUE(SemiGlobalCandidates(5, ends, starts, SdatEnergy{config}, {}).empty());
}

// A walker at 1.2 m/s along y = 0 lost by the consecutive association at 1 s:
// the new tracklet of window 2 starts where the old one ended, but RANSAC left
// its far end at (2, 1) (2.6 m/s), and the smoothness at the junction
// (150 * 1.02 = 153) outweighs lambda_traj: no link. One window later that end
// is shared with window 3's tracklet at (1.8, 0), and the link to it costs
// only the 2 cm step at the junction: kept. (Dropping window 1's tracklet and
// bridging from 0.5 s is a candidate too, but gains far less.)
TEST(SemiGlobalTest, RelinksAConsecutivePairOnceTheNewTrackletsEndIsShared) {
  const Tracklet t0 = Piece(0, {0.0, 0.0}, {0.6, 0.0});
  const Tracklet t1 = Piece(1, {0.6, 0.0}, {1.2, 0.0});
  const Tracklet raw = Piece(2, {1.2, 0.02}, {2.0, 1.0});
  SdatConfig config;
  EXPECT_TRUE(
      ConsecutiveLinkCandidates({&t1}, {Eigen::Vector2d(0.0, 0.0)}, {&raw}, SdatEnergy{config})
          .empty());
  Tracklet shared = raw;
  shared.end_W = {1.8, 0.0};
  const Tracklet next = Piece(3, {1.8, 0.0}, {2.4, 0.0});
  const SdatTrajectory x = Joined({&t0, &t1});
  const SdatTrajectory y = Joined({&shared, &next});
  const std::vector<OpenTrajectory> ends = {{.trajectory = &x, .last = &t1, .before_last = &t0}};
  const std::vector<OpenTrajectory> starts = {{.trajectory = &y, .first = &shared}};
  const std::vector<Link> links = SemiGlobalCandidates(3, ends, starts, SdatEnergy{config}, {});
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].kind, LinkKind::kConsecutive);
  EXPECT_LT(links[0].delta_energy, -140.0);
  EXPECT_NEAR(links[0].merged_W.y(), 0.0, 0.02);
  config.gap_relink_consecutive = false;
  config.gap_drop_last_tracklet = false;
  config.gap_drop_first_tracklet = false;
  EXPECT_TRUE(SemiGlobalCandidates(3, ends, starts, SdatEnergy{config}, {}).empty());
}

// A walker at 1.2 m/s along y = 0, tracked until 1 s, lost in window 2 and
// found again in window 3 by a tracklet that starts 0.6 m to the side, at
// (1.8, 0.6), as when the person comes out from behind another, and meets the
// line at (2.4, 0) at 2 s. The straight piece to that start kinks twice, 75 *
// (1.2 + 2.4) m/s = 270 of smoothness: no gap link. Without its first
// tracklet the new trajectory starts at (2.4, 0), and the piece from (1.2, 0)
// runs straight on: -150 of lambda_traj, +60 of density over the 1 s gap,
// and dropping the tracklet gives up its dE (+100) and the smoothness at its
// end (150 * 0.6 = -90); its 12 inliers within r_out of the straight piece
// count as the gap's (-8.9 by Eq. 5). Off: nothing.
TEST(SemiGlobalTest, DropsAStrayFirstTrackletToBridgeAGap) {
  const Tracklet t0 = Piece(0, {0.0, 0.0}, {0.6, 0.0});
  const Tracklet t1 = Piece(1, {0.6, 0.0}, {1.2, 0.0});
  const Tracklet stray = Piece(3, {1.8, 0.6}, {2.4, 0.0});
  const Tracklet y1 = Piece(4, {2.4, 0.0}, {3.0, 0.0});
  const SdatTrajectory x = Joined({&t0, &t1});
  const SdatTrajectory y = Joined({&stray, &y1});
  const std::vector<OpenTrajectory> ends = {{.trajectory = &x, .last = &t1, .before_last = &t0}};
  const std::vector<OpenTrajectory> starts = {{.trajectory = &y, .first = &stray}};
  SdatConfig config;
  const std::vector<Link> links = SemiGlobalCandidates(4, ends, starts, SdatEnergy{config}, {});
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0].kind, LinkKind::kGapDroppingFirst);
  EXPECT_LT(links[0].delta_energy, -86.0);
  EXPECT_GT(links[0].delta_energy, -92.0);
  config.gap_drop_first_tracklet = false;
  EXPECT_TRUE(SemiGlobalCandidates(4, ends, starts, SdatEnergy{config}, {}).empty());
}

}  // namespace
}  // namespace footfall
