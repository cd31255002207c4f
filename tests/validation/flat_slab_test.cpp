// Flat liquid slab (validation 3): σ from the pressure tensor. Label `validation`.
//
// A water slab 16 dx thick, periodic over 16 × 16 dx, PF-SPH with H_pf = 4 dx, Wendland C2 at
// h = 1.4 dx, c0 = 20 m/s, μ = 1e-3 Pa s, lattice start jittered by 0.1 dx (a disordered liquid, not a
// crystal), velocities damped (τ = 0.2 ms) to 4 ms, then free to 8 ms. σ is the Kirkwood–Buff integral
// of seed eq. (9) over the box, [W_zz − (W_xx + W_yy)/2] / (2A), with every pair force (SPH pressure and
// pairwise) and the kinetic term, averaged over the free half.
//   - Free surfaces (no gas): continuity density without diffusion (the free-surface set-up of
//     docs/ARCHITECTURE.md, "Surface tension").
//   - In gas: the slab between two gas layers 8 dx thick in a box periodic in z too; the gas has
//     water's density and EOS and no pairwise force (the project convention); summation density.
// The strengths use the measured λ_eff (sph/pairwise_calibration.hpp). Those factors came from runs
// with jitter seed 3; this test uses seed 5, so it checks that the calibration carries over to another
// disordered start. Tolerance: within 3 % of the input σ. The uncalibrated figure, σ_eff/σ
// with the continuum λ, is the measured ratio times the factor (σ_eff is linear in s at this small
// compression) and is printed.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "flat_slab_check.hpp"

using namespace sph;
using slab::SlabResult;
using slab::runSlab;

using slab::checkSlab;

TEST(FlatSlab, FreeSurfacePressureTensorGivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Vacuum, 5);
  checkSlab("free surfaces, continuity density", r);
}

TEST(FlatSlab, InGasPressureTensorGivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Gas, 5);
  checkSlab("in gas without pairwise force, summation density", r);
}

// The seed's density-ratio-1 table: the slab between layers of a second fluid with the liquid's
// density, EOS and cohesion (s_gg = s_ll, s_lg = s_ll/2 from seed eq. 10), summation density. Its
// factor 1.164 came from seed 3; the static droplet of this table is its check
// (static_droplet_test.cpp, `InAirAtDensityRatio1FollowsLaplace`).
TEST(FlatSlab, InCohesiveGasPressureTensorGivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::CohesiveGas, 5);
  checkSlab("in a second fluid with the liquid's cohesion (density ratio 1), summation density", r);
}

// The wide cutoff of the fine wetting runs, H_pf = 8 dx, with free surfaces and summation density
// (what scene files use; at 4 dx that slab never settles): 24 dx thick, 27 × 27 dx periodic. The
// factor 1.008 came from seed 3; seed 5 reads 0.9999 with it, uncalibrated 1.008 (samples within
// 0.028; 1,677 s on a shared core).
TEST(FlatSlab, FreeSurfaceSummationAtAWideCutoffGivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Vacuum, 5, 3, true, 1000, 8, DensityUpdate::Summation);
  checkSlab("free surfaces, summation density, H_pf = 8 dx", r);
}

// 2D ("the default suite runs 2D or octant-symmetric 3D versions"): the 64 dx wide slab. The
// free-surface one runs in the default suite (flat_slab_reduced_test.cpp); in gas at ratio 1000 the
// gas's sound speed makes it about a minute.
TEST(FlatSlab, TwoDimensionalInGasAtDensityRatio1000GivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Gas, 5, 2, true, 1.0);
  checkSlab("2D, in gas at density ratio 1000 without pairwise force, summation density", r);
}

// 3D at density ratio 1000 (air at 1 kg/m³, γ = 1.4, μ = 1.8e-5 Pa s): the stored 3D factor for a
// liquid in gas came from density ratio 1, so this checks whether it carries over to water/air.
// Measured (8192 particles, 64854 steps, about 40 min on one core): 1.021 (uncalibrated
// 1.181).
TEST(FlatSlab, InGasAtDensityRatio1000GivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Gas, 5, 3, true, 1.0);
  checkSlab("3D, in gas at density ratio 1000 without pairwise force, summation density", r);
}
