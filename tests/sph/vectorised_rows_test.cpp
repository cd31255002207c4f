// The AVX2 row sums (src/fluid_rows_avx2.cpp) against the scalar loops, the reference. Force pass:
// the same accelerations to round-off (1e-12 of the largest) on a jittered two-phase lattice with
// random velocities, densities and pressures, for every switch the row loop is instantiated for
// (pairwise force, periodic axes, artificial viscosity) and both kernels. Skipped on a processor
// without AVX2 and FMA, where the scalar loop is the only one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "../support/lattice_fixture.hpp"
#include "sph/pairwise_force.hpp"

using namespace sph;
using testsupport::LatticeFluid;

namespace {

struct Case {
  KernelType kernel;
  bool pairwise, periodic, artificial;
  PairForceProfile profile = PairForceProfile::Cosine;
};

// The accelerations of the case's lattice, by the vectorised or the scalar rows, from a list whose rows
// are split at the kernel support (near part first, NeighbourList::near) or whole. `farEntries` gets the
// number of entries beyond the near parts.
// With `inertGas` the second phase has no pairwise strength with either phase but `gasSelfStrength`
// with itself (0: a gas of the default table, whose rows the force pass skips for the pairwise force).
struct GasTable {
  bool inertGas = false;
  Real gasSelfStrength = 0;
  long long* evaluated = nullptr;  //!< the list entries the force pass evaluated
};
// Adds an air phase to the lattice (its artificial viscosity `airArtificial`), jitters it, and gives
// every particle right of x = splitX phase 1 and random velocities, densities and pressures.
void makeTwoPhaseState(LatticeFluid& lattice, Real dx, Real splitX, Real airArtificial, unsigned jitterSeed, unsigned seed) {
  Material air = lattice.materials[0];
  air.name = "air";
  air.referenceDensity = 1.2;
  air.dynamicViscosity = 1.8e-5;
  air.artificialViscosity = airArtificial;
  lattice.materials.add(air);
  lattice.restDensity.push_back(air.referenceDensity);
  lattice.jitter(0.15 * dx, jitterSeed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> unit(-1, 1);
  auto& f = lattice.fluid;
  for (Index i = 0; i < f.size(); ++i) {
    f.phase[i] = f.position[i].x() > splitX ? 1 : 0;
    const Real rho0 = lattice.materials[f.phase[i]].referenceDensity;
    f.velocity[i] = 0.3 * Vec3(unit(rng), unit(rng), unit(rng));
    f.density[i] = rho0 * (1 + 0.02 * unit(rng));
    f.mass[i] = rho0 * dx * dx * dx;
    f.pressure[i] = 200 * unit(rng);
  }
}

std::vector<Vec3> accelerations(const Case& c, bool vectorised, bool splitRows, Index* farEntries = nullptr,
                                GasTable gas = {}) {
  const Real dx = 0.01;
  Domain domain;
  domain.lower = Vec3(0, 0, 0);
  domain.upper = Vec3(12 * dx, 8 * dx, 12 * dx);  // periodic axes ≥ 3 cutoffs
  if (c.periodic) domain.periodic = {true, false, true};
  Material water = testsupport::enclosedWater();
  water.artificialViscosity = c.artificial ? 0.3 : 0;
  LatticeFluid lattice(3, dx, domain.lower + Vec3::Constant(0.5 * dx), domain.upper, domain, water, c.kernel);
  makeTwoPhaseState(lattice, dx, 7 * dx, c.artificial ? 0.1 : 0, 11, 5);
  auto& f = lattice.fluid;
  // The pairwise cutoff reaches beyond the kernel support: the lists must reach it too.
  const Real cutoff = 3.5 * dx;
  if (c.pairwise) {
    lattice.pairwise = PairwiseForceTable(PairForceLaw(c.profile, cutoff), 2, 1);
    lattice.pairwise.setFluidFluid(0, 0, 2e-6);
    lattice.pairwise.setFluidFluid(0, 1, gas.inertGas ? 0 : 0.5e-6);
    lattice.pairwise.setFluidFluid(1, 1, gas.inertGas ? gas.gasSelfStrength : 0);
  }
  const Real radius = c.pairwise ? cutoff : lattice.kernel.supportRadius();
  lattice.grid.build(f.position, radius, domain, 3);
  lattice.neighbours.build(lattice.grid, f.position, f.position, true,
                           c.pairwise && splitRows ? lattice.kernel.supportRadius() : 0);
  if (farEntries) {
    *farEntries = 0;
    for (Index i = 0; i < f.size(); ++i)
      *farEntries += static_cast<Index>(lattice.neighbours.of(i).size() - lattice.neighbours.near(i).size());
  }

  FluidState state = lattice.state(Vec3(0, 0, -9.81));
  state.vectorisedRows = vectorised;
  const long long evaluated = computeAccelerations(state);
  if (gas.evaluated) *gas.evaluated = evaluated;
  return f.acceleration;
}

// Largest |a − reference| over the particles, relative to the largest |reference|.
Real relativeDeviation(const std::vector<Vec3>& a, const std::vector<Vec3>& reference) {
  Real largest = 0, deviation = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    largest = std::max(largest, reference[i].norm());
    deviation = std::max(deviation, (a[i] - reference[i]).norm());
  }
  return deviation / largest;
}

Real vectorisedDeviation(const Case& c) {
  return relativeDeviation(accelerations(c, true, true), accelerations(c, false, true));
}

}  // namespace

TEST(VectorisedRows, MatchTheScalarLoopForEverySwitch) {
  if (!vectorisedRowsAvailable()) GTEST_SKIP() << "no AVX2 + FMA on this processor";
  for (const KernelType kernel : {KernelType::WendlandC2, KernelType::CubicSpline})
    for (const bool pairwise : {false, true})
      for (const bool periodic : {false, true})
        for (const bool artificial : {false, true})
          for (const PairForceProfile profile : {PairForceProfile::Cosine, PairForceProfile::Quartic}) {
            if (!pairwise && profile != PairForceProfile::Cosine) continue;
            const Case c{kernel, pairwise, periodic, artificial, profile};
            const Real deviation = vectorisedDeviation(c);
            // Measured ~5e-16 to 1e-15: the sums differ only in their order and fused multiply-adds.
            EXPECT_LT(deviation, 1e-12)
                << "kernel " << (kernel == KernelType::WendlandC2 ? "Wendland" : "cubic") << " pairwise " << pairwise
                << " periodic " << periodic << " artificial " << artificial << " quartic " << (profile == PairForceProfile::Quartic);
            EXPECT_GT(deviation, 0) << "bit-identical: the vectorised rows did not run";
          }
}

// With PF-SPH the force pass sums only the pairwise force over a row's far part (beyond the kernel
// support + skin when the list was built). The same accelerations from whole rows, both loops.
TEST(VectorisedRows, SplitRowsMatchWholeRows) {
  for (const KernelType kernel : {KernelType::WendlandC2, KernelType::CubicSpline})
    for (const bool periodic : {false, true})
      for (const bool vectorised : {false, true}) {
        if (vectorised && !vectorisedRowsAvailable()) continue;
        const Case c{kernel, true, periodic, true};
        Index farEntries = 0;
        const auto split = accelerations(c, vectorised, true, &farEntries);
        EXPECT_GT(farEntries, 0) << "no row has a far part: the split is not tested";
        // Measured 2e-17 to 3e-16: the pairwise sum is added in another order.
        EXPECT_LT(relativeDeviation(split, accelerations(c, vectorised, false)), 1e-12)
            << "kernel " << (kernel == KernelType::WendlandC2 ? "Wendland" : "cubic") << " periodic " << periodic
            << " vectorised " << vectorised;
      }
}

// A phase with no pairwise strength (a gas under the default table) skips the pairwise force and its
// rows' far parts. The same accelerations as when that gas carries a negligible strength (1e-300 N)
// with itself, which makes its rows sum everything, both loops.
TEST(VectorisedRows, InertGasRowsSkipOnlyZeros) {
  for (const KernelType kernel : {KernelType::WendlandC2, KernelType::CubicSpline})
    for (const bool vectorised : {false, true}) {
      if (vectorised && !vectorisedRowsAvailable()) continue;
      const Case c{kernel, true, false, true};
      long long skippedEntries = 0, summedEntries = 0;
      const auto skipped = accelerations(c, vectorised, true, nullptr, {true, 0, &skippedEntries});
      const auto summed = accelerations(c, vectorised, true, nullptr, {true, 1e-300, &summedEntries});
      EXPECT_LT(skippedEntries, summedEntries) << "the gas rows' far parts were not skipped";
      EXPECT_EQ(relativeDeviation(skipped, summed), 0)
          << "kernel " << (kernel == KernelType::WendlandC2 ? "Wendland" : "cubic") << " vectorised " << vectorised;
    }
}

// Density summation: the fluid and the wall sums, a wall slab under the lattice, both kernels, with
// and without periodic axes; the same densities to 1e-13 relative.
TEST(VectorisedRows, DensitySumsMatchTheScalarLoop) {
  if (!vectorisedRowsAvailable()) GTEST_SKIP() << "no AVX2 + FMA on this processor";
  for (const KernelType kernelType : {KernelType::WendlandC2, KernelType::CubicSpline})
    for (const bool periodic : {false, true}) {
      const Real dx = 0.01;
      Domain domain;
      domain.lower = Vec3(0, 0, -3 * dx);
      domain.upper = Vec3(12 * dx, 12 * dx, 8 * dx);
      if (periodic) domain.periodic = {true, true, false};
      LatticeFluid lattice(3, dx, Vec3(0.5 * dx, 0.5 * dx, 0.5 * dx), Vec3(12 * dx, 12 * dx, 6 * dx), domain,
                           testsupport::enclosedWater(), kernelType);
      lattice.jitter(0.2 * dx, 3);
      // Three layers of wall particles below z = 0.
      std::vector<Vec3> wallPosition, wallNormal;
      std::vector<Real> wallVolume;
      std::vector<int> wallSurface;
      for (const auto& p : latticePoints(Vec3(0.5 * dx, 0.5 * dx, -2.5 * dx), Vec3(12 * dx, 12 * dx, 0), dx, 3)) {
        wallPosition.push_back(p);
        wallNormal.emplace_back(0, 0, 1);
        wallVolume.push_back(dx * dx * dx * (1 + 0.1 * std::sin(100 * p.x())));
        wallSurface.push_back(0);
      }
      WallNeighbourhood wall;
      wall.view = WallParticlesView{wallPosition, {}, {}, wallNormal, wallVolume, wallSurface};
      const Real radius = lattice.kernel.supportRadius();
      CellGrid wallGrid;
      wallGrid.build(wallPosition, radius, domain, 3);
      wall.fluidToWall.build(wallGrid, wallPosition, lattice.fluid.position, false);
      lattice.walls.push_back(std::move(wall));

      FluidState state = lattice.state();
      state.vectorisedRows = false;
      sumDensity(state);
      const std::vector<Real> scalar = lattice.fluid.density;
      state.vectorisedRows = true;
      sumDensity(state);
      Real deviation = 0;
      for (Index i = 0; i < lattice.fluid.size(); ++i)
        deviation = std::max(deviation, std::abs(lattice.fluid.density[i] - scalar[i]) / scalar[i]);
      EXPECT_LT(deviation, 1e-13) << "kernel " << (kernelType == KernelType::WendlandC2 ? "Wendland" : "cubic") << " periodic " << periodic;
      EXPECT_GT(deviation, 0) << "bit-identical: the vectorised rows did not run";
    }
}

// The fluid–wall pairs of the force pass (simd::wallPairAccelerations) against the scalar
// wallPairAcceleration: a two-phase jittered lattice over a wall slab of three surface ids (the third
// beyond the pairwise table), random boundary values per (wall particle, phase) and a moving wall, for
// both kernels, with and without periodic axes, artificial viscosity and the pairwise force. The fluid
// accelerations and the force on every wall particle to 1e-12 of the largest.
TEST(VectorisedRows, WallPairsMatchTheScalarLoop) {
  if (!vectorisedRowsAvailable()) GTEST_SKIP() << "no AVX2 + FMA on this processor";
  for (const KernelType kernelType : {KernelType::WendlandC2, KernelType::CubicSpline})
    for (const bool periodic : {false, true})
      for (const bool artificial : {false, true})
        for (const int variant : {0, 1, 2}) {  // no pairwise force, the cosine, the quartic
          const bool pairwise = variant > 0;
          const PairForceProfile profile = variant == 2 ? PairForceProfile::Quartic : PairForceProfile::Cosine;
          const Real dx = 0.01, cutoff = 3.5 * dx;
          Domain domain;
          domain.lower = Vec3(0, 0, -4 * dx);
          domain.upper = Vec3(12 * dx, 12 * dx, 8 * dx);
          if (periodic) domain.periodic = {true, true, false};
          Material water = testsupport::enclosedWater();
          water.artificialViscosity = artificial ? 0.3 : 0;
          LatticeFluid lattice(3, dx, Vec3(0.5 * dx, 0.5 * dx, 0.5 * dx), Vec3(12 * dx, 12 * dx, 6 * dx), domain, water,
                               kernelType);
          makeTwoPhaseState(lattice, dx, 8 * dx, water.artificialViscosity, 4, 8);
          std::mt19937 rng(9);
          std::uniform_real_distribution<Real> unit(-1, 1);
          auto& f = lattice.fluid;
          std::vector<Vec3> wallPosition, wallNormal, wallVelocity;
          std::vector<Real> wallVolume;
          std::vector<int> wallSurface;
          for (const auto& p : latticePoints(Vec3(0.5 * dx, 0.5 * dx, -3.5 * dx), Vec3(12 * dx, 12 * dx, 0), dx, 3)) {
            wallPosition.push_back(p);
            wallNormal.emplace_back(0, 0, 1);
            wallVelocity.emplace_back(0.1, -0.05, 0.02);
            wallVolume.push_back(dx * dx * dx * (1 + 0.1 * std::sin(100 * p.x())));
            wallSurface.push_back(p.y() < 4 * dx ? 0 : (p.y() < 8 * dx ? 1 : 2));
          }
          if (pairwise) {
            lattice.pairwise = PairwiseForceTable(PairForceLaw(profile, cutoff), 2, 2);
            lattice.pairwise.setFluidFluid(0, 0, 2e-6);
            lattice.pairwise.setFluidWall(0, 0, 0.7e-6);
            lattice.pairwise.setFluidWall(0, 1, 1.5e-6);
          }
          const Real radius = pairwise ? cutoff : lattice.kernel.supportRadius();
          const Real nearRadius = pairwise ? lattice.kernel.supportRadius() : 0;
          lattice.grid.build(f.position, radius, domain, 3);
          lattice.neighbours.build(lattice.grid, f.position, f.position, true, nearRadius);
          WallNeighbourhood wall;
          wall.view = WallParticlesView{wallPosition, wallVelocity, {}, wallNormal, wallVolume, wallSurface};
          CellGrid wallGrid;
          wallGrid.build(wallPosition, radius, domain, 3);
          wall.fluidToWall.build(wallGrid, wallPosition, f.position, false, nearRadius);
          const std::size_t entries = wallPosition.size() * 2;
          for (std::size_t e = 0; e < entries; ++e) {
            wall.pressureForPhase.push_back(150 * unit(rng));
            wall.velocityForPhase.push_back(0.2 * Vec3(unit(rng), unit(rng), unit(rng)));
            wall.volumeForPhase.push_back(dx * dx * dx * (1 + 0.02 * unit(rng)));
          }
          lattice.walls.push_back(std::move(wall));

          FluidState state = lattice.state(Vec3(0, 0, -9.81));
          state.vectorisedRows = false;
          computeAccelerations(state);
          const std::vector<Vec3> scalar = f.acceleration, scalarWallForce = lattice.walls[0].force;
          state.vectorisedRows = true;
          computeAccelerations(state);
          const std::string label = std::string(kernelType == KernelType::WendlandC2 ? "Wendland" : "cubic") +
                                    (periodic ? " periodic" : "") + (artificial ? " artificial" : "") +
                                    (pairwise ? " pairwise" : "") + (variant == 2 ? " quartic" : "");
          const Real deviation = relativeDeviation(f.acceleration, scalar);
          EXPECT_LT(deviation, 1e-12) << label;
          EXPECT_GT(deviation, 0) << label << ": bit-identical, the vectorised rows did not run";
          const Real wallDeviation = relativeDeviation(lattice.walls[0].force, scalarWallForce);
          EXPECT_LT(wallDeviation, 1e-12) << label;
          EXPECT_GT(wallDeviation, 0) << label << ": bit-identical wall forces, the vectorised wall pairs did not run";
        }
}
