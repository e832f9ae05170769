#include "sensors/sim/beam_divergence.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/check.h"

namespace footfall {

bool BeamDivergence::IsSubrayCount(int n) {
  for (int rings = 1; 1 + 3 * rings * (rings + 1) <= kMaxSubrays; ++rings) {
    if (n == 1 + 3 * rings * (rings + 1)) return true;
  }
  return false;
}

BeamDivergence::BeamDivergence(double divergence_rad, int subrays, double range_resolution_m,
                               double exponent)
    : range_resolution_m_(range_resolution_m), exponent_(exponent) {
  FOOTFALL_CHECK(divergence_rad > 0.0 && IsSubrayCount(subrays) && range_resolution_m > 0.0);
  const double w = 0.5 * divergence_rad;  // 1/e^2 radius per metre
  int rings = 1;
  while (1 + 3 * rings * (rings + 1) != subrays) ++rings;
  const double spacing = w / rings;
  offsets_.emplace_back(0.0, 0.0);
  for (int k = 1; k <= rings; ++k) {
    // Ring k: the hexagon of corners k * spacing at 0, 60, ... degrees, with
    // k - 1 lattice points between neighbouring corners.
    for (int side = 0; side < 6; ++side) {
      const double a0 = side * std::numbers::pi / 3.0, a1 = (side + 1) * std::numbers::pi / 3.0;
      const Eigen::Vector2d c0 = k * spacing * Eigen::Vector2d(std::cos(a0), std::sin(a0));
      const Eigen::Vector2d c1 = k * spacing * Eigen::Vector2d(std::cos(a1), std::sin(a1));
      for (int i = 0; i < k; ++i) {
        offsets_.push_back(c0 + (c1 - c0) * (static_cast<double>(i) / k));
      }
    }
  }
  double sum = 0.0;
  for (const Eigen::Vector2d& o : offsets_) {
    weights_.push_back(std::exp(-2.0 * o.squaredNorm() / (w * w)));
    sum += weights_.back();
  }
  for (double& weight : weights_) weight /= sum;
}

void BeamDivergence::SubrayDirections(const Eigen::Vector3d& direction_W, Directions* out) const {
  // The horizontal side of the beam; for a beam straight up or down, x.
  Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(direction_W);
  side = side.norm() > 1e-9 ? side.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up = direction_W.cross(side);
  (*out)[0] = direction_W;
  for (int j = 1; j < num_subrays(); ++j) {
    const Eigen::Vector2d& o = offsets_[static_cast<std::size_t>(j)];
    // The angle off the axis is atan |o| = |o| (1 - |o|^2 / 3): within 3.3e-5
    // of |o| at the widest divergence (a 10 mrad half-angle).
    (*out)[static_cast<std::size_t>(j)] = (direction_W + o.x() * side + o.y() * up).normalized();
  }
}

void BeamDivergence::CastSubrays(const LaserScene& scene, const SceneRay& beam,
                                 std::uint64_t subray_foliage_key, std::span<TrueHit> hits) const {
  FOOTFALL_CHECK(hits.size() == weights_.size());
  Directions directions;
  SubrayDirections(beam.direction_W, &directions);
  std::array<SceneRay, kMaxSubrays> rays;
  const auto n = static_cast<std::size_t>(num_subrays());
  for (std::size_t j = 0; j < n; ++j) {
    rays[j] = beam;
    rays[j].foliage_key = subray_foliage_key;
    rays[j].direction_W = directions[j];
    rays[j].index = beam.index * n + j;
  }
  // A beam's sub-rays are as coherent as rays get.
  for (std::size_t first = 0; first < n; first += LaserScene::kPacket) {
    const std::size_t count = std::min<std::size_t>(LaserScene::kPacket, n - first);
    scene.CastPacket(std::span(rays).subspan(first, count), hits.subspan(first, count));
  }
}

TrueHit BeamDivergence::Combine(std::span<const TrueHit> hits) const {
  FOOTFALL_CHECK(hits.size() == weights_.size());
  struct Part {
    double distance_m;
    double energy;
    const HitLabel* label;
  };
  std::array<Part, kMaxSubrays> parts;
  std::size_t n = 0;
  for (std::size_t j = 0; j < hits.size(); ++j) {
    const TrueHit& h = hits[j];
    if (!h.hit) continue;
    const double rho = std::clamp(h.reflectivity * h.cos_incidence, 0.0, 1.0);
    parts[n++] = {h.distance_m, weights_[j] * rho / std::pow(h.distance_m, exponent_), &h.label};
  }
  TrueHit echo;
  if (n == 0) return echo;
  // By range; equal ranges keep sub-ray order, so the result is unique.
  std::stable_sort(parts.begin(), parts.begin() + n,
                   [](const Part& a, const Part& b) { return a.distance_m < b.distance_m; });
  double best_energy = -1.0;
  for (std::size_t begin = 0, end = 0; begin < n; begin = end) {
    double energy = 0.0, moment = 0.0;
    for (end = begin;
         end < n && parts[end].distance_m - parts[begin].distance_m <= range_resolution_m_; ++end) {
      energy += parts[end].energy;
      moment += parts[end].energy * parts[end].distance_m;
    }
    if (energy <= best_energy) continue;  // ties: the nearer echo
    best_energy = energy;
    echo.distance_m = energy > 0.0 ? moment / energy : parts[begin].distance_m;
    // The label with the most energy in the echo (ties: the nearest).
    double label_energy = -1.0;
    for (std::size_t i = begin; i < end; ++i) {
      double sum = 0.0;
      for (std::size_t m = begin; m < end; ++m) {
        if (*parts[m].label == *parts[i].label) sum += parts[m].energy;
      }
      if (sum > label_energy) {
        label_energy = sum;
        echo.label = *parts[i].label;
      }
    }
  }
  echo.hit = true;
  echo.cos_incidence = 1.0;
  echo.reflectivity = std::min(1.0, best_energy * std::pow(echo.distance_m, exponent_));
  return echo;
}

}  // namespace footfall
