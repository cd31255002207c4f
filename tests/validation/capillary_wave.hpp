// A standing capillary wave on a flat free surface (2D): a liquid layer periodic in x over one
// wavelength L, depth D = L/2 over a free-slip mirror plane, no gravity. The lattice (optionally first
// settled flat under damping, a −= u/τ with τ = 0.2 ms, into the compression its pair forces hold it
// at) is moved by the wave's own divergence-free displacement,
//   ξ = a0 (−sin(kx) cosh(ky), cos(kx) sinh(ky)) / sinh(kD),
// which puts the surface at y = D + a0 cos(kx) without compressing the liquid, and released at rest;
// times count from the release. Each sample also holds the kinetic energy of all particles and of the
// wave's own velocity field, to tell the wave's energy from what goes into particle motion. The amplitude of the first Fourier mode,
//   a(t) = (2 dx²/L) Σ_i cos(k x_i)            (∫ η cos(kx) dx over the wavelength is a L/2),
// is compared with Prosperetti's initial-value solution (scripts/validation/capillary_wave.py, free
// surface: ω0² = σk³/ρ less its viscous shift, decay ≈ 2νk² and its correction). The set-up is the
// scene default: Wendland C2 at h = 1.4 dx, the pairwise surface tension of the chosen model at
// H_pf = 4 dx with summation density, c0 by the scene rule (10 √(7.06 σ/(ρ H_pf)) for the cosine).
#pragma once
#include <cmath>
#include <numbers>
#include <vector>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/surface_tension.hpp"

namespace capillary_wave {

using namespace sph;

struct WaveOptions {
  Real wavelengthOverDx = 32;
  Real wavelength = 1e-3;     //!< L [m]
  Real amplitude = 0.05;      //!< a0 / L: k a0 = 0.31, a nonlinear frequency shift below 1 %
  Real periods = 6;           //!< run length in inviscid periods 2π/ω0
  Real viscosity = 1e-3;      //!< μ [Pa s]
  Real cutoffOverDx = 4;      //!< H_pf/dx
  const char* model = kDefaultSurfaceTensionModel;
  DensityUpdate density = DensityUpdate::Summation;
  Real soundSpeedFactor = 1;  //!< c0 over the scene rule's
  Real smoothingOverDx = 1.4; //!< h/dx
  Real shifting = 0;          //!< A of the particle shifting (sph/particle_shifting.hpp); 0: off
  //! 0: a capillary wave (σ of water, no gravity); g > 0: a gravity wave of plain SPH (σ = 0, gravity g),
  //! the same free surface without the pair forces, ω0² = g k tanh(kD).
  Real gravity = 0;
  Real settleTime = 0;  //!< [s] of damped settling of the flat layer before the wave starts
};

struct WaveSample {
  Real time = 0, amplitude = 0;  //!< [s], a(t) [m]
  //! Kinetic energy of all particles, and of the wave's own velocity field, the projection of u onto
  //! the mode ξ/a0 above [J per m of depth]: what is in neither went into particle noise.
  Real kinetic = 0, modeKinetic = 0;
  Vec3 meanVelocity = Vec3::Zero();  //!< of the layer [m/s]: a drift, not the wave
};

struct WaveRun {
  std::vector<WaveSample> samples;  //!< 40 per inviscid period
  Real omega0 = 0;                  //!< √(σk³/ρ), or √(g k tanh(kD)) for a gravity wave
  Real calibration = 1;             //!< the model's λ factor for this set-up
};

inline WaveRun runCapillaryWave(const WaveOptions& o) {
  const Real L = o.wavelength, dx = L / o.wavelengthOverDx, depth = 0.5 * L, rho = 1000;
  const Real sigma = o.gravity > 0 ? 0 : 0.0728;
  const Real k = 2 * std::numbers::pi / L;
  SolverSettings st;
  st.dimension = 2;
  st.particleSpacing = dx;
  st.gravity = Vec3(0, -o.gravity, 0);
  st.densityUpdate = o.density;
  st.smoothingLengthRatio = o.smoothingOverDx;
  st.shifting.enabled = o.shifting > 0;
  st.shifting.strength = o.shifting;
  SurfaceTensionInputs in;
  in.smoothingOverSpacing = o.smoothingOverDx;
  in.dimension = 2;
  in.spacing = dx;
  in.cutoffOverSpacing = o.cutoffOverDx;
  in.density = o.density;
  in.surfaceTension = sigma;
  const SurfaceTensionRegistry models = builtInSurfaceTensionModels();
  SurfaceTensionSetup tension;
  if (sigma > 0) {
    tension = models.model(o.model).build(in);
    st.pairwise = std::move(tension.pairwise);
    st.surfaceForce = tension.surfaceForce;
  }
  Material water;
  water.referenceDensity = rho;
  water.dynamicViscosity = o.viscosity;
  // The scene rule: 10 × the fastest speed, here the model's bulk pressure's (7.06 σ/H_pf for the
  // cosine), the wave's phase speed or the free fall's over the depth.
  const Real cohesion = sigma > 0 ? models.model(o.model).bulkPressure(in) : 0;
  water.soundSpeed = o.soundSpeedFactor * 10 *
                     (sigma > 0 ? std::max(std::sqrt(cohesion / rho), std::sqrt(sigma * k / rho)) : std::sqrt(2 * o.gravity * depth));
  st.damping = {0, o.settleTime, 2e-4};
  Domain domain;
  domain.lower = Vec3(0, 0, 0);
  domain.upper = Vec3(L, 2 * L, 0);
  domain.periodic = {true, false, false};
  domain.symmetryPlanes.push_back({1, 0.0, +1});  // the free-slip floor
  Solver s(st, MaterialTable({water}), domain);
  const Real a0 = o.amplitude * L;
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3(0, 0, 0), Vec3(L, depth, 0), dx, 2))
    s.fluid().add(p, Vec3::Zero(), latticeParticleMass(rho, dx, 2), 0, id++);
  while (s.time() < o.settleTime) s.step();
  const Real scale = a0 / std::sinh(k * depth);
  for (Index i = 0; i < s.fluid().ownedCount(); ++i) {
    Vec3& p = s.fluid().position[i];
    p += scale * Vec3(-std::sin(k * p.x()) * std::cosh(k * p.y()), std::cos(k * p.x()) * std::sinh(k * p.y()), 0);
    s.fluid().velocity[i] = Vec3::Zero();
  }
  const Real start = s.time();
  WaveRun run;
  run.omega0 = sigma > 0 ? std::sqrt(sigma * k * k * k / rho) : std::sqrt(o.gravity * k * std::tanh(k * depth));
  run.calibration = tension.calibration.factor;
  const Real period = 2 * std::numbers::pi / run.omega0, every = period / 40;
  auto sampleNow = [&] {
    const auto& f = s.fluid();
    Real sum = 0, kinetic = 0, projection = 0, norm = 0, mass = 0;
    Vec3 momentum = Vec3::Zero();
    for (Index i = 0; i < f.ownedCount(); ++i) {
      const Vec3& x = f.position[i];
      sum += std::cos(k * x.x());
      kinetic += 0.5 * f.mass[i] * f.velocity[i].squaredNorm();
      momentum += f.mass[i] * f.velocity[i];
      mass += f.mass[i];
      const Vec3 mode = Vec3(-std::sin(k * x.x()) * std::cosh(k * x.y()), std::cos(k * x.x()) * std::sinh(k * x.y()), 0) /
                        std::sinh(k * depth);
      projection += f.mass[i] * f.velocity[i].dot(mode);
      norm += f.mass[i] * mode.squaredNorm();
    }
    return WaveSample{s.time() - start, 2 * dx * dx / L * sum, kinetic, 0.5 * projection * projection / norm, momentum / mass};
  };
  run.samples.push_back(sampleNow());
  Real next = every;
  while (s.time() - start < o.periods * period) {
    s.step();
    if (s.time() - start < next) continue;
    next += every;
    run.samples.push_back(sampleNow());
  }
  return run;
}

//! What a run's a(t) shows: the oscillation's angular frequency (from the mean spacing of its zero
//! crossings) and decay rate (a least-squares line through ln|a| at its extrema), or, where a(t) does
//! not cross zero three times, the surface frozen in a deformed shape (`frozenAt`, the mean of a(t)/a0
//! over the second half).
struct WaveFigures {
  int zeroCrossings = 0;
  Real omega = 0, decay = 0;  //!< [rad/s], [1/s]; 0 when there are too few crossings or extrema
  Real frozenAt = 0;
};

inline WaveFigures analyseWave(const std::vector<WaveSample>& x) {
  WaveFigures out;
  std::vector<Real> crossings;
  for (std::size_t i = 1; i < x.size(); ++i)
    if ((x[i - 1].amplitude > 0) != (x[i].amplitude > 0))
      crossings.push_back(x[i - 1].time - x[i - 1].amplitude * (x[i].time - x[i - 1].time) / (x[i].amplitude - x[i - 1].amplitude));
  out.zeroCrossings = static_cast<int>(crossings.size());
  Real late = 0;
  for (std::size_t i = x.size() / 2; i < x.size(); ++i) late += x[i].amplitude;
  out.frozenAt = late / static_cast<Real>(x.size() - x.size() / 2) / x.front().amplitude;
  if (crossings.size() < 3) return out;
  out.omega = std::numbers::pi * static_cast<Real>(crossings.size() - 1) / (crossings.back() - crossings.front());
  // The extremum of |a| between successive crossings (and before the first).
  std::vector<Real> t, logA;
  std::size_t c = 0;
  Real bestT = x.front().time, best = std::abs(x.front().amplitude);
  for (const auto& sample : x) {
    if (c < crossings.size() && sample.time > crossings[c]) {
      t.push_back(bestT), logA.push_back(std::log(best));
      best = 0, ++c;
    }
    if (std::abs(sample.amplitude) > best) best = std::abs(sample.amplitude), bestT = sample.time;
  }
  const Real n = static_cast<Real>(t.size());
  Real st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t i = 0; i < t.size(); ++i) st += t[i], sl += logA[i], stt += t[i] * t[i], stl += t[i] * logA[i];
  out.decay = -(n * stl - st * sl) / (n * stt - st * st);
  return out;
}

}  // namespace capillary_wave
