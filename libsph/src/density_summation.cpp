#include "sph/fluid_equations.hpp"

namespace sph {

namespace {

// ρ_i = ρref_i [ self + Σ_j w_j W_ij (× 1/ρref_i for eq. 3) + Σ_w V_w W_iw ], the fluid neighbours
// read through plain pointers with one weight w_j per particle, instantiated with and without
// periodic axes so that the pair loop carries no minimum-image test.
template <bool Periodic>
void sumDensityRows(FluidState& s, const Real* weight, const Real* referenceOf, const Real* inverseReferenceOf,
                    bool massWeighted) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();  // halo copies receive their owner's value
  const Kernel kernel = s.kernel;
  const Real selfWeight = kernel.value(0);
  const Vec3* const position = f.position.data();
  const Domain& domain = s.domain;
  forEachRowBalanced(s.fluidNeighbours, n, [&](Index i) {
    const Vec3 xi = position[i];
    const int phi = f.phase[i];
    Real fluidSum = 0;
    for (const Index j : s.fluidNeighbours.near(i)) {
      const Vec3 d = Periodic ? domain.displacement(xi, position[j]) : Vec3(xi - position[j]);
      fluidSum += kernel.value(d.norm()) * weight[j];
    }
    Real volumeSum = selfWeight * f.mass[i] * inverseReferenceOf[phi] + (massWeighted ? fluidSum * inverseReferenceOf[phi] : fluidSum);
    for (const auto& w : s.walls) {
      for (const Index k : w.fluidToWall.near(i)) {
        const Real r = domain.displacement(xi, w.view.position[k]).norm();
        volumeSum += kernel.value(r) * w.view.volume[k];
      }
    }
    f.density[i] = referenceOf[phi] * volumeSum;
  });
}

}  // namespace

void sumDensity(FluidState& s) {
  auto& f = s.fluid;
  // 1/ρref per phase: the loops multiply instead of dividing (a division per pair cost more than the
  // kernel itself).
  std::vector<Real> referenceOf(static_cast<std::size_t>(s.materials.size())), inverseReferenceOf(referenceOf.size());
  for (int ph = 0; ph < s.materials.size(); ++ph) {
    referenceOf[ph] = s.materials[ph].referenceDensity;
    inverseReferenceOf[ph] = 1 / referenceOf[ph];
  }
  // The weight of neighbour j. Eq. (4): its own phase's reference volume m_j/ρref_j, so a light phase
  // next to a heavy one does not see the heavy one's mass. Eq. (3) weighs every neighbour by its mass,
  // i.e. with i's reference volume m_j/ρref_i: the sum of m_j W_ij, divided by ρref_i afterwards.
  const bool massWeighted = s.densitySummation == DensitySummation::MassWeighted;
  std::vector<Real> ownWeight;
  std::vector<Real>& weight = s.workspace ? *s.workspace : ownWeight;
  weight.resize(static_cast<std::size_t>(f.size()));
  for (Index j = 0; j < f.size(); ++j) weight[j] = massWeighted ? f.mass[j] : f.mass[j] * inverseReferenceOf[f.phase[j]];
  if (s.domain.anyPeriodic())
    sumDensityRows<true>(s, weight.data(), referenceOf.data(), inverseReferenceOf.data(), massWeighted);
  else
    sumDensityRows<false>(s, weight.data(), referenceOf.data(), inverseReferenceOf.data(), massWeighted);
}

void computePressure(FluidState& s) {
  auto& f = s.fluid;
  const Index n = f.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const int ph = f.phase[i];
    f.pressure[i] = taitPressure(s.materials[ph], f.density[i], s.restDensity[ph]);
  }
}

}  // namespace sph
