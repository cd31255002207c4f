#include "sph/pairwise_energy.hpp"

#include <vector>

#include "sph/pairwise_force.hpp"

namespace sph {

PairwiseEnergy pairwiseEnergy(const FluidState& s) {
  PairwiseEnergy e;
  if (!s.pairwise.enabled()) return e;
  const auto& f = s.fluid;
  const Index n = f.ownedCount();
  const PairForceLaw& law = s.pairwise.law();
  // Per-particle sums added in particle order afterwards: the result does not depend on the thread count.
  std::vector<Real> fluidOf(static_cast<std::size_t>(n)), wallOf(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Real sumFluid = 0, sumWall = 0;
    for (const Index j : s.fluidNeighbours.of(i)) {
      const Real strength = s.pairwise.fluidFluid(f.phase[i], f.phase[j]);
      if (strength != 0) sumFluid += strength * law.potential(s.domain.displacement(f.position[i], f.position[j]).norm());
    }
    for (const auto& w : s.walls)
      for (const Index k : w.fluidToWall.of(i)) {
        const Real strength = s.pairwise.fluidWall(f.phase[i], w.view.surface[k]);
        if (strength != 0) sumWall += strength * law.potential(s.domain.displacement(f.position[i], w.view.position[k]).norm());
      }
    fluidOf[static_cast<std::size_t>(i)] = 0.5 * sumFluid;  // each fluid pair is visited from both ends
    wallOf[static_cast<std::size_t>(i)] = sumWall;
  }
  for (Index i = 0; i < n; ++i) {
    e.fluidFluid += fluidOf[static_cast<std::size_t>(i)];
    e.fluidWall += wallOf[static_cast<std::size_t>(i)];
  }
  return e;
}

}  // namespace sph
