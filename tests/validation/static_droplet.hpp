// Static droplet with PF-SPH surface tension (paper Fig. 2): a water drop at rest, gravity
// off, run as an octant with three mirror-symmetry planes.
//
// Set-up: σ = 0.0728 N/m, R = 1 mm, H_pf = 4 dx, Wendland C2 at h = 1.4 dx, c0 = 15 m/s (10 × the
// speed of the bulk offset pressure 7σ/H), lattice start with a 0.1 dx random jitter (so the drop does
// not stay a cubic crystal), velocities damped (τ = 0.2 ms) for the first sixth of the run, then free.
// Free surface (`Surroundings::Vacuum`): continuity density without density diffusion and the measured
// λ_eff of that set-up (sph/pairwise_calibration.hpp, from the flat slab). Why continuity: summation
// density is truncated at a free surface and the surface layers of a 3D drop or slab then keep
// restructuring (a slab's σ_eff drifts from 1.06 to 0.95 over 4 ms, measured); why no diffusion: the
// δ-SPH term drives the density towards uniform, while the equilibrium density rises through the
// surface layer where the cohesion is balanced, and the drop's pressure drifts (0.70 → 0.64 × 2σ/R over
// 12 ms at δ = 0.1). μ = 0.01 Pa s (Oh 10 × water's; the equilibrium does not depend on μ): at water's
// own viscosity the undiffused continuity drop grows a velocity noise after ~7 ms free.
// With air (`Surroundings::AirAtDensityRatio1`): the box extends 2 H_pf past the drop and is closed by
// mirror planes; air has water's density, viscosity and EOS, s_gg = s_ll and s_lg = s_ll − σ/(2λn²)
// (seed eq. 10 with n_l = n_g), summation density, the λ_eff of its own slab (1.164), and
// Δp = p_in − p_out with p_out averaged over air beyond R + H_pf.
// Primary figure: the interior mechanical pressure (virial of every pair force, per particle,
// averaged over r < R − H_pf and over the second half), against Laplace 2σ/R.
#pragma once
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <random>
#include <vector>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/pairwise_calibration.hpp"
#include "sph/solver.hpp"

namespace droplet {

using namespace sph;

struct StaticDropletResult {
  Real laplaceRatio = 0;         //!< (p_in − p_out) / (2σ/R_eff), time-averaged
  Real interiorPressure = 0;     //!< [Pa]
  Real laplacePressure = 0;      //!< 2σ/R_eff (σ/R_eff in 2D) [Pa], time-averaged
  Real relativeSpread = 0;       //!< std/mean of the interior mechanical pressure, per particle
  Real spuriousSpeed = 0;        //!< max |u| in the free half / √(σ/(ρ R))
  //! Closest liquid pair over the samples / dx: the pairwise force's clustering (tensile instability)
  //! draws pairs together well inside the lattice spacing.
  Real closestLiquidPair = 0;
  Real worstGasDensityError = 0;  //!< max |ρ/ρrest − 1| over the gas particles and the samples
  Real steps = 0;
  int particles = 0;
  //! Radial profile (paper Fig. 2b), time-averaged over the second half: shells of width dx.
  struct Shell {
    Real radius = 0;               //!< shell centre / R
    Real mechanicalPressure = 0;   //!< mean per-particle virial pressure [Pa]
    Real taitPressure = 0;         //!< mean EOS pressure [Pa]
    Real samples = 0;              //!< particle samples in the shell
  };
  std::vector<Shell> profile;
};

//! Vacuum: free surface. AirAtDensityRatio1: gas with water's density and EOS, s_gg = s_ll (the
//! seed's ratio-1 case). AirAtDensityRatio1000: air at ρ = 1 kg/m³, γ = 1.4, μ_l/55, with the liquid's
//! Tait stiffness, and no pairwise force on the gas (the project convention); the density-ratio map
//! sets another ratio through StaticDropletVariation::gasDensityRatio.
enum class Surroundings { Vacuum, AirAtDensityRatio1, AirAtDensityRatio1000 };

//! What the stability maps vary (scripts/validation/stability.py through static_droplet_scan); the
//! defaults are the validated set-up above.
struct StaticDropletVariation {
  Real gasDensityRatio = 1000;  //!< ρ_l/ρ_g of the light gas (AirAtDensityRatio1000 only)
  DensitySummation summation = DensitySummation::PerPhaseReference;  //!< seed eq. 4, or eq. 3
  Real strengthFactor = 1;  //!< s (and so σ) times the water value: cohesion against the Tait stiffness
  Real cutoffOverDx = 4;    //!< H_pf/dx; λ_eff where a slab measured it (sph/pairwise_calibration.hpp), else the continuum λ
  DensityUpdate vacuumDensity = DensityUpdate::Continuity;  //!< a free-surface drop's density model (in air: summation)
  unsigned jitterSeed = 3;  //!< the start lattice's ±0.1 dx jitter: another seed is another packing
};

//! The least distance between two particles of `phase` (brute force: the liquid of a validation drop
//! is a few thousand particles at most).
inline Real closestPairDistance(const FluidParticles& f, int phase) {
  std::vector<Vec3> points;
  for (Index i = 0; i < f.ownedCount(); ++i)
    if (f.phase[i] == phase) points.push_back(f.position[i]);
  Real least2 = std::numeric_limits<Real>::infinity();
  for (std::size_t a = 0; a < points.size(); ++a)
    for (std::size_t b = a + 1; b < points.size(); ++b) least2 = std::min(least2, (points[a] - points[b]).squaredNorm());
  return std::sqrt(least2);
}

inline StaticDropletResult runStaticDroplet(int dim, Real radiusOverDx, Real endTime,
                                            Surroundings around = Surroundings::Vacuum, Real radius = 1e-3,
                                            const StaticDropletVariation& vary = {}) {
  const bool air = around != Surroundings::Vacuum;
  const bool lightAir = around == Surroundings::AirAtDensityRatio1000;
  const Real gasDensity = lightAir ? 1000.0 / vary.gasDensityRatio : 1000.0;
  const Real dx = radius / radiusOverDx, sigma = 0.0728 * vary.strengthFactor, cutoff = vary.cutoffOverDx * dx;
  SolverSettings st;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  st.damping = {0, endTime / 6, 2e-4};
  st.densitySummation = vary.summation;
  if (!air) {
    st.densityUpdate = vary.vacuumDensity;
    st.densityDiffusion = 0;
  }
  Material water;
  water.soundSpeed = 15;
  water.dynamicViscosity = air ? 1e-3 : 1e-2;
  water.bordersVacuum = !air;
  Material gas = water;
  std::ostringstream gasName;
  gasName << "air (density ratio " << (lightAir ? vary.gasDensityRatio : 1.0) << ")";
  gas.name = gasName.str();
  gas.bordersVacuum = false;
  if (lightAir) {
    gas.referenceDensity = gasDensity;
    gas.taitExponent = 1.4;
    gas.dynamicViscosity = water.dynamicViscosity / 55;
    gas.soundSpeed = equalStiffnessSoundSpeed(water, gasDensity, gas.taitExponent);
  }
  const MaterialTable materials(air ? std::vector<Material>{water, gas} : std::vector<Material>{water});
  // Each table with the λ_eff its flat slab measured (ratio 1: the cohesive second fluid).
  const LiquidSurroundings beyond = !air                                     ? LiquidSurroundings::Vacuum
                                    : around == Surroundings::AirAtDensityRatio1 ? LiquidSurroundings::CohesiveGas
                                                                                 : LiquidSurroundings::Gas;
  const Real calibration =
      lambdaCalibration(dim, st.kernel, st.smoothingLengthRatio, cutoff / dx, st.densityUpdate, beyond).factor;
  const Real n = 1 / std::pow(dx, dim), lambda = calibration * pairwiseForceLambda(dim, cutoff);
  const Real sll = sigma / (lambda * n * n);
  st.pairwise = PairwiseForceTable(cutoff, materials.size(), 0);
  st.pairwise.setFluidFluid(0, 0, sll);
  if (air && !lightAir) {
    st.pairwise.setFluidFluid(1, 1, sll);
    st.pairwise.setFluidFluid(0, 1, sll - sigma / (2 * lambda * n * n));
  }
  st.pairwise.setSurfaceTension(sigma);
  const Real box = std::ceil((radius + 2 * cutoff) / dx) * dx;  // gas beyond R + H_pf for p_out
  Domain domain;
  for (int k = 0; k < dim; ++k) {
    domain.symmetryPlanes.push_back({k, 0.0, +1});
    if (air) domain.symmetryPlanes.push_back({k, box, -1});
  }
  Solver s(st, materials, domain);
  std::mt19937 rng(vary.jitterSeed);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  const Real extent = air ? box : radius + dx;
  const Vec3 upper(extent, extent, dim == 3 ? extent : 0);
  for (auto p : latticePoints(Vec3::Zero(), upper, dx, dim)) {
    const bool liquid = p.norm() < radius;
    if (!liquid && !air) continue;
    for (int k = 0; k < dim; ++k) p[k] = std::abs(p[k] + jitter(rng));  // stays dx/2 − 0.1 dx inside the far planes
    s.fluid().add(p, Vec3::Zero(), latticeParticleMass(liquid ? 1000 : gasDensity, dx, dim), liquid ? 0 : 1, id++);
  }
  const Real capillarySpeed = std::sqrt(sigma / (1000 * radius));
  StaticDropletResult r;
  r.particles = s.fluid().ownedCount();
  r.closestLiquidPair = std::numeric_limits<Real>::infinity();
  Real sumRatio = 0, sumPressure = 0, sumSpread = 0;
  int samples = 0;
  Real nextSample = 0.5 * endTime;
  r.profile.resize(static_cast<std::size_t>(std::ceil((air ? box * std::sqrt(Real(dim)) : radius + 2 * dx) / dx)));
  for (std::size_t b = 0; b < r.profile.size(); ++b) r.profile[b].radius = (b + 0.5) * dx / radius;
  while (s.time() < endTime) {
    s.step();
    if (s.time() < 0.5 * endTime) continue;
    r.spuriousSpeed = std::max(r.spuriousSpeed, maxSpeed(s.fluid()) / capillarySpeed);
    if (s.time() < nextSample) continue;
    nextSample += endTime / 40;
    const PairVirial v = s.pairVirial();
    const auto& f = s.fluid();
    r.closestLiquidPair = std::min(r.closestLiquidPair, closestPairDistance(f, 0) / dx);
    if (air)
      for (Index i = 0; i < f.ownedCount(); ++i)
        if (f.phase[i] == 1)
          r.worstGasDensityError = std::max(r.worstGasDensityError, std::abs(f.density[i] / s.restDensity()[1] - 1));
    Real volume = 0, sum = 0, sum2 = 0, outside = 0;
    int count = 0, outsideCount = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      const Real p = v.pressureForcePressure[i] + v.pairwisePressure[i];
      const Real distance = f.position[i].norm();
      const auto shell = static_cast<std::size_t>(distance / dx);
      if (shell < r.profile.size()) {
        r.profile[shell].mechanicalPressure += p;
        r.profile[shell].taitPressure += f.pressure[i];
        r.profile[shell].samples += 1;
      }
      if (f.phase[i] == 1) {
        if (distance > radius + cutoff) {
          outside += p;
          ++outsideCount;
        }
        continue;
      }
      volume += f.mass[i] / 1000;
      if (distance >= radius - cutoff) continue;
      sum += p;
      sum2 += p * p;
      ++count;
    }
    const Real pOut = outsideCount > 0 ? outside / outsideCount : 0;
    const Real images = std::pow(2.0, dim);
    const Real Reff = dim == 3 ? std::cbrt(3 * images * volume / (4 * std::numbers::pi)) : std::sqrt(images * volume / std::numbers::pi);
    const Real laplace = (dim == 3 ? 2 : 1) * sigma / Reff;
    const Real mean = sum / count;
    sumRatio += (mean - pOut) / laplace;
    r.laplacePressure += laplace;
    sumPressure += mean;
    sumSpread += std::sqrt(std::max(Real(0), sum2 / count - mean * mean)) / std::abs(mean);
    ++samples;
  }
  r.steps = static_cast<Real>(s.stepCount());
  r.laplaceRatio = sumRatio / samples;
  r.interiorPressure = sumPressure / samples;
  r.relativeSpread = sumSpread / samples;
  r.laplacePressure /= samples;
  for (auto& shell : r.profile) {
    if (shell.samples == 0) continue;
    shell.mechanicalPressure /= shell.samples;
    shell.taitPressure /= shell.samples;
  }
  return r;
}

//! The radial pressure profile as CSV (scripts/plot_pressure_profile.py draws it).
inline void writeProfileCsv(const StaticDropletResult& r, const std::string& path) {
  std::ofstream csv(path);
  csv << "r_over_R,mechanical_pressure_Pa,tait_pressure_Pa,samples,laplace_Pa\n";
  for (const auto& shell : r.profile)
    if (shell.samples > 0)
      csv << shell.radius << ',' << shell.mechanicalPressure << ',' << shell.taitPressure << ',' << shell.samples << ','
          << r.laplacePressure << '\n';
  if (!csv) throw std::runtime_error("cannot write the pressure profile '" + path + "'");
}

}  // namespace droplet
