#include "sph/fluid_equations.hpp"
#include "sph/pair_terms.hpp"

namespace sph {

namespace {
// Acceleration of fluid particle i due to wall particle k: one expression for action and reaction.
inline Vec3 wallPairAcceleration(const FluidState& s, const Kernel& kernel, const WallNeighbourhood& w, Index i,
                                 Index k, Real mui) {
  const auto& f = s.fluid;
  const Vec3 rik = s.domain.displacement(f.position[i], w.view.position[k]);
  const Vec3 gradW = kernel.derivativeOverR(rik.norm()) * rik;
  const Real Vk = w.view.volume[k];
  // The wall particle carries fluid i's own viscosity (its phase's no-slip partner).
  return pressureAcceleration(Vk, f.pressure[i], w.pressure[k], f.density[i], gradW) +
         viscousAcceleration(Vk, mui, mui, f.density[i], rik, gradW, s.eta2, f.velocity[i] - w.velocity[k]);
}
}  // namespace

void computeAccelerations(FluidState& s) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  std::vector<Real> viscosityOf(static_cast<std::size_t>(s.materials.size()));
  for (int ph = 0; ph < s.materials.size(); ++ph) viscosityOf[ph] = s.materials[ph].dynamicViscosity;

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i], ui = f.velocity[i];
    const Real pi = f.pressure[i], rhoi = f.density[i], mui = viscosityOf[f.phase[i]];
    Vec3 a = s.gravity;
    for (const Index j : s.fluidNeighbours.of(i)) {
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      const Vec3 gradW = kernel.derivativeOverR(rij.norm()) * rij;
      const Real Vj = f.mass[j] / f.density[j];
      a += pressureAcceleration(Vj, pi, f.pressure[j], rhoi, gradW);
      a += viscousAcceleration(Vj, mui, viscosityOf[f.phase[j]], rhoi, rij, gradW, s.eta2, ui - f.velocity[j]);
    }
    for (const auto& w : s.walls)
      for (const Index k : w.fluidToWall.of(i)) a += wallPairAcceleration(s, kernel, w, i, k, mui);
    f.acceleration[i] = a;
  }

  // Reaction on each wall particle: gathered over its fluid neighbours with the same pair
  // expression, so fluid and wall momentum balance to round-off and no thread writes shared data.
  for (auto& w : s.walls) {
    const Index nw = static_cast<Index>(w.view.size());
    w.force.assign(static_cast<std::size_t>(nw), Vec3::Zero());
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nw; ++k) {
      Vec3 F = Vec3::Zero();
      for (const Index i : w.wallToFluid.of(k)) {
        if (i >= n) continue;  // halo copies are another owner's to account for
        F -= f.mass[i] * wallPairAcceleration(s, kernel, w, i, k, viscosityOf[f.phase[i]]);
      }
      w.force[k] = F;
    }
  }
}

}  // namespace sph
