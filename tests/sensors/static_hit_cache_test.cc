#include "sensors/sim/static_hit_cache.h"

#include <gtest/gtest.h>

namespace footfall {
namespace {

TEST(StaticHitCacheTest, ADirectionIsFoundOnlyOnceStoredAndClaimedOnce) {
  StaticHitCache cache(2304000);  // an HDL-64E's 64 lasers x 36000 encoder steps
  EXPECT_EQ(cache.size(), 2304000u);
  EXPECT_EQ(cache.Find(17), nullptr);
  EXPECT_TRUE(cache.Claim(17));
  EXPECT_FALSE(cache.Claim(17));  // another caller casts for itself
  EXPECT_EQ(cache.Find(17), nullptr);
  cache.Store(17, {.distance_m = 4.5f, .geometry = 3, .cos_incidence = 0.25});
  const StaticFirstHit* hit = cache.Find(17);
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit->distance_m, 4.5f);
  EXPECT_EQ(hit->geometry, 3u);
  EXPECT_EQ(hit->cos_incidence, 0.25);
  EXPECT_FALSE(cache.Claim(17));
  EXPECT_EQ(cache.Find(16), nullptr);
  EXPECT_EQ(cache.Find(18), nullptr);
}

}  // namespace
}  // namespace footfall
