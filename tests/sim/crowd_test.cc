#include "sim/crowd.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "tests/sim/plaza_fixture.h"

namespace footfall {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The fixture network tests/data/crowd/plaza.{nod,edg}.xml: the plaza
// [0, 20] x [0, 20] is one junction walking area; on each side four access
// edges, 3 m long and 2 m wide, end at the border at 2.5, 7.5, 12.5 and 17.5 m
// and point into the plaza; a one-lane road runs east along y = -6 from
// x = -20 to 40.
constexpr double kPlaza_m = 20.0;
constexpr double kAccessLength_m = 3.0;
constexpr double kAccessWidth_m = 2.0;
constexpr double kRoadY_m = -6.0;

std::filesystem::path WorkDir(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("footfall_crowd_test_" + name);
}

// The outer end (position 0) of access edge `edge` ("w1", "n3", ...), and the
// unit vector pointing into the plaza along it.
struct AccessEdge {
  Eigen::Vector2d outer_W;
  Eigen::Vector2d inward_W;
};
AccessEdge Access(const std::string& edge) {
  const double offset_m = 2.5 + 5.0 * (edge[1] - '0');
  switch (edge[0]) {
    case 'w': return {{-kAccessLength_m, offset_m}, {1, 0}};
    case 'e': return {{kPlaza_m + kAccessLength_m, offset_m}, {-1, 0}};
    case 's': return {{offset_m, -kAccessLength_m}, {0, 1}};
    default: return {{offset_m, kPlaza_m + kAccessLength_m}, {0, -1}};
  }
}

// Whether p lies on access edge `edge` (its 2 m x 3 m rectangle), with a margin.
bool OnAccessEdge(const std::string& edge, const Eigen::Vector2d& p, double margin_m) {
  const AccessEdge a = Access(edge);
  const Eigen::Vector2d d = p - a.outer_W;
  const double along = d.dot(a.inward_W);
  const double across = std::abs(d.x() * a.inward_W.y() - d.y() * a.inward_W.x());
  return along >= -margin_m && along <= kAccessLength_m + margin_m &&
         across <= kAccessWidth_m / 2 + margin_m;
}

bool InPlaza(const Eigen::Vector2d& p, double margin_m) {
  return p.x() >= -margin_m && p.x() <= kPlaza_m + margin_m && p.y() >= -margin_m &&
         p.y() <= kPlaza_m + margin_m;
}

// Every sample of a run, by agent id.
using Tracks = std::map<int, std::vector<std::pair<double, AgentSample>>>;
Tracks RunCrowd(Crowd& crowd, double until_s) {
  Tracks tracks;
  while (crowd.time_s() < until_s - 1e-9) {
    crowd.Step();
    for (const AgentSample& a : crowd.agents()) tracks[a.id].emplace_back(crowd.time_s(), a);
  }
  return tracks;
}

TEST(CrowdTest, RefusesASecondLiveCrowd) {
  const CrowdConfig config = PlazaCrowd("");
  {
    Crowd first(config, 1, 10.0, WorkDir("second"));
    EXPECT_THAT([&] { Crowd second(config, 2, 10.0, WorkDir("second_b")); },
                ThrowsMessage<std::logic_error>(HasSubstr("another Crowd is alive")));
    first.Step();  // The refused one left the live one alone.
    EXPECT_EQ(first.steps(), 1);
  }
  // Once the first is gone, a new one may start.
  Crowd third(config, 3, 10.0, WorkDir("second"));
  third.Step();
  EXPECT_EQ(third.steps(), 1);
}

TEST(CrowdTest, TimeIsStepsTimesStep) {
  Crowd crowd(PlazaCrowd("step_s: 0.05\n"), 1, 10.0, WorkDir("time"));
  EXPECT_EQ(crowd.time_s(), 0.0);
  for (int k = 1; k <= 7; ++k) {
    crowd.Step();
    EXPECT_EQ(crowd.time_s(), k * 0.05);  // Exactly: counted, not accumulated.
  }
  EXPECT_EQ(crowd.step_s(), 0.05);
}

TEST(CrowdTest, StraightWalkHasCompassHeadingConvertedAndCentreBehindFront) {
  // One person west -> east along y = 7.5, then, once it is gone, one south ->
  // north along x = 12.5 (so that they do not step aside for each other).
  const CrowdConfig config = PlazaCrowd(R"(
persons:
  - {depart_s: 0, from: w1, to: e1, speed_mps: 1.2}
  - {depart_s: 25, from: s2, to: n2, speed_mps: 1.0}
)");
  Crowd crowd(config, 1, 60.0, WorkDir("straight"));
  const Tracks tracks = RunCrowd(crowd, 55.0);
  ASSERT_EQ(tracks.size(), 2u);
  const auto& east = tracks.at(1);
  const auto& north = tracks.at(2);
  EXPECT_EQ(east.front().second.sumo_id, "p0");
  EXPECT_EQ(north.front().second.sumo_id, "p1");
  for (const auto& [t, a] : east) {
    EXPECT_NEAR(a.heading_rad, 0.0, 1e-9) << t;
    // SUMO's stripe keeps it within the 2 m lane.
    EXPECT_NEAR(a.p_W.y(), 7.5, 1.0) << t;
  }
  for (const auto& [t, a] : north) EXPECT_NEAR(a.heading_rad, std::numbers::pi / 2, 1e-9) << t;
  // Walking at its speed: 1.2 m/s * 0.1 s per step once under way.
  for (std::size_t i = 10; i + 1 < east.size(); ++i) {
    EXPECT_NEAR(east[i + 1].second.p_W.x() - east[i].second.p_W.x(), 0.12, 1e-6);
    EXPECT_NEAR(east[i].second.speed_mps, 1.2, 1e-9);
  }
  // It departs at the outer end of w1 (SUMO puts its front there), so its
  // centre starts half a body length behind, outside the edge.
  EXPECT_NEAR(east.front().second.p_W.x(), -kAccessLength_m - kPersonLength_m / 2, 1e-6);
}

TEST(CrowdTest, PersonsWalkAtTheSpeedTheDemandDrewForThem) {
  // Speeds from 0.6 to 2.4 m/s, beyond SUMO's default pedestrian maximum of
  // 1.39 m/s.
  const CrowdConfig config = PlazaCrowd(R"(
walking_speed: {mean_mps: 1.5, sd_mps: 0.5, min_mps: 0.6, max_mps: 2.4}
pedestrian_flows:
  - {from: west, to: east, rate_per_min: 10}
  - {from: south, to: north, rate_per_min: 10}
)");
  Crowd crowd(config, 9, 60.0, WorkDir("speeds"));
  std::map<std::string, double> drawn_mps;
  for (const PersonTrip& t : crowd.demand().persons) drawn_mps[t.sumo_id] = t.speed_mps;
  const Tracks tracks = RunCrowd(crowd, 60.0);
  ASSERT_GE(tracks.size(), 10u);  // 20 per minute for 60 s.
  // Others may slow a person down for a while, never speed it up: it walks
  // at its drawn speed whenever its way is free, and never faster.
  double fastest_mps = 0.0;
  for (const auto& [id, samples] : tracks) {
    const std::string& sumo_id = samples.front().second.sumo_id;
    double top_mps = 0.0;
    for (const auto& [t, a] : samples) top_mps = std::max(top_mps, a.speed_mps);
    EXPECT_NEAR(top_mps, drawn_mps.at(sumo_id), 1e-9) << sumo_id;
    fastest_mps = std::max(fastest_mps, top_mps);
  }
  EXPECT_GT(fastest_mps, 1.39);
}

TEST(CrowdTest, PersonsFollowTheirRoutesAndArriveAtTheirDestinationGate) {
  const CrowdConfig config = PlazaCrowd(R"(
pedestrian_flows:
  - {from: west, to: east, rate_per_min: 20, end_s: 40}
  - {from: north, to: south, rate_per_min: 20, end_s: 40}
  - {from: south, to: west, rate_per_min: 20, end_s: 40}
)");
  Crowd crowd(config, 7, 40.0, WorkDir("routes"));
  const double until_s = 100.0;  // Everyone is out by then: 26 m at >= 0.5 m/s.
  const Tracks tracks = RunCrowd(crowd, until_s);
  std::map<std::string, const PersonTrip*> trips;
  for (const PersonTrip& t : crowd.demand().persons) trips[t.sumo_id] = &t;
  ASSERT_GE(trips.size(), 30u);  // 3 flows of 20/min for 40 s: 40 expected.
  ASSERT_EQ(tracks.size(), trips.size());
  // Margins: SUMO's stripes keep a person's centre inside its lane, and the
  // centre sits half a body length (0.105 m) behind SUMO's front point.
  const double margin_m = 0.3;
  for (const auto& [id, samples] : tracks) {
    const std::string& sumo_id = samples.front().second.sumo_id;
    const PersonTrip& trip = *trips.at(sumo_id);
    SCOPED_TRACE(sumo_id + " " + trip.from_edge + " -> " + trip.to_edge);
    // Enters at the outer end of its origin edge...
    const Eigen::Vector2d& first = samples.front().second.p_W;
    EXPECT_TRUE(OnAccessEdge(trip.from_edge, first, margin_m)) << first.transpose();
    EXPECT_LT((first - Access(trip.from_edge).outer_W).dot(Access(trip.from_edge).inward_W),
              margin_m);
    // ...walks only on its two access edges and the plaza, without jumps...
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& [t, a] = samples[i];
      EXPECT_TRUE(InPlaza(a.p_W, margin_m) || OnAccessEdge(trip.from_edge, a.p_W, margin_m) ||
                  OnAccessEdge(trip.to_edge, a.p_W, margin_m))
          << "t = " << t << " at " << a.p_W.transpose();
      if (i == 0) continue;
      // A step moves a person its speed x step, give or take what Crowd lets
      // through of SUMO's sideways jumps: 5 cm, plus a tenth of a fading
      // offset of at most 1 m (Crowd::kJumpTolerance_m, kJumpFade_s). SUMO's
      // own positions jump up to 0.8 m here.
      const double excess_m =
          (a.p_W - samples[i - 1].second.p_W).norm() - a.speed_mps * crowd.step_s();
      EXPECT_LT(excess_m, 0.15) << "t = " << t;
    }
    // ...and leaves from the outer end of its destination edge.
    const Eigen::Vector2d& last = samples.back().second.p_W;
    EXPECT_TRUE(OnAccessEdge(trip.to_edge, last, margin_m)) << last.transpose();
    EXPECT_LT((last - Access(trip.to_edge).outer_W).dot(Access(trip.to_edge).inward_W), 0.5);
    EXPECT_LT(samples.back().first, until_s);
  }
  EXPECT_TRUE(crowd.agents().empty());
}

TEST(CrowdTest, SameSeedGivesIdenticalSamplesAndAnotherSeedDoesNot) {
  const CrowdConfig config = PlazaCrowd(R"(
groups: {fraction: 0.3}
pedestrian_flows:
  - {from: west, to: north, rate_per_min: 30}
  - {from: south, to: east, rate_per_min: 30}
vehicle_flows:
  - {route: road, rate_per_min: 10}
)");
  const auto run = [&](std::uint64_t seed) {
    Crowd crowd(config, seed, 30.0, WorkDir("determinism"));
    std::vector<AgentSample> all;
    while (crowd.time_s() < 40.0) {
      crowd.Step();
      all.insert(all.end(), crowd.agents().begin(), crowd.agents().end());
    }
    return all;
  };
  const std::vector<AgentSample> a = run(5);
  const std::vector<AgentSample> b = run(5);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 1000u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].id, b[i].id) << i;
    ASSERT_EQ(a[i].sumo_id, b[i].sumo_id) << i;
    ASSERT_EQ(a[i].p_W, b[i].p_W) << i;  // Bit for bit.
    ASSERT_EQ(a[i].heading_rad, b[i].heading_rad) << i;
    ASSERT_EQ(a[i].speed_mps, b[i].speed_mps) << i;
  }
  const std::vector<AgentSample> c = run(6);
  const bool differs = a.size() != c.size() || !std::equal(a.begin(), a.end(), c.begin(),
      [](const AgentSample& x, const AgentSample& y) { return x.p_W == y.p_W; });
  EXPECT_TRUE(differs);
}

TEST(CrowdTest, IdsFollowFirstAppearanceAcrossPersonsAndVehicles) {
  const CrowdConfig config = PlazaCrowd(R"(
persons:
  - {depart_s: 0, from: w0, to: e0}
  - {depart_s: 2, from: w1, to: e1, pair: true}
  - {depart_s: 3.05, from: w2, to: e2}
vehicle_flows:
  - {route: road, rate_per_min: 30}
)");
  Crowd crowd(config, 3, 20.0, WorkDir("ids"));
  std::map<int, std::pair<double, std::string>> first_seen;  // id -> (t, SUMO id)
  std::set<std::string> sumo_ids;
  while (crowd.time_s() < 25.0) {
    crowd.Step();
    for (const AgentSample& a : crowd.agents()) {
      first_seen.try_emplace(a.id, crowd.time_s(), a.sumo_id);
      EXPECT_EQ(first_seen.at(a.id).second, a.sumo_id) << "id " << a.id << " was reused";
      sumo_ids.insert(a.sumo_id);
    }
  }
  ASSERT_EQ(static_cast<int>(first_seen.size()), crowd.agents_seen());
  // Ids are 1, 2, ... with non-decreasing first appearance.
  int expected_id = 1;
  double last_t = 0.0;
  for (const auto& [id, seen] : first_seen) {
    EXPECT_EQ(id, expected_id++);
    EXPECT_GE(seen.first, last_t);
    last_t = seen.first;
  }
  EXPECT_EQ(first_seen.at(1).second, "p0");
  EXPECT_TRUE(sumo_ids.contains(crowd.demand().persons[1].sumo_id + ".left"));
  EXPECT_TRUE(sumo_ids.contains(crowd.demand().persons[1].sumo_id + ".right"));
  EXPECT_FALSE(crowd.demand().vehicles.empty());
}

TEST(CrowdTest, PairsWalkSideBySideAtTheirSpacing) {
  // Straight across (w1 -> e1), and round a corner (s0 -> w0).
  const CrowdConfig config = PlazaCrowd(R"(
groups: {spacing_m: 0.8}
persons:
  - {depart_s: 0, from: w1, to: e1, speed_mps: 1.2, pair: true}
  - {depart_s: 0, from: s0, to: w0, speed_mps: 1.2, pair: true}
)");
  Crowd crowd(config, 1, 60.0, WorkDir("pairs"));
  const Tracks tracks = RunCrowd(crowd, 40.0);
  ASSERT_EQ(tracks.size(), 4u);
  for (int left : {1, 3}) {
    const auto& l = tracks.at(left);
    const auto& r = tracks.at(left + 1);
    ASSERT_EQ(l.size(), r.size());
    for (std::size_t i = 0; i < l.size(); ++i) {
      const AgentSample& a = l[i].second;
      const AgentSample& b = r[i].second;
      ASSERT_EQ(l[i].first, r[i].first);
      EXPECT_EQ(a.partner_id, b.id);
      EXPECT_EQ(b.partner_id, a.id);
      EXPECT_EQ(a.heading_rad, b.heading_rad);
      const Eigen::Vector2d across = a.p_W - b.p_W;
      EXPECT_NEAR(across.norm(), 0.8, 1e-9);
      // Abreast: the line between them is square to their heading, the left
      // one on the left.
      const Eigen::Vector2d heading(std::cos(a.heading_rad), std::sin(a.heading_rad));
      EXPECT_NEAR(across.dot(heading), 0.0, 1e-9);
      EXPECT_GT(heading.x() * across.y() - heading.y() * across.x(), 0.0);
      // No jumps: on the outside of a turn one walks faster than the pair,
      // at most twice as fast here; a jump would be >= 0.5 m in a step (5 m/s).
      EXPECT_LT(a.speed_mps, 1.2 * 2) << l[i].first;
      EXPECT_LT(b.speed_mps, 1.2 * 2) << l[i].first;
    }
  }
  // Straight across the middle of the plaza (x from 5 to 15, 4 s after the
  // corner where it entered), both walk at the pair's speed, give or take the
  // fading of the jumps SUMO made at that corner (Crowd::kJumpFade_s), one
  // 0.8 m north of the other.
  const auto& straight = tracks.at(1);
  for (std::size_t i = 0; i < straight.size(); ++i) {
    if (straight[i].second.p_W.x() < 5.0 || straight[i].second.p_W.x() > 15.0) continue;
    EXPECT_NEAR(straight[i].second.speed_mps, 1.2, 0.01);
    EXPECT_NEAR(straight[i].second.p_W.y() - tracks.at(2)[i].second.p_W.y(), 0.8, 1e-9);
  }
}

// Person pairs closer than `distance_m`, counted over every step of a run.
int StepsCloserThan(const Tracks& tracks, double distance_m) {
  std::map<double, std::vector<Eigen::Vector2d>> by_time;
  for (const auto& [id, samples] : tracks) {
    for (const auto& [t, a] : samples) by_time[t].push_back(a.p_W);
  }
  int count = 0;
  for (const auto& [t, points] : by_time) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        count += (points[i] - points[j]).norm() < distance_m;
      }
    }
  }
  return count;
}

TEST(CrowdTest, PersonalSpaceKeepsBodiesApartWhereSumoWalksThemThroughEachOther) {
  const std::string flows = R"(
pedestrian_flows:
  - {from: west, to: east, rate_per_min: 20}
  - {from: south, to: north, rate_per_min: 20}
)";
  // Pair-steps closer than 0.2 m and than 0.4 m, without and with the sidestep.
  int close[2][2];
  for (const double min_distance_m : {0.0, 0.5}) {
    const CrowdConfig config = PlazaCrowd(
        flows + "personal_space: {min_distance_m: " + std::to_string(min_distance_m) + "}\n");
    Crowd crowd(config, 3, 120.0, WorkDir("personal_space"));
    const Tracks tracks = RunCrowd(crowd, 120.0);
    close[min_distance_m > 0][0] = StepsCloserThan(tracks, 0.2);
    close[min_distance_m > 0][1] = StepsCloserThan(tracks, 0.4);
  }
  // SUMO walks persons through each other here (4 and 29 pair-steps, seed 3);
  // the sidestep leaves none under 0.2 m and a few under 0.4 m, where SUMO
  // stops a person dead in another's way (3).
  EXPECT_GT(close[0][0], 0);
  EXPECT_EQ(close[1][0], 0);
  EXPECT_LE(5 * close[1][1], close[0][1]);
}

TEST(CrowdTest, VehiclesAreBoxesOfTheirTypeOnTheRoad) {
  const CrowdConfig config = PlazaCrowd(R"(
vehicle_flows:
  - {route: road, rate_per_min: 20, length_m: 6.5, width_m: 2.1, height_m: 2.4, max_speed_mps: 10}
)");
  Crowd crowd(config, 2, 30.0, WorkDir("vehicles"));
  const Tracks tracks = RunCrowd(crowd, 40.0);
  ASSERT_GE(tracks.size(), 5u);  // 20/min for 30 s: 10 expected.
  for (const auto& [id, samples] : tracks) {
    for (const auto& [t, a] : samples) {
      EXPECT_EQ(a.cls, AgentClass::kVehicle);
      EXPECT_EQ(a.box_size_m, Eigen::Vector3d(6.5, 2.1, 2.4));
      EXPECT_NEAR(a.p_W.y(), kRoadY_m, 1e-6);
      EXPECT_NEAR(a.heading_rad, 0.0, 1e-9);
      EXPECT_LE(a.speed_mps, 10.0 + 1e-9);
      // The whole box stays on the road (x from -20 to 40): the centre is
      // half a length behind SUMO's front bumper.
      EXPECT_GE(a.p_W.x() - 6.5 / 2, -20.0 - 1e-6) << t;
      EXPECT_LE(a.p_W.x() + 6.5 / 2, 40.0 + 1e-6) << t;
    }
    // It enters with its rear at the start of the road: SUMO's departPos
    // "base" puts the front bumper at the length plus POSITION_EPS (0.1 m).
    EXPECT_NEAR(samples.front().second.p_W.x(), -20.0 + 0.1 + 6.5 / 2, 1e-6);
  }
}

TEST(CrowdTest, VisitorsStandAtTheirStopForTheirDwellTime) {
  // A stop on n1 (x = 7.5, y from 23 down to 20): visitors stand still there
  // for 6 s, then walk on to the east gate.
  const CrowdConfig config = PlazaCrowd(R"(
stops:
  - {name: corner, edge: n1, start_pos_m: 0.5, end_pos_m: 2.9, capacity: 3}
pedestrian_flows:
  - {from: west, to: east, rate_per_min: 6, visit: corner, dwell_min_s: 6, dwell_max_s: 6}
)");
  Crowd crowd(config, 4, 40.0, WorkDir("stops"));
  const Tracks tracks = RunCrowd(crowd, 100.0);
  ASSERT_GE(tracks.size(), 2u);
  for (const auto& [id, samples] : tracks) {
    SCOPED_TRACE(samples.front().second.sumo_id);
    // The longest stretch standing still.
    double longest_s = 0.0;
    double since_s = -1.0;
    Eigen::Vector2d standing_W{0.0, 0.0};
    for (const auto& [t, a] : samples) {
      if (a.speed_mps == 0.0) {
        if (since_s < 0) since_s = t;
        if (t - since_s > longest_s) longest_s = t - since_s, standing_W = a.p_W;
      } else {
        since_s = -1.0;
      }
    }
    // 6 s (less one step: counted from the first to the last step standing)
    // and up to 0.4 s more, which SUMO's walk takes to set off after a stop.
    EXPECT_GE(longest_s, 6.0 - 0.1 - 1e-9);
    EXPECT_LE(longest_s, 6.0 + 0.4 + 1e-9);
    EXPECT_TRUE(OnAccessEdge("n1", standing_W, 1.0)) << standing_W.transpose();
  }
}

// Each message is located where the key was read (FILE:LINE:COLUMN: KEY.PATH).
TEST(CrowdTest, RejectsEdgesTheNetworkDoesNotHave) {
  const CrowdConfig unknown = ReadYamlText<CrowdConfig>(R"(
network: tests/data/crowd/plaza.net.xml
gates: [{name: west, edges: "w0 w9"}, {name: east, edges: e0}]
)");
  EXPECT_THAT([&] { Crowd c(unknown, 1, 10.0, WorkDir("reject")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:3:29: gates.0.edges: edge 'w9' is not in the network")));
  const CrowdConfig road_gate = ReadYamlText<CrowdConfig>(R"(
network: tests/data/crowd/plaza.net.xml
gates: [{name: west, edges: "w0 road"}]
)");
  EXPECT_THAT([&] { Crowd c(road_gate, 1, 10.0, WorkDir("reject")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "edge 'road' has no lane that allows pedestrians")));
  const CrowdConfig footpath_route = ReadYamlText<CrowdConfig>(R"(
network: tests/data/crowd/plaza.net.xml
vehicle_flows: [{route: "w0"}]
)");
  EXPECT_THAT([&] { Crowd c(footpath_route, 1, 10.0, WorkDir("reject")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:3:25: vehicle_flows.0.route: edge 'w0' has no lane that allows passenger cars")));
  const CrowdConfig long_stop = ReadYamlText<CrowdConfig>(R"(
network: tests/data/crowd/plaza.net.xml
stops: [{name: s, edge: n1, end_pos_m: 3.5}]
)");
  EXPECT_THAT([&] { Crowd c(long_stop, 1, 10.0, WorkDir("reject")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:3:40: stops.0.end_pos_m: 3.5 is beyond the end of edge 'n1'; expected <= 3")));
  // A refused Crowd leaves libsumo free for the next one.
  Crowd ok(PlazaCrowd(""), 1, 10.0, WorkDir("reject"));
  ok.Step();
}

TEST(CrowdTest, RejectsDemandThatCannotGetWhereItIsSent) {
  // The footpath "island" exists but no walk leads there; road (east along
  // y = -6) does not lead on to road_back (west along y = -12). SUMO would
  // only notice when they depart.
  const CrowdConfig island = PlazaCrowd(R"(
persons: [{depart_s: 5, from: w0, to: island}]
)");
  EXPECT_THAT([&] { Crowd c(island, 1, 10.0, WorkDir("unreachable")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:9:31: persons.0.from: there is no walking route from edge 'w0' to edge "
                  "'island'")));
  const CrowdConfig detour = PlazaCrowd(R"(
vehicle_flows: [{route: "road road_back", rate_per_min: 60}]
)");
  EXPECT_THAT([&] { Crowd c(detour, 1, 10.0, WorkDir("unreachable")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:9:25: vehicle_flows.0.route: edge 'road' does not lead on to edge 'road_back'")));
  const CrowdConfig far = PlazaCrowd(R"(
persons: [{depart_s: 5, from: w0, to: e0, depart_pos_m: 4}]
)");
  EXPECT_THAT([&] { Crowd c(far, 1, 10.0, WorkDir("unreachable")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:9:57: persons.0.depart_pos_m: 4 is beyond the end of edge 'w0'; expected <= 3")));
}

TEST(CrowdTest, ReportsWhySumoRefusesTheNetwork) {
  const CrowdConfig config = ReadYamlText<CrowdConfig>(
      "network: tests/data/crowd/not_a_network.net.xml\n");
  EXPECT_THAT([&] { Crowd c(config, 1, 10.0, WorkDir("broken")); },
              ThrowsMessage<InputError>(AllOf(
                  HasSubstr("crowd: SUMO could not load the network"),
                  HasSubstr("not_a_network.net.xml"), HasSubstr("sumo.log"))));
}

}  // namespace
}  // namespace footfall
