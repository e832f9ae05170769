#pragma once

#include <Eigen/Core>

#include "sim/sliding_vector.h"

namespace footfall {

/// The smooth 2D path of one agent, built from positions sampled at discrete times
/// (SUMO steps) and asked for position and velocity at any time in between.
///
/// Model: a C1 piecewise-cubic Hermite curve through the samples. The tangent at an
/// interior sample i is the derivative at t_i of the parabola through samples i-1,
/// i, i+1 (Bessel's tangent, de Boor, "A Practical Guide to Splines", ch. IV):
///
///   m_i = (h_i d_{i-1} + h_{i-1} d_i) / (h_{i-1} + h_i),
///   h_i = t_{i+1} - t_i,  d_i = (p_{i+1} - p_i) / h_i,
///
/// so the curve reproduces any quadratic path exactly, whatever the sample spacing.
/// The first sample takes the forward difference d_0; after End() the last takes
/// the backward difference. Position and velocity are continuous everywhere
/// (acceleration jumps at samples), and the curve passes through every sample.
///
/// Query range. A segment [t_i, t_{i+1}] is final once both its tangents are,
/// and m_{i+1} needs sample i+2. So with samples t_0 < ... < t_{n-1}:
///   - valid_until_s() = t_{n-2} while more samples may come (n >= 2), so the
///     curve lags the newest sample by one sample interval;
///   - valid_until_s() = t_{n-1} after End();
///   - valid_until_s() < begin_s() while nothing is final (n < 2, not ended).
/// PositionAt and VelocityAt accept t in [begin_s(), valid_until_s()], and the
/// answer for such a t never changes when samples are appended later. begin_s()
/// is t_0 until ForgetBefore moves it forward.
///
///   Trajectory path;
///   for (int k = 0; k < 30; ++k) path.Append(0.1 * k, {1.3 * 0.1 * k, 0.0});
///   Eigen::Vector2d p = path.PositionAt(2.55);  // valid_until_s() is 2.8
///
/// Not thread-safe for writing; the const queries may run concurrently.
class Trajectory {
 public:
  /// Adds the position at `t_s`.
  /// @pre not ended(); t_s and p_W finite; t_s greater than every earlier t_s.
  void Append(double t_s, const Eigen::Vector2d& p_W);

  /// Declares that no sample follows (the agent left the simulation): the path
  /// becomes final up to the last sample. @pre at least one sample.
  void End();
  bool ended() const { return ended_; }

  /// Earliest time that can be queried (the first kept sample).
  /// @pre at least one sample was appended.
  double begin_s() const;
  /// Latest time whose answer can no longer change (see the class comment).
  /// Minus infinity while there are no samples.
  double valid_until_s() const;
  /// Time of the newest sample. @pre at least one sample.
  double last_sample_s() const;

  /// @pre begin_s() <= t_s <= valid_until_s().
  Eigen::Vector2d PositionAt(double t_s) const;
  /// Time derivative of PositionAt, m/s. @pre as PositionAt.
  Eigen::Vector2d VelocityAt(double t_s) const;

  /// Drops the samples that no query at t >= t_s needs (all before the segment
  /// that contains t_s), so a long run keeps a handful of samples per agent.
  /// Answers for t >= t_s are unchanged, bit for bit. Times before the first
  /// sample, or beyond the newest, drop what they can and nothing more.
  void ForgetBefore(double t_s);

  /// Samples currently kept.
  int num_samples() const { return static_cast<int>(samples_.size()); }

 private:
  struct Sample {
    double t_s;
    Eigen::Vector2d p_W;
    Eigen::Vector2d m_W;  // tangent; final once `tangent_final`
    bool tangent_final;
  };
  // Index of the segment [t_i, t_{i+1}] holding t (the last one for t at its end).
  std::size_t SegmentOf(double t_s) const;

  SlidingVector<Sample> samples_;
  bool ended_{false};
};

}  // namespace footfall
