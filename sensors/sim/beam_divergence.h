#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sensors/sim/firing.h"
#include "sensors/sim/laser_scene.h"

namespace footfall {

/// A divergent laser beam cast as several sub-rays and read back as one
/// single-return echo (Hdl64eConfig::beam_divergence_mrad; the model of the
/// mixed returns a real sensor gives on an edge: a point between a box's edge
/// and the wall behind it).
///
/// Profile. A Gaussian beam whose 1/e^2 intensity radius grows by w = half the
/// full-angle divergence per metre of range. The sub-rays sample its
/// cross-section on a hexagonal lattice: the centre and K rings of 6k sub-rays
/// (k = 1..K, 1 + 3K(K + 1) sub-rays: 7, 19, 37 or 61), lattice spacing w / K,
/// so the outermost ring's corners lie on the 1/e^2 radius. Each lattice point
/// stands for an equal area of the footprint (a hexagonal cell), so its share
/// of the beam's energy is the profile there, exp(-2 r^2 / w^2), normalised:
/// a quadrature of the Gaussian. A hexagonal lattice rather than a square
/// grid or a spiral because its cells are equal and it has six-fold symmetry:
/// a vertical and a horizontal edge are sampled alike (within the hexagon's
/// sqrt(3)/2), and 7 sub-rays already give the centre and a full ring. The
/// ring's corners lie on the horizontal (the "horizontal" side is taken
/// perpendicular to the beam and to the world's z).
///
/// Echoes. Each sub-ray j that hits returns energy e_j = weight_j * rho_j /
/// d_j^k, rho_j = reflectivity x cos(incidence) (the HDL-64E's detection law,
/// Hdl64eModel). The hits, by range, fall into echoes: an echo starts at the
/// nearest hit not yet taken and takes every hit within `range_resolution_m`
/// of it (a receiver cannot tell apart surfaces closer than half a pulse
/// length along the beam); an echo's energy is the sum of its e_j and its range
/// their energy-weighted mean. The sensor reports the strongest echo (a
/// single-return sensor), labelled with the label that carries most of that
/// echo's energy.
///
/// Immutable, thread-safe; every result depends only on its inputs (and the
/// sub-ray's own foliage stream), so outputs are the same whatever the thread.
class BeamDivergence {
 public:
  static constexpr int kMaxSubrays = 61;
  using Directions = std::array<Eigen::Vector3d, kMaxSubrays>;

  /// Whether n is a sub-ray count of the pattern (7, 19, 37, 61).
  static bool IsSubrayCount(int n);

  /// @param divergence_rad full angle. @param exponent k of the detection law.
  /// @pre divergence_rad > 0, IsSubrayCount(subrays), range_resolution_m > 0.
  BeamDivergence(double divergence_rad, int subrays, double range_resolution_m, double exponent);

  int num_subrays() const { return static_cast<int>(weights_.size()); }
  /// Share of the beam's energy of sub-ray j (they sum to 1); 0 is the centre.
  double weight(int j) const { return weights_[static_cast<std::size_t>(j)]; }
  /// Angular offset of sub-ray j from the beam's axis, radians, along the
  /// horizontal side and the side above the axis.
  const Eigen::Vector2d& offset_rad(int j) const { return offsets_[static_cast<std::size_t>(j)]; }

  /// The unit directions of the sub-rays of a beam along unit `direction_W`;
  /// (*out)[0] is `direction_W`.
  void SubrayDirections(const Eigen::Vector3d& direction_W, Directions* out) const;

  /// Casts every sub-ray of `beam` (its origin, time and reach; each its own
  /// direction) into `hits` (num_subrays() of them). Sub-ray j draws its
  /// foliage decisions from FiringRng(subray_foliage_key, beam.index *
  /// num_subrays() + j), a stream of its own: not the beam's (which uses
  /// beam.foliage_key) nor another sub-ray's.
  void CastSubrays(const LaserScene& scene, const SceneRay& beam, std::uint64_t subray_foliage_key,
                   std::span<TrueHit> hits) const;

  /// The echo the sensor reports from its sub-rays' hits, as the TrueHit of an
  /// equivalent single ray: the echo's range, its label, cos_incidence 1 and
  /// the reflectivity rho with rho / d^k = the echo's energy (clamped to 1), so
  /// that the model's detection law and intensity apply to it unchanged. No
  /// hit (label nothing) if no sub-ray hit.
  TrueHit Combine(std::span<const TrueHit> hits) const;

 private:
  std::vector<double> weights_;
  std::vector<Eigen::Vector2d> offsets_;
  double range_resolution_m_;
  double exponent_;
};

}  // namespace footfall
