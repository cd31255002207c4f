// Static droplet with PF-SPH surface tension (issue #3, paper Fig. 2): a water drop at rest, gravity
// off, free surface (no air), run as an octant with three mirror-symmetry planes.
//
// Set-up: σ = 0.0728 N/m, R = 1 mm, H_pf = 4 dx, Wendland C2 at h = 1.4 dx, c0 = 15 m/s (10 × the
// speed of the bulk offset pressure 7σ/H), lattice start with a 0.1 dx random jitter (so the drop does
// not stay a cubic crystal). Water's own viscosity; velocities damped (τ = 0.2 ms) for the first sixth
// of the run, then free. Why not a high viscosity: a viscous drop freezes into one disordered packing
// whose surface stress differs from seed to seed by ±7 % (four seeds at μ = 0.02 Pa s, R/dx = 12:
// 1.01–1.18); with water's viscosity the packing keeps rearranging and the time average over the
// second half agrees between seeds within 0.5 % (R/dx = 10: 1.173, 1.169, 1.176).
// Primary figure: the interior mechanical pressure (virial of every pair force, per particle,
// averaged over r < R − H_pf and over the second half), against Laplace 2σ/R.
#pragma once
#include <cmath>
#include <random>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"

namespace droplet {

using namespace sph;

struct StaticDropletResult {
  Real laplaceRatio = 0;         //!< (p_in − p_out) / (2σ/R_eff), time-averaged
  Real interiorPressure = 0;     //!< [Pa]
  Real relativeSpread = 0;       //!< std/mean of the interior mechanical pressure, per particle
  Real spuriousSpeed = 0;        //!< max |u| in the free half / √(σ/(ρ R))
  int particles = 0;
};

inline StaticDropletResult runStaticDroplet(int dim, Real radiusOverDx, Real endTime) {
  const Real radius = 1e-3, dx = radius / radiusOverDx, sigma = 0.0728, cutoff = 4 * dx;
  SolverSettings st;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  st.damping = {0, endTime / 6, 2e-4};
  Material water;
  water.soundSpeed = 15;
  water.dynamicViscosity = 1e-3;
  const Real n = 1 / std::pow(dx, dim);
  st.pairwise = PairwiseForceTable(cutoff, 1, 0);
  st.pairwise.setFluidFluid(0, 0, sigma / (pairwiseForceLambda(dim, cutoff) * n * n));
  st.pairwise.setSurfaceTension(sigma);
  Domain domain;
  for (int k = 0; k < dim; ++k) domain.symmetryPlanes.push_back({k, 0.0, +1});
  Solver s(st, MaterialTable({water}), domain);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  const Vec3 upper(radius + dx, radius + dx, dim == 3 ? radius + dx : 0);
  for (auto p : latticePoints(Vec3::Zero(), upper, dx, dim)) {
    if (p.norm() >= radius) continue;
    for (int k = 0; k < dim; ++k) p[k] = std::abs(p[k] + jitter(rng));
    s.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, dx, dim), 0, id++);
  }
  const Real capillarySpeed = std::sqrt(sigma / (1000 * radius));
  StaticDropletResult r;
  r.particles = s.fluid().ownedCount();
  Real sumRatio = 0, sumPressure = 0, sumSpread = 0;
  int samples = 0;
  Real nextSample = 0.5 * endTime;
  while (s.time() < endTime) {
    s.step();
    if (s.time() < 0.5 * endTime) continue;
    r.spuriousSpeed = std::max(r.spuriousSpeed, maxSpeed(s.fluid()) / capillarySpeed);
    if (s.time() < nextSample) continue;
    nextSample += endTime / 40;
    const PairVirial v = s.pairVirial();
    const auto& f = s.fluid();
    Real volume = 0, sum = 0, sum2 = 0;
    int count = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      volume += f.mass[i] / 1000;
      if (f.position[i].norm() >= radius - cutoff) continue;
      const Real p = v.pressureForcePressure[i] + v.pairwisePressure[i];
      sum += p;
      sum2 += p * p;
      ++count;
    }
    const Real images = std::pow(2.0, dim);
    const Real Reff = dim == 3 ? std::cbrt(3 * images * volume / (4 * std::numbers::pi)) : std::sqrt(images * volume / std::numbers::pi);
    const Real laplace = (dim == 3 ? 2 : 1) * sigma / Reff;
    const Real mean = sum / count;
    sumRatio += mean / laplace;
    sumPressure += mean;
    sumSpread += std::sqrt(std::max(Real(0), sum2 / count - mean * mean)) / std::abs(mean);
    ++samples;
  }
  r.laplaceRatio = sumRatio / samples;
  r.interiorPressure = sumPressure / samples;
  r.relativeSpread = sumSpread / samples;
  return r;
}

}  // namespace droplet
