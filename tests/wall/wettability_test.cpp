// Wettability on parts (issue #4), label `validation`: the two-surface plate at R0/dx = 8 (issue #3's
// reduced tolerances, 10° and 10 %) and 16 (its full ones, 5° and 5 %), and the ridges at R0/dx = 16
// (the 5°). The ridges at R0/dx = 8 run in the default suite (wettability_reduced_test.cpp).
#include "part_wettability.hpp"

namespace {
using namespace part_wettability;

TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngleReduced) { checkTwoSurfaceDrops(8, 10, 0.10); }
TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngle) { checkTwoSurfaceDrops(16, 5, 0.05); }

// The ridges at R0/dx = 16 run with H_pf = R0/2 = 8 dx, the ratio of H_pf to the ridge's size that
// R0/dx = 8 has with the default 4 dx (59.9° and 121.8° there). With 4 dx at R0/dx = 16 the packing's
// yield holds them at 69.1° and 130.6°, misses (docs/ARCHITECTURE.md, "A wide cutoff with the default kernel").
// Measured at 8 dx (one core, no guard bounces): 60° reads 57.8°, contact 43.8° from the top against
// 44.2° (2,996 s); 120° reads 123.5°, contact 18.1° against 19.9° (2,538 s).
constexpr Supports kHalfRadiusCutoff{8, 1.4};
TEST(PartWettability, RidgeOnATubeMeetsItAt60Degrees) { checkRidge(60, 16, 0.03, 5, kHalfRadiusCutoff); }
TEST(PartWettability, RidgeOnATubeMeetsItAt120Degrees) { checkRidge(120, 16, 0.03, 5, kHalfRadiusCutoff); }

}  // namespace
