#include "sph/fluid_equations.hpp"
#include "fluid_rows_simd.hpp"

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
  // The same sums four pairs at a time where the processor has AVX2 and FMA (fluid_rows_avx2.cpp).
  const bool vectorised = s.vectorisedRows && simd::fluidRowsAvailable();
  simd::KernelSumArrays fluidArrays{reinterpret_cast<const double*>(position), weight, kernel.type() == KernelType::WendlandC2,
                                    1 / kernel.smoothingLength(), kernel.normalisationFactor(), {0, 0, 0}};
  for (int k = 0; k < 3; ++k) fluidArrays.periodicLength[k] = domain.periodic[k] ? domain.upper[k] - domain.lower[k] : 0;
  auto wallArrays = [&](const WallNeighbourhood& w) {
    simd::KernelSumArrays a = fluidArrays;
    a.position = reinterpret_cast<const double*>(w.view.position.data());
    a.weight = w.view.volume.data();
    return a;
  };
  forEachRowBalanced(s.fluidNeighbours, n, [&](Index i) {
    const Vec3 xi = position[i];
    const int phi = f.phase[i];
    Real fluidSum = 0;
    const auto row = s.fluidNeighbours.near(i);
    if (vectorised) fluidSum = simd::sumKernelWeighted<Periodic>(fluidArrays, xi.data(), row.data(), static_cast<std::int32_t>(row.size()));
    else
      for (const Index j : row) {
        const Vec3 d = Periodic ? domain.displacement(xi, position[j]) : Vec3(xi - position[j]);
        fluidSum += kernel.value(d.norm()) * weight[j];
      }
    Real volumeSum = selfWeight * f.mass[i] * inverseReferenceOf[phi] + (massWeighted ? fluidSum * inverseReferenceOf[phi] : fluidSum);
    for (const auto& w : s.walls) {
      const auto wallRow = w.fluidToWall.near(i);
      if (vectorised) {
        // Walls may cross a periodic box, so the minimum image is taken whenever the box has one.
        const auto a = wallArrays(w);
        volumeSum += domain.anyPeriodic()
                         ? simd::sumKernelWeighted<true>(a, xi.data(), wallRow.data(), static_cast<std::int32_t>(wallRow.size()))
                         : simd::sumKernelWeighted<false>(a, xi.data(), wallRow.data(), static_cast<std::int32_t>(wallRow.size()));
      } else
        for (const Index k : wallRow) {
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
