// Hydrostatic tank: a water column settles to p = ρ g (H − z) and stays put.
//
// Set-up: a column 8 particles wide and 24 high (dx = 1 cm, H = 0.24 m; 8 × 8 × 24 in 3D) in a tank of
// fixed wall particles (Adami et al. 2012 boundary), c0 = 10 √(2 g H), Monaghan artificial viscosity
// α = 0.05 (water's own viscosity is negligible at this grid; without it the column does not settle).
// Density by the continuity equation with δ-SPH diffusion (sph::DensityUpdate::Continuity, the
// free-surface treatment of docs/ARCHITECTURE.md): with summation density the truncated kernel
// leaves the top layer without stiffness, and in 3D it sinks into the hollows of the layer below.
// Documented settling phase (sph::SettlingDamping): gravity ramps in over 0.3 s and velocities are
// damped (τ = 0.05 s) until t = 0.6 s. Then the column runs free to t = 1.2 s (about 12 periods
// of its slowest acoustic mode, 4 H / c0).
// Checks at t = 1.2 s: |p − ρ0 g (H − z)| ≤ 0.02 ρ0 g H for particles at least two layers from the free
// surface and from the walls; no particle drifts more than 0.1 dx from t = 0.8 s to 1.2 s; every
// free-surface particle is within 0.1 dx of its place, the initial lattice height lowered by the
// weakly compressible column's own compression g H² / (2 c0²) (0.06 dx here).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/primitives.hpp"

using namespace sph;

namespace hydrostatic {

struct ColumnResult {
  Real worstPressureError = 0;  // / (ρ0 g H)
  Real maxDrift = 0;            // / dx, during the free run
  Real maxSurfaceDisplacement = 0;  // / dx, top layer from its initial place
  Real bottomPressureRatio = 0;     // mean p of the bottom layer / (ρ0 g (H − dx/2))
  Real floorLoadOverWeight = 0;     // vertical force of the fluid on the tank / its weight
  int checked = 0;
};

inline ColumnResult runColumn(int dim) {
  const Real dx = 0.01, g = 9.81;
  const int nx = 8, nz = 24;
  const Real H = nz * dx, width = nx * dx;
  const int up = dim == 3 ? 2 : 1;

  SolverSettings settings;
  settings.dimension = dim;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  settings.gravity[up] = -g;
  settings.damping = {0.3, 0.6, 0.05};
  settings.densityUpdate = DensityUpdate::Continuity;
  Material water;
  water.soundSpeed = 10 * std::sqrt(2 * g * H);
  water.artificialViscosity = 0.05;
  Domain domain;
  Solver solver(settings, MaterialTable({water}), domain);

  const Vec3 lower = Vec3::Zero();
  Vec3 upper(width, dim == 3 ? width : H, dim == 3 ? H : 0.0);
  const Real mass = latticeParticleMass(water.referenceDensity, dx, dim);
  GlobalId id = 0;
  for (const auto& p : latticePoints(lower, upper, dx, dim)) solver.fluid().add(p, Vec3::Zero(), mass, 0, id++);
  std::vector<Vec3> initial = solver.fluid().position;  // indexed by id (ids are 0..n-1 in this order)

  wall::ParticleWall tank("tank");
  const int layers = static_cast<int>(std::ceil(solver.kernel().supportRadius() / dx));
  wall::addTank(tank, lower, upper, layers, dx, dim, /*openTop=*/true, 0);
  solver.addWall(tank);

  auto positionsById = [&] {
    std::vector<Vec3> out(solver.fluid().position.size());
    for (Index i = 0; i < solver.fluid().size(); ++i) out[solver.fluid().id[i]] = solver.fluid().position[i];
    return out;
  };

  while (solver.time() < 0.8) solver.step();
  const auto settled = positionsById();
  while (solver.time() < 1.2) solver.step();
  solver.updateOutputFields();
  const auto final = positionsById();

  ColumnResult r;
  const Real scale = water.referenceDensity * g * H;
  Real bottomSum = 0;
  int bottomCount = 0;
  const auto& f = solver.fluid();
  for (Index i = 0; i < f.size(); ++i) {
    const Vec3 x = f.position[i];
    const Real z = x[up];
    bool awayFromWalls = z > 2 * dx && z < H - 2 * dx;
    for (int k = 0; k < dim; ++k)
      if (k != up) awayFromWalls = awayFromWalls && x[k] > 2 * dx && x[k] < width - 2 * dx;
    if (awayFromWalls) {
      const Real expected = water.referenceDensity * g * (H - z);
      r.worstPressureError = std::max(r.worstPressureError, std::abs(f.pressure[i] - expected) / scale);
      ++r.checked;
    }
    if (initial[f.id[i]][up] < dx) {
      bottomSum += f.pressure[i];
      ++bottomCount;
    }
  }
  r.bottomPressureRatio = bottomSum / bottomCount / (water.referenceDensity * g * (H - 0.5 * dx));
  const Real compression = g * H * H / (2 * water.soundSpeed * water.soundSpeed);
  for (std::size_t k = 0; k < final.size(); ++k) {
    r.maxDrift = std::max(r.maxDrift, (final[k] - settled[k]).norm() / dx);
    if (initial[k][up] > H - dx) {
      Vec3 place = initial[k];
      place[up] -= compression;
      r.maxSurfaceDisplacement = std::max(r.maxSurfaceDisplacement, (final[k] - place).norm() / dx);
    }
  }
  r.floorLoadOverWeight = -tank.totalFluidForce()[up] / (totalMass(f) * g);
  std::cout << dim << "D hydrostatic column (" << f.size() << " fluid, " << tank.size() << " wall particles, "
            << solver.stepCount() << " steps): worst |p - rho g (H - z)| / (rho g H) = " << r.worstPressureError
            << " over " << r.checked << " particles; bottom-layer pressure / rho g (H - dx/2) = " << r.bottomPressureRatio
            << "; max drift in the free run = " << r.maxDrift << " dx; max free-surface displacement = "
            << r.maxSurfaceDisplacement << " dx; floor load / weight = " << r.floorLoadOverWeight << "\n";
  return r;
}
}  // namespace hydrostatic
