// Density by the continuity equation (sph::computeDensityRate): the discrete divergence of linear
// velocity fields, and a δ-SPH diffusion that leaves the hydrostatic density alone but smooths noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lattice_fixture.hpp"

using namespace sph;
using testsupport::LatticeFluid;

namespace {

Material water() { return testsupport::enclosedWater(); }

LatticeFluid periodicLattice(int dim, Real dx) {
  Domain domain;
  domain.upper = Vec3(10 * dx, 10 * dx, dim == 3 ? 10 * dx : 0.0);
  domain.periodic = {true, true, dim == 3};
  return LatticeFluid(dim, dx, domain.lower, domain.upper, domain, water());
}

// The velocity field u = G x about the box centre, without wrapping: in a periodic box the field
// jumps at the boundary, so only particles farther than the support from it are checked.
bool interior(const LatticeFluid& lf, const Vec3& x) {
  const Real margin = lf.kernel.supportRadius() + 1e-9;
  for (int k = 0; k < lf.kernel.dimension(); ++k)
    if (x[k] < lf.domain.lower[k] + margin || x[k] > lf.domain.upper[k] - margin) return false;
  return true;
}

TEST(ContinuityDensity, RateIsMinusDensityTimesDivergenceOfALinearField) {
  // dρ/dt = −ρ ∇·u. With the lattice normalisation of the gradient operator the discrete divergence
  // of any linear field is exact on the lattice, shear and rotation contributing nothing.
  for (const int dim : {2, 3}) {
    const Real dx = 0.01;
    auto lf = periodicLattice(dim, dx);
    Eigen::Matrix3d G;
    G << 0.3, -1.1, 0.4, 0.7, -0.2, 0.9, -0.5, 0.6, 0.5;
    if (dim == 2) {
      G.row(2).setZero();
      G.col(2).setZero();
    }
    const Real divergence = G.trace();
    for (Index i = 0; i < lf.fluid.size(); ++i) {
      lf.fluid.velocity[i] = G * lf.fluid.position[i];
      lf.fluid.density[i] = lf.restDensity[0];
    }
    auto s = lf.state();
    s.densityDiffusion = 0;
    computeDensityRate(s);
    int checked = 0;
    for (Index i = 0; i < lf.fluid.size(); ++i) {
      if (!interior(lf, lf.fluid.position[i])) continue;
      ASSERT_NEAR(lf.fluid.densityRate[i], -lf.restDensity[0] * divergence, 1e-9 * lf.restDensity[0]) << dim << "D " << i;
      ++checked;
    }
    EXPECT_GT(checked, dim == 3 ? 7 : 15);
  }
}

TEST(ContinuityDensity, DiffusionLeavesTheHydrostaticDensityAndSmoothsNoise) {
  // The Fourtakas et al. (2019) correction: diffusion acts on ρ − ρ_hydrostatic only, so a column
  // at rest in hydrostatic balance gets no density rate at all (to round-off).
  const Real dx = 0.01, g = 9.81;
  auto lf = periodicLattice(3, dx);
  const Vec3 gravity(0, 0, -g);
  const Real rho0 = lf.restDensity[0], c0 = lf.materials[0].soundSpeed;
  for (Index i = 0; i < lf.fluid.size(); ++i)
    lf.fluid.density[i] = rho0 * (1 + g * (0.1 - lf.fluid.position[i][2]) / (c0 * c0));
  auto s = lf.state(gravity);
  computeDensityRate(s);
  for (Index i = 0; i < lf.fluid.size(); ++i) {
    if (!interior(lf, lf.fluid.position[i])) continue;
    ASSERT_NEAR(lf.fluid.densityRate[i], 0.0, 1e-9 * rho0) << i;
  }

  // Random density noise on a fluid at rest: diffusion moves every extreme towards the mean
  // (negative rate at the densest particle, positive at the lightest) and conserves total mass
  // in the periodic box: Σ_i V_i D_i vanishes pair by pair, the terms being antisymmetric in i, j.
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> noise(-1, 1);
  for (Index i = 0; i < lf.fluid.size(); ++i) lf.fluid.density[i] = rho0 * (1 + 1e-3 * noise(rng));
  auto quiet = lf.state();
  computeDensityRate(quiet);
  Index densest = 0, lightest = 0;
  Real totalRate = 0, scale = 0;
  for (Index i = 0; i < lf.fluid.size(); ++i) {
    if (lf.fluid.density[i] > lf.fluid.density[densest]) densest = i;
    if (lf.fluid.density[i] < lf.fluid.density[lightest]) lightest = i;
    totalRate += lf.fluid.densityRate[i] / lf.fluid.density[i];
    scale += std::abs(lf.fluid.densityRate[i] / lf.fluid.density[i]);
  }
  EXPECT_LT(lf.fluid.densityRate[densest], 0);
  EXPECT_GT(lf.fluid.densityRate[lightest], 0);
  EXPECT_LT(std::abs(totalRate), 1e-12 * scale);
}

}  // namespace
