#include <algorithm>

#include "sph/fluid_equations.hpp"
#include "sph/pair_terms.hpp"
#include "fluid_rows_simd.hpp"

namespace sph {

namespace {
// Acceleration of fluid particle i due to wall particle k, evaluated once per pair: the reaction on k
// re-sums it (groupPairsByWall). The wall particle carries fluid i's own properties (mass ρref V_w,
// its EOS density, viscosity), so the terms of pair_terms.hpp simplify: the harmonic viscosity is
// 2 μ_i, and the wall's density is needed only for the artificial viscosity of an approaching pair.
// Written out here with one shared 1/(r² + η²).
inline Vec3 wallPairAcceleration(const FluidState& s, const Kernel& kernel, const WallNeighbourhood& w, Index i,
                                 Index k, Real mui) {
  const auto& f = s.fluid;
  const Vec3 rik = s.domain.displacement(f.position[i], w.view.position[k]);
  const Real r2 = rik.squaredNorm();
  const Real r = std::sqrt(r2);
  Vec3 a = Vec3::Zero();
  if (s.pairwise.enabled()) {
    const Real strength = s.pairwise.fluidWall(f.phase[i], w.view.surface[k]);
    if (strength != 0) a = (s.pairwise.law().forceOverDistance(strength, r) / f.mass[i]) * rik;
  }
  const Real dWdrOverR = kernel.derivativeOverR(r);
  if (dWdrOverR == 0) return a;  // beyond the support: only the pairwise force reaches this far
  const Vec3 gradW = dWdrOverR * rik;
  const int phases = s.materials.size();
  const std::size_t seen = static_cast<std::size_t>(k) * phases + f.phase[i];  // the values phase(i) sees
  const Real Vk = w.volumeForPhase[seen];
  const Vec3 uik = f.velocity[i] - w.velocityForPhase[seen];
  const Real rhoi = f.density[i];
  const Real inverseSoftR2 = 1 / (r2 + s.eta2);
  // Pressure (seed eq. 5 with m_w/ρ_w = V_k) and viscosity (Morris et al. 1997, μ̃ = 2 μ_i).
  a += (-Vk * (f.pressure[i] + w.pressureForPhase[seen]) / (rhoi * s.pressureScale)) * gradW +
       (Vk * 2 * mui * dWdrOverR * r2 * inverseSoftR2 / (rhoi * s.viscousScale)) * uik;
  const Material& m = s.materials[f.phase[i]];
  const Real approach = uik.dot(rik);
  if (approach < 0 && m.artificialViscosity > 0) {
    // Monaghan's Π with ρ̄ = (ρ_i + ρ_w)/2, ρ_w = ρref V_w / V_k; a_i −= m_w Π ∇W.
    const Real wallMass = m.referenceDensity * w.view.volume[k];
    const Real wallDensity = wallMass / Vk;
    const Real Pi = -m.artificialViscosity * m.soundSpeed * kernel.smoothingLength() * approach * inverseSoftR2 /
                    (Real(0.5) * (rhoi + wallDensity));
    a -= (wallMass * Pi) * gradW;
  }
  return a;
}

// The entries of w.fluidToWall that the fluid rows 0 .. owned evaluate (a whole row, or its near part
// where `wholeRow` of the particle's phase is 0): w.evaluatedOffsets[i] is where row i's values start
// in w.pairAcceleration, which holds only those. Then the same values grouped by wall particle, each
// as (value, fluid particle), in row order within a group: a counting sort, one pass to count and one
// to place.
void indexEvaluatedPairs(WallNeighbourhood& w, Index owned, const FluidState& s, const unsigned char* wholeRow) {
  const auto& list = w.fluidToWall;
  w.evaluatedOffsets.resize(static_cast<std::size_t>(owned) + 1);
  w.evaluatedOffsets[0] = 0;
  for (Index i = 0; i < owned; ++i) {
    const Index length = wholeRow[s.fluid.phase[i]] ? list.offsets[i + 1] - list.offsets[i] : static_cast<Index>(list.near(i).size());
    w.evaluatedOffsets[static_cast<std::size_t>(i) + 1] = w.evaluatedOffsets[static_cast<std::size_t>(i)] + length;
  }
}

void groupPairsByWall(WallNeighbourhood& w, Index owned) {
  const auto& list = w.fluidToWall;
  const Index nw = static_cast<Index>(w.view.size());
  const auto& at = w.evaluatedOffsets;
  w.pairsByWallOffsets.assign(static_cast<std::size_t>(nw) + 1, 0);
  for (Index i = 0; i < owned; ++i)
    for (Index c = at[i], e = list.offsets[i]; c < at[i + 1]; ++c, ++e) ++w.pairsByWallOffsets[static_cast<std::size_t>(list.indices[e]) + 1];
  for (Index k = 0; k < nw; ++k) w.pairsByWallOffsets[k + 1] += w.pairsByWallOffsets[k];
  w.pairsByWall.resize(static_cast<std::size_t>(w.pairsByWallOffsets[nw]));
  std::vector<Index> next(w.pairsByWallOffsets.begin(), w.pairsByWallOffsets.end() - 1);
  for (Index i = 0; i < owned; ++i)
    for (Index c = at[i], e = list.offsets[i]; c < at[i + 1]; ++c, ++e)
      w.pairsByWall[static_cast<std::size_t>(next[static_cast<std::size_t>(list.indices[e])]++)] = {c, i};
}

// What the fluid–fluid rows read of the materials, per pair of phases (a, b) at [a * phases + b], and
// the volumes V_j = m_j/ρ_j of all particles.
struct FluidPairTables {
  int phases;
  const Real* harmonicViscosity;  //!< 4 μ_a μ_b / (μ_a + μ_b) of viscousAcceleration
  const Real* alphaSoundH;        //!< α c̄ h of artificialViscosityAcceleration
  const Real* viscosityOf;        //!< μ_a, for the wall pairs
  const Real* strength;           //!< s_ab of seed eq. (7)
  const unsigned char* pairwiseRow;  //!< per phase a: some s_ab ≠ 0 (else a's rows skip the pairwise force)
  const unsigned char* wallPairwise; //!< per phase a: some s towards a wall surface ≠ 0 (else a's wall rows stop at the near part)
  const Real* volume;             //!< V_j
};

static_assert(sizeof(Vec3) == 3 * sizeof(double), "simd::FluidRowArrays reads Vec3 arrays as x, y, z triples");

// The fluid–fluid sums of seed eqs. (5)–(7) with the factors common to all j taken out of the sum:
//   pressure  −(1/ρ_i) Σ_j V_j (p_i + p_j) ∇W_ij,
//   viscous   (1/ρ_i) Σ_j V_j μ̃_ij (r_ij·∇W_ij)/(r² + η²) u_ij,
// artificial viscosity and the pairwise force as in pair_terms.hpp, then the wall pairs. One division
// per pair, 1/(r² + η²), shared by the viscous and artificial terms; the arrays are read through
// plain pointers so that the compiler keeps them in registers across the inner loop.
template <bool Pairwise, bool Periodic, bool Artificial>
void accelerateFluidRows(FluidState& s, const FluidPairTables& t) {
  auto& f = s.fluid;
  const Kernel kernel = s.kernel;
  const Index n = f.ownedCount();
  const Vec3* const position = f.position.data();
  const Vec3* const velocity = f.velocity.data();
  const Real* const pressure = f.pressure.data();
  const Real* const density = f.density.data();
  const Real* const mass = f.mass.data();
  const int* const phase = f.phase.data();
  const Real* const volume = t.volume;
  const PairForceLaw law = s.pairwise.law();
  const Real eta2 = s.eta2;
  const Domain& domain = s.domain;
  // The same sums four pairs at a time where the processor has AVX2 and FMA (fluid_rows_avx2.cpp).
  const bool vectorised = s.vectorisedRows && simd::fluidRowsAvailable();
  simd::FluidRowArrays arrays{reinterpret_cast<const double*>(position), reinterpret_cast<const double*>(velocity),
                              pressure, density, mass, volume, phase, kernel.type() == KernelType::WendlandC2,
                              1 / kernel.smoothingLength(), kernel.normalisationFactor(), eta2, law, {0, 0, 0}};
  for (int k = 0; k < 3; ++k) arrays.periodicLength[k] = domain.periodic[k] ? domain.upper[k] - domain.lower[k] : 0;
  // The fluid–wall pairs in the same four-pair form (simd::wallPairAccelerations): per wall its arrays
  // and, per fluid phase, a strength row over every surface id the wall carries.
  struct WallRows {
    std::vector<simd::WallRowArrays> arrays;
    std::vector<std::vector<Real>> strength;
    std::vector<int> surfaceIds;
  } walls;
  if (vectorised) {
    for (const auto& w : s.walls) {
      simd::WallRowArrays wa{reinterpret_cast<const double*>(w.view.position.data()), w.view.surface.data(), w.view.volume.data(),
                             w.volumeForPhase.data(), w.pressureForPhase.data(), reinterpret_cast<const double*>(w.velocityForPhase.data()),
                             s.materials.size(), kernel.type() == KernelType::WendlandC2, 1 / kernel.smoothingLength(),
                             kernel.normalisationFactor(), eta2, law, {0, 0, 0}};
      for (int k = 0; k < 3; ++k) wa.periodicLength[k] = arrays.periodicLength[k];
      walls.arrays.push_back(wa);
      std::vector<Real> row;
      walls.surfaceIds.push_back(s.pairwise.wallStrengthRows(t.phases, w.view.surface, row));
      walls.strength.push_back(std::move(row));
    }
  }
  // Rows split by cost: a fluid pair, a fluid–wall pair (several table lookups, and its value kept for
  // the reaction) and the row itself, in fluid pairs.
  const long long wallPairCost = 2;  // both kinds of pair vectorised, or both scalar
  auto costBefore = [&](Index i) {
    long long cost = s.fluidNeighbours.offsets[static_cast<std::size_t>(i)] + 4LL * i;
    for (const auto& w : s.walls) cost += wallPairCost * w.fluidToWall.offsets[static_cast<std::size_t>(i)];
    return cost;
  };
  forEachRowBalancedBy(costBefore, n, [&](Index i) {
    const Vec3 xi = position[i], ui = velocity[i];
    const int phi = phase[i];
    const Real pi = pressure[i], rhoi = density[i];
    const Real* viscosityRow = t.harmonicViscosity + static_cast<std::size_t>(phi) * t.phases;
    const Real* alphaRow = t.alphaSoundH + static_cast<std::size_t>(phi) * t.phases;
    Vec3 pressureSum = Vec3::Zero(), viscousSum = Vec3::Zero(), artificialSum = Vec3::Zero(), pairForce = Vec3::Zero();
    // The row's near part holds every pair within the kernel's support (NeighbourList::near); beyond it,
    // where the list reaches only for the longer pairwise cutoff (about two thirds of a PF-SPH row),
    // the pressure and viscous terms are exact zeros and only the pairwise force is summed.
    // A phase with no pairwise strength (a gas under the default table) adds only exact zeros there:
    // its rows skip the pairwise force and the far part altogether.
    // The near-wall pass may have summed this row's fluid pairwise force already (FluidState::fluidPairForce).
    const bool pairForceKnown = Pairwise && t.pairwiseRow[phi] && s.fluidPairForceKnown && (*s.fluidPairForceKnown)[i];
    const bool rowPairwise = Pairwise && t.pairwiseRow[phi] && !pairForceKnown;
    const auto row = s.fluidNeighbours.near(i);
    const auto farRow = rowPairwise ? s.fluidNeighbours.of(i).subspan(row.size()) : std::span<const Index>();
    const Real* strengthRow = t.strength + static_cast<std::size_t>(phi) * t.phases;
    if (vectorised) {
      const simd::FluidRowQuery query{xi.data(), ui.data(), pi, rhoi, viscosityRow, alphaRow, strengthRow};
      const auto count = static_cast<std::int32_t>(row.size());
      const auto sums = rowPairwise ? simd::sumFluidRow<true, Periodic, Artificial>(arrays, query, row.data(), count)
                                    : simd::sumFluidRow<false, Periodic, Artificial>(arrays, query, row.data(), count);
      pressureSum = Vec3(sums.pressure[0], sums.pressure[1], sums.pressure[2]);
      viscousSum = Vec3(sums.viscous[0], sums.viscous[1], sums.viscous[2]);
      artificialSum = Vec3(sums.artificial[0], sums.artificial[1], sums.artificial[2]);
      pairForce = Vec3(sums.pairwise[0], sums.pairwise[1], sums.pairwise[2]);
      if (rowPairwise) {
        const auto far = simd::sumPairwiseRow<Periodic>(arrays, query, farRow.data(), static_cast<std::int32_t>(farRow.size()));
        pairForce += Vec3(far.force[0], far.force[1], far.force[2]);
      }
    }
    for (const Index j : vectorised ? std::span<const Index>() : row) {
      const Vec3 rij = Periodic ? domain.displacement(xi, position[j]) : Vec3(xi - position[j]);
      const Real r2 = rij.squaredNorm();
      const Real r = std::sqrt(r2);
      const int phj = phase[j];
      if constexpr (Pairwise) {
        if (rowPairwise) {
          const Real strength = strengthRow[phj];
          if (strength != 0) pairForce += law.forceOverDistance(strength, r) * rij;
        }
      }
      const Real dWdrOverR = kernel.derivativeOverR(r);
      if (dWdrOverR == 0) continue;  // beyond the support (the near part reaches support + skin)
      const Vec3 gradW = dWdrOverR * rij;
      const Real Vj = volume[j];
      const Vec3 uij = ui - velocity[j];
      const Real inverseSoftR2 = 1 / (r2 + eta2);
      pressureSum += (Vj * (pi + pressure[j])) * gradW;
      viscousSum += (Vj * viscosityRow[phj] * dWdrOverR * r2 * inverseSoftR2) * uij;
      if constexpr (Artificial) {
        // Monaghan's Π_ij = −α c̄ h (u_ij·r_ij) / (ρ̄ (r² + η²)), ρ̄ = (ρ_i + ρ_j)/2, for approaching pairs
        // only; a_i −= m_j Π_ij ∇W_ij. Without a branch: whether a pair approaches is a coin toss to
        // the branch predictor, and a receding pair adds an exact zero.
        const Real approach = std::min(uij.dot(rij), Real(0));
        const Real Pi = -alphaRow[phj] * approach * inverseSoftR2 * 2 / (rhoi + density[j]);
        artificialSum -= (mass[j] * Pi) * gradW;
      }
    }
    if (rowPairwise) {
      for (const Index j : vectorised ? std::span<const Index>() : farRow) {
        const Vec3 rij = Periodic ? domain.displacement(xi, position[j]) : Vec3(xi - position[j]);
        const Real strength = strengthRow[phase[j]];
        if (strength != 0) pairForce += law.forceOverDistance(strength, rij.norm()) * rij;
      }
    }
    if (pairForceKnown) pairForce = (*s.fluidPairForce)[static_cast<std::size_t>(i)];
    Vec3 a = s.gravity + artificialSum;
    a += pressureSum * (-1 / (rhoi * s.pressureScale)) + viscousSum * (1 / (rhoi * s.viscousScale));
    if constexpr (Pairwise) a += pairForce / mass[i];
    for (std::size_t wi = 0; wi < s.walls.size(); ++wi) {
      auto& w = s.walls[wi];
      // Beyond the near part only the pairwise force reaches: a phase without strength towards any
      // wall surface (a gas under the default table) adds exact zeros there, skipped (wallPairRow).
      const auto wallRow = t.wallPairwise[phi] ? w.fluidToWall.of(i) : w.fluidToWall.near(i);
      Vec3* const kept = w.pairAcceleration.data() + w.evaluatedOffsets[static_cast<std::size_t>(i)];
      if (vectorised) {
        const Material& m = s.materials[phi];
        const simd::WallRowQuery query{xi.data(), ui.data(), pi, rhoi, phi,
                                       s.pairwise.enabled() ? walls.strength[wi].data() + static_cast<std::size_t>(phi) * walls.surfaceIds[wi] : nullptr,
                                       1 / mass[i], 1 / (rhoi * s.pressureScale), 2 * t.viscosityOf[phi] / (rhoi * s.viscousScale),
                                       m.artificialViscosity > 0 ? m.artificialViscosity * m.soundSpeed * kernel.smoothingLength() : 0,
                                       m.referenceDensity};
        const auto count = static_cast<std::int32_t>(wallRow.size());
        // An empty row may sit at the start of an empty buffer (a null `kept`): nothing to evaluate.
        double* const out = reinterpret_cast<double*>(kept);
        if (count > 0 && Periodic) simd::wallPairAccelerations<true>(walls.arrays[wi], query, wallRow.data(), count, out);
        else if (count > 0) simd::wallPairAccelerations<false>(walls.arrays[wi], query, wallRow.data(), count, out);
        for (std::size_t e = 0; e < wallRow.size(); ++e) a += kept[e];
        continue;
      }
      for (std::size_t e = 0; e < wallRow.size(); ++e) {
        kept[e] = wallPairAcceleration(s, kernel, w, i, wallRow[e], t.viscosityOf[phi]);
        a += kept[e];
      }
    }
    f.acceleration[i] = a;
  });
}
}  // namespace

long long computeAccelerations(FluidState& s) {
  auto& f = s.fluid;
  const Index n = f.ownedCount();
  const Kernel kernel = s.kernel;
  const int phases = s.materials.size();
  const Real h = kernel.smoothingLength();
  // Per pair of phases (a, b), what the pair terms need of the materials, so that the pair loop does
  // no table arithmetic: the harmonic-mean viscosity factor 4 μ_a μ_b / (μ_a + μ_b) of
  // viscousAcceleration and α c̄ h of artificialViscosityAcceleration (sph/pair_terms.hpp).
  std::vector<Real> viscosityOf(phases), harmonicViscosity(phases * phases), alphaSoundH(phases * phases), strength(phases * phases, 0);
  std::vector<unsigned char> pairwiseRow(phases, 0), wallPairwise(phases, 0);
  for (int a = 0; a < phases; ++a) {
    viscosityOf[a] = s.materials[a].dynamicViscosity;
    pairwiseRow[a] = s.pairwise.enabled() && s.pairwise.actsBetweenFluids(a);
    for (int surface = 0; surface < s.pairwise.surfaces(); ++surface)
      wallPairwise[a] = wallPairwise[a] || (s.pairwise.enabled() && s.pairwise.fluidWall(a, surface) != 0);
    for (int b = 0; b < phases; ++b) {
      if (s.pairwise.enabled()) strength[a * phases + b] = s.pairwise.fluidFluid(a, b);
      const Material &ma = s.materials[a], &mb = s.materials[b];
      const Real muSum = ma.dynamicViscosity + mb.dynamicViscosity;
      harmonicViscosity[a * phases + b] = muSum > 0 ? 4 * ma.dynamicViscosity * mb.dynamicViscosity / muSum : 0;
      alphaSoundH[a * phases + b] =
          0.5 * (ma.artificialViscosity + mb.artificialViscosity) * 0.5 * (ma.soundSpeed + mb.soundSpeed) * h;
    }
  }
  // V_j = m_j/ρ_j once per particle (halo copies included) rather than once per pair.
  std::vector<Real> ownVolume;
  std::vector<Real>& volume = s.workspace ? *s.workspace : ownVolume;
  volume.resize(static_cast<std::size_t>(f.size()));
#pragma omp parallel for schedule(static)
  for (Index j = 0; j < f.size(); ++j) volume[j] = f.mass[j] / f.density[j];
  // Room for every fluid–wall pair the owned rows evaluate (each row writes its own entries).
  for (auto& w : s.walls) {
    const Index rows = std::min(n, w.fluidToWall.queryCount());
    indexEvaluatedPairs(w, rows, s, wallPairwise.data());
    w.pairAcceleration.resize(static_cast<std::size_t>(w.evaluatedOffsets[static_cast<std::size_t>(rows)]));
  }
  const FluidPairTables tables{phases, harmonicViscosity.data(), alphaSoundH.data(), viscosityOf.data(), strength.data(),
                               pairwiseRow.data(), wallPairwise.data(), volume.data()};
  // One instantiation of the row loop per combination of the switches that change its inner loop
  // (pairwise force, periodic axes, artificial viscosity), so that it carries none of the tests per pair.
  const bool pairwise = s.pairwise.enabled();
  const bool periodic = s.domain.anyPeriodic();
  const bool artificial = std::any_of(alphaSoundH.begin(), alphaSoundH.end(), [](Real v) { return v > 0; });
  auto run = [&]<bool Pairwise, bool Periodic>() {
    if (artificial) accelerateFluidRows<Pairwise, Periodic, true>(s, tables);
    else accelerateFluidRows<Pairwise, Periodic, false>(s, tables);
  };
  if (pairwise && periodic) run.template operator()<true, true>();
  else if (pairwise) run.template operator()<true, false>();
  else if (periodic) run.template operator()<false, true>();
  else run.template operator()<false, false>();

  // Reaction on each wall particle: −Σ m_i a_ik over the pairs the fluid rows evaluated, grouped by
  // wall particle in the order of the fluid rows, so fluid and wall momentum balance to round-off, no
  // thread writes shared data and the sums do not depend on the thread count. Evaluating the pairs
  // again from the wall's side (wallToFluid) cost as much as the fluid's side: a quarter of a sessile
  // drop's step.
  for (auto& w : s.walls) {
    groupPairsByWall(w, std::min(n, w.fluidToWall.queryCount()));
    const Index nw = static_cast<Index>(w.view.size());
    w.force.resize(static_cast<std::size_t>(nw));
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < nw; ++k) {
      Vec3 F = Vec3::Zero();
      for (Index q = w.pairsByWallOffsets[k]; q < w.pairsByWallOffsets[k + 1]; ++q) {
        const auto [entry, i] = w.pairsByWall[static_cast<std::size_t>(q)];
        F -= f.mass[i] * w.pairAcceleration[static_cast<std::size_t>(entry)];
      }
      w.force[k] = F;
    }
  }

  // The entries evaluated (the bench's pair rates): every entry of the owned fluid rows, less the far
  // parts that rows of a phase without pairwise strength skipped (counted only then), and the
  // fluid–wall pairs the rows evaluated (the wall's reaction re-sums them and evaluates none).
  const auto ownedEntries = [n](const NeighbourList& list) { return static_cast<long long>(list.offsets[std::min(n, list.queryCount())]); };
  long long evaluated = ownedEntries(s.fluidNeighbours);
  for (const auto& w : s.walls) evaluated += static_cast<long long>(w.pairsByWall.size());
  if (pairwise && std::find(pairwiseRow.begin(), pairwiseRow.end(), 0) != pairwiseRow.end())
    for (Index i = 0; i < n; ++i)
      if (!pairwiseRow[f.phase[i]])
        evaluated -= static_cast<long long>(s.fluidNeighbours.of(i).size() - s.fluidNeighbours.near(i).size());
  return evaluated;
}

bool vectorisedRowsAvailable() { return simd::fluidRowsAvailable(); }

}  // namespace sph
