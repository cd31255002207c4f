// Density by the continuity equation (docs/ARCHITECTURE.md, "Density"). See computeDensityRate in
// sph/fluid_equations.hpp for the formula and why a free-surface liquid uses it.
#include "sph/fluid_equations.hpp"

namespace sph {

void computeDensityRate(FluidState& s) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  const Real h = kernel.smoothingLength();
  const int phases = s.materials.size();
  std::vector<Real> diffusionOf(phases), hydrostaticOf(phases), divergenceScaleOf(phases);
  for (int ph = 0; ph < phases; ++ph) {
    const Material& m = s.materials[ph];
    diffusionOf[ph] = s.densityDiffusion * h * m.soundSpeed;
    hydrostaticOf[ph] = s.restDensity[ph] / (m.soundSpeed * m.soundSpeed);
    // Σ_j V_j x_ij ⊗ ∇W_ij on the rest lattice, with V_j = dx³/S: the gradient scale of the momentum
    // equation (which carries one more 1/S from its m_j/ρ_j² form) times S.
    divergenceScaleOf[ph] = s.pressureScale * s.restDensity[ph] / m.referenceDensity;
  }

  forEachRowBalanced(s.fluidNeighbours, n, [&](Index i) {
    const Vec3 xi = f.position[i], ui = f.velocity[i];
    const int phi = f.phase[i];
    const Real rhoi = f.density[i];
    Real divergence = 0, diffusion = 0;
    for (const Index j : s.fluidNeighbours.near(i)) {
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      const Real r2 = rij.squaredNorm();
      const Vec3 gradW = kernel.derivativeOverR(std::sqrt(r2)) * rij;
      const Real Vj = f.mass[j] / f.density[j];
      divergence += Vj * (ui - f.velocity[j]).dot(gradW);
      // Diffusion only within a phase: across an interface the density jump is physical.
      if (f.phase[j] == phi) {
        const Real dynamicDifference = (rhoi - f.density[j]) - hydrostaticOf[phi] * s.gravity.dot(rij);
        diffusion += 2 * Vj * dynamicDifference * rij.dot(gradW) / (r2 + s.eta2);
      }
    }
    for (const auto& w : s.walls)
      for (const Index k : w.fluidToWall.near(i)) {
        const Vec3 rik = s.domain.displacement(xi, w.view.position[k]);
        const Vec3 gradW = kernel.derivativeOverR(rik.norm()) * rik;
        divergence += w.view.volume[k] * (ui - w.view.velocityOf(k)).dot(gradW);
      }
    f.densityRate[i] = rhoi * divergence / divergenceScaleOf[phi] + diffusionOf[phi] * diffusion;
  });
}

}  // namespace sph
