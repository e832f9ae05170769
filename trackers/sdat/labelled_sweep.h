#pragma once

#include <vector>

#include "sensors/stream/laser_return.h"

namespace footfall {

/// A sweep with a moving-point detector's verdict on each of its returns:
/// moving[i] belongs to sweep.returns[i] and is false for a firing without a
/// return and for a return the detector did not consider (beyond its range).
struct LabelledSweep {
  LaserSweep sweep;
  std::vector<bool> moving;
};

/// The exact label the detectors are scored against: a return is "moving" when
/// it hit a person or a vehicle. The paper's ground truth (Sec. 4.1, Table 1)
/// is points "on moving objects", pedestrians among them; a person standing
/// still is counted moving too, because the exact label knows the object, not
/// its motion (docs/sdat.md says what that costs the Nearest-point recall).
inline bool IsMovingTruth(const HitLabel& label) {
  return label.kind == HitKind::kPerson || label.kind == HitKind::kVehicle;
}

}  // namespace footfall
