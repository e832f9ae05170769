#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>

#include "trackers/cui/cui_laser_config.h"
#include "trackers/cui/foot_candidates.h"
#include "trackers/cui/step_candidates.h"

namespace footfall {

/// A seed of a new trajectory: a chain of step candidates, one in each of the
/// last `seed_frames` frames, that meets the paper's two conditions.
struct Seed {
  std::vector<double> t_s;             ///< Frame times, oldest first.
  std::vector<Eigen::Vector2d> mid_W;  ///< Each step candidate's feet midpoint.
  Eigen::Vector2d feet_W[2];           ///< The newest step candidate's two feet.
  int swing{0};  ///< Which of feet_W moved in the last frame (the other stood).
  /// Sum of motion-vector changes and stance offsets plus the mean step width, metres.
  double cost{0.0};
};

/// Finds seeds of new trajectories (Cui et al. 2005, Sec. III): "A seed
/// trajectory is then extracted along a certain number (N>3) of previous
/// frames, which satisfies the following two conditions. First, two step
/// candidates in successive frames overlap at the position of at least
/// one-foot candidate. Secondly, the motion vector decided by the other pair of
/// non-overlapping foot candidates changes smoothly along the frame sequence."
///
/// Condition 1, as implemented: step candidates {a, b} in frame i and {a', b'}
/// in frame i + 1 overlap when, for one of the two ways of pairing their feet,
/// the closer pair (the stance foot) lies within `seed_overlap_m`; the other
/// pair (the swing foot) gives the motion vector m_i = b' - b. Condition 2:
/// |m_{i+1} - m_i| <= seed_max_motion_change_mps * frame period for every two
/// successive motion vectors. Footfall adds one condition the paper leaves
/// implicit (moving people are what it tracks): the midpoint of the feet moves
/// between seed_min_speed_mps and seed_max_speed_mps on average over the chain.
///
/// Of all chains ending in a step candidate of the newest frame, the one of
/// least cost (sum of stance offsets and motion-vector changes) is kept; then
/// seeds are accepted greedily by increasing cost plus mean step width (a
/// footfall choice: of two smooth chains, a person's own feet are usually the
/// closer pair, where a neighbour's foot also forms a step candidate),
/// skipping any that reuses a foot candidate of an accepted seed (in any frame)
/// or whose newest midpoint lies within `foot_gate_m` of a live trajectory or
/// of an accepted seed. Accepted seeds' foot candidates leave the history.
///
/// Memory: the last `seed_frames` frames of unassociated foot candidates.
class SeedFinder {
 public:
  explicit SeedFinder(const CuiLaserConfig& config);

  /// Appends the frame at `t_s` (the frame after the previous call's) with its
  /// foot candidates that no trajectory took, and returns the seeds that end in
  /// it, sorted by increasing cost. `live_mid_W`: positions of the live
  /// trajectories at t_s.
  std::vector<Seed> AddFrame(double t_s, std::vector<FootCandidate> free_feet,
                             const std::vector<Eigen::Vector2d>& live_mid_W);

 private:
  struct Frame {
    double t_s{0.0};
    std::vector<FootCandidate> feet;
    std::vector<char> taken;  ///< per foot: used by an accepted seed
    std::vector<StepCandidate> steps;
  };
  struct Chain {
    std::vector<int> steps;            ///< per history frame, oldest first
    std::vector<int> stance_in_newer;  ///< per transition: which foot of the newer step stood
    double cost{0.0};
  };
  void Search(int frame, int step, const Eigen::Vector2d* newer_motion, Chain* partial,
              Chain* best) const;

  CuiLaserConfig config_;
  std::deque<Frame> history_;
};

}  // namespace footfall
