#include "sph/fluid_equations.hpp"
#include "sph/pair_terms.hpp"

namespace sph {

namespace {
// Pairwise force of seed eq. (7) per unit strength, as a vector along r_ij (zero beyond the cutoff):
// cos(3π r / (2 H)) r_ij / r. Repulsive (along r_ij) below H/3, attractive beyond.
inline Vec3 pairwiseDirection(const Vec3& rij, Real r, Real cutoff) {
  if (r >= cutoff || r <= 0) return Vec3::Zero();
  return (pairwiseForceShape(r, cutoff) / r) * rij;
}

// Acceleration of fluid particle i due to wall particle k: one expression for action and reaction.
inline Vec3 wallPairAcceleration(const FluidState& s, const Kernel& kernel, const WallNeighbourhood& w, Index i,
                                 Index k, Real mui) {
  const auto& f = s.fluid;
  const Vec3 rik = s.domain.displacement(f.position[i], w.view.position[k]);
  const Real r = rik.norm();
  const Vec3 gradW = kernel.derivativeOverR(r) * rik;
  const int phases = s.materials.size();
  const Real Vk = w.volumeForPhase[static_cast<std::size_t>(k) * phases + f.phase[i]];
  const Vec3 uik = f.velocity[i] - w.velocity[k];
  const Material& m = s.materials[f.phase[i]];
  // The wall particle carries fluid i's own properties: mass ρref V_w, its EOS density, viscosity.
  const Real wallMass = m.referenceDensity * w.view.volume[k];
  const Real wallDensity = wallMass / Vk;
  Vec3 a = Vec3::Zero();
  if (s.pairwise.enabled()) {
    const Real strength = s.pairwise.fluidWall(f.phase[i], w.view.surface[k]);
    if (strength != 0) a = (strength / f.mass[i]) * pairwiseDirection(rik, r, s.pairwise.cutoff());
  }
  return a + pressureAcceleration(Vk, f.pressure[i], w.pressure[k], f.density[i], gradW) / s.pressureScale +
         viscousAcceleration(Vk, mui, mui, f.density[i], rik, gradW, s.eta2, uik) / s.viscousScale +
         artificialViscosityAcceleration(wallMass, m.artificialViscosity, m.soundSpeed, kernel.smoothingLength(),
                                         0.5 * (f.density[i] + wallDensity), rik, uik, gradW, s.eta2);
}
}  // namespace

void computeAccelerations(FluidState& s) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  const int phases = s.materials.size();
  std::vector<Real> viscosityOf(phases), soundSpeedOf(phases), alphaOf(phases);
  for (int ph = 0; ph < phases; ++ph) {
    viscosityOf[ph] = s.materials[ph].dynamicViscosity;
    soundSpeedOf[ph] = s.materials[ph].soundSpeed;
    alphaOf[ph] = s.materials[ph].artificialViscosity;
  }
  const Real h = kernel.smoothingLength();
  const bool pairwise = s.pairwise.enabled();
  const Real cutoff = s.pairwise.cutoff();

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i], ui = f.velocity[i];
    const int phi = f.phase[i];
    const Real pi = f.pressure[i], rhoi = f.density[i], mui = viscosityOf[phi];
    Vec3 pressureSum = Vec3::Zero(), viscousSum = Vec3::Zero(), pairForce = Vec3::Zero(), a = s.gravity;
    for (const Index j : s.fluidNeighbours.of(i)) {
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      const Real r = rij.norm();
      if (pairwise) pairForce += s.pairwise.fluidFluid(phi, f.phase[j]) * pairwiseDirection(rij, r, cutoff);
      const Vec3 gradW = kernel.derivativeOverR(r) * rij;
      const Real Vj = f.mass[j] / f.density[j];
      pressureSum += pressureAcceleration(Vj, pi, f.pressure[j], rhoi, gradW);
      const int phj = f.phase[j];
      const Vec3 uij = ui - f.velocity[j];
      viscousSum += viscousAcceleration(Vj, mui, viscosityOf[phj], rhoi, rij, gradW, s.eta2, uij);
      a += artificialViscosityAcceleration(f.mass[j], 0.5 * (alphaOf[phi] + alphaOf[phj]),
                                           0.5 * (soundSpeedOf[phi] + soundSpeedOf[phj]), h,
                                           0.5 * (rhoi + f.density[j]), rij, uij, gradW, s.eta2);
    }
    a += pressureSum / s.pressureScale + viscousSum / s.viscousScale + pairForce / f.mass[i];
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
