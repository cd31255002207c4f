// Static contact angle (validation 2; paper Fig. 3): a water drop of radius R0 = 1 mm starts
// as a sphere (circle in 2D) touching a flat wall, gravity off, free surface, and settles to a
// spherical cap. 3D runs as a quarter with two mirror planes (x = 0, y = 0), 2D as a half (x = 0);
// the wall extends past the planes by H_pf so the fluid next to a plane sees a full wall.
//
// Set-up: H_pf = 4 dx (8 dx in the full-resolution tests), Wendland C2 at h = 1.4 dx (SessileOptions can widen both), c0 = 15 m/s, wall
// of ceil(max(H_pf, 2h)/dx) + 1 layers, s from σ and θ0 by wettingTable (gases carry no pair force;
// n_s = n_l), λ uncalibrated. μ raised to 0.03 Pa s so the drop settles within 30 ms (Oh ≈ 0.1; the
// equilibrium does not depend on μ).
//
// Measurement (sph/droplet_shape.hpp), averaged over the last quarter of the run; "up" is z
// in 3D, y in 2D:
// - interface particles by the same-phase kernel gradient (sph::interfaceParticles), mirrored into
//   the other quadrants (half), those within H_pf of the wall left out; Kåsa sphere (circle) fit;
//   wall plane at the first wall layer + dx/2 (up = 0); cos θ = (z_w − z_c)/R_s;
// - base radius where the equimolar sphere cuts the wall plane: concentric with the fit, its cap
//   holds the drop's volume (the fit runs through the outermost particles' centres, about dx/2 inside
//   the surface); the fitted sphere's own base, √(R_s² − (z_w − z_c)²), is written beside it. Under a
//   drop above 90° the first fluid layer's footprint overstates the base by up to cot(180° − θ) dx
//   (150° at R0/dx = 8: 0.72 R0 against 0.50);
// - base radius from the area of the first fluid layer (up < dx): π a² = 4 N₁ dx² (3D), a = N₁ dx
//   (2D), and θ from the volume and that radius (the cap formula): the figures for flat caps (30°),
//   where a fit through a few layers is ill-conditioned.
#pragma once
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>

#include "sph/diagnostics.hpp"
#include "sph/droplet_shape.hpp"
#include "sph/lattice.hpp"
#include "langevin_anneal.hpp"
#include "mirrored_drop.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"
#include "wall/primitives.hpp"

namespace sessile {

using namespace sph;

struct SessileResult {
  Real fittedAngleDeg = 0;   //!< sphere fit
  Real volumeAngleDeg = 0;   //!< from volume and base radius
  Real baseRadius = 0;       //!< a / R0 from the first layer's footprint
  Real fittedBaseRadius = 0; //!< a / R0 where the fitted cap meets the wall plane
  Real equimolarBaseRadius = 0; //!< a / R0 where the equimolar cap meets it (mirrored_drop.hpp)
  Real surfaceOffset = 0;    //!< equimolar − fitted sphere radius / dx
  Real equimolarAngleDeg = 0; //!< where the equimolar cap meets the wall plane (mirrored_drop.hpp)
  Real targetBaseRadius = 0; //!< equilibrium a / R0 at the target angle
  Real fitCentreUp = 0;      //!< last sample's fitted centre above the wall plane / R0
  Real fitRadius = 0;        //!< last sample's fitted radius / R0
  Real maxSpeedLate = 0;     //!< max |u| over the averaging window / √(σ/(ρ R0))
  int particles = 0;
  long long guardBounces = 0;  //!< particles the no-penetration guard put back over the run
  //! The wall's outward (radial) force on the drop per unit length of contact line / σ (the input σ),
  //! its pressure and pairwise parts: the contact line's share of the drop's lateral balance, cos θ =
  //! cos θ_flat + f_line/σ (tests/validation/contact_line_balance_test.cpp, with θ_flat from
  //! wall_film.hpp); a laterally uniform wall exerts none away from a line.
  Real linePressureForce = 0, linePairwiseForce = 0;
};

//! Model switches the sessile drop is run with (defaults: what scene files use).
struct SessileOptions {
  bool pairForceInWallPressure = SolverSettings{}.pairForceInWallPressure;
  DensityUpdate density = DensityUpdate::Summation;
  //! Start shape: a cap of this angle with the drop's volume; 180 is the sphere touching the wall
  //! (the drop then advances to its angle; a flatter start makes it recede).
  Real initialCapAngleDeg = 180;
  int dimension = 3;
  //! When set, the final particles are written here as (radial distance, height) / R0 with an
  //! interface flag, for the figure of the drops (scripts/plot_contact_angles.py).
  std::string profileCsv;
  //! μ of the liquid [Pa s]: 30 × water's, so that drops settle quickly (the equilibrium does not
  //! depend on it).
  Real viscosity = 0.03;
  //! The plate's viscous condition; the equilibrium does not depend on it either.
  bool wallNoSlip = true;
  //! c0 of the liquid [m/s].
  Real soundSpeed = 15;
  //! The plate's particle spacing / dx.
  Real wallSpacingRatio = 1;
  //! The no-penetration guard on the plate (sph/wall_crossing.hpp).
  bool noPenetrationGuard = true;
  //! Langevin anneal (langevin_anneal.hpp): thermal speed at the start / √(σ/(ρR0)), cooled to 0
  //! at half the run; 0 runs without it.
  Real annealSpeed = 0;
  Real annealFrictionTime = 5e-4;  //!< the anneal's τ_L [s]
  //! H_pf / dx and h / dx. Wider supports free a drop from the packing's yield at fine resolution;
  //! a wider kernel fails at walls, a wider cutoff (H_pf = R0/2) does not (docs/ARCHITECTURE.md,
  //! "Wider supports free the packing", "A wide cutoff with the default kernel"). The sphere fit
  //! leaves out the interface within H_pf of the wall (the protocol), so a wider cutoff fits
  //! less of a flat cap.
  Real cutoffOverDx = 4;
  Real smoothingOverDx = 1.4;
  Real timeStepScale = 1;  //!< every time-step coefficient times this
  unsigned jitterSeed = 3;  //!< the start lattice's ±0.1 dx jitter: another seed is another packing
};

inline SessileResult runSessileDrop(Real targetDeg, Real radiusOverDx, Real endTime, const SessileOptions& options = {}) {
  const int dim = options.dimension, up = dim - 1;
  const Real R0 = 1e-3, dx = R0 / radiusOverDx, sigma = 0.0728;
  const Real cutoff = options.cutoffOverDx * dx, h = options.smoothingOverDx * dx;
  const Real theta = targetDeg * std::numbers::pi / 180;
  const Real cellVolume = std::pow(dx, dim);
  SolverSettings st;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.smoothingLengthRatio = h / dx;
  st.gravity = Vec3::Zero();
  for (Real* c : {&st.timeStep.acoustic, &st.timeStep.viscous, &st.timeStep.force, &st.timeStep.capillary})
    *c *= options.timeStepScale;
  Material water;
  water.soundSpeed = options.soundSpeed;
  water.dynamicViscosity = options.viscosity;
  WettingInputs in;
  in.dimension = dim;
  in.cutoff = cutoff;
  in.surfaceTension = sigma;
  in.liquidNumberDensity = 1 / cellVolume;
  in.contactAngles = {theta};
  const Real wallDx = options.wallSpacingRatio * dx;
  in.wallNumberDensity = {1 / std::pow(wallDx, dim)};
  in.lambda = pairwiseForceLambda(dim, cutoff);
  st.pairwise = wettingTable(in);
  st.pairForceInWallPressure = options.pairForceInWallPressure;
  st.wallNoSlip = options.wallNoSlip;
  st.densityUpdate = options.density;
  if (options.density == DensityUpdate::Continuity) st.densityDiffusion = 0;
  Domain domain;
  domain.symmetryPlanes = {{0, 0.0, +1}};
  if (dim == 3) domain.symmetryPlanes.push_back({1, 0.0, +1});
  Solver s(st, MaterialTable({water}), domain);

  const CapGeometry cap = equilibriumCap(R0, theta, dim);
  const CapGeometry start = options.initialCapAngleDeg >= 180
                                ? CapGeometry{R0, 0, 2 * R0}
                                : equilibriumCap(R0, options.initialCapAngleDeg * std::numbers::pi / 180, dim);
  const int layers = static_cast<int>(std::ceil(std::max(cutoff, 2 * h) / wallDx)) + 1;
  const Real reach = std::ceil((std::max({cap.baseRadius, start.baseRadius, R0}) + cutoff) / dx + 3) * dx;
  const Real margin = std::ceil(cutoff / dx + 1) * dx;
  wall::ParticleWall plate("plate");
  Vec3 plateLower(-margin, -margin, -margin), plateUpper(reach, reach, reach), normal = Vec3::Zero();
  plateLower[up] = -layers * wallDx;
  plateUpper[up] = 0;
  normal[up] = 1;
  if (dim == 2) plateLower[2] = plateUpper[2] = 0;
  wall::addSlab(plate, plateLower, plateUpper, normal, wallDx, dim, 0);
  if (!options.noPenetrationGuard) plate.forgetDepths();
  s.addWall(plate);

  std::mt19937 rng(options.jitterSeed);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  Vec3 centre = Vec3::Zero();
  centre[up] = start.height - start.sphereRadius;
  const Real extent = start.sphereRadius + dx;
  Vec3 fillUpper(extent, extent, extent);
  fillUpper[up] = start.height + dx;
  if (dim == 2) fillUpper[2] = 0;
  for (auto p : latticePoints(Vec3::Zero(), fillUpper, dx, dim)) {
    if ((p - centre).norm() >= start.sphereRadius) continue;
    for (int a = 0; a < dim; ++a) p[a] = a == up ? std::max(Real(0.3) * dx, p[a] + jitter(rng)) : std::abs(p[a] + jitter(rng));
    s.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, dx, dim), 0, id++);
  }

  SessileResult r;
  r.particles = static_cast<int>(s.fluid().ownedCount());
  r.targetBaseRadius = cap.baseRadius / R0;
  const Real capillarySpeed = std::sqrt(sigma / (1000 * R0));
  Real sumLinePressure = 0, sumLinePairwise = 0;
  Real sumFit = 0, sumEquimolarAngle = 0, sumVolume = 0, sumBase = 0, sumFittedBase = 0, sumEquimolarBase = 0, sumOffset = 0;
  int samples = 0;
  Real nextSample = 0.75 * endTime;
  anneal::LangevinAnneal shake(options.annealSpeed * capillarySpeed, 0.5 * endTime, options.annealFrictionTime);
  while (s.time() < endTime) {
    const Real dt = s.step();
    shake.apply(s.fluid(), dim, s.time(), dt);
    if (s.time() < 0.75 * endTime) continue;
    r.maxSpeedLate = std::max(r.maxSpeedLate, maxSpeed(s.fluid()) / capillarySpeed);
    if (s.time() < nextSample) continue;
    nextSample += endTime / 40;
    const auto c = mirrored_drop::sampleCap(s.fluid(), interfaceParticles(s.samePhaseInterfaceSums(), h), Vec3::Zero(),
                                            dim, dx, cutoff, water.referenceDensity, [](Index) { return true; });
    {
      const PairVirial v = s.pairVirial();
      const auto& f = s.fluid();
      Real outwardPressure = 0, outwardPairwise = 0;
      for (Index i = 0; i < f.ownedCount(); ++i) {
        Vec3 radial = f.position[i];
        radial[up] = 0;
        if (radial.norm() == 0) continue;
        radial.normalize();
        outwardPressure += v.wallPressureForce[i].dot(radial);
        outwardPairwise += v.wallPairwiseForce[i].dot(radial);
      }
      // The run holds a quarter (3D) or half (2D) of the drop: a quarter of the line, or one of its two points.
      const Real line = dim == 3 ? 0.5 * std::numbers::pi * c.equimolarBaseRadius : 1;
      sumLinePressure += outwardPressure / (line * sigma);
      sumLinePairwise += outwardPairwise / (line * sigma);
    }
    sumFit += c.fittedAngle;
    sumEquimolarAngle += c.equimolarAngle;
    sumFittedBase += c.fittedBaseRadius / R0;
    sumEquimolarBase += c.equimolarBaseRadius / R0;
    sumOffset += c.surfaceOffset / dx;
    sumVolume += c.volumeAngle;
    sumBase += c.footprintRadius / R0;
    ++samples;
    r.fitCentreUp = c.sphere.centre[up] / R0;
    r.fitRadius = c.sphere.radius / R0;
  }
  r.guardBounces = s.wallReflections();
  r.linePressureForce = sumLinePressure / samples;
  r.linePairwiseForce = sumLinePairwise / samples;
  r.fittedAngleDeg = sumFit / samples * 180 / std::numbers::pi;
  r.volumeAngleDeg = sumVolume / samples * 180 / std::numbers::pi;
  r.equimolarAngleDeg = sumEquimolarAngle / samples * 180 / std::numbers::pi;
  r.baseRadius = sumBase / samples;
  r.fittedBaseRadius = sumFittedBase / samples;
  r.equimolarBaseRadius = sumEquimolarBase / samples;
  r.surfaceOffset = sumOffset / samples;
  if (!options.profileCsv.empty()) {
    std::ofstream out(options.profileCsv);
    out << "radial_over_R0,height_over_R0,interface,speed_over_capillary,density,pressure\n";
    const auto& f = s.fluid();
    std::vector<char> onInterface(f.ownedCount(), 0);
    for (const Index i : interfaceParticles(s.samePhaseInterfaceSums(), h)) onInterface[i] = 1;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      const Vec3& x = f.position[i];
      const Real radial = dim == 3 ? std::hypot(x[0], x[1]) : std::abs(x[0]);
      out << radial / R0 << ',' << x[up] / R0 << ',' << int(onInterface[i]) << ',' << f.velocity[i].norm() / capillarySpeed << ','
          << f.density[i] << ',' << f.pressure[i] << '\n';
    }
    if (!out) throw std::runtime_error("cannot write " + options.profileCsv);
  }
  return r;
}

//! The columns of a contact-angle CSV (one drop per row; scripts/plot_contact_angles.py reads them).
inline const char* contactAngleCsvHeader() {
  return "target_deg,fit_deg,volume_deg,base_radius_over_R0,fitted_base_radius_over_R0,equimolar_base_radius_over_R0,"
         "surface_offset_over_dx,target_base_radius_over_R0,fit_centre_height_over_R0,fit_radius_over_R0,"
         "max_speed_over_capillary,particles,equimolar_deg,profile_csv";
}

//! One drop's row under contactAngleCsvHeader (no line end).
inline void writeContactAngleRow(std::ostream& csv, Real targetDeg, const SessileResult& r, const std::string& profileCsv) {
  csv << targetDeg << ',' << r.fittedAngleDeg << ',' << r.volumeAngleDeg << ',' << r.baseRadius << ',' << r.fittedBaseRadius << ','
      << r.equimolarBaseRadius << ',' << r.surfaceOffset << ',' << r.targetBaseRadius << ',' << r.fitCentreUp << ','
      << r.fitRadius << ',' << r.maxSpeedLate << ',' << r.particles << ',' << r.equimolarAngleDeg << ',' << profileCsv;
}

}  // namespace sessile
