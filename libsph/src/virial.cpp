#include "sph/virial.hpp"

#include "sph/pair_terms.hpp"

namespace sph {

PairVirial pairVirial(const FluidState& s) {
  const auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  const int dim = kernel.dimension();
  PairVirial out;
  out.pairwisePressure.assign(static_cast<std::size_t>(n), 0);
  out.pressureForcePressure.assign(static_cast<std::size_t>(n), 0);
  out.particlePressureVirial.assign(static_cast<std::size_t>(n), Mat3::Zero());
  out.particlePairwiseVirial.assign(static_cast<std::size_t>(n), Mat3::Zero());
  out.wallPressureForce.assign(static_cast<std::size_t>(n), Vec3::Zero());
  out.wallPairwiseForce.assign(static_cast<std::size_t>(n), Vec3::Zero());
  const int phases = s.materials.size();
  const PairForceLaw& law = s.pairwise.law();

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i];
    Mat3 wp = Mat3::Zero(), wf = Mat3::Zero();
    for (const Index j : s.fluidNeighbours.of(i)) {
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      const Real r = rij.norm();
      const Vec3 gradW = kernel.derivativeOverR(r) * rij;
      const Vec3 Fp = f.mass[i] * pressureAcceleration(f.mass[j] / f.density[j], f.pressure[i], f.pressure[j], f.density[i], gradW) /
                      s.pressureScale;
      wp += rij * Fp.transpose();
      if (s.pairwise.enabled()) wf += rij * (law.forceOverDistance(s.pairwise.fluidFluid(f.phase[i], f.phase[j]), r) * rij).transpose();
    }
    // Each pair is visited from both ends: half of it belongs to each particle.
    out.particlePressureVirial[i] = 0.5 * wp;
    out.particlePairwiseVirial[i] = 0.5 * wf;
    // The wall pairs as the momentum equation evaluates them (momentum_equation.cpp, wallPairAcceleration):
    // the wall particle carries the pressure and volume phase(i) sees.
    Vec3 wallPressureSum = Vec3::Zero(), wallPairwiseSum = Vec3::Zero();
    for (const auto& w : s.walls)
      for (const Index k : w.fluidToWall.of(i)) {
        const Vec3 rik = s.domain.displacement(xi, w.view.position[k]);
        const Real r = rik.norm();
        const Real dWdrOverR = kernel.derivativeOverR(r);
        if (dWdrOverR != 0) {
          const auto seen = static_cast<std::size_t>(k) * phases + f.phase[i];
          const Vec3 F = f.mass[i] *
                         pressureAcceleration(w.volumeForPhase[seen], f.pressure[i], w.pressureForPhase[seen], f.density[i], dWdrOverR * rik) /
                         s.pressureScale;
          wallPressureSum += F;
        }
        if (s.pairwise.enabled()) wallPairwiseSum += law.forceOverDistance(s.pairwise.fluidWall(f.phase[i], w.view.surface[k]), r) * rik;
      }
    out.wallPressureForce[i] = wallPressureSum;
    out.wallPairwiseForce[i] = wallPairwiseSum;
    out.pairwisePressure[i] = f.density[i] / f.mass[i] * wf.trace() / (2 * dim);
    out.pressureForcePressure[i] = f.density[i] / f.mass[i] * wp.trace() / (2 * dim);
  }
  for (Index i = 0; i < n; ++i) {
    out.pressure += out.particlePressureVirial[i];
    out.pairwise += out.particlePairwiseVirial[i];
    out.kinetic += f.mass[i] * f.velocity[i] * f.velocity[i].transpose();
  }
  return out;
}

Real slabSurfaceTension(const PairVirial& virial, int normalAxis, Real crossSection, int dimension) {
  const Mat3 W = virial.total();
  Real tangential = 0;
  for (int k = 0; k < dimension; ++k)
    if (k != normalAxis) tangential += W(k, k) / (dimension - 1);
  return (W(normalAxis, normalAxis) - tangential) / (2 * crossSection);
}

}  // namespace sph
