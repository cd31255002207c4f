// Wettability on parts, label `validation`: the two-surface plate at R0/dx = 8 (the target's
// reduced tolerances, 10° and 10 %) and 16 (its full ones, 5° and 5 %), and the ridges at R0/dx = 16
// (the required 5°). The ridges at R0/dx = 8 run in the default suite (wettability_reduced_test.cpp).
#include "part_wettability.hpp"

namespace {
using namespace part_wettability;

// At R0/dx = 16 the drops and ridges run with H_pf = R0/2 = 8 dx (h 1.4 dx), the ratio of H_pf to the
// drop's size that R0/dx = 8 has with the default 4 dx, as the full-resolution contact angles of
// sessile_drop_test.cpp do: the packing's yield, whose hold scales with R0/H_pf, otherwise holds the
// ridges at 69.1° and 130.6° (misses; 59.9° and 121.8° at R0/dx = 8; docs/ARCHITECTURE.md, "A wide
// cutoff with the default kernel"). Measured at 8 dx (one core, no guard bounces): the 60° ridge
// 57.8°, contact 43.8° from the top against 44.2° (2,996 s); the 120° ridge 123.5°, contact 18.1°
// against 19.9° (2,538 s); the plate 118.9° (base +3.9 %) and 56.3° (+2.2 %) (3,868 s on a shared
// core), where 4 dx read 122.6° and 63.7°. All four tests pass under ctest (the
// 60° ridge in 3,036 s on one core).
constexpr Supports kHalfRadiusCutoff{8, 1.4};

TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngleReduced) { checkTwoSurfaceDrops(8, 10, 0.10); }
TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngle) { checkTwoSurfaceDrops(16, 5, 0.05, kHalfRadiusCutoff); }
TEST(PartWettability, RidgeOnATubeMeetsItAt60Degrees) { checkRidge(60, 16, 0.03, 5, kHalfRadiusCutoff); }
TEST(PartWettability, RidgeOnATubeMeetsItAt120Degrees) { checkRidge(120, 16, 0.03, 5, kHalfRadiusCutoff); }

}  // namespace
