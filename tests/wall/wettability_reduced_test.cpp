// Wettability on a part (issue #4), default suite: a 120° and a 60° drop on the two surfaces of
// meshes/plate_two_surfaces.stl at R0/dx = 8 with issue #3's reduced tolerances (10°, base radius
// 10 %). Measured: 114.6° and 57.2°, a/R0 −2.3 % and −7.8 % of the equilibrium caps.
#include "part_wettability.hpp"

namespace {
using namespace part_wettability;

TEST(PartWettabilityReduced, DropsOnATwoSurfacePlateTakeEachSurfaceAngle) { checkTwoSurfaceDrops(8, 10, 0.10); }

}  // namespace
