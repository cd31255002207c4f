#include "sph/continuum_surface_force.hpp"

#include <cmath>

namespace sph {

long long computeColourNormals(const FluidState& s, const ContinuumSurfaceForceSettings& o, std::vector<Vec3>& normal) {
  const auto& f = s.fluid;
  const Index n = f.ownedCount();
  normal.assign(static_cast<std::size_t>(f.size()), Vec3::Zero());
  long long visits = 0;
#pragma omp parallel for schedule(static) reduction(+ : visits)
  for (Index i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i];
    Vec3 gradient = Vec3::Zero();
    const auto row = s.fluidNeighbours.near(i);
    visits += static_cast<long long>(row.size());
    for (const Index j : row) {
      if (f.phase[j] != o.liquidPhase) continue;  // c_j = 0
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      gradient += (f.mass[j] / f.density[j] * s.kernel.derivativeOverR(rij.norm())) * rij;
    }
    normal[static_cast<std::size_t>(i)] = -gradient;
  }
  return visits;
}

long long computeSurfaceCurvature(const FluidState& s, const ContinuumSurfaceForceSettings& o, const std::vector<Vec3>& normal,
                                  std::vector<Real>& curvature) {
  const auto& f = s.fluid;
  const Index n = f.ownedCount();
  curvature.assign(static_cast<std::size_t>(f.size()), 0);
  const Real resolved = o.normalThreshold / s.kernel.smoothingLength();
  const Real d = s.kernel.dimension();
  long long visits = 0;
#pragma omp parallel for schedule(static) reduction(+ : visits)
  for (Index i = 0; i < n; ++i) {
    const Vec3 ni = normal[static_cast<std::size_t>(i)];
    const Real length = ni.norm();
    if (!(length > resolved)) continue;
    const Vec3 unitI = ni / length;
    const Vec3 xi = f.position[i];
    Real divergence = 0, tangential = 0;
    const auto row = s.fluidNeighbours.near(i);
    visits += static_cast<long long>(row.size());
    for (const Index j : row) {
      const Vec3& nj = normal[static_cast<std::size_t>(j)];
      const Real lengthJ = nj.norm();
      if (!(lengthJ > resolved)) continue;
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      const Real r = rij.norm();
      const Real dWdrOverR = s.kernel.derivativeOverR(r);
      if (dWdrOverR == 0) continue;
      const Real Vj = f.mass[j] / f.density[j];
      divergence += Vj * dWdrOverR * (nj / lengthJ - unitI).dot(rij);
      const Real normalPart = rij.dot(unitI);
      tangential -= Vj * dWdrOverR * (r * r - normalPart * normalPart);
    }
    if (tangential > 0) curvature[static_cast<std::size_t>(i)] = (d - 1) * divergence / tangential;
  }
  return visits;
}

long long addContinuumSurfaceForce(const FluidState& s, const ContinuumSurfaceForceSettings& o, const std::vector<Vec3>& normal,
                                   const std::vector<Real>& curvature) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Real resolved = o.normalThreshold / s.kernel.smoothingLength();
  const Real factor = o.freeSurface ? 2 : 1;
  long long visits = 0;
#pragma omp parallel for schedule(static) reduction(+ : visits)
  for (Index i = 0; i < n; ++i) {
    const Vec3 ni = normal[static_cast<std::size_t>(i)];
    if (!(ni.norm() > resolved)) continue;
    // κ averaged over the resolved neighbours (Shepard): one particle's κ carries the noise of its
    // neighbours' normals, at the scale 1/dx, far above the curvature 1/R of the interface.
    const Vec3 xi = f.position[i];
    Real weight = s.kernel.value(0) * f.mass[i] / f.density[i];
    Real sum = weight * curvature[static_cast<std::size_t>(i)];
    const auto row = s.fluidNeighbours.near(i);
    visits += static_cast<long long>(row.size());
    for (const Index j : row) {
      if (!(normal[static_cast<std::size_t>(j)].norm() > resolved)) continue;
      const Real w = s.kernel.value(s.domain.displacement(xi, f.position[j]).norm()) * f.mass[j] / f.density[j];
      weight += w;
      sum += w * curvature[static_cast<std::size_t>(j)];
    }
    const Real kappa = sum / weight;
    f.acceleration[i] -= (factor * o.surfaceTension * kappa / f.density[i]) * ni;
  }
  return visits;
}

}  // namespace sph
