// Flat slab, reduced for the default suite (validation 3; label `physics`): the 2D
// free-surface slab of flat_slab.hpp, 64 dx periodic, 16 dx thick, continuity density, jitter seed 5
// (the stored 2D factor 0.761 came from seed 3). σ from the pressure tensor (seed eq. 9) within 3 %
// of the input once calibrated, the required tolerance; the uncalibrated figure is printed. Measured
// (1024 particles, 4574 steps, 9 s on a shared core): 0.984, uncalibrated 0.749.
#include "flat_slab_check.hpp"

TEST(FlatSlabReduced, TwoDimensionalFreeSurfaceGivesTheInputSurfaceTension) {
  slab::checkSlab("2D, free surfaces, continuity density", slab::runSlab(LiquidSurroundings::Vacuum, 5, 2));
}

// Where PF-SPH's surface tension comes from: an attraction shaped exactly like the kernel's gradient
// over the kernel's support (the matched attraction of shear_creep_test.cpp, which leaves the bulk a
// liquid) acts as a uniform negative pressure through the same operator as the liquid's pressure, and
// a uniform pressure pulls on no surface. The slab's tension is then zero with either density model:
// the tension needs a pair law that differs from the kernel, and so does the packing's yield.
TEST(FlatSlabReduced, AttractionMirroringTheKernelCarriesNoTension) {
  for (const auto density : {DensityUpdate::Summation, DensityUpdate::Continuity}) {
    const auto r = slab::runSlab(LiquidSurroundings::Vacuum, 5, 2, false, 1000, 2.8, density, 0.008, PairForceProfile::Attractive);
    EXPECT_LT(std::abs(r.ratio), 0.01) << (density == DensityUpdate::Summation ? "summation" : "continuity") << ": sigma_eff/sigma "
                                       << r.ratio;
  }
}
