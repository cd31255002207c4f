// Flat slab, reduced for the default suite (issue #3, validation 3; label `physics`): the 2D
// free-surface slab of flat_slab.hpp, 64 dx periodic, 16 dx thick, continuity density, jitter seed 5
// (the stored 2D factor 0.761 came from seed 3). σ from the pressure tensor (seed eq. 9) within 3 %
// of the input once calibrated, the tolerance; the uncalibrated figure is printed. Measured
// (session 32, 1024 particles, 4574 steps, 9 s on a shared core): 0.984, uncalibrated 0.749.
#include "flat_slab_check.hpp"

TEST(FlatSlabReduced, TwoDimensionalFreeSurfaceGivesTheInputSurfaceTension) {
  slab::checkSlab("2D, free surfaces, continuity density", slab::runSlab(LiquidSurroundings::Vacuum, 5, 2));
}
