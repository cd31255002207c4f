// Total linear momentum in a periodic box without walls or gravity stays at its initial value to
// round-off over 1000 steps (issue #2): the pair forces are antisymmetric to the last bit.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"

using namespace sph;

TEST(Conservation, PeriodicBoxKeepsTotalMomentum) {
  const Real dx = 0.01;
  SolverSettings settings;
  settings.dimension = 3;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  Material water;
  water.soundSpeed = 10;
  water.dynamicViscosity = 1e-2;     // viscous pairs are exercised too
  water.bordersVacuum = false;  // a closed periodic box has no free surface
  Domain domain;
  domain.upper = Vec3(10 * dx, 10 * dx, 10 * dx);  // ≥ 3 supports per periodic axis
  domain.periodic = {true, true, true};
  Solver solver(settings, MaterialTable({water}), domain);
  std::mt19937 rng(42);
  std::normal_distribution<Real> speed(0, 0.5);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  for (auto p : latticePoints(domain.lower, domain.upper, dx, 3)) {
    p += Vec3(jitter(rng), jitter(rng), jitter(rng));
    solver.fluid().add(domain.wrap(p), Vec3(speed(rng), speed(rng), speed(rng)), latticeParticleMass(1000, dx, 3), 0, id++);
  }
  const Vec3 p0 = totalMomentum(solver.fluid());
  Real scale = 0;  // Σ m|u|: the size of the terms whose round-off the total carries
  for (Index i = 0; i < solver.fluid().size(); ++i) scale += solver.fluid().mass[i] * solver.fluid().velocity[i].norm();
  for (int s = 0; s < 1000; ++s) solver.step();
  const Vec3 drift = totalMomentum(solver.fluid()) - p0;
  std::cout << "momentum drift after 1000 steps: " << drift.norm() << " (scale sum m|u| = " << scale
            << ", relative " << drift.norm() / scale << "), kinetic energy " << kineticEnergy(solver.fluid()) << "\n";
  RecordProperty("relative_momentum_drift", std::to_string(drift.norm() / scale));
  EXPECT_LT(drift.norm(), 1e-12 * scale);
  EXPECT_GT(kineticEnergy(solver.fluid()), 0);  // the run did something
}
