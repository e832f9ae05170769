#include "trackers/sdat/ransac.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace footfall {
namespace {

// A uniform grid over (x, y) of the window's points; cells of r_out, so that the
// points near a segment are found from the cells its r_out-wide band touches.
class PointGrid {
 public:
  PointGrid(const std::vector<SpaceTimePoint>& points, double cell_m) : cell_m_(cell_m) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      cells_[Key(Cell(points[i].p_W.x()), Cell(points[i].p_W.y()))].push_back(
          static_cast<int>(i));
    }
  }
  // Calls f(index) for every point in the cells meeting the box [lo, hi].
  template <class F>
  void ForEachIn(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F f) const {
    for (std::int64_t ix = Cell(lo.x()); ix <= Cell(hi.x()); ++ix) {
      for (std::int64_t iy = Cell(lo.y()); iy <= Cell(hi.y()); ++iy) {
        const auto it = cells_.find(Key(ix, iy));
        if (it == cells_.end()) continue;
        for (int i : it->second) f(i);
      }
    }
  }

 private:
  std::int64_t Cell(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_m_)); }
  static std::uint64_t Key(std::int64_t ix, std::int64_t iy) {
    return (static_cast<std::uint64_t>(ix) << 32) ^ static_cast<std::uint32_t>(iy);
  }
  double cell_m_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

constexpr double kRefitTolerance = 0.05;

struct Segment {
  Eigen::Vector2d begin_W{0.0, 0.0};
  Eigen::Vector2d end_W{0.0, 0.0};
  double delta_energy{std::numeric_limits<double>::infinity()};
};

class Extractor {
 public:
  Extractor(const ControlWindow& window, const SdatEnergy& energy)
      : w_(window),
        e_(energy),
        c_(energy.config()),
        grid_(window.points, energy.config().r_out_m),
        last_sweep_grid_(LastSweep(window), energy.config().r_out_m),
        alive_(window.points.size(), true) {}

  // The points of the window's last sweep (seed x_b candidates), indexed like
  // window.points: the others are moved far away, out of every query box.
  static std::vector<SpaceTimePoint> LastSweep(const ControlWindow& w) {
    std::vector<SpaceTimePoint> points = w.points;
    for (SpaceTimePoint& p : points) {
      if (p.t_s < w.t_end_s - w.scan_period_s) p.p_W = Eigen::Vector2d(1e12, 1e12);
    }
    return points;
  }

  Eigen::Vector2d At(const Segment& s, double t_s) const {
    const double u = (t_s - w_.t_begin_s) / (w_.t_end_s - w_.t_begin_s);
    return s.begin_W + u * (s.end_W - s.begin_W);
  }

  // Calls f(index, distance) for the alive points within r_out of the segment.
  template <class F>
  void ForEachNear(const Segment& s, F f) const {
    const Eigen::Vector2d pad(c_.r_out_m, c_.r_out_m);
    grid_.ForEachIn(s.begin_W.cwiseMin(s.end_W) - pad, s.begin_W.cwiseMax(s.end_W) + pad,
                    [&](int i) {
                      if (!alive_[i]) return;
                      const double d = (w_.points[i].p_W - At(s, w_.points[i].t_s)).norm();
                      if (d <= c_.r_out_m) f(i, d);
                    });
  }

  // Eq. 7; infinite for a segment faster than a pedestrian.
  double Score(const Segment& s) const {
    if (!e_.SpeedAllowed(s.begin_W, s.end_W, w_.t_end_s - w_.t_begin_s)) {
      return std::numeric_limits<double>::infinity();
    }
    double sum = e_.DensityTerm(w_.t_end_s - w_.t_begin_s);
    ForEachNear(s, [&](int, double d) { sum += e_.PointEnergy(d) - c_.max_point_energy; });
    return sum;
  }

  // Least-squares line x(t) through the points for_each(visit) visits (it
  // calls visit(i) for each), as a segment over the window.
  template <class ForEach>
  bool LeastSquaresLine(ForEach for_each, Segment* out) const {
    double n = 0, st = 0, stt = 0;
    Eigen::Vector2d sp(0, 0), stp(0, 0);
    const double tm = 0.5 * (w_.t_begin_s + w_.t_end_s);
    for_each([&](int i) {
      const double t = w_.points[i].t_s - tm;
      n += 1;
      st += t;
      stt += t * t;
      sp += w_.points[i].p_W;
      stp += t * w_.points[i].p_W;
    });
    const double det = n * stt - st * st;
    if (n < 2 || det <= 1e-12) return false;
    const Eigen::Vector2d velocity = (n * stp - st * sp) / det;
    const Eigen::Vector2d mid = (sp - velocity * st) / n;
    const double half = 0.5 * (w_.t_end_s - w_.t_begin_s);
    out->begin_W = mid - half * velocity;
    out->end_W = mid + half * velocity;
    return true;
  }

  // The least-squares line through the inliers of s, scored.
  bool Refit(const Segment& s, Segment* out) const {
    const auto inliers = [&](auto visit) { ForEachNear(s, [&](int i, double) { visit(i); }); };
    if (!LeastSquaresLine(inliers, out)) return false;
    out->delta_energy = Score(*out);
    return true;
  }

  std::vector<Tracklet> Run(std::mt19937_64& rng) {
    std::vector<Segment> segments;
    std::vector<std::vector<int>> inliers;  // indices into w_.points, by segment
    const double first_end_s = w_.t_begin_s + w_.scan_period_s;
    const double last_begin_s = w_.t_end_s - w_.scan_period_s;
    std::vector<int> seeds_a;
    for (std::size_t i = 0; i < w_.points.size(); ++i) {
      if (w_.points[i].t_s < first_end_s) seeds_a.push_back(static_cast<int>(i));
    }
    const double reach_m = c_.max_speed_mps * (w_.t_end_s - w_.t_begin_s);
    std::vector<int> seeds_b;
    while (static_cast<int>(segments.size()) < c_.ransac_max_tracklets) {
      std::erase_if(seeds_a, [&](int i) { return !alive_[i]; });
      if (seeds_a.empty()) break;
      Segment best;
      for (int sample = 0; sample < c_.ransac_samples; ++sample) {
        const SpaceTimePoint& a = w_.points[seeds_a[std::uniform_int_distribution<std::size_t>(
            0, seeds_a.size() - 1)(rng)]];
        seeds_b.clear();
        const Eigen::Vector2d pad(reach_m, reach_m);
        last_sweep_grid_.ForEachIn(a.p_W - pad, a.p_W + pad, [&](int i) {
          const SpaceTimePoint& b = w_.points[i];
          if (alive_[i] && b.t_s >= last_begin_s && b.t_s > a.t_s &&
              e_.SpeedAllowed(a.p_W, b.p_W, b.t_s - a.t_s)) {
            seeds_b.push_back(i);
          }
        });
        if (seeds_b.empty()) continue;
        const SpaceTimePoint& b = w_.points[seeds_b[std::uniform_int_distribution<std::size_t>(
            0, seeds_b.size() - 1)(rng)]];
        // Extrapolate the segment through the seeds to the window's ends.
        const Eigen::Vector2d velocity = (b.p_W - a.p_W) / (b.t_s - a.t_s);
        Segment s{.begin_W = a.p_W + (w_.t_begin_s - a.t_s) * velocity,
                  .end_W = a.p_W + (w_.t_end_s - a.t_s) * velocity};
        s.delta_energy = Score(s);
        if (s.delta_energy < best.delta_energy) best = s;
      }
      for (int k = 0; k < c_.refine_iterations && std::isfinite(best.delta_energy); ++k) {
        Segment refit;
        // Eq. 5 is flat within r_in, so a line through the body's centre often
        // scores the same as one through its edge: keep the refit unless it
        // costs more than kRefitTolerance of the energy gained.
        if (!Refit(best, &refit) ||
            refit.delta_energy > best.delta_energy + kRefitTolerance * std::abs(best.delta_energy)) {
          break;
        }
        best = refit;
      }
      if (!(best.delta_energy < 0.0)) break;
      std::vector<int>& taken = inliers.emplace_back();
      ForEachNear(best, [&](int i, double) { taken.push_back(i); });
      for (int i : taken) alive_[i] = false;
      segments.push_back(best);
    }
    if (c_.ransac_swap_ends) SwapEnds(&segments, &inliers);
    std::vector<Tracklet> found;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      Tracklet& t = found.emplace_back(Tracklet{.window = w_.index,
                                                .t_begin_s = w_.t_begin_s,
                                                .t_end_s = w_.t_end_s,
                                                .begin_W = segments[k].begin_W,
                                                .end_W = segments[k].end_W,
                                                .delta_energy = segments[k].delta_energy,
                                                .inliers = {},
                                                .num_inliers = 0,
                                                .track_id = 0});
      for (int i : inliers[k]) t.inliers.push_back(w_.points[i]);
      t.num_inliers = static_cast<int>(t.inliers.size());
    }
    return found;
  }

  // ransac_swap_ends: pairs of tracklets that come within 2 r_out of each
  // other try the other pairing of their ends, (a_begin, b_end) and (b_begin,
  // a_end), each line refitted to the points nearer it; the pairing of lower
  // energy over the points the two compete for is kept. Passes over all pairs
  // in index order (deterministic) until one changes nothing.
  void SwapEnds(std::vector<Segment>* segments, std::vector<std::vector<int>>* inliers) {
    constexpr int kMaxPasses = 4;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      bool changed = false;
      for (std::size_t a = 0; a < segments->size(); ++a) {
        for (std::size_t b = a + 1; b < segments->size(); ++b) {
          if (ClosestApproach((*segments)[a], (*segments)[b]) > 2.0 * c_.r_out_m) continue;
          changed |= TrySwapEnds(&(*segments)[a], &(*segments)[b], &(*inliers)[a], &(*inliers)[b]);
        }
      }
      if (!changed) break;
    }
  }

  // The least distance between two tracklets at the same time in the window.
  static double ClosestApproach(const Segment& a, const Segment& b) {
    const Eigen::Vector2d d0 = a.begin_W - b.begin_W;
    const Eigen::Vector2d dd = (a.end_W - b.end_W) - d0;
    const double u = dd.squaredNorm() > 0.0 ? std::clamp(-d0.dot(dd) / dd.squaredNorm(), 0.0, 1.0)
                                            : 0.0;
    return (d0 + u * dd).norm();
  }

  double PointEnergyTo(const Segment& s, int i) const {
    return e_.PointEnergy((w_.points[i].p_W - At(s, w_.points[i].t_s)).norm());
  }

  // The data terms, sum of E(x_i) - E_m, of a and b over the points of `pool`
  // nearer each; owner[k] is 0 (a), 1 (b) or -1 (beyond r_out of both).
  struct PairTerms {
    std::array<double, 2> data{0.0, 0.0};
    double total() const { return data[0] + data[1]; }
  };
  PairTerms PairData(const Segment& a, const Segment& b, const std::vector<int>& pool,
                     std::vector<int>* owner) const {
    PairTerms terms;
    owner->assign(pool.size(), -1);
    for (std::size_t k = 0; k < pool.size(); ++k) {
      const double ea = PointEnergyTo(a, pool[k]), eb = PointEnergyTo(b, pool[k]);
      const int nearer = ea <= eb ? 0 : 1;
      const double e = std::min(ea, eb);
      if (e >= c_.max_point_energy) continue;
      (*owner)[k] = nearer;
      terms.data[nearer] += e - c_.max_point_energy;
    }
    return terms;
  }

  // The least-squares line through the points of `pool` whose owner is `who`.
  bool FitLine(const std::vector<int>& pool, const std::vector<int>& owner, int who,
               Segment* out) const {
    const auto owned = [&](auto visit) {
      for (std::size_t k = 0; k < pool.size(); ++k) {
        if (owner[k] == who) visit(pool[k]);
      }
    };
    return LeastSquaresLine(owned, out);
  }

  // The swapped pairing, each line refitted to the points nearer it, if it
  // explains the points the two compete for better than the pair as it is.
  bool TrySwapEnds(Segment* a, Segment* b, std::vector<int>* inliers_a,
                   std::vector<int>* inliers_b) {
    const double duration_s = w_.t_end_s - w_.t_begin_s;
    Segment sa{.begin_W = a->begin_W, .end_W = b->end_W};
    Segment sb{.begin_W = b->begin_W, .end_W = a->end_W};
    if (!e_.SpeedAllowed(sa.begin_W, sa.end_W, duration_s) ||
        !e_.SpeedAllowed(sb.begin_W, sb.end_W, duration_s)) {
      return false;
    }
    // What the two compete for: their inliers and the free points near the
    // swapped lines (points near the current ones are inliers already).
    std::vector<int> pool = *inliers_a;
    pool.insert(pool.end(), inliers_b->begin(), inliers_b->end());
    for (const Segment* s : {&sa, &sb}) {
      ForEachNear(*s, [&](int i, double) { pool.push_back(i); });
    }
    std::sort(pool.begin(), pool.end());
    pool.erase(std::unique(pool.begin(), pool.end()), pool.end());
    std::vector<int> owner;
    const double before = PairData(*a, *b, pool, &owner).total();
    PairTerms after = PairData(sa, sb, pool, &owner);
    for (int k = 0; k < c_.refine_iterations; ++k) {
      Segment ra = sa, rb = sb;
      if (!FitLine(pool, owner, 0, &ra) || !FitLine(pool, owner, 1, &rb) ||
          !e_.SpeedAllowed(ra.begin_W, ra.end_W, duration_s) ||
          !e_.SpeedAllowed(rb.begin_W, rb.end_W, duration_s)) {
        break;
      }
      std::vector<int> refit_owner;
      const PairTerms refit = PairData(ra, rb, pool, &refit_owner);
      if (!(refit.total() < after.total())) break;
      sa = ra;
      sb = rb;
      after = refit;
      owner = std::move(refit_owner);
    }
    // Two lines closer than r_out at some time would be one person's points
    // split between two tracklets, which Eq. 5's flat core makes cheap: the
    // swapped pair must stay two people. (Refitting the pair in its own
    // pairing as a third choice cost more than it gave: polyterrasse, 300 s,
    // re-fed, 42 -> 45 and 70 -> 79 ID switches.)
    if (!(after.total() < before) || ClosestApproach(sa, sb) < c_.r_out_m) return false;
    inliers_a->clear();
    inliers_b->clear();
    for (std::size_t k = 0; k < pool.size(); ++k) {
      alive_[pool[k]] = owner[k] < 0;
      if (owner[k] >= 0) (owner[k] == 0 ? *inliers_a : *inliers_b).push_back(pool[k]);
    }
    const double density = e_.DensityTerm(duration_s);
    sa.delta_energy = density + after.data[0];
    sb.delta_energy = density + after.data[1];
    *a = sa;
    *b = sb;
    return true;
  }

  void Unexplained(std::vector<SpaceTimePoint>* out) const {
    for (std::size_t i = 0; i < w_.points.size(); ++i) {
      if (alive_[i]) out->push_back(w_.points[i]);
    }
  }

 private:
  const ControlWindow& w_;
  const SdatEnergy& e_;
  const SdatConfig& c_;
  PointGrid grid_;
  PointGrid last_sweep_grid_;
  std::vector<bool> alive_;
};

}  // namespace

std::vector<Tracklet> ExtractTracklets(const ControlWindow& window, const SdatEnergy& energy,
                                       std::mt19937_64& rng,
                                       std::vector<SpaceTimePoint>* unexplained) {
  if (unexplained != nullptr) unexplained->clear();
  if (window.points.empty()) return {};
  Extractor extractor(window, energy);
  std::vector<Tracklet> found = extractor.Run(rng);
  if (unexplained != nullptr) extractor.Unexplained(unexplained);
  return found;
}

}  // namespace footfall
