#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "sensors/sim/laser_scene.h"

namespace footfall {

/// The first static hits of a sensor that does not move, by the direction of
/// its ray: it fires the same directions again and again (an LD-A its beams
/// every scan; an HDL-64E each laser at the 0.01 degree steps of its encoder,
/// 6250 of them at 10 Hz), and the static scene never changes, so each
/// direction's first static surface (LaserScene::CastStaticFirst) is cast once
/// and kept. What a ray does there (a foliage draw, a person in front) is still
/// decided ray by ray. A lane's answer does not depend on its packet, so a
/// kept hit is the one the ray would have been given: outputs do not change.
///
/// Threads: any number may Find, Claim and Store at once. A direction is
/// filled by the one caller whose Claim succeeded; others that miss it cast
/// the ray themselves without keeping it.
class StaticHitCache {
 public:
  /// @param num_directions the directions' ids are 0 .. num_directions - 1.
  /// Memory is reserved for all of them and touched for those filled only.
  explicit StaticHitCache(std::size_t num_directions);

  std::size_t size() const { return size_; }
  /// The direction's first hit if it has been stored, else nullptr.
  /// @pre direction < size().
  const StaticFirstHit* Find(std::size_t direction) const;
  /// True if the caller is the first to claim `direction` and is to Store it.
  bool Claim(std::size_t direction);
  /// @pre this caller's Claim(direction) returned true.
  void Store(std::size_t direction, const StaticFirstHit& hit);

 private:
  enum State : std::uint8_t { kEmpty, kClaimed, kStored };
  std::size_t size_;
  std::unique_ptr<std::atomic<std::uint8_t>[]> state_;
  std::unique_ptr<StaticFirstHit[]> hits_;
};

}  // namespace footfall
