// Wettability on a part, default suite: a liquid ridge on a horizontal tube (R0/dx = 8)
// meets it at the surface's angle within the required 5°, for a 60° and a 120° surface. Measured:
// 59.9° and 121.8°.
#include "part_wettability.hpp"

namespace {
using namespace part_wettability;

TEST(PartWettabilityReduced, RidgeOnATubeMeetsItAt60Degrees) { checkRidge(60, 8, 0.03, 5); }
TEST(PartWettabilityReduced, RidgeOnATubeMeetsItAt120Degrees) { checkRidge(120, 8, 0.03, 5); }

}  // namespace
