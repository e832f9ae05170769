#include "sensors/sim/static_hit_cache.h"

#include "base/check.h"

namespace footfall {

// The hits are left uninitialised (make_unique_for_overwrite): an HDL-64E's
// 64 lasers x 36000 encoder steps take 37 MB, of which a 10 Hz sensor fills
// 6.4 MB; pages never written are never touched.
StaticHitCache::StaticHitCache(std::size_t num_directions)
    : size_(num_directions),
      state_(std::make_unique<std::atomic<std::uint8_t>[]>(num_directions)),
      hits_(std::make_unique_for_overwrite<StaticFirstHit[]>(num_directions)) {}

const StaticFirstHit* StaticHitCache::Find(std::size_t direction) const {
  FOOTFALL_CHECK(direction < size_);
  return state_[direction].load(std::memory_order_acquire) == kStored ? &hits_[direction]
                                                                      : nullptr;
}

bool StaticHitCache::Claim(std::size_t direction) {
  FOOTFALL_CHECK(direction < size_);
  std::uint8_t empty = kEmpty;
  return state_[direction].compare_exchange_strong(empty, kClaimed, std::memory_order_relaxed);
}

void StaticHitCache::Store(std::size_t direction, const StaticFirstHit& hit) {
  FOOTFALL_CHECK(direction < size_ && state_[direction].load() == kClaimed);
  hits_[direction] = hit;
  state_[direction].store(kStored, std::memory_order_release);
}

}  // namespace footfall
