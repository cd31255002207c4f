#pragma once
// Test helper: fluid particles on a lattice with neighbour lists, ready for the equation stages.
#include <random>
#include <vector>

#include "sph/fluid_equations.hpp"
#include "sph/lattice.hpp"
#include "sph/material.hpp"
#include "sph/solver.hpp"

namespace testsupport {

using namespace sph;

//! Water (ρ0 = 1000, μ = 1e-3, c0 = 20) filling its kernels on all sides (no free-surface treatment).
inline Material enclosedWater() {
  Material m;
  m.referenceDensity = 1000;
  m.dynamicViscosity = 1e-3;
  m.soundSpeed = 20;
  m.bordersVacuum = false;
  return m;
}

struct LatticeFluid {
  LatticeFluid(int dim, Real dx, const Vec3& lower, const Vec3& upper, const Domain& dom, const Material& water,
               KernelType type = KernelType::WendlandC2, Real hOverDx = SolverSettings{}.smoothingLengthRatio)
      : kernel(type, dim, hOverDx * dx), domain(dom), materials({water}) {
    restDensity = {water.referenceDensity * latticeKernelSum(kernel, dx)};
    scales = latticeOperatorScales(kernel, dx, SolverSettings{}.viscosityEtaRatio * kernel.smoothingLength());
    const Real m = latticeParticleMass(water.referenceDensity, dx, dim);
    GlobalId id = 0;
    for (const auto& p : latticePoints(lower, upper, dx, dim)) fluid.add(p, Vec3::Zero(), m, 0, id++);
    grid.build(fluid.position, kernel.supportRadius(), domain, dim);
    neighbours.build(grid, fluid.position, fluid.position, true);
  }

  FluidState state(const Vec3& gravity = Vec3::Zero()) {
    const Real eta = 0.1 * kernel.smoothingLength();
    return FluidState{kernel, domain,  materials, restDensity,    fluid,         neighbours,
                      walls,  gravity, eta * eta, scales.pressure, scales.viscous, pairwise};
  }

  //! Moves every particle by a uniform random offset of up to ±amplitude per axis and rebins.
  void jitter(Real amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-amplitude, amplitude);
    const int dim = kernel.dimension();
    for (auto& x : fluid.position)
      for (int k = 0; k < dim; ++k) x[k] += u(rng);
    grid.build(fluid.position, kernel.supportRadius(), domain, dim);
    neighbours.build(grid, fluid.position, fluid.position, true);
  }

  Kernel kernel;
  Domain domain;
  LatticeOperatorScales scales;
  MaterialTable materials;
  std::vector<Real> restDensity;
  FluidParticles fluid;
  CellGrid grid;
  NeighbourList neighbours;
  std::vector<WallNeighbourhood> walls;
  PairwiseForceTable pairwise;
};

}  // namespace testsupport
