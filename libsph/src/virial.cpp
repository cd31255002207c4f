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
  const Real cutoff = s.pairwise.cutoff();
  std::vector<Mat3> pressureOf(static_cast<std::size_t>(n), Mat3::Zero()), pairwiseOf(static_cast<std::size_t>(n), Mat3::Zero());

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
      if (s.pairwise.enabled() && r < cutoff && r > 0)
        wf += rij * ((s.pairwise.fluidFluid(f.phase[i], f.phase[j]) * pairwiseForceShape(r, cutoff) / r) * rij).transpose();
    }
    // Each pair is visited from both ends: half of it belongs to each particle.
    pressureOf[i] = 0.5 * wp;
    pairwiseOf[i] = 0.5 * wf;
    out.pairwisePressure[i] = f.density[i] / f.mass[i] * wf.trace() / (2 * dim);
    out.pressureForcePressure[i] = f.density[i] / f.mass[i] * wp.trace() / (2 * dim);
  }
  for (Index i = 0; i < n; ++i) {
    out.pressure += pressureOf[i];
    out.pairwise += pairwiseOf[i];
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
