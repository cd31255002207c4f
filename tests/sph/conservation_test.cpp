// Total linear momentum in a periodic box without walls or gravity stays at its initial value to
// round-off (with the pairwise forces of PF-SPH): every pair force is
// antisymmetric to the last bit.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"

using namespace sph;

namespace {

// Water on a jittered lattice filling the periodic box, with random velocities.
void fillJitteredBox(Solver& solver, Real dx, unsigned seed, Real speedSpread) {
  std::mt19937 rng(seed);
  std::normal_distribution<Real> speed(0, speedSpread);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  const Domain& domain = solver.domain();
  GlobalId id = 0;
  for (auto p : latticePoints(domain.lower, domain.upper, dx, 3)) {
    p += Vec3(jitter(rng), jitter(rng), jitter(rng));
    solver.fluid().add(domain.wrap(p), Vec3(speed(rng), speed(rng), speed(rng)), latticeParticleMass(1000, dx, 3), 0, id++);
  }
}

// |Δ Σ m u| after `steps` steps, relative to Σ m|u| (the size of the terms whose round-off the total carries).
Real relativeMomentumDrift(Solver& solver, int steps) {
  const Vec3 p0 = totalMomentum(solver.fluid());
  Real scale = 0;
  for (Index i = 0; i < solver.fluid().size(); ++i) scale += solver.fluid().mass[i] * solver.fluid().velocity[i].norm();
  for (int s = 0; s < steps; ++s) solver.step();
  return (totalMomentum(solver.fluid()) - p0).norm() / scale;
}

Domain periodicBox(Real side) {
  Domain domain;
  domain.upper = Vec3(side, side, side);
  domain.periodic = {true, true, true};
  return domain;
}

}  // namespace

TEST(Conservation, PeriodicBoxKeepsTotalMomentum) {
  const Real dx = 0.01;
  SolverSettings settings;
  settings.dimension = 3;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  Material water;
  water.soundSpeed = 10;
  water.dynamicViscosity = 1e-2;  // viscous pairs are exercised too
  water.bordersVacuum = false;    // a closed periodic box has no free surface
  Solver solver(settings, MaterialTable({water}), periodicBox(10 * dx));  // ≥ 3 supports per axis
  fillJitteredBox(solver, dx, 42, 0.5);
  const Real drift = relativeMomentumDrift(solver, 1000);
  std::cout << "momentum drift after 1000 steps: relative " << drift << ", kinetic energy "
            << kineticEnergy(solver.fluid()) << "\n";
  RecordProperty("relative_momentum_drift", std::to_string(drift));
  EXPECT_LT(drift, 1e-12);
  EXPECT_GT(kineticEnergy(solver.fluid()), 0);  // the run did something
}

TEST(Conservation, PairwiseForcesConserveMomentumInAPeriodicBox) {
  const Real dx = 1e-4, H = 3.5 * dx, n = 1 / (dx * dx * dx);
  SolverSettings settings;
  settings.dimension = 3;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  settings.pairwise = PairwiseForceTable(H, 1, 0);
  settings.pairwise.setFluidFluid(0, 0, 0.0728 / (pairwiseForceLambda(3, H) * n * n));
  Material water;
  water.soundSpeed = 15;
  water.bordersVacuum = false;
  Solver solver(settings, MaterialTable({water}), periodicBox(12 * dx));  // ≥ 3 interaction radii per axis
  fillJitteredBox(solver, dx, 7, 0.2);
  const Real drift = relativeMomentumDrift(solver, 200);
  std::cout << "momentum drift with pairwise forces after 200 steps: relative " << drift << "\n";
  EXPECT_LT(drift, 1e-12);
}
