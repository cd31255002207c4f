// Static contact angle (issue #3, validation 2; paper Fig. 3): a water drop of radius R0 = 1 mm starts
// as a sphere touching a flat wall, gravity off, free surface, and settles to a spherical cap.
// Run as a quarter with two mirror planes (x = 0, y = 0); the wall extends past them by H_pf so the
// fluid next to a plane sees a full wall.
//
// Set-up: H_pf = 4 dx, Wendland C2 at h = 1.4 dx, c0 = 15 m/s, wall of ceil(H_pf/dx) + 1 layers, s
// from σ and θ0 by wettingTable (gases carry no pair force; n_s = n_l), λ uncalibrated. μ raised to
// 0.03 Pa s so the drop settles within 30 ms (Oh ≈ 0.1; the equilibrium does not depend on μ).
//
// Measurement (../shared/refs/physics.md §3), averaged over the last quarter of the run:
// - interface particles by the same-phase kernel gradient (sph::interfaceParticles), mirrored into
//   the four quadrants, those within H_pf of the wall left out; Kåsa sphere fit; wall plane at the
//   first wall layer + dx/2 (z = 0); cos θ = (z_w − z_c)/R_s;
// - base radius a from the area of the first fluid layer (z < dx): π a² = 4 N₁ dx²;
// - θ from the volume and a (the cap formula), the figure used for flat caps (θ = 30°).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "sph/diagnostics.hpp"
#include "sph/droplet_shape.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/primitives.hpp"

namespace sessile {

using namespace sph;

struct SessileResult {
  Real fittedAngleDeg = 0;   //!< sphere fit
  Real volumeAngleDeg = 0;   //!< from volume and base radius
  Real baseRadius = 0;       //!< a / R0
  Real targetBaseRadius = 0; //!< equilibrium a / R0 at the target angle
  Real maxSpeedLate = 0;     //!< max |u| over the averaging window / √(σ/(ρ R0))
  int particles = 0;
};

//! Model switches the sessile drop is run with (defaults: what scene files use).
struct SessileOptions {
  bool pairForceInWallPressure = SolverSettings{}.pairForceInWallPressure;
  DensityUpdate density = DensityUpdate::Summation;
  //! Start shape: a cap of this angle with the drop's volume; 180 is the sphere touching the wall
  //! (the drop then advances to its angle; a flatter start makes it recede).
  Real initialCapAngleDeg = 180;
};

inline SessileResult runSessileDrop(Real targetDeg, Real radiusOverDx, Real endTime, const SessileOptions& options = {}) {
  const Real R0 = 1e-3, dx = R0 / radiusOverDx, sigma = 0.0728, cutoff = 4 * dx, h = 1.4 * dx;
  const Real theta = targetDeg * std::numbers::pi / 180;
  SolverSettings st;
  st.dimension = 3;
  st.particleSpacing = dx;
  st.smoothingLengthRatio = h / dx;
  st.gravity = Vec3::Zero();
  Material water;
  water.soundSpeed = 15;
  water.dynamicViscosity = 0.03;
  WettingInputs in;
  in.cutoff = cutoff;
  in.surfaceTension = sigma;
  in.liquidNumberDensity = 1 / (dx * dx * dx);
  in.contactAngles = {theta};
  in.wallNumberDensity = {1 / (dx * dx * dx)};
  in.lambda = pairwiseForceLambda(3, cutoff);
  st.pairwise = wettingTable(in);
  st.pairForceInWallPressure = options.pairForceInWallPressure;
  st.densityUpdate = options.density;
  if (options.density == DensityUpdate::Continuity) st.densityDiffusion = 0;
  Domain domain;
  domain.symmetryPlanes = {{0, 0.0, +1}, {1, 0.0, +1}};
  Solver s(st, MaterialTable({water}), domain);

  const CapGeometry cap = equilibriumCap(R0, theta, 3);
  const int layers = static_cast<int>(std::ceil(std::max(cutoff, 2 * h) / dx)) + 1;
  const Real reach = std::ceil((std::max(cap.baseRadius, R0) + cutoff) / dx + 3) * dx;
  const Real margin = std::ceil(cutoff / dx + 1) * dx;
  wall::ParticleWall plate("plate");
  wall::addSlab(plate, Vec3(-margin, -margin, -layers * dx), Vec3(reach, reach, 0), Vec3(0, 0, 1), dx, 3, 0);
  s.addWall(plate);

  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  const CapGeometry start = options.initialCapAngleDeg >= 180
                                ? CapGeometry{R0, 0, 2 * R0}
                                : equilibriumCap(R0, options.initialCapAngleDeg * std::numbers::pi / 180, 3);
  const Vec3 centre(0, 0, start.height - start.sphereRadius);
  const Real extent = start.sphereRadius + dx;
  for (auto p : latticePoints(Vec3::Zero(), Vec3(extent, extent, start.height + dx), dx, 3)) {
    if ((p - centre).norm() >= start.sphereRadius) continue;
    p[0] = std::abs(p[0] + jitter(rng));
    p[1] = std::abs(p[1] + jitter(rng));
    p[2] = std::max(Real(0.3) * dx, p[2] + jitter(rng));
    s.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, dx, 3), 0, id++);
  }

  SessileResult r;
  r.particles = static_cast<int>(s.fluid().ownedCount());
  r.targetBaseRadius = cap.baseRadius / R0;
  const Real capillarySpeed = std::sqrt(sigma / (1000 * R0));
  Real sumFit = 0, sumVolume = 0, sumBase = 0;
  int samples = 0;
  Real nextSample = 0.75 * endTime;
  while (s.time() < endTime) {
    s.step();
    if (s.time() < 0.75 * endTime) continue;
    r.maxSpeedLate = std::max(r.maxSpeedLate, maxSpeed(s.fluid()) / capillarySpeed);
    if (s.time() < nextSample) continue;
    nextSample += endTime / 40;
    const PhaseInterfaceSums sums = s.samePhaseInterfaceSums();
    const auto& f = s.fluid();
    Real volume = 0;
    int firstLayer = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      volume += 4 * f.mass[i] / water.referenceDensity;
      if (f.position[i][2] < dx) ++firstLayer;
    }
    std::vector<Vec3> surface;
    for (const Index i : interfaceParticles(sums, h)) {
      const Vec3 x = f.position[i];
      if (x[2] <= cutoff) continue;
      for (const Real sx : {-1.0, 1.0})
        for (const Real sy : {-1.0, 1.0}) surface.emplace_back(sx * x[0], sy * x[1], x[2]);
    }
    const Real base = std::sqrt(4 * firstLayer * dx * dx / std::numbers::pi);
    sumFit += capContactAngle(fitSphere(surface, 3), 0, 2);
    sumVolume += firstLayer > 0 ? capContactAngleFromVolume(volume, base, 3) : std::numbers::pi;
    sumBase += base / R0;
    ++samples;
  }
  r.fittedAngleDeg = sumFit / samples * 180 / std::numbers::pi;
  r.volumeAngleDeg = sumVolume / samples * 180 / std::numbers::pi;
  r.baseRadius = sumBase / samples;
  return r;
}

}  // namespace sessile
