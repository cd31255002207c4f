// PF-SPH constants: λ against quadrature, and the strength table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sph/pairwise_calibration.hpp"
#include "sph/pairwise_force.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/primitives.hpp"

using namespace sph;

namespace {

// pairwiseForceLambda is the cosine law's λ (checked against quadrature in pair_force_law_test.cpp),
// with the closed-form figures 0.0423574 H⁵ and 0.0475678 H⁴.
TEST(PairwiseForce, LambdaIsTheCosineLawsWithItsReferenceFigures) {
  for (const double H : {1.0, 3.5e-5, 0.2})
    for (const int dim : {2, 3}) EXPECT_EQ(pairwiseForceLambda(dim, H), PairForceLaw(PairForceProfile::Cosine, H).lambda(dim));
  EXPECT_NEAR(pairwiseForceLambda(3, 1.0), 0.0423574, 1e-7);
  EXPECT_NEAR(pairwiseForceLambda(2, 1.0), 0.0475678, 1e-7);
  EXPECT_THROW(pairwiseForceLambda(1, 1.0), std::invalid_argument);
  EXPECT_THROW(pairwiseForceLambda(3, 0.0), std::invalid_argument);
}

TEST(PairwiseForce, FreeSurfaceStrengthsReproduceSigmaAndContactAngle) {
  // Example: water σ = 0.0728 N/m, dx = 50 µm, H = 4 dx → s_ll = 8.4e-8 N.
  const double dx = 50e-6, n = 1 / (dx * dx * dx), lambda = pairwiseForceLambda(3, 4 * dx);
  for (const double degrees : {30.0, 60.0, 90.0, 120.0, 150.0}) {
    const double theta = degrees * std::numbers::pi / 180;
    const auto s = freeSurfaceStrengths(0.0728, theta, n, n, lambda);
    EXPECT_NEAR(s.liquidLiquid, 8.4e-8, 0.05e-8);
    EXPECT_NEAR(lambda * n * n * s.liquidLiquid, 0.0728, 1e-12);             // eq. 10, one phase
    EXPECT_NEAR(2 * n * s.liquidSolid / (n * s.liquidLiquid) - 1, std::cos(theta), 1e-12);  // §1.4
  }
  // θ0 = 90° halves the strength; unequal number densities scale it.
  EXPECT_NEAR(freeSurfaceStrengths(0.07, std::numbers::pi / 2, n, 2 * n, lambda).liquidSolid /
                  freeSurfaceStrengths(0.07, std::numbers::pi / 2, n, 2 * n, lambda).liquidLiquid,
              0.25, 1e-12);
  EXPECT_THROW(freeSurfaceStrengths(0.07, 4.0, n, n, lambda), std::invalid_argument);
  EXPECT_THROW(freeSurfaceStrengths(-1, 1.0, n, n, lambda), std::invalid_argument);
}

TEST(PairwiseForce, WettingTableFollowsTheConvention) {
  // Water in air: the gas carries no pairwise force; two surfaces at 60° and 150°, the second with
  // wall particles twice as dense as the liquid.
  const double dx = 1e-4, n = 1 / (dx * dx * dx), H = 3.5 * dx, lambda = pairwiseForceLambda(3, H);
  WettingInputs in;
  in.cutoff = H;
  in.phases = 2;
  in.liquidPhase = 0;
  in.surfaceTension = 0.0728;
  in.liquidNumberDensity = n;
  in.contactAngles = {60 * std::numbers::pi / 180, 150 * std::numbers::pi / 180};
  in.wallNumberDensity = {n, 2 * n};
  in.lambda = lambda;
  const PairwiseForceTable t = wettingTable(in);
  const double sll = 0.0728 / (lambda * n * n);
  EXPECT_NEAR(t.fluidFluid(0, 0) / sll, 1.0, 1e-14);
  EXPECT_EQ(t.fluidFluid(0, 1), 0);
  EXPECT_EQ(t.fluidFluid(1, 1), 0);
  EXPECT_NEAR(t.fluidWall(0, 0) / sll, 0.75, 1e-14);  // (1 + cos 60°)/2
  EXPECT_NEAR(t.fluidWall(0, 1) / sll, (1 + std::cos(150 * std::numbers::pi / 180)) / 4, 1e-14);
  EXPECT_EQ(t.fluidWall(1, 0), 0);
  EXPECT_EQ(t.fluidWall(0, 7), 0);  // a surface without a wettability feels no pairwise force
  EXPECT_EQ(t.surfaceTension(), 0.0728);
  EXPECT_EQ(t.cutoff(), H);
  // The general table is symmetric.
  PairwiseForceTable general(H, 2, 1);
  general.setFluidFluid(0, 1, 3.0);
  EXPECT_EQ(general.fluidFluid(1, 0), 3.0);
  EXPECT_THROW(general.setFluidFluid(0, 2, 1.0), std::out_of_range);
  EXPECT_THROW(general.setFluidWall(0, 1, 1.0), std::out_of_range);
  in.contactAngles[1] = 200 * std::numbers::pi / 180;
  EXPECT_THROW(wettingTable(in), std::invalid_argument);
  EXPECT_FALSE(PairwiseForceTable().enabled());
}

// The measured λ_eff table answers for the measured set-ups only, and says so.
TEST(PairwiseForce, LambdaCalibrationIsKnownOnlyWhereMeasured) {
  const auto vacuum = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Continuity, LiquidSurroundings::Vacuum);
  EXPECT_TRUE(vacuum.measured);
  EXPECT_GT(vacuum.factor, 0.5);
  EXPECT_LT(vacuum.factor, 1.5);
  const auto gas = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Summation, LiquidSurroundings::Gas);
  EXPECT_TRUE(gas.measured);
  EXPECT_NE(gas.factor, vacuum.factor);
  // The ratio-1 table whose gas carries the liquid's cohesion has its own slab.
  const auto cohesive = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Summation, LiquidSurroundings::CohesiveGas);
  EXPECT_TRUE(cohesive.measured);
  EXPECT_NE(cohesive.factor, gas.factor);
  // 2D has its own entries, measured on 2D slabs.
  const auto vacuum2d = lambdaCalibration(2, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Continuity, LiquidSurroundings::Vacuum);
  EXPECT_TRUE(vacuum2d.measured);
  EXPECT_NE(vacuum2d.factor, vacuum.factor);
  EXPECT_TRUE(lambdaCalibration(2, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Summation, LiquidSurroundings::Gas).measured);
  // Shorter cutoffs, measured on the same slab: fewer pairs inside H_pf, further from the continuum.
  const auto at3 = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 3.0, DensityUpdate::Continuity, LiquidSurroundings::Vacuum);
  const auto at35 = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 3.5, DensityUpdate::Continuity, LiquidSurroundings::Vacuum);
  EXPECT_TRUE(at3.measured && at35.measured);
  EXPECT_LT(at3.factor, at35.factor);
  EXPECT_LT(at35.factor, vacuum.factor);
  const auto at5 = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 5.0, DensityUpdate::Continuity, LiquidSurroundings::Vacuum);
  EXPECT_TRUE(at5.measured);
  EXPECT_GT(at5.factor, vacuum.factor);
  // Free-surface summation only at the wide cutoff, where its slab settles.
  const auto wideSummation = lambdaCalibration(3, KernelType::WendlandC2, 1.4, 8.0, DensityUpdate::Summation, LiquidSurroundings::Vacuum);
  EXPECT_TRUE(wideSummation.measured);
  EXPECT_NEAR(wideSummation.factor, 1.0, 0.05);
  for (const auto& other : {lambdaCalibration(3, KernelType::CubicSpline, 1.4, 4.0, DensityUpdate::Continuity, LiquidSurroundings::Vacuum),
                            lambdaCalibration(3, KernelType::WendlandC2, 1.4, 2.5, DensityUpdate::Continuity, LiquidSurroundings::Vacuum),
                            lambdaCalibration(3, KernelType::WendlandC2, 1.4, 6.0, DensityUpdate::Continuity, LiquidSurroundings::Vacuum),
                            lambdaCalibration(3, KernelType::WendlandC2, 1.4, 3.5, DensityUpdate::Summation, LiquidSurroundings::Vacuum),
                            lambdaCalibration(3, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Summation, LiquidSurroundings::Vacuum),
                            lambdaCalibration(2, KernelType::WendlandC2, 1.4, 4.0, DensityUpdate::Summation, LiquidSurroundings::Vacuum)}) {
    EXPECT_FALSE(other.measured);
    EXPECT_EQ(other.factor, 1.0);
  }
}

}  // namespace

// The solver's sum of the pair potential (PairForceLaw::potential, checked against the force in
// pair_force_law_test.cpp) equals a brute-force sum over the same particles (each pair once; walls in).
TEST(PairwiseEnergy, SolverSumsThePairPotentialOverPairs) {
  const Real H = 4e-4;
  const PairForceLaw law(PairForceProfile::Cosine, H);
  // A small cluster with a wall under it.
  const Real dx = 1e-4;
  SolverSettings st;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  st.pairwise = PairwiseForceTable(H, 1, 1);
  st.pairwise.setFluidFluid(0, 0, 2e-9);
  st.pairwise.setFluidWall(0, 0, 1.5e-9);
  Solver s(st, MaterialTable({Material{}}), Domain{});
  std::vector<Vec3> fluid;
  for (const auto& p : latticePoints(Vec3(0, 0, 0), Vec3(4 * dx, 4 * dx, 4 * dx), dx, 3)) {
    fluid.push_back(p + Vec3(0.1 * dx * std::sin(1e4 * p.x()), 0, 0.05 * dx));
    s.fluid().add(fluid.back(), Vec3::Zero(), latticeParticleMass(1000, dx, 3), 0, static_cast<GlobalId>(fluid.size()));
  }
  wall::ParticleWall plate;
  wall::addSlab(plate, Vec3(-dx, -dx, -5 * dx), Vec3(5 * dx, 5 * dx, 0), Vec3::UnitZ(), dx, 5, 0);
  s.addWall(plate);
  const PairwiseEnergy e = s.pairwiseEnergy();
  Real fluidFluid = 0, fluidWall = 0;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    for (std::size_t j = i + 1; j < fluid.size(); ++j) fluidFluid += 2e-9 * law.potential((fluid[i] - fluid[j]).norm());
    for (const Vec3& w : plate.positions()) fluidWall += 1.5e-9 * law.potential((fluid[i] - w).norm());
  }
  EXPECT_LT(fluidFluid, 0);
  EXPECT_NEAR(e.fluidFluid, fluidFluid, 1e-12 * std::abs(fluidFluid));
  EXPECT_NEAR(e.fluidWall, fluidWall, 1e-12 * std::abs(fluidWall));
}
