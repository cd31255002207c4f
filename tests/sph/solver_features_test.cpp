// Solver features that are not physics validation (momentum conservation with pairwise
// forces is in conservation_test.cpp): the pair virial of a uniform pressure is that pressure, mirror-symmetry planes reproduce a full run,
// the stability guard names the step and particle, and particles that leave the domain are removed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>

#include "lattice_fixture.hpp"
#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"

using namespace sph;

namespace {

// A small water droplet with PF-SPH surface tension, free surface, gravity off (R = 5 dx).
struct DropletSetup {
  Real dx = 1e-4, radius = 5e-4, sigma = 0.0728;
  SolverSettings settings;
  Material water;
  DropletSetup() {
    settings.dimension = 3;
    settings.particleSpacing = dx;
    settings.gravity = Vec3::Zero();
    water.soundSpeed = 15;
    const Real H = 3.5 * dx, n = 1 / (dx * dx * dx);
    PairwiseForceTable t(H, 1, 0);
    t.setFluidFluid(0, 0, sigma / (pairwiseForceLambda(3, H) * n * n));
    t.setSurfaceTension(sigma);
    settings.pairwise = t;
  }
  // Lattice points of the sphere centred at the origin, restricted to x, y, z > 0 when `octant`.
  void fill(Solver& s, bool octant, const Vec3& velocityGradient = Vec3::Zero()) const {
    const Real a = radius + dx;
    GlobalId id = 0;
    for (const auto& p : latticePoints(Vec3(-a, -a, -a), Vec3(a, a, a), dx, 3)) {
      if (p.norm() >= radius || (octant && (p.array() < 0).any())) continue;
      // A symmetric, non-trivial initial motion: u_k = G_k x_k.
      s.fluid().add(p, velocityGradient.cwiseProduct(p), latticeParticleMass(1000, dx, 3), 0, id++);
    }
  }
};

TEST(SolverFeatures, PairVirialOfAUniformPressureIsThatPressure) {
  // On the periodic rest lattice Σ_pairs r_ij ⊗ F_ij of the pressure force (seed eq. 5, normalised by
  // the lattice operator scale) is exactly p0 V I: the virial route gives back the EOS pressure.
  const Real dx = 0.01, p0 = 1234.5;
  Domain domain;
  domain.upper = Vec3(10 * dx, 10 * dx, 10 * dx);
  domain.periodic = {true, true, true};
  Material water;
  water.bordersVacuum = false;
  testsupport::LatticeFluid lattice(3, dx, domain.lower, domain.upper, domain, water);
  for (Index i = 0; i < lattice.fluid.size(); ++i) {
    lattice.fluid.density[i] = lattice.restDensity[0];
    lattice.fluid.pressure[i] = p0;
  }
  const PairVirial v = pairVirial(lattice.state());
  const Real volume = std::pow(10 * dx, 3);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(v.pressure(a, b) / volume, a == b ? p0 : 0.0, 1e-9 * p0) << a << b;
  EXPECT_EQ(v.pairwise.norm(), 0);
}

TEST(SolverFeatures, OctantWithSymmetryPlanesMatchesTheFullDroplet) {
  DropletSetup setup;
  const Vec3 gradient(-200, 100, 100);  // an oscillating drop: mirror-symmetric about each plane
  Solver full(setup.settings, MaterialTable({setup.water}), Domain{});
  setup.fill(full, false, gradient);
  Domain octantDomain;
  for (int k = 0; k < 3; ++k) octantDomain.symmetryPlanes.push_back({k, 0.0, +1});
  Solver octant(setup.settings, MaterialTable({setup.water}), octantDomain);
  setup.fill(octant, true, gradient);
  const Real dt = 0.5 * full.chooseTimeStep().dt;
  for (int s = 0; s < 300; ++s) {
    full.step(dt);
    octant.step(dt);
  }
  std::vector<Vec3> fullById(static_cast<std::size_t>(full.fluid().ownedCount()));
  // Ids differ between the runs: match particles by their initial lattice site instead.
  Real worst = 0, moved = 0;
  const auto& fo = octant.fluid();
  const auto& ff = full.fluid();
  for (Index i = 0; i < fo.ownedCount(); ++i) {
    Real best = 1e30;
    Index match = -1;
    for (Index j = 0; j < ff.ownedCount(); ++j) {
      const Real d = (ff.position[j] - fo.position[i]).norm();
      if (d < best) {
        best = d;
        match = j;
      }
    }
    worst = std::max(worst, best);
    moved = std::max(moved, (ff.velocity[match] - fo.velocity[i]).norm());
  }
  Real speed = maxSpeed(fo);
  std::cout << "octant vs full droplet after 300 steps: worst position mismatch " << worst / setup.dx
            << " dx, velocity mismatch " << moved << " m/s (max speed " << speed << " m/s), octant "
            << fo.ownedCount() << " of " << ff.ownedCount() << " particles\n";
  EXPECT_EQ(8 * fo.ownedCount(), ff.ownedCount());
  EXPECT_LT(worst, 1e-6 * setup.dx);
  EXPECT_LT(moved, 1e-6 * speed);
  EXPECT_GT(speed, 0.01);  // the drop did move
}

TEST(SolverFeatures, TooLargeTimeStepIsCaughtNamingStepAndParticle) {
  DropletSetup setup;
  setup.settings.timeStep.acoustic = 4;  // 16 × the stable CFL coefficient
  setup.settings.timeStep.capillary = 4;
  setup.settings.timeStep.force = 4;
  Solver solver(setup.settings, MaterialTable({setup.water}), Domain{});
  setup.fill(solver, false, Vec3(-200, 100, 100));
  std::string message;
  long long failedAt = -1;
  try {
    for (int s = 0; s < 2000; ++s) solver.step();
  } catch (const UnstableRunError& e) {
    message = e.what();
    failedAt = e.step();
  }
  std::cout << "guard: " << message << "\n";
  ASSERT_GT(failedAt, 0) << "the unstable run was not caught";
  EXPECT_NE(message.find("step " + std::to_string(failedAt)), std::string::npos);
  EXPECT_NE(message.find("fluid particle"), std::string::npos);
  EXPECT_TRUE(message.find("non-finite") != std::string::npos || message.find("kinetic-energy") != std::string::npos);
}

TEST(SolverFeatures, ParticlesLeavingTheDomainAreRemovedAndCounted) {
  SolverSettings settings;
  settings.dimension = 3;
  settings.particleSpacing = 0.01;
  settings.gravity = Vec3::Zero();
  Domain domain;
  domain.upper = Vec3(1, 1, 1);
  domain.removeOutside = true;
  Solver solver(settings, MaterialTable({Material{}}), domain);
  solver.fluid().add(Vec3(0.5, 0.5, 0.5), Vec3::Zero(), 1e-3, 0, 0);
  solver.fluid().add(Vec3(0.2, 0.2, 0.2), Vec3::Zero(), 1e-3, 0, 1);
  solver.fluid().add(Vec3(0.98, 0.5, 0.5), Vec3(5, 0, 0), 1e-3, 0, 2);  // a splash droplet leaving
  for (int s = 0; s < 20 && solver.removedParticles() == 0; ++s) solver.step(2e-3);
  solver.step(2e-3);
  EXPECT_EQ(solver.removedParticles(), 1);
  ASSERT_EQ(solver.fluid().ownedCount(), 2);
  EXPECT_EQ(solver.fluid().id[0] + solver.fluid().id[1], 1);  // the two that stayed
}

}  // namespace

// The skin test keeps the positions at the last list build in single precision, relative to the first
// particle (solver.hpp, positionsAtBuild_). Far from the origin, where a float's spacing (1e-3 m at
// 1e4 m) is five times half the skin, two particles moving together must rebuild their lists exactly as
// often as the same pair near the origin: not every step (positions rounded absolutely would), nor late;
// and that is once per half skin travelled.
namespace {
long long listBuildsOfAMovingPair(const Vec3& start, Real& halfSkinsTravelled) {
  const Real dx = 1e-3, speed = 1.0;
  SolverSettings st;
  st.dimension = 3;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  Material water;
  water.soundSpeed = 15;
  water.dynamicViscosity = 0;
  Domain domain;
  domain.lower = start - Vec3::Constant(0.1);
  domain.upper = start + Vec3::Constant(0.1);
  Solver s(st, MaterialTable(std::vector<Material>{water}), domain);
  // 10 dx apart: beyond each other's reach, so nothing changes their velocity.
  s.fluid().add(start, Vec3(speed, 0, 0), latticeParticleMass(1000, dx, 3), 0, 0);
  s.fluid().add(start + Vec3(0, 10 * dx, 0), Vec3(speed, 0, 0), latticeParticleMass(1000, dx, 3), 0, 1);
  while (s.time() < 0.02) s.step();
  halfSkinsTravelled = (s.fluid().position[0].x() - start.x()) / (0.5 * st.neighbourSkinRatio * s.kernel().supportRadius());
  return s.neighbourBuilds();
}
}  // namespace

TEST(SolverFeatures, SkinTestFarFromTheOriginRebuildsAsNearIt) {
  Real nearTravel = 0, farTravel = 0;
  const long long nearBuilds = listBuildsOfAMovingPair(Vec3::Constant(0.2), nearTravel);
  const long long farBuilds = listBuildsOfAMovingPair(Vec3::Constant(1e4), farTravel);
  std::cout << "list builds over " << nearTravel << " half skins: " << nearBuilds << " near the origin, " << farBuilds
            << " at 1e4 m\n";
  EXPECT_NEAR(farTravel, nearTravel, 1e-6 * nearTravel);
  EXPECT_EQ(farBuilds, nearBuilds);
  // One build at the start, then one each time the travel since the last build passes half the skin,
  // which takes half a skin plus at most one step's travel (about a tenth of it here); the spatial
  // reorder every 25 steps waits for such a build instead of forcing one.
  EXPECT_LE(nearBuilds, 1 + static_cast<long long>(nearTravel));
  EXPECT_GE(nearBuilds, static_cast<long long>(nearTravel / 1.1));
}
