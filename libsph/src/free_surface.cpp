// Free-surface pressure of a liquid that borders vacuum (docs/ARCHITECTURE.md, "Free surface").
//
// Summation density (seed eq. 4) cannot tell a particle that misses neighbours above a free surface
// from one that is expanded: the surface layer reads 20-40 % low. Its Tait pressure is therefore not
// used; like the wall pressure of Adami, Hu & Adams (2012), it is extrapolated from the neighbours
// whose kernel is full, with the hydrostatic correction:
//   p_i = max(0, Σ_j [p_j + ρ_j g·(x_i − x_j)] W_ij / Σ_j W_ij),  j interior (completeness ≥ threshold).
// Without this, clipping alone lets the surface layers collapse by about half a particle spacing
// before they carry pressure, and lets surface particles slide into walls at the contact line.
#include <algorithm>

#include "sph/fluid_equations.hpp"

namespace sph {

namespace {
// The surface layer of a phase is extrapolated only where no pairwise cohesion acts on it. With
// surface tension (seed eq. 7) the pressure drops across the surface layer by the Laplace jump and
// the cohesive pair forces hold that layer; the extrapolated bulk pressure would push it off (a flat
// slab then disintegrates), so such a phase keeps its Tait pressure, clipped at zero.
bool extrapolatesSurfacePressure(const FluidState& s, int phase) {
  return s.materials[phase].bordersVacuum && !(s.pairwise.enabled() && s.pairwise.fluidFluid(phase, phase) != 0);
}
}  // namespace

CompletenessPass computeKernelCompleteness(FluidState& s, std::vector<Real>& completeness, bool densityJustSummed) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  bool any = false;
  for (int ph = 0; ph < s.materials.size(); ++ph) any = any || extrapolatesSurfacePressure(s, ph);
  completeness.assign(static_cast<std::size_t>(f.size()), 1);
  if (!any) return {};

  // Interior particles need no sum (most of them: the pass cost 16 % of a dam break). Right after
  // sumDensity (eq. 4), ρ_i/ρref_i = Σ_j (m_j/ρref_j) W_ij + Σ_w V_w W_iw over the same pairs, and
  // Γ_i = Σ_j (m_j/ρref_j)(ρref_j/ρ_j) W_ij + Σ_w V_w (ρref_i/ρrest_i) W_iw, so
  //   Γ_i ≥ (ρ_i/ρref_i) · min(min_j ρref_j/ρ_j, ρref_i/ρrest_i).
  // Where that bound clears the threshold (by 1e-9, far above round-off) the particle is interior and
  // keeps the bound as its completeness; only the layer near the surface is summed, and every
  // comparison with the threshold comes out as with the full sum.
  Real largestDensityRatio = 0;  // max_j ρ_j/ρref_j, halo copies included
  if (densityJustSummed && s.densitySummation == DensitySummation::PerPhaseReference) {
    const Index all = f.size();
#pragma omp parallel for schedule(static) reduction(max : largestDensityRatio)
    for (Index j = 0; j < all; ++j)
      largestDensityRatio = std::max(largestDensityRatio, f.density[j] / s.materials[f.phase[j]].referenceDensity);
  }

  auto interiorBound = [&](Index i) -> Real {  // the bound above, or 0 where it proves nothing
    if (!(largestDensityRatio > 0)) return 0;
    const Material& m = s.materials[f.phase[i]];
    const Real bound = f.density[i] / m.referenceDensity *
                       std::min(1 / largestDensityRatio, m.referenceDensity / s.restDensity[f.phase[i]]);
    return bound >= kFreeSurfaceCompleteness + 1e-9 ? bound : 0;
  };
  // Shepard sum with the summed volumes m_j/ρ_j (walls: the volume each phase sees): 1 in the bulk
  // whatever the compression, below 1 where part of the kernel lies in vacuum. Only the surface layer
  // is summed and it is not spread evenly over the rows, so the rows are handed out in small chunks
  // (each row is written by one thread alone, so the result does not depend on the schedule).
  long long pairVisits = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : pairVisits)
  for (Index i = 0; i < n; ++i) {
    if (!extrapolatesSurfacePressure(s, f.phase[i])) continue;
    if (const Real bound = interiorBound(i); bound > 0) {
      completeness[i] = bound;
      continue;
    }
    pairVisits += static_cast<long long>(s.fluidNeighbours.near(i).size());
    const Vec3 xi = f.position[i];
    Real sum = kernel.value(0) * f.mass[i] / f.density[i];
    for (const Index j : s.fluidNeighbours.near(i))
      sum += kernel.value(s.domain.displacement(xi, f.position[j]).norm()) * f.mass[j] / f.density[j];
    for (const auto& w : s.walls) {
      const Real restVolumeRatio = s.materials[f.phase[i]].referenceDensity / s.restDensity[f.phase[i]];
      for (const Index k : w.fluidToWall.near(i))
        sum += kernel.value(s.domain.displacement(xi, w.view.position[k]).norm()) * w.view.volume[k] * restVolumeRatio;
    }
    completeness[i] = sum;
  }
  return {true, pairVisits};
}

long long extrapolateFreeSurfacePressure(FluidState& s, const std::vector<Real>& completeness, std::vector<Real>& scratch) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  scratch.assign(f.pressure.begin(), f.pressure.end());
  long long visited = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : visited)
  for (Index i = 0; i < n; ++i) {
    if (completeness[i] >= kFreeSurfaceCompleteness) continue;
    visited += static_cast<long long>(s.fluidNeighbours.near(i).size());
    const Vec3 xi = f.position[i];
    Real weight = 0, sum = 0;
    for (const Index j : s.fluidNeighbours.near(i)) {
      if (completeness[j] < kFreeSurfaceCompleteness) continue;
      const Vec3 rij = s.domain.displacement(xi, f.position[j]);
      const Real W = kernel.value(rij.norm());
      weight += W;
      sum += W * (f.pressure[j] + f.density[j] * s.gravity.dot(rij));
    }
    // A particle with no interior neighbour (a drop in flight) keeps its clipped Tait pressure.
    if (weight > 0) scratch[i] = std::max(sum / weight, Real(0));
  }
  f.pressure.swap(scratch);
  return visited;
}

}  // namespace sph
