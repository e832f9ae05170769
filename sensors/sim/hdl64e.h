#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/archive.h"
#include "sensors/sim/beam_divergence.h"
#include "sensors/sim/firing.h"
#include "sensors/stream/velodyne_calibration.h"

namespace footfall {

/// A Velodyne HDL-64E S2, the sensor of the SDAT paper (Xiao et al. 2016). Each
/// figure below is from Velodyne's HDL-64E S2 data sheet ("HDL-64E S2 High
/// Definition LiDAR Sensor", 2010) or user's manual ("HDL-64E S2 and S2.1
/// User's Manual and Programming Guide"), as cited per field; "chosen" marks
/// footfall's own choices where neither gives a number.
///
/// Lasers. 64 lasers in an upper block (ids 0-31) and a lower block (32-63),
/// each with its own vertical and rotational correction and its own vertical
/// and horizontal offset from the calibration table (`calibration`; the
/// default is a real S2.1 unit's table, sensors/data/SOURCES.md). Every beam is
/// cast from its own origin (VelodyneCalibration::BeamAt), so beams do not
/// leave from one point, exactly as the manual's conversion back to points
/// assumes.
///
/// Timing (manual, "Packet format" and "Timing"): the sensor sends about 3472
/// data packets per second whatever the spin rate; a packet holds 12 blocks,
/// i.e. 6 columns of one upper and one lower firing. So a column takes
/// 1 / (6 * 3472) s = 48.0 us and the azimuth step follows from the spin rate:
/// 360 deg * rate_hz * 48.0 us = 0.1728 deg at 10 Hz. Within a column the upper
/// and lower block fire together and each block fires its 32 lasers one after
/// another (manual: "each block issuing one laser pulse at a time"); footfall
/// spreads them evenly over the column, 1.5 us apart. Column c (from 0 at
/// phase_s) fires laser i at
///
///     t = phase_s + c * 48.0 us + (i mod 32) * 1.5 us
///
/// at the encoder rotation 360 * frac(rotation_rate_hz * c * 48.0 us) degrees,
/// truncated to the packet's 0.01 degree (the rotation the packet reports; the
/// head's turn of at most 0.17 degree during a column is not modelled). A sweep is
/// one revolution, encoder rotation 0 up to 360 (2083 or 2084 columns at 10 Hz).
///
/// Measurement. Every number the datasheet gives is a field: 1-sigma range
/// noise, the minimum range, the ranges on 10% and 80% reflective targets.
/// footfall turns the two range figures into a detection law: a return comes
/// back when the surface's effective reflectivity rho_eff = reflectivity *
/// cos(incidence) satisfies rho_eff / d^k >= 0.1 / range_at_10pct_m^k, with k
/// chosen so that the same law gives range_at_80pct_m for 0.8 (k = ln 8 /
/// ln(120 / 50) = 2.375 at the defaults), capped at max_range_m. Ranges are
/// quantised to the calibration's distance resolution (2 mm) as the packet
/// carries them. Intensity (chosen: the manual describes the 0..255 scale but
/// not its law): 255 * rho_eff, falling as (intensity_reference_range_m / d)^k
/// beyond intensity_reference_range_m, at least 1 for any return. A share
/// dropout_probability of firings returns nothing whatever they hit (chosen).
///
/// Beam divergence (optional, off by default). With beam_divergence_mrad > 0
/// each firing is cast as beam_subrays sub-rays spread over the beam's cone
/// from the laser's own origin at the firing's own time, and read back as the
/// strongest echo, sub-ray hits within range_resolution_m of each other merged
/// into one at their energy-weighted mean range: the mixed returns a real
/// sensor gives on an edge (BeamDivergence). Velodyne's S2 data sheet and
/// manual give no divergence figure that footfall could find; models of the
/// HDL-64E elsewhere use 0.7 mrad (HELIOS++, data/scanners_tls.xml,
/// beamDivergence_rad) or a spot of 3.3 x 0.7 mrad (MAVS,
/// src/sensors/lidar/hdl64e.cpp), so the key has no data-sheet default. The
/// S2 reports one return per laser and firing (the packet has one distance;
/// dual returns came with the S3, as ros-drivers/velodyne issue 198 reads its
/// manual), hence
/// the strongest echo. Noise, dropouts, quantisation, the detection law and
/// intensity then apply to that echo as to a single ray's hit.
struct Hdl64eConfig {
  /// Spin rate of the head (manual: 5 to 20 Hz, set through the serial command
  /// interface; default 10 Hz, 600 rpm). @pre in [5, 20]
  double rotation_rate_hz{10.0};
  /// The calibration table: `default` (the shipped S2.1 table, built in), or a
  /// Velodyne db.xml (.xml) or ROS-style YAML (.yaml, .yml) file, resolved
  /// against the scenario's folder.
  std::string calibration{"default"};
  /// Range accuracy (data sheet: "< 2 cm", read as 1-sigma). @pre >= 0
  double range_noise_sigma_m{0.02};
  /// Closest return (manual: returns closer than about 0.9 m are not reported
  /// reliably). @pre >= 0
  double min_range_m{0.9};
  /// Data sheet: "50 m for pavement" (about 10% reflectivity). @pre > 0
  double range_at_10pct_m{50.0};
  /// Data sheet: "120 m for cars and foliage" (about 80%). @pre > range_at_10pct_m
  double range_at_80pct_m{120.0};
  /// No return beyond this, whatever the target (data sheet: 120 m). @pre > min_range_m
  double max_range_m{120.0};
  double dropout_probability{0.001};         ///< Chosen. @pre in [0, 1]
  double intensity_reference_range_m{10.0};  ///< Chosen. @pre > 0
  /// Time of column 0; offsets unsynchronised sensors. @pre >= 0
  double phase_s{0.0};
  /// Full-angle divergence of each beam (1/e^2 diameter per metre of range);
  /// 0 casts one ray per firing. Chosen (see above). @pre in [0, 20]
  double beam_divergence_mrad{0.0};
  /// Sub-rays a divergent beam is cast as: the centre and 1 to 4 hexagonal
  /// rings (BeamDivergence). 7 is the centre and one ring. @pre 7, 19, 37 or 61
  int beam_subrays{7};
  /// Surfaces closer than this along a divergent beam give one merged echo:
  /// half the pulse length, c * 5 ns / 2 = 0.75 m for a 5 ns pulse (chosen:
  /// the pulse BlenSor's HDL-64E S2 model uses, not found in Velodyne's data
  /// sheet; HELIOS++ uses 10 ns). @pre > 0
  double range_resolution_m{0.75};

  void Serialize(Archive& a);
};

/// The HDL-64E's firing schedule and measurement model; immutable, thread-safe.
class Hdl64eModel {
 public:
  /// Packets per second and columns per packet (manual, see Hdl64eConfig).
  static constexpr double kPacketsPerSecond = 3472.0;
  static constexpr int kColumnsPerPacket = 6;
  static constexpr int kLasersPerBlock = 32;
  /// The encoder's steps in a turn: the packet carries rotation in 0.01 deg.
  static constexpr int kRotationSteps = 36000;

  /// @pre calibration.num_lasers() == 64
  Hdl64eModel(const Hdl64eConfig& config, VelodyneCalibration calibration);

  const Hdl64eConfig& config() const { return config_; }
  const VelodyneCalibration& calibration() const { return calibration_; }
  double column_period_s() const { return 1.0 / (kPacketsPerSecond * kColumnsPerPacket); }
  int num_lasers() const { return calibration_.num_lasers(); }

  double ColumnTime(std::int64_t column) const;
  /// Encoder rotation of a column, degrees in [0, 360), multiple of 0.01;
  /// and as the encoder's step, 0 .. kRotationSteps - 1 (degrees x 100).
  double ColumnRotationDeg(std::int64_t column) const;
  int ColumnRotationStep(std::int64_t column) const;
  /// The revolution (sweep) a column belongs to.
  std::int64_t SweepOfColumn(std::int64_t column) const;

  /// Every firing with t_s in [t_begin_s, t_end_s), in firing order; firing
  /// index g = column * 64 + laser.
  void FiringsIn(double t_begin_s, double t_end_s, std::vector<Firing>* out) const;
  /// The directions a firing can take in the sensor frame (Firing::direction):
  /// each laser at each encoder step, step * 64 + laser (a column's together).
  std::size_t num_directions() const {
    return static_cast<std::size_t>(num_lasers()) * kRotationSteps;
  }
  /// The sensor's reading of a beam's true hit; as LdaModel::Measure.
  LaserReturn Measure(const Firing& firing, const TrueHit& hit, FiringRng rng) const;
  /// The sub-ray pattern of a divergent beam; nullptr when beam_divergence_mrad
  /// is 0 (one ray per firing). Measure takes its Combine as the hit.
  const BeamDivergence* divergence() const { return divergence_ ? &*divergence_ : nullptr; }

 private:
  Hdl64eConfig config_;
  VelodyneCalibration calibration_;
  double exponent_;  // k of the detection law
  double range_at_10pct_k_;   // R10^k
  double reference_range_k_;  // intensity_reference_range^k
  // Each laser's beam at encoder rotation 0: the head turns it rigidly about z
  // (VelodyneCalibration::BeamAt), so a column needs one sine and cosine.
  std::vector<Eigen::Vector3d> origin0_S_;
  std::vector<Eigen::Vector3d> direction0_S_;
  std::optional<BeamDivergence> divergence_;
};

/// The calibration an Hdl64eConfig names (the built-in table for `default`).
/// @throws InputError when the file cannot be read or has not 64 lasers.
VelodyneCalibration LoadHdl64eCalibration(const Hdl64eConfig& config);

}  // namespace footfall
