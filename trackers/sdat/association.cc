#include "trackers/sdat/association.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "base/check.h"
#include "trackers/sdat/max_weight_clique.h"

namespace footfall {

Eigen::Vector2d MergedEndpoint(const Tracklet& a, const Tracklet& b, const SdatConfig& config) {
  if (config.endpoint_merge == "midpoint") return 0.5 * (a.end_W + b.begin_W);
  FOOTFALL_CHECK(a.num_inliers + b.num_inliers > 0);
  const double wa = a.num_inliers, wb = b.num_inliers;
  return (wa * a.end_W + wb * b.begin_W) / (wa + wb);
}

std::vector<Link> ConsecutiveLinkCandidates(
    const std::vector<const Tracklet*>& ending,
    const std::vector<std::optional<Eigen::Vector2d>>& before,
    const std::vector<const Tracklet*>& starting, const SdatEnergy& energy,
    const std::vector<std::optional<Eigen::Vector2d>>& after) {
  const SdatConfig& c = energy.config();
  std::vector<Link> links;
  for (std::size_t i = 0; i < ending.size(); ++i) {
    const Tracklet& a = *ending[i];
    const double a_data =
        energy.DataTerm(a.inliers, a.begin_W, a.end_W, a.t_begin_s, a.t_end_s);
    for (std::size_t k = 0; k < starting.size(); ++k) {
      const Tracklet& b = *starting[k];
      if ((a.end_W - b.begin_W).norm() > c.max_link_distance_m) continue;
      std::vector<Eigen::Vector2d> tried = {MergedEndpoint(a, b, c)};
      if (c.endpoint_merge == "least_energy") {
        for (int j = 0; j < kMergeSamples; ++j) {
          const double f = static_cast<double>(j) / (kMergeSamples - 1);
          tried.push_back((1.0 - f) * a.end_W + f * b.begin_W);
        }
      }
      const double b_data = energy.DataTerm(b.inliers, b.begin_W, b.end_W, b.t_begin_s, b.t_end_s);
      const double smooth_before =
          before[i] ? energy.SmoothnessTerm(*before[i], a.begin_W, a.end_W) : 0.0;
      const std::optional<Eigen::Vector2d> next = after.empty() ? std::nullopt : after[k];
      const double smooth_after = next ? energy.SmoothnessTerm(b.begin_W, b.end_W, *next) : 0.0;
      std::optional<Link> best;
      for (const Eigen::Vector2d& merged : tried) {
        if (!energy.SpeedAllowed(a.begin_W, merged, a.t_end_s - a.t_begin_s) ||
            !energy.SpeedAllowed(merged, b.end_W, b.t_end_s - b.t_begin_s)) {
          continue;
        }
        double de = -c.lambda_traj;
        de += energy.DataTerm(a.inliers, a.begin_W, merged, a.t_begin_s, a.t_end_s) - a_data;
        de += energy.DataTerm(b.inliers, merged, b.end_W, b.t_begin_s, b.t_end_s) - b_data;
        de += energy.SmoothnessTerm(a.begin_W, merged, b.end_W);
        if (before[i]) de += energy.SmoothnessTerm(*before[i], a.begin_W, merged) - smooth_before;
        if (next) de += energy.SmoothnessTerm(merged, b.end_W, *next) - smooth_after;
        if (de < 0.0 && (!best || de < best->delta_energy)) {
          best = Link{.from = static_cast<int>(i), .to = static_cast<int>(k),
                      .delta_energy = de, .merged_W = merged};
        }
      }
      if (best) links.push_back(*best);
    }
  }
  return links;
}

std::vector<Link> GapLinkCandidates(const std::vector<const SdatTrajectory*>& ends,
                                    const std::vector<const SdatTrajectory*>& starts,
                                    const SdatEnergy& energy,
                                    const std::vector<SpaceTimePoint>& gap_points,
                                    const std::vector<double>& end_costs) {
  const SdatConfig& c = energy.config();
  std::vector<Link> links;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const SdatTrajectory& x = *ends[i];
    const std::size_t n = x.t_s.size();
    const Eigen::Vector2d v_in = (x.p_W[n - 1] - x.p_W[n - 2]) / (x.t_s[n - 1] - x.t_s[n - 2]);
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const SdatTrajectory& y = *starts[k];
      const int gap_windows = y.first_window - x.last_window - 1;
      if (gap_windows < 1 || gap_windows > c.max_gap_windows) continue;
      const double gap_s = y.t_s[0] - x.t_s[n - 1];
      if (gap_s <= 0.0 || !energy.SpeedAllowed(x.p_W[n - 1], y.p_W[0], gap_s)) continue;
      const Eigen::Vector2d v_gap = (y.p_W[0] - x.p_W[n - 1]) / gap_s;
      const Eigen::Vector2d v_out = (y.p_W[1] - y.p_W[0]) / (y.t_s[1] - y.t_s[0]);
      double de = (end_costs.empty() ? 0.0 : end_costs[i]) - c.lambda_traj +
                  energy.DensityTerm(gap_s) +
                  c.lambda_rigid_per_m * c.window_s *
                      ((v_gap - v_in).norm() + (v_out - v_gap).norm());
      if (c.gap_data_term) {
        // Only points in the gap's time span, near the straight piece (its
        // bounding box padded by r_out; the others add nothing to Eq. 6).
        const Eigen::Vector2d pad(c.r_out_m, c.r_out_m);
        const Eigen::Vector2d lo = x.p_W[n - 1].cwiseMin(y.p_W[0]) - pad;
        const Eigen::Vector2d hi = x.p_W[n - 1].cwiseMax(y.p_W[0]) + pad;
        std::vector<SpaceTimePoint> in_gap;
        for (const SpaceTimePoint& p : gap_points) {
          if (p.t_s >= x.t_s[n - 1] && p.t_s < y.t_s[0] && (p.p_W.array() >= lo.array()).all() &&
              (p.p_W.array() <= hi.array()).all()) {
            in_gap.push_back(p);
          }
        }
        // Each gap_data_bin_s of the gap is credited at most its density term:
        // points that explain more than lambda_track asks are not an
        // under-detected pedestrian (RANSAC would have taken them) but a
        // burst of clutter the piece crosses, such as a passing car's returns.
        std::map<int, std::vector<SpaceTimePoint>> bins;
        for (const SpaceTimePoint& p : in_gap) {
          bins[static_cast<int>(std::floor((p.t_s - x.t_s[n - 1]) / c.gap_data_bin_s))]
              .push_back(p);
        }
        for (const auto& [bin, points] : bins) {
          de += std::max(-energy.DensityTerm(c.gap_data_bin_s),
                         energy.DataTerm(points, x.p_W[n - 1], y.p_W[0], x.t_s[n - 1], y.t_s[0]));
        }
      }
      if (de < 0.0) {
        links.push_back({.from = static_cast<int>(i), .to = static_cast<int>(k), .delta_energy = de,
                         .kind = LinkKind::kGap});
      }
    }
  }
  return links;
}

namespace {

// Control points i and i + 1 of x as a trajectory of their own, as a gap link
// reads it (only its first two or last two control points and windows).
SdatTrajectory TwoControlPoints(const SdatTrajectory& x, std::size_t i, int first_window,
                                int last_window) {
  return {.t_s = {x.t_s[i], x.t_s[i + 1]},
          .p_W = {x.p_W[i], x.p_W[i + 1]},
          .tracklets = {},
          .first_window = first_window,
          .last_window = last_window,
          .energy = x.energy};
}

// The gap's unexplained points and those of a tracklet a link drops.
std::vector<SpaceTimePoint> WithInliers(const std::vector<SpaceTimePoint>& gap_points,
                                        const Tracklet& dropped) {
  std::vector<SpaceTimePoint> freed = gap_points;
  freed.insert(freed.end(), dropped.inliers.begin(), dropped.inliers.end());
  return freed;
}

}  // namespace

std::vector<Link> SemiGlobalCandidates(int c, const std::vector<OpenTrajectory>& ends,
                                       const std::vector<OpenTrajectory>& starts,
                                       const SdatEnergy& energy,
                                       const std::vector<SpaceTimePoint>& gap_points) {
  const SdatConfig& config = energy.config();
  const auto gap_in_reach = [&](int last_window) {
    return last_window <= c - 3 && last_window >= c - 2 - config.max_gap_windows;
  };
  std::vector<const SdatTrajectory*> start_trajectories;
  std::vector<const Tracklet*> firsts;
  std::vector<std::optional<Eigen::Vector2d>> after;
  for (const OpenTrajectory& s : starts) {
    start_trajectories.push_back(s.trajectory);
    firsts.push_back(s.first);
    const SdatTrajectory& y = *s.trajectory;
    after.push_back(y.tracklets.size() >= 2 && y.p_W.size() >= 3 ? std::optional(y.p_W[2])
                                                                 : std::nullopt);
  }
  std::map<std::pair<int, int>, Link> best;
  const auto keep = [&](const Link& link) {
    const auto [it, inserted] = best.emplace(std::pair(link.from, link.to), link);
    if (!inserted && link.delta_energy < it->second.delta_energy) it->second = link;
  };
  const auto add = [&](std::size_t from, const std::vector<Link>& links, LinkKind kind) {
    for (Link link : links) {
      link.from = static_cast<int>(from);
      link.kind = kind;
      keep(link);
    }
  };
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const SdatTrajectory& x = *ends[i].trajectory;
    const Tracklet& last = *ends[i].last;
    const std::size_t n = x.t_s.size();
    if (gap_in_reach(x.last_window)) {
      add(i, GapLinkCandidates({&x}, start_trajectories, energy, gap_points), LinkKind::kGap);
    }
    if (config.gap_relink_consecutive && x.last_window == c - 2) {
      const std::optional<Eigen::Vector2d> before =
          n >= 3 ? std::optional(x.p_W[n - 3]) : std::nullopt;
      add(i, ConsecutiveLinkCandidates({&last}, {before}, firsts, energy, after),
          LinkKind::kConsecutive);
    }
    const Tracklet* before_last = ends[i].before_last;
    if (config.gap_drop_last_tracklet && before_last != nullptr && n >= 3 &&
        before_last->window + 1 == last.window && last.t_begin_s == x.t_s[n - 2] &&
        gap_in_reach(before_last->window)) {
      const SdatTrajectory trimmed =
          TwoControlPoints(x, n - 3, x.first_window, before_last->window);
      const std::vector<SpaceTimePoint> freed = WithInliers(gap_points, last);
      add(i,
          GapLinkCandidates({&trimmed}, start_trajectories, energy, freed,
                            {DropLastTrackletCost(x, last, energy)}),
          LinkKind::kGapDroppingLast);
    }
  }
  if (config.gap_drop_first_tracklet) {
    std::vector<const SdatTrajectory*> end_trajectories;
    for (const OpenTrajectory& e : ends) end_trajectories.push_back(e.trajectory);
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const SdatTrajectory& y = *starts[k].trajectory;
      const Tracklet& first = *starts[k].first;
      if (y.tracklets.size() < 2 || y.t_s.size() < 3 || y.t_s[1] != first.t_end_s) continue;
      const SdatTrajectory trimmed = TwoControlPoints(y, 1, first.window + 1, y.last_window);
      const std::vector<SpaceTimePoint> freed = WithInliers(gap_points, first);
      // GapLinkCandidates takes one extra cost per end: here every end pays
      // the same, the dropped first tracklet's.
      const std::vector<double> cost(ends.size(), DropFirstTrackletCost(y, first, energy));
      for (Link link : GapLinkCandidates(end_trajectories, {&trimmed}, energy, freed, cost)) {
        link.to = static_cast<int>(k);
        link.kind = LinkKind::kGapDroppingFirst;
        keep(link);
      }
    }
  }
  std::vector<Link> links;
  for (const auto& [pair, link] : best) links.push_back(link);
  return links;
}

double DropLastTrackletCost(const SdatTrajectory& x, const Tracklet& last,
                            const SdatEnergy& energy) {
  const std::size_t n = x.t_s.size();
  return -last.delta_energy - energy.SmoothnessTerm(x.p_W[n - 3], x.p_W[n - 2], x.p_W[n - 1]);
}

double DropFirstTrackletCost(const SdatTrajectory& y, const Tracklet& first,
                             const SdatEnergy& energy) {
  return -first.delta_energy - energy.SmoothnessTerm(y.p_W[0], y.p_W[1], y.p_W[2]);
}

namespace {

// Two links conflict when they share `from` or `to`. A set of compatible links
// (a clique of the compatibility graph) is an independent set of the conflict
// graph, so the best set is the union of the best sets of its connected
// components. Cliquer's search grows exponentially with the graph, so each
// component is searched on its own: the same optimum, and a window full of
// false detections (Max-Distance on fences and trees: hundreds of candidates)
// no longer makes one search of them all. Components in order of their first
// candidate, candidates in increasing order.
std::vector<std::vector<int>> ConflictComponents(const std::vector<Link>& candidates) {
  std::vector<int> parent(candidates.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<int, int> first_from, first_to;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const int u = static_cast<int>(i);
    for (auto [first, key] : {std::pair{&first_from, candidates[i].from},
                              std::pair{&first_to, candidates[i].to}}) {
      const auto [it, inserted] = first->emplace(key, u);
      if (!inserted) parent[root(u)] = root(it->second);
    }
  }
  std::vector<std::vector<int>> components;
  std::map<int, std::size_t> component_of_root;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto [it, inserted] = component_of_root.emplace(root(static_cast<int>(i)), components.size());
    if (inserted) components.emplace_back();
    components[it->second].push_back(static_cast<int>(i));
  }
  return components;
}

}  // namespace

std::vector<Link> SelectLinks(const std::vector<Link>& candidates,
                              const std::vector<double>& from_energy,
                              const std::vector<double>& to_energy) {
  std::vector<Link> gaining;
  std::map<std::pair<int, int>, double> own;
  std::set<int> has_kept_alternative;  // from: a candidate to a tracklet kept on its own
  for (const Link& link : candidates) {
    if (!to_energy.empty() && to_energy.at(link.to) < 0.0) has_kept_alternative.insert(link.from);
  }
  for (const Link& link : candidates) {
    double gain = link.delta_energy + std::max(0.0, from_energy.at(link.from));
    if (!to_energy.empty() && has_kept_alternative.count(link.from)) {
      gain += std::max(0.0, to_energy.at(link.to));
    }
    if (gain < 0.0) {
      gaining.push_back(link);
      gaining.back().delta_energy = gain;
      own[{link.from, link.to}] = link.delta_energy;
    }
  }
  std::vector<Link> chosen = SelectLinks(gaining);
  for (Link& link : chosen) link.delta_energy = own.at({link.from, link.to});
  return chosen;
}

std::vector<Link> SelectLinks(const std::vector<Link>& candidates) {
  std::vector<Link> chosen;
  for (const std::vector<int>& component : ConflictComponents(candidates)) {
    std::vector<int> weights;
    weights.reserve(component.size());
    for (int i : component) {
      // Clamped so that the sum over any clique stays far inside an int.
      const double w = std::clamp(-candidates[i].delta_energy * kWeightPerEnergy, 1.0, 1e6);
      weights.push_back(static_cast<int>(std::lround(w)));
    }
    std::vector<std::pair<int, int>> edges;
    for (std::size_t u = 0; u < component.size(); ++u) {
      for (std::size_t v = u + 1; v < component.size(); ++v) {
        const Link& a = candidates[component[u]];
        const Link& b = candidates[component[v]];
        if (a.from != b.from && a.to != b.to) {
          edges.emplace_back(static_cast<int>(u), static_cast<int>(v));
        }
      }
    }
    for (int v : MaxWeightClique(weights, edges)) chosen.push_back(candidates[component[v]]);
  }
  std::sort(chosen.begin(), chosen.end(), [](const Link& a, const Link& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });
  return chosen;
}

}  // namespace footfall
