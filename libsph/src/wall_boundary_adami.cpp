// Generalised wall boundary condition of Adami, Hu & Adams, J. Comput. Phys. 231 (2012) 7057.
#include "sph/fluid_equations.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "fluid_rows_simd.hpp"

namespace sph {

namespace {
constexpr int kMaxWallPhases = 8;  // per-row scratch on the stack; scenes have one liquid and a gas
}  // namespace

void extrapolateWallValues(FluidState& s) {
  const auto& f = s.fluid;
  const Kernel kernel = s.kernel;
  // A liquid without cohesion cannot pull on a wall, so free-surface scenes clip p_w at zero. With the
  // pairwise force in the extrapolation the cohesion's own tension is part of the field being
  // continued: near a weakly wetting wall the pressure falls steeply towards the wall and its
  // continuation 2-3 dx deep is negative. Clipping it there adds a repulsion that grows as the wall
  // gets less wetting (sessile drops at 120°: 125 / 130° at R0/dx = 8 / 12, against 112 / 117 / 122°
  // at R0/dx = 8 / 12 / 16 unclipped, which converge; docs/ARCHITECTURE.md, "Contact angles").
  bool clip = s.materials.size() > 0 && s.pairAcceleration == nullptr;
  for (int ph = 0; ph < s.materials.size(); ++ph) clip = clip && s.materials[ph].bordersVacuum;

  const int phases = s.materials.size();
  // Most wall particles of a tank have no fluid neighbour and read p_w = 0: their volumes are these,
  // computed once rather than by one pow per wall particle and phase (the pass's largest cost).
  std::vector<Real> wallDensityAtZeroPressure(static_cast<std::size_t>(phases));
  for (int ph = 0; ph < phases; ++ph) wallDensityAtZeroPressure[ph] = taitDensity(s.materials[ph], 0, s.restDensity[ph]);
  if (phases > kMaxWallPhases) throw std::invalid_argument("the wall boundary handles at most 8 fluid phases");
  for (auto& w : s.walls) {
    const Index nw = static_cast<Index>(w.view.size());
    const auto entries = static_cast<std::size_t>(nw) * phases;  // every row writes its own entries
    w.pressureForPhase.resize(entries);
    w.velocityForPhase.resize(entries);
    w.volumeForPhase.resize(entries);
    forEachRowBalanced(w.wallToFluid, nw, [&](Index k) {
      const Vec3 xw = w.view.position[k];
      std::array<Real, kMaxWallPhases> weightSum{}, pressureSum{};
      std::array<Vec3, kMaxWallPhases> densityMoment, velocitySum;
      densityMoment.fill(Vec3::Zero());
      velocitySum.fill(Vec3::Zero());
      for (const Index j : w.wallToFluid.near(k)) {
        const auto ph = static_cast<std::size_t>(f.phase[j]);
        const Vec3 rwf = s.domain.displacement(xw, f.position[j]);
        const Real W = kernel.value(rwf.norm());
        weightSum[ph] += W;
        pressureSum[ph] += f.pressure[j] * W;
        densityMoment[ph] += (f.density[j] * W) * rwf;
        if (s.pairAcceleration) pressureSum[ph] += f.density[j] * W * (*s.pairAcceleration)[j].dot(rwf);
        velocitySum[ph] += W * f.velocity[j];
      }
      // (g − a_w): the wall's own acceleration enters as an inertial body force on the fluid.
      const Vec3 bodyForce = s.gravity - w.view.accelerationOf(k);
      for (int ph = 0; ph < phases; ++ph) {
        const auto e = static_cast<std::size_t>(k) * phases + ph;
        Real& pressure = w.pressureForPhase[e];
        Vec3& velocity = w.velocityForPhase[e];
        if (weightSum[ph] > 0) {
          const Real p = (pressureSum[ph] + bodyForce.dot(densityMoment[ph])) / weightSum[ph];
          pressure = clip ? std::max(p, Real(0)) : p;
          const Vec3 smoothed = velocitySum[ph] / weightSum[ph];
          if (s.wallNoSlip) {
            velocity = 2 * w.view.velocityOf(k) - smoothed;
          } else {
            const Vec3 n = w.view.normal[k];
            velocity = smoothed + 2 * (w.view.velocityOf(k) - smoothed).dot(n) * n;
          }
        } else {
          pressure = 0;
          velocity = w.view.velocityOf(k);
        }
        const Material& m = s.materials[ph];
        const Real wallDensity = pressure == 0 ? wallDensityAtZeroPressure[ph] : taitDensity(m, pressure, s.restDensity[ph]);
        w.volumeForPhase[e] = m.referenceDensity * w.view.volume[k] / wallDensity;
      }
    });
  }
}

void pairAccelerationsNearWalls(const FluidState& s, std::vector<Vec3>& out, std::vector<Vec3>* fluidPairForce,
                                std::vector<unsigned char>* known) {
  const auto& f = s.fluid;
  out.assign(static_cast<std::size_t>(f.size()), Vec3::Zero());
  const bool keepFluidPart = fluidPairForce != nullptr && known != nullptr;
  if (keepFluidPart) {
    fluidPairForce->resize(static_cast<std::size_t>(f.size()));
    known->assign(static_cast<std::size_t>(f.size()), 0);
  }
  if (!s.pairwise.enabled()) return;
  const PairForceLaw& law = s.pairwise.law();
  const Index n = f.ownedCount();
  const int phases = s.pairwise.phases();
  // A phase with no strength towards any fluid phase or wall surface (a gas under the default table)
  // gets an exact zero: skipped.
  std::vector<unsigned char> interacts(static_cast<std::size_t>(phases));
  for (int a = 0; a < phases; ++a) interacts[a] = s.pairwise.acts(a);
  // The rows of most particles of a sessile drop or a film reach a wall, so this pass costs about as
  // much as the force pass's pairwise sums: it takes the same four-pair rows where the processor has
  // AVX2 and FMA (a wall's surface ids stand for the fluid's phases there, indexing a strength row per
  // fluid phase that covers every id the wall carries; ids beyond the table read 0, as fluidWall does).
  const bool vectorised = s.vectorisedRows && simd::fluidRowsAvailable();
  std::vector<Real> fluidStrength(static_cast<std::size_t>(phases * phases));
  for (int a = 0; a < phases; ++a)
    for (int b = 0; b < phases; ++b) fluidStrength[a * phases + b] = s.pairwise.fluidFluid(a, b);
  std::vector<std::vector<Real>> wallStrength(s.walls.size());
  std::vector<int> wallIds(s.walls.size(), 0);
  for (std::size_t w = 0; w < s.walls.size() && vectorised; ++w)
    wallIds[w] = s.pairwise.wallStrengthRows(phases, s.walls[w].view.surface, wallStrength[w]);
  simd::FluidRowArrays fluidArrays{};
  fluidArrays.position = reinterpret_cast<const double*>(f.position.data());
  fluidArrays.phase = f.phase.data();
  fluidArrays.pairLaw = law;
  for (int k = 0; k < 3; ++k)
    fluidArrays.periodicLength[k] = s.domain.periodic[k] ? s.domain.upper[k] - s.domain.lower[k] : 0;
  const bool periodic = s.domain.anyPeriodic();
  auto pairSum = [periodic](const simd::FluidRowArrays& arrays, const simd::FluidRowQuery& query, std::span<const Index> row) {
    const auto sum = periodic ? simd::sumPairwiseRow<true>(arrays, query, row.data(), static_cast<std::int32_t>(row.size()))
                              : simd::sumPairwiseRow<false>(arrays, query, row.data(), static_cast<std::int32_t>(row.size()));
    return Vec3(sum.force[0], sum.force[1], sum.force[2]);
  };
#pragma omp parallel for schedule(dynamic, 64)
  for (Index i = 0; i < n; ++i) {
    const int phi = f.phase[i];
    if (!interacts[static_cast<std::size_t>(phi)]) continue;
    bool nearWall = false;
    // Only particles within the kernel support of a wall particle enter the wall's extrapolation.
    for (const auto& w : s.walls) nearWall = nearWall || !w.fluidToWall.near(i).empty();
    if (!nearWall) continue;
    Vec3 force = Vec3::Zero(), fluidPart = Vec3::Zero();
    const Vec3 xi = f.position[i];
    if (vectorised) {
      simd::FluidRowQuery query{};
      query.position = xi.data();
      query.strength = fluidStrength.data() + static_cast<std::size_t>(phi) * phases;
      force += pairSum(fluidArrays, query, s.fluidNeighbours.of(i));
      fluidPart = force;
      for (std::size_t w = 0; w < s.walls.size(); ++w) {
        const auto& wall = s.walls[w];
        simd::FluidRowArrays wallArrays = fluidArrays;
        wallArrays.position = reinterpret_cast<const double*>(wall.view.position.data());
        wallArrays.phase = wall.view.surface.data();
        query.strength = wallStrength[w].data() + static_cast<std::size_t>(phi) * wallIds[w];
        force += pairSum(wallArrays, query, wall.fluidToWall.of(i));
      }
    } else {
      for (const Index j : s.fluidNeighbours.of(i)) {
        const Vec3 rij = s.domain.displacement(xi, f.position[j]);
        const Real strength = s.pairwise.fluidFluid(phi, f.phase[j]);
        if (strength != 0) force += law.forceOverDistance(strength, rij.norm()) * rij;
      }
      fluidPart = force;
      for (const auto& w : s.walls)
        for (const Index k : w.fluidToWall.of(i)) {
          const Vec3 rik = s.domain.displacement(xi, w.view.position[k]);
          const Real strength = s.pairwise.fluidWall(phi, w.view.surface[k]);
          if (strength != 0) force += law.forceOverDistance(strength, rik.norm()) * rik;
        }
    }
    out[static_cast<std::size_t>(i)] = force / f.mass[i];
    if (keepFluidPart) {
      (*fluidPairForce)[static_cast<std::size_t>(i)] = fluidPart;
      (*known)[static_cast<std::size_t>(i)] = 1;
    }
  }
}

}  // namespace sph
