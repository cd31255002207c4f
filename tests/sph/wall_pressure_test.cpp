// Adami's wall pressure with the pairwise force counted as a body force (sph/fluid_equations.hpp,
// stages 3 and 3'): the pair acceleration enters the extrapolation exactly as gravity does, and the
// pass that computes it near walls gives the force pass's own pairwise accelerations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../support/lattice_fixture.hpp"
#include "sph/pairwise_force.hpp"

using namespace sph;
using testsupport::LatticeFluid;

namespace {

// A jittered water block (10 × 10 × 7 dx, z > 0) over three layers of wall particles (z < 0), lists to the pairwise cutoff.
struct FilmOnWall {
  static constexpr Real dx = 0.01, cutoff = 3.5 * dx;
  Domain domain;
  std::vector<Vec3> wallPosition, wallNormal;
  std::vector<Real> wallVolume;
  std::vector<int> wallSurface;
  LatticeFluid lattice;

  FilmOnWall()
      : domain(makeDomain()),
        lattice(3, dx, Vec3::Zero(), Vec3(10 * dx, 10 * dx, 7 * dx), domain,
                testsupport::enclosedWater()) {
    lattice.jitter(0.15 * dx, 7);
    std::mt19937 rng(9);
    std::uniform_real_distribution<Real> unit(-1, 1);
    auto& f = lattice.fluid;
    for (Index i = 0; i < f.size(); ++i) {
      f.density[i] = 1000 * (1 + 0.01 * unit(rng));
      f.pressure[i] = 100 * unit(rng);
    }
    for (const auto& p : latticePoints(Vec3(-4 * dx, -4 * dx, -3 * dx), Vec3(14 * dx, 14 * dx, 0), dx, 3)) {
      wallPosition.push_back(p);
      wallNormal.emplace_back(0, 0, 1);
      wallVolume.push_back(dx * dx * dx);
      wallSurface.push_back(0);
    }
    lattice.pairwise = PairwiseForceTable(cutoff, 1, 1);
    lattice.pairwise.setFluidFluid(0, 0, 2e-6);
    lattice.pairwise.setFluidWall(0, 0, 0.7e-6);
    const Real support = lattice.kernel.supportRadius();
    lattice.grid.build(f.position, cutoff, domain, 3);
    lattice.neighbours.build(lattice.grid, f.position, f.position, true, support);
    WallNeighbourhood wall;
    wall.view = WallParticlesView{wallPosition, {}, {}, wallNormal, wallVolume, wallSurface};
    CellGrid wallGrid;
    wallGrid.build(wallPosition, cutoff, domain, 3);
    wall.fluidToWall.build(wallGrid, wallPosition, f.position, false, support);
    wall.wallToFluid.build(lattice.grid, f.position, wallPosition, false, support);
    lattice.walls.push_back(std::move(wall));
  }

  static Domain makeDomain() {
    Domain d;
    d.lower = Vec3(-4 * FilmOnWall::dx, -4 * FilmOnWall::dx, -3 * FilmOnWall::dx);
    d.upper = Vec3(14 * FilmOnWall::dx, 14 * FilmOnWall::dx, 10 * FilmOnWall::dx);
    return d;
  }
};

TEST(WallPressure, PairAccelerationEntersTheExtrapolationAsGravityDoes) {
  // p_w = Σ_f [p_f + ρ_f (g + a_f^pf)·r_wf] W / Σ W: a uniform a^pf with g = 0 gives the wall
  // pressures of g = a^pf without it.
  FilmOnWall film;
  const Vec3 bodyAcceleration(1.5, -2.0, -9.81);
  FluidState withGravity = film.lattice.state(bodyAcceleration);
  extrapolateWallValues(withGravity);
  const std::vector<Real> expected = film.lattice.walls[0].pressureForPhase;

  const std::vector<Vec3> uniform(static_cast<std::size_t>(film.lattice.fluid.size()), bodyAcceleration);
  FluidState withPairForce = film.lattice.state(Vec3::Zero());
  withPairForce.pairAcceleration = &uniform;
  extrapolateWallValues(withPairForce);
  const std::vector<Real>& measured = film.lattice.walls[0].pressureForPhase;

  Real largest = 0, deviation = 0, reached = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    largest = std::max(largest, std::abs(expected[k]));
    deviation = std::max(deviation, std::abs(measured[k] - expected[k]));
    if (!film.lattice.walls[0].wallToFluid.near(static_cast<Index>(k)).empty()) ++reached;
  }
  EXPECT_GT(reached, 100);  // the first layers see the fluid
  EXPECT_GT(largest, 0);
  EXPECT_LT(deviation, 1e-12 * largest);
}

TEST(WallPressure, PairAccelerationsNearWallsAreTheForcePassPairwiseTerms) {
  // With every pressure, velocity and gravity zero the force pass leaves only the pairwise force
  // (fluid and wall neighbours): the near-wall pass must give the same, and zero away from the wall.
  FilmOnWall film;
  auto& f = film.lattice.fluid;
  for (Index i = 0; i < f.size(); ++i) f.pressure[i] = 0;
  FluidState state = film.lattice.state(Vec3::Zero());
  auto& wall = film.lattice.walls[0];
  wall.pressureForPhase.assign(film.wallPosition.size(), 0);
  wall.velocityForPhase.assign(film.wallPosition.size(), Vec3::Zero());
  wall.volumeForPhase = film.wallVolume;
  computeAccelerations(state);
  std::vector<Vec3> nearWall;
  pairAccelerationsNearWalls(state, nearWall);
  ASSERT_EQ(nearWall.size(), static_cast<std::size_t>(f.size()));

  Real largest = 0, deviation = 0;
  int near = 0, far = 0;
  for (Index i = 0; i < f.size(); ++i) {
    if (wall.fluidToWall.near(i).empty()) {
      EXPECT_EQ(nearWall[static_cast<std::size_t>(i)], Vec3::Zero()) << "particle " << i;
      ++far;
      continue;
    }
    ++near;
    largest = std::max(largest, f.acceleration[i].norm());
    deviation = std::max(deviation, (nearWall[static_cast<std::size_t>(i)] - f.acceleration[i]).norm());
  }
  EXPECT_GT(near, 100);
  EXPECT_GT(far, 100);
  EXPECT_GT(largest, 0);
  EXPECT_LT(deviation, 1e-12 * largest);
}

TEST(WallPressure, VectorisedPairAccelerationsNearWallsMatchTheScalarPass) {
  // The near-wall pass takes the force pass's four-pair rows on AVX2 + FMA; the scalar loop is the
  // reference. Three surface ids on the wall, one beyond the table (no pairwise force, as fluidWall
  // says), so that the per-surface strength rows are exercised.
  if (!vectorisedRowsAvailable()) GTEST_SKIP() << "no AVX2 + FMA on this processor";
  FilmOnWall film;
  for (std::size_t k = 0; k < film.wallSurface.size(); ++k)
    film.wallSurface[k] = film.wallPosition[k].x() < 3 * FilmOnWall::dx ? 0 : (film.wallPosition[k].x() < 6 * FilmOnWall::dx ? 1 : 2);
  film.lattice.pairwise = PairwiseForceTable(FilmOnWall::cutoff, 1, 2);
  film.lattice.pairwise.setFluidFluid(0, 0, 2e-6);
  film.lattice.pairwise.setFluidWall(0, 0, 0.7e-6);
  film.lattice.pairwise.setFluidWall(0, 1, 1.6e-6);
  FluidState state = film.lattice.state(Vec3::Zero());
  std::vector<Vec3> scalar, vectorised;
  state.vectorisedRows = false;
  pairAccelerationsNearWalls(state, scalar);
  state.vectorisedRows = true;
  pairAccelerationsNearWalls(state, vectorised);
  ASSERT_EQ(scalar.size(), vectorised.size());
  Real largest = 0, deviation = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    largest = std::max(largest, scalar[i].norm());
    deviation = std::max(deviation, (vectorised[i] - scalar[i]).norm());
  }
  EXPECT_GT(largest, 0);
  EXPECT_LT(deviation, 1e-12 * largest);
  // The surfaces matter: with every wall particle on surface 0 the accelerations differ well beyond
  // round-off, so the strength rows of surfaces 1 and 2 (beyond the table) were read.
  for (auto& id : film.wallSurface) id = 0;
  std::vector<Vec3> oneSurface;
  pairAccelerationsNearWalls(state, oneSurface);
  Real change = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) change = std::max(change, (oneSurface[i] - vectorised[i]).norm());
  EXPECT_GT(change, 1e-3 * largest);
}

TEST(WallPressure, ForcePassTakesTheNearWallPassFluidPairForcesUnchanged) {
  // The near-wall pass's fluid part of each pair force, handed to the force pass, replaces that row's
  // own pairwise sums: the accelerations and the wall's reaction are those of the force pass alone.
  FilmOnWall film;
  auto& wall = film.lattice.walls[0];
  wall.pressureForPhase.assign(film.wallPosition.size(), 50);
  wall.velocityForPhase.assign(film.wallPosition.size(), Vec3::Zero());
  wall.volumeForPhase = film.wallVolume;
  FluidState alone = film.lattice.state(Vec3::Zero());
  computeAccelerations(alone);
  const std::vector<Vec3> expected = film.lattice.fluid.acceleration;
  const std::vector<Vec3> expectedWallForce = wall.force;

  FluidState reused = film.lattice.state(Vec3::Zero());
  std::vector<Vec3> nearWall, fluidPart;
  std::vector<unsigned char> known;
  pairAccelerationsNearWalls(reused, nearWall, &fluidPart, &known);
  reused.fluidPairForce = &fluidPart;
  reused.fluidPairForceKnown = &known;
  computeAccelerations(reused);
  const auto& f = film.lattice.fluid;
  EXPECT_GT(std::count(known.begin(), known.end(), 1), 100);
  EXPECT_LT(std::count(known.begin(), known.end(), 1), f.size());
  Real largest = 0, deviation = 0;
  for (Index i = 0; i < f.size(); ++i) {
    largest = std::max(largest, expected[i].norm());
    deviation = std::max(deviation, (f.acceleration[i] - expected[i]).norm());
  }
  EXPECT_GT(largest, 0);
  EXPECT_LT(deviation, 1e-12 * largest);
  Real largestForce = 0, forceDeviation = 0;
  for (std::size_t k = 0; k < expectedWallForce.size(); ++k) {
    largestForce = std::max(largestForce, expectedWallForce[k].norm());
    forceDeviation = std::max(forceDeviation, (wall.force[k] - expectedWallForce[k]).norm());
  }
  EXPECT_GT(largestForce, 0);
  EXPECT_EQ(forceDeviation, 0);  // the wall pairs are evaluated as before
}

}  // namespace

TEST(WallVelocity, FreeSlipGhostsKeepTheTangentialFlowAndReverseTheNormalOne) {
  // Fluid moving uniformly at u over a wall at rest: a no-slip ghost moves at −u (Adami eq. 23), a
  // free-slip ghost keeps u along the wall and reverses only its normal part, so the wall exerts no
  // shear while it stays impermeable.
  FilmOnWall film;
  const Vec3 u(0.3, -0.2, 0.05);
  for (auto& v : film.lattice.fluid.velocity) v = u;
  FluidState noSlip = film.lattice.state();
  extrapolateWallValues(noSlip);
  const std::vector<Vec3> noSlipGhosts = film.lattice.walls[0].velocityForPhase;
  FluidState freeSlip = film.lattice.state();
  freeSlip.wallNoSlip = false;
  extrapolateWallValues(freeSlip);
  const auto& wall = film.lattice.walls[0];
  int reached = 0;
  for (std::size_t k = 0; k < wall.velocityForPhase.size(); ++k) {
    if (wall.wallToFluid.near(static_cast<Index>(k)).empty()) continue;
    ++reached;
    EXPECT_LT((noSlipGhosts[k] + u).norm(), 1e-12);
    EXPECT_LT((wall.velocityForPhase[k] - Vec3(u.x(), u.y(), -u.z())).norm(), 1e-12);
  }
  EXPECT_GT(reached, 100);
}

TEST(WallPressure, EachPhaseSeesTheWallPressureOfItsOwnParticles) {
  // Liquid at ~100 Pa beside gas at ~1 Pa over one wall: each phase's wall pressure is the Adami
  // extrapolation over that phase's particles alone. Mixed, the gas would be pushed with the
  // liquid's pressure over its own density, ρ_l/ρ_g times harder (sph/wall_neighbourhood.hpp).
  FilmOnWall film;
  auto& lattice = film.lattice;
  Material air = testsupport::enclosedWater();
  air.referenceDensity = 1.2;
  air.taitExponent = 1.4;
  lattice.materials = MaterialTable({testsupport::enclosedWater(), air});
  lattice.restDensity.push_back(lattice.restDensity[0] * air.referenceDensity / 1000);
  auto& f = lattice.fluid;
  std::mt19937 rng(4);
  std::uniform_real_distribution<Real> unit(-1, 1);
  for (Index i = 0; i < f.size(); ++i) {
    if (f.position[i].x() < 5 * FilmOnWall::dx) {
      f.phase[i] = 1;
      f.density[i] = 1.2 * (1 + 0.01 * unit(rng));
      f.pressure[i] = 1 + 0.5 * unit(rng);
    }
  }
  lattice.pairwise = PairwiseForceTable(FilmOnWall::cutoff, 2, 1);  // no pairwise force, two phases
  const Vec3 gravity(0, 0, -9.81);
  FluidState state = lattice.state(gravity);
  extrapolateWallValues(state);
  const auto& wall = lattice.walls[0];
  ASSERT_EQ(wall.pressureForPhase.size(), 2 * film.wallPosition.size());
  int both = 0;
  for (std::size_t k = 0; k < film.wallPosition.size(); ++k) {
    Real weight[2] = {0, 0}, sum[2] = {0, 0};
    for (const Index j : wall.wallToFluid.near(static_cast<Index>(k))) {
      const Vec3 r = film.wallPosition[k] - f.position[j];
      const Real W = lattice.kernel.value(r.norm());
      weight[f.phase[j]] += W;
      sum[f.phase[j]] += (f.pressure[j] + f.density[j] * gravity.dot(r)) * W;
    }
    if (weight[0] > 0 && weight[1] > 0) ++both;
    for (int ph = 0; ph < 2; ++ph) {
      const Real expected = weight[ph] > 0 ? sum[ph] / weight[ph] : 0;
      EXPECT_NEAR(wall.pressureForPhase[2 * k + ph], expected, 1e-12 * (1 + std::abs(expected))) << "wall particle " << k;
    }
    // The gas's own pressures (0.5-1.5 Pa) and its hydrostatic term (ρ_g g × 2.8 dx = 0.3 Pa) bound it.
    if (weight[1] > 0) {
      EXPECT_LT(std::abs(wall.pressureForPhase[2 * k + 1]), 2.0) << "gas wall pressure at " << k;
    }
  }
  EXPECT_GT(both, 20);  // wall particles under the boundary between the phases see both
}
