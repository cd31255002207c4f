// Flat liquid slab (validation 3): the run behind tests/validation/flat_slab_test.cpp and
// the λ_eff measurements of sph/pairwise_calibration.hpp. See flat_slab_test.cpp for the set-up.
#pragma once
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/pairwise_calibration.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"

using namespace sph;

namespace slab {

struct SlabResult {
  Real ratio = 0;        //!< σ_eff / σ with the calibrated λ, mean over the free half
  Real calibration = 0;  //!< λ_eff / λ used
  Real spread = 0;       //!< max − min of the sampled ratios
  bool measured = false; //!< the set-up has a measured λ_eff entry
  int particles = 0;
  long long steps = 0;
  std::vector<Real> sampleTimes, sampleRatios;  //!< every sample of σ_eff/σ (calibrated) over the free half
};

//! `dim` 3: 16 × 16 dx periodic; 2D: 64 dx periodic (a 2D slab of 16 dx reads ±5 % from sample to sample). calibrated = false uses the continuum λ (to
//! measure λ_eff for a set-up that has no entry yet). Gas carries no pairwise force; CohesiveGas the
//! liquid's (s_gg = s_ll, s_lg = s_ll/2, seed eq. 10). gasDensity: 1000 is density ratio 1; below
//! that the gas gets γ = 1.4, μ = 1.8e-5 Pa s and the liquid's Tait stiffness (equalStiffnessSoundSpeed).
//! cutoffOverDx: H_pf/dx (4 is the default of every scene; the others measure λ_eff(H_pf)).
//! vacuumDensity: the density model of a free-surface slab (in gas it is summation, eq. 4). endTime:
//! the velocities are damped over its first half and σ sampled over the second.
inline SlabResult runSlab(LiquidSurroundings around, unsigned seed, int dim = 3, bool calibrated = true,
                          Real gasDensity = 1000, Real cutoffOverDx = 4,
                          DensityUpdate vacuumDensity = DensityUpdate::Continuity, Real endTime = 0.008,
                          PairForceProfile profile = PairForceProfile::Cosine) {
  const bool gas = around != LiquidSurroundings::Vacuum;
  const Real dx = 1e-4, sigma = 0.0728, cutoff = cutoffOverDx * dx;
  // A periodic side must hold three interaction radii (the neighbour search's minimum): 16 dx up to
  // H_pf = 4.9 dx, wider beyond. The slab is 16 dx thick, or three cutoffs beyond H_pf = 5.3 dx, so
  // that a bulk remains between the two surface layers (each about H_pf deep).
  const int across = dim == 3 ? std::max(16, static_cast<int>(std::ceil(3.3 * cutoffOverDx))) : 64,
            thick = std::max(16, static_cast<int>(std::ceil(3 * cutoffOverDx))), gasLayer = gas ? 8 : 0;
  SolverSettings st;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  st.damping = {0, 0.5 * endTime, 2e-4};
  if (!gas) {
    st.densityUpdate = vacuumDensity;
    st.densityDiffusion = 0;
  }
  const auto calibration = calibrated ? lambdaCalibration(dim, st.kernel, st.smoothingLengthRatio, cutoff / dx, st.densityUpdate,
                                                         around, profile)
                                      : LambdaCalibration{};
  const Real n = 1 / std::pow(dx, dim);
  const PairForceLaw law(profile, cutoff);
  st.pairwise = PairwiseForceTable(law, gas ? 2 : 1, 0);
  const Real lambda = calibration.factor * law.lambda(dim), sll = sigma / (lambda * n * n);
  st.pairwise.setFluidFluid(0, 0, sll);
  if (around == LiquidSurroundings::CohesiveGas) {
    st.pairwise.setFluidFluid(1, 1, sll);
    st.pairwise.setFluidFluid(0, 1, sll - sigma / (2 * lambda * n * n));
  }
  st.pairwise.setSurfaceTension(sigma);
  Material water;
  water.soundSpeed = 20;
  water.dynamicViscosity = 1e-3;
  water.bordersVacuum = !gas;
  Material air = water;
  air.name = "gas";
  air.bordersVacuum = false;
  if (gasDensity < 1000) {
    air.referenceDensity = gasDensity;
    air.taitExponent = 1.4;
    air.dynamicViscosity = 1.8e-5;
    air.soundSpeed = equalStiffnessSoundSpeed(water, gasDensity, air.taitExponent);
  }
  Domain domain;
  const Real height = (thick + 2 * gasLayer) * dx;
  // The slab's normal is the last axis: z in 3D, y in 2D.
  const int normal = dim - 1;
  domain.upper = dim == 3 ? Vec3(across * dx, across * dx, gas ? height : 1.0) : Vec3(across * dx, gas ? height : 1.0, 0);
  domain.periodic = {true, dim == 3 || gas, dim == 3 && gas};
  Solver s(st, MaterialTable(gas ? std::vector<Material>{water, air} : std::vector<Material>{water}), domain);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  const Vec3 extent = dim == 3 ? Vec3(across * dx, across * dx, height) : Vec3(across * dx, height, 0);
  for (auto p : latticePoints(Vec3::Zero(), extent, dx, dim)) {
    const bool liquid = p[normal] > gasLayer * dx && p[normal] < (gasLayer + thick) * dx;
    for (int k = 0; k < dim; ++k) p[k] += jitter(rng);
    s.fluid().add(domain.wrap(p), Vec3::Zero(), latticeParticleMass(liquid ? 1000 : gasDensity, dx, dim), liquid ? 0 : 1, id++);
  }
  const Real area = dim == 3 ? across * dx * across * dx : across * dx;
  SlabResult r;
  r.calibration = calibration.factor;
  r.measured = calibration.measured;
  r.particles = s.fluid().ownedCount();
  Real sum = 0, lowest = 1e9, highest = -1e9;
  int samples = 0;
  Real next = 0.5 * endTime;
  while (s.time() < endTime) {
    s.step();
    if (s.time() < next) continue;
    next += endTime / 40;
    const Real ratio = slabSurfaceTension(s.pairVirial(), normal, area, dim) / sigma;
    sum += ratio;
    r.sampleTimes.push_back(s.time());
    r.sampleRatios.push_back(ratio);
    lowest = std::min(lowest, ratio);
    highest = std::max(highest, ratio);
    ++samples;
  }
  r.ratio = sum / samples;
  r.spread = highest - lowest;
  r.steps = s.stepCount();
  return r;
}

}  // namespace slab
