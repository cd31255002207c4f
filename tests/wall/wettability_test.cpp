// Wettability on parts (issue #4), label `validation`: the two-surface plate at R0/dx = 8 (issue #3's
// reduced tolerances, 10° and 10 %) and 16 (its full ones, 5° and 5 %), and the ridges at R0/dx = 16
// (the 5°). The ridges at R0/dx = 8 run in the default suite (wettability_reduced_test.cpp).
#include "part_wettability.hpp"

namespace {
using namespace part_wettability;

TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngleReduced) { checkTwoSurfaceDrops(8, 10, 0.10); }
TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngle) { checkTwoSurfaceDrops(16, 5, 0.05); }

TEST(PartWettability, RidgeOnATubeMeetsItAt60Degrees) { checkRidge(60, 16, 0.03, 5); }
TEST(PartWettability, RidgeOnATubeMeetsItAt120Degrees) { checkRidge(120, 16, 0.03, 5); }

}  // namespace
