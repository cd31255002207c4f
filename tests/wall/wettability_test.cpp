// Wettability on parts (issue #4), label `validation`: the reduced ridges and the full-resolution
// runs (R0/dx = 16, issue #3's full tolerances: 5° and 5 % for the drops; the 5° for the
// ridges). The reduced plate runs in the default suite (wettability_reduced_test.cpp).
#include "part_wettability.hpp"

namespace {
using namespace part_wettability;

TEST(PartWettability, DropsOnATwoSurfacePlateTakeEachSurfaceAngle) { checkTwoSurfaceDrops(16, 5, 0.05); }

TEST(PartWettability, RidgeOnATubeMeetsItAt60DegreesReduced) { checkRidge(60, 8, 0.03, 5); }
TEST(PartWettability, RidgeOnATubeMeetsItAt120DegreesReduced) { checkRidge(120, 8, 0.03, 5); }
TEST(PartWettability, RidgeOnATubeMeetsItAt60Degrees) { checkRidge(60, 16, 0.03, 5); }
TEST(PartWettability, RidgeOnATubeMeetsItAt120Degrees) { checkRidge(120, 16, 0.03, 5); }

}  // namespace
