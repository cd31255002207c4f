#include "sph/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
// Calls visit(r_ij, V_j) for every fluid and wall neighbour of i within the kernel's support lists.
template <class Visit>
void forEachNeighbour(const FluidState& s, Index i, Visit&& visit) {
  const auto& f = s.fluid;
  const Vec3 xi = f.position[i];
  for (const Index j : s.fluidNeighbours.near(i)) visit(s.domain.displacement(xi, f.position[j]), f.mass[j] / f.density[j]);
  for (const auto& w : s.walls)
    for (const Index k : w.fluidToWall.near(i)) visit(s.domain.displacement(xi, w.view.position[k]), w.view.volume[k]);
}
}  // namespace

void computeParticleConcentration(const FluidState& s, std::vector<Real>& concentration) {
  const auto& f = s.fluid;
  const Index n = f.ownedCount();
  concentration.resize(static_cast<std::size_t>(f.size()));
  const Kernel& kernel = s.kernel;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Real c = kernel.value(0) * f.mass[i] / f.density[i];
    forEachNeighbour(s, i, [&](const Vec3& rij, Real volume) { c += volume * kernel.value(rij.norm()); });
    concentration[static_cast<std::size_t>(i)] = c;
  }
}

Real computeParticleShifts(const FluidState& s, const ParticleShiftingSettings& o, Real spacing,
                           const std::vector<Real>& concentration, std::vector<Vec3>& shift) {
  const auto& f = s.fluid;
  const Index n = f.ownedCount();
  shift.assign(static_cast<std::size_t>(n), Vec3::Zero());
  const Kernel& kernel = s.kernel;
  const Real h = kernel.smoothingLength();
  const Real referenceW = kernel.value(spacing);
  const Real maxShift = o.maxShiftOverSpacing * spacing;
  std::vector<Real> largest(static_cast<std::size_t>(n), 0);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Vec3 gradient = Vec3::Zero(), weighted = Vec3::Zero();
    forEachNeighbour(s, i, [&](const Vec3& rij, Real volume) {
      const Real r = rij.norm();
      const Real dWdrOverR = kernel.derivativeOverR(r);
      if (dWdrOverR == 0) return;
      const Real ratio = kernel.value(r) / referenceW;
      const Vec3 gradW = dWdrOverR * rij;
      gradient += volume * gradW;
      weighted += (volume * (1 + o.antiClumping * ratio * ratio * ratio * ratio)) * gradW;
    });
    // Near a free surface (i or a fluid neighbour in the surface layer) the concentration falls
    // towards the vacuum as it should: only the shift along the surface is kept.
    bool nearSurface = concentration[static_cast<std::size_t>(i)] < o.surfaceConcentration;
    for (const Index j : s.fluidNeighbours.near(i))
      nearSurface = nearSurface || concentration[static_cast<std::size_t>(j)] < o.surfaceConcentration;
    Vec3 d = (-o.strength * h * h) * weighted;
    if (nearSurface) {
      const Real g = gradient.norm();
      if (g > 0) {
        const Vec3 normal = -gradient / g;
        d -= d.dot(normal) * normal;
      } else {
        d = Vec3::Zero();
      }
    }
    const Real length = d.norm();
    if (length > maxShift) d *= maxShift / length;
    shift[static_cast<std::size_t>(i)] = d;
    largest[static_cast<std::size_t>(i)] = std::min(length, maxShift);
  }
  return largest.empty() ? 0 : *std::max_element(largest.begin(), largest.end());
}

}  // namespace sph
