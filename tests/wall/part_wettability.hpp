// Wettability on a part: drops on meshes/plate_two_surfaces.stl take each surface's angle
// on its own side, and a liquid ridge on the outside of a horizontal tube settles to the circular arc
// that meets the tube at the surface's angle. The runs and their checks; the tests are
// wettability_test.cpp (label `validation`) and wettability_reduced_test.cpp (default suite).
//
// Both run with the sessile set-up (tests/validation/sessile_drop.hpp): water, σ = 0.0728
// N/m, gravity off, free surface, H_pf = 4 dx by default (8 dx for the R0/dx = 16 tests), Wendland C2 at h = 1.4 dx, c0 = 15 m/s, μ = 0.03 Pa s
// (Oh ≈ 0.1, so the shapes settle in tens of milliseconds; the equilibrium does not depend on μ),
// s from σ and the surface's angle by wettingTable, and the mesh wall particles of libwall.
// Shapes are averaged over the last quarter of the run.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include "mirrored_drop.hpp"
#include "ridge_on_tube.hpp"
#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/mesh_wall.hpp"

namespace part_wettability {

using namespace sph;

inline constexpr Real kSigma = 0.0728, kRestDensity = 1000;
inline constexpr Real kDegree = std::numbers::pi / 180;

//! H_pf / dx and h / dx. The defaults are the scene files'. A wider cutoff with the default kernel
//! (H_pf = R0/2) frees a drop at fine resolution from the packing's yield; a wider kernel fails at
//! walls (docs/ARCHITECTURE.md, "Wider supports free the packing", "A wide cutoff with the default kernel").
struct Supports {
  Real cutoffOverDx = 4;
  Real smoothingOverDx = 1.4;
  //! The farther of the pairwise cutoff and the kernel support 2h, / dx.
  Real interactionRadiusOverDx() const { return std::max(cutoffOverDx, 2 * smoothingOverDx); }
};

//! The sessile set-up for spacing dx; the caller adds the wetting table and the domain.
inline SolverSettings surfaceTensionSettings(Real dx, const Supports& supports = {}) {
  SolverSettings st;
  st.dimension = 3;
  st.particleSpacing = dx;
  st.smoothingLengthRatio = supports.smoothingOverDx;
  st.gravity = Vec3::Zero();
  return st;
}

inline Material viscousWater() {
  Material water;
  water.soundSpeed = 15;
  water.dynamicViscosity = 0.03;
  return water;
}

//! s for the mesh's surfaces, by name, wall particles at one per dx³.
inline PairwiseForceTable meshWettingTable(const wall::WallMesh& mesh, const std::map<std::string, Real>& angleDegByName, Real dx,
                                           const Supports& supports = {}) {
  WettingInputs in;
  in.cutoff = supports.cutoffOverDx * dx;
  in.surfaceTension = kSigma;
  in.liquidNumberDensity = 1 / (dx * dx * dx);
  for (const auto& name : mesh.surfaceNames()) {
    in.contactAngles.push_back(angleDegByName.at(name) * kDegree);
    in.wallNumberDensity.push_back(1 / (dx * dx * dx));
  }
  in.lambda = pairwiseForceLambda(3, in.cutoff);
  return wettingTable(in);
}

inline int wallLayers(const Supports& supports = {}) {
  return static_cast<int>(std::ceil(supports.interactionRadiusOverDx())) + 1;
}

//! The part's wall particles inside `region` on the fluid's lattice, `wallLayers` deep.
inline std::size_t addPartWall(wall::ParticleWall& wall, const wall::WallMesh& mesh, Real dx,
                               const Eigen::AlignedBox3d& region, const Supports& supports = {}) {
  wall::MeshWallOptions o;
  o.spacing = dx;
  o.layers = wallLayers(supports);
  o.regionOfInterest = region;
  return wall::addMeshWall(wall, mesh, o).particles;
}

// ---------------------------------------------------------------------------------------------
// Two drops on the plate with two wettabilities

struct TwoSurfaceDrops {
  Real coatedDeg = 0, bareDeg = 0;            //!< sphere-fit angles
  Real coatedBase = 0, bareBase = 0;          //!< equimolar cap's base radius / R0 (mirrored_drop.hpp)
  Real coatedTargetBase = 0, bareTargetBase = 0;
  std::size_t wallParticles = 0, fluidParticles = 0;
};

// The plate's top (z = 0) is `coated` for x < 0 and `bare_metal` for x > 0. A drop of R0 = 1 mm
// starts as a sphere touching the plate on each side, its axis at x = ∓c; each runs as a quarter
// (mirror planes x = ∓c and y = 0), so one run holds both drops. c = 3 mm keeps each drop, its
// base and the pair-force range (a/R0 = 1.61 at 60°, + H_pf) on its own surface.
inline TwoSurfaceDrops runTwoSurfaceDrops(Real radiusOverDx, Real endTime, Real coatedDeg, Real bareDeg,
                                          const Supports& supports = {}) {
  const Real R0 = 1e-3, dx = R0 / radiusOverDx, c = 3e-3, cutoff = supports.cutoffOverDx * dx;
  const wall::WallMesh plate =
      wall::WallMesh::fromFile(std::filesystem::path(PFSPH_MESH_DIR) / "plate_two_surfaces.stl");
  SolverSettings st = surfaceTensionSettings(dx, supports);
  st.pairwise = meshWettingTable(plate, {{"coated", coatedDeg}, {"bare_metal", bareDeg}}, dx, supports);
  const Material water = viscousWater();
  Domain domain;
  domain.lower = Vec3(-c, 0, -R0);
  domain.upper = Vec3(c, 3 * R0, 3 * R0);
  domain.symmetryPlanes = {{0, -c, +1}, {0, c, -1}, {1, 0.0, +1}};
  Solver s(st, MaterialTable({water}), domain);

  const Real margin = std::ceil(cutoff / dx + 1) * dx;
  wall::ParticleWall wall("plate");
  TwoSurfaceDrops r;
  r.wallParticles = addPartWall(wall, plate, dx,
                                {Vec3(-c - margin, -margin, -(wallLayers(supports) + 1) * dx), Vec3(c + margin, 2.5 * R0, dx)},
                                supports);
  s.addWall(wall);

  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  const Vec3 centre(0, 0, R0);
  for (const Real side : {+1.0, -1.0}) {  // +1: the coated drop, axis x = −c, fluid at x > −c
    for (auto p : latticePoints(Vec3::Zero(), Vec3(R0 + dx, R0 + dx, 2 * R0 + dx), dx, 3)) {
      if ((p - centre).norm() >= R0) continue;
      const Vec3 q(std::abs(p[0] + jitter(rng)), std::abs(p[1] + jitter(rng)), std::max(0.3 * dx, p[2] + jitter(rng)));
      s.fluid().add(Vec3(-side * c + side * q[0], q[1], q[2]), Vec3::Zero(), latticeParticleMass(kRestDensity, dx, 3), 0, id++);
    }
  }
  r.fluidParticles = s.fluid().ownedCount();
  r.coatedTargetBase = equilibriumCap(R0, coatedDeg * kDegree, 3).baseRadius / R0;
  r.bareTargetBase = equilibriumCap(R0, bareDeg * kDegree, 3).baseRadius / R0;

  int samples = 0;
  Real nextSample = 0.75 * endTime;
  const auto& f = s.fluid();
  while (s.time() < endTime) {
    s.step();
    if (s.time() < nextSample) continue;
    nextSample += endTime / 40;
    const auto interface = interfaceParticles(s.samePhaseInterfaceSums(), st.smoothingLengthRatio * dx);
    const auto coated = mirrored_drop::sampleCap(f, interface, Vec3(-c, 0, 0), 3, dx, cutoff, kRestDensity,
                                                 [&](Index i) { return f.position[i][0] < 0; });
    const auto bare = mirrored_drop::sampleCap(f, interface, Vec3(c, 0, 0), 3, dx, cutoff, kRestDensity,
                                               [&](Index i) { return f.position[i][0] > 0; });
    r.coatedDeg += coated.fittedAngle / kDegree;
    r.bareDeg += bare.fittedAngle / kDegree;
    r.coatedBase += coated.equimolarBaseRadius / R0;
    r.bareBase += bare.equimolarBaseRadius / R0;
    ++samples;
  }
  r.coatedDeg /= samples;
  r.bareDeg /= samples;
  r.coatedBase /= samples;
  r.bareBase /= samples;
  return r;
}

inline void checkTwoSurfaceDrops(Real radiusOverDx, Real angleTolerance, Real baseTolerance, const Supports& supports = {}) {
  const Real coatedDeg = 120, bareDeg = 60;
  const auto r = runTwoSurfaceDrops(radiusOverDx, 0.03, coatedDeg, bareDeg, supports);
  std::cout << "two-surface plate, R0/dx = " << radiusOverDx << ", H_pf/dx = " << supports.cutoffOverDx << " (" << r.wallParticles << " wall, " << r.fluidParticles
            << " fluid particles): coated " << r.coatedDeg << " deg (target " << coatedDeg << "), a/R0 " << r.coatedBase
            << " (" << r.coatedTargetBase << "); bare metal " << r.bareDeg << " deg (target " << bareDeg << "), a/R0 "
            << r.bareBase << " (" << r.bareTargetBase << ")\n";
  EXPECT_NEAR(r.coatedDeg, coatedDeg, angleTolerance);
  EXPECT_NEAR(r.bareDeg, bareDeg, angleTolerance);
  EXPECT_NEAR(r.coatedBase / r.coatedTargetBase, 1.0, baseTolerance);
  EXPECT_NEAR(r.bareBase / r.bareTargetBase, 1.0, baseTolerance);
}

// ---------------------------------------------------------------------------------------------
// A liquid ridge on a horizontal tube

struct RidgeResult {
  Real angleDeg = 0;        //!< where the fitted arc meets the tube
  Real arcRadius = 0;       //!< fitted / reference
  Real arcCentre = 0;       //!< height of the fitted centre above the tube axis / reference
  Real contactHalfAngleDeg = 0, referenceHalfAngleDeg = 0;
  Real maxSpeedLate = 0;    //!< max |u| over the averaging window / √(σ/(ρ R0))
  long long guardBounces = 0;  //!< particles the no-penetration guard put back over the run
  std::size_t wallParticles = 0, fluidParticles = 0;
};

// A tube of radius Rt = 2 mm (a 256-sided prism from cylinderSoup, its axis along y through the
// origin) carries a ridge of cross-section π R0², R0 = 1 mm, on top; periodic along the axis over
// 3 interaction radii + 2 dx (the solver needs 3; 14 dx with the default supports), run as a half
// (mirror plane x = 0). The ridge starts as a circle of radius R0 resting on the tube. The interface
// particles more than H_pf from the tube, seen in the (x, z) section and mirrored, get a least-squares
// circle; its intersection P with the tube's circle gives cos θ = n_arc(P)·n_tube(P). The reference arc is ridge_on_tube.hpp's
// construction for the measured cross-section area.
inline RidgeResult runRidgeOnTube(Real thetaDeg, Real radiusOverDx, Real endTime, const Supports& supports = {}) {
  const Real R0 = 1e-3, Rt = 2e-3, dx = R0 / radiusOverDx, cutoff = supports.cutoffOverDx * dx;
  const Real period = (std::ceil(3 * supports.interactionRadiusOverDx()) + 2) * dx;  // 14 dx with the defaults
  const wall::WallMesh tube(wall::cylinderSoup(Vec3(0, -5e-3, 0), Vec3(0, 5e-3, 0), Rt, 256, "tube"), {}, "tube");
  SolverSettings st = surfaceTensionSettings(dx, supports);
  st.pairwise = meshWettingTable(tube, {{"tube", thetaDeg}}, dx, supports);
  const Material water = viscousWater();
  Domain domain;
  domain.lower = Vec3(0, 0, 0);
  domain.upper = Vec3(Rt + 2 * R0, period, Rt + 3 * R0);
  domain.periodic = {false, true, false};
  domain.symmetryPlanes = {{0, 0.0, +1}};
  Solver s(st, MaterialTable({water}), domain);

  const Real margin = std::ceil(cutoff / dx + 1) * dx;
  wall::ParticleWall wall("tube");
  RidgeResult r;
  r.wallParticles = addPartWall(wall, tube, dx, {Vec3(-margin, 0, 0), Vec3(Rt + 2 * R0, period, Rt + dx)}, supports);
  wall.wrapInto(domain);
  s.addWall(wall);

  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  const Real startCentre = Rt + R0;  // the circle touches the tube's top
  for (auto p : latticePoints(Vec3(0, 0, Rt), Vec3(R0 + dx, period, Rt + 2 * R0 + dx), dx, 3)) {
    if (std::hypot(p[0], p[2] - startCentre) >= R0) continue;
    const Vec3 q(std::abs(p[0] + jitter(rng)), p[1], p[2] + jitter(rng));
    if (std::hypot(q[0], q[2]) < Rt + 0.5 * dx) continue;  // keep the first layer off the wall
    s.fluid().add(q, Vec3::Zero(), latticeParticleMass(kRestDensity, dx, 3), 0, id++);
  }
  r.fluidParticles = s.fluid().ownedCount();

  int samples = 0;
  Real nextSample = 0.75 * endTime, area = 0, arcRadius = 0, arcCentre = 0, halfAngle = 0;
  const auto& f = s.fluid();
  const Real capillarySpeed = std::sqrt(kSigma / (kRestDensity * R0));
  while (s.time() < endTime) {
    s.step();
    if (s.time() >= 0.75 * endTime) r.maxSpeedLate = std::max(r.maxSpeedLate, maxSpeed(f) / capillarySpeed);
    if (s.time() < nextSample) continue;
    nextSample += endTime / 40;
    std::vector<Vec3> section;  // (x, z, 0) for the 2D circle fit
    for (const Index i : interfaceParticles(s.samePhaseInterfaceSums(), st.smoothingLengthRatio * dx)) {
      const Vec3& x = f.position[i];
      if (std::hypot(x[0], x[2]) - Rt <= cutoff) continue;
      section.emplace_back(x[0], x[2], 0);
      section.emplace_back(-x[0], x[2], 0);
    }
    Real sectionArea = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) sectionArea += 2 * f.mass[i] / kRestDensity / period;
    const SphereFit arc = fitSphere(section, 2);
    const auto meet = ridge_on_tube::contactAngleWithTube(arc.centre, arc.radius, Rt);
    r.angleDeg += meet.contactAngle / kDegree;
    halfAngle += meet.contactHalfAngle;
    area += sectionArea;
    arcRadius += arc.radius;
    arcCentre += arc.centre[1];
    ++samples;
  }
  r.angleDeg /= samples;
  r.guardBounces = s.wallReflections();
  const auto reference = ridge_on_tube::equilibriumRidge(Rt, thetaDeg * kDegree, area / samples);
  r.arcRadius = arcRadius / samples / reference.arcRadius;
  r.arcCentre = arcCentre / samples / reference.centreHeight;
  r.contactHalfAngleDeg = halfAngle / samples / kDegree;
  r.referenceHalfAngleDeg = reference.contactHalfAngle / kDegree;
  return r;
}

inline void checkRidge(Real thetaDeg, Real radiusOverDx, Real endTime, Real tolerance, const Supports& supports = {}) {
  const auto r = runRidgeOnTube(thetaDeg, radiusOverDx, endTime, supports);
  std::cout << "ridge on a tube, theta0 = " << thetaDeg << " deg, R0/dx = " << radiusOverDx << ", H_pf/dx = "
            << supports.cutoffOverDx << " (" << r.wallParticles
            << " wall, " << r.fluidParticles << " fluid particles): " << r.angleDeg << " deg; contact at "
            << r.contactHalfAngleDeg << " deg from the top (reference " << r.referenceHalfAngleDeg
            << "); arc radius / reference " << r.arcRadius << ", arc centre height / reference " << r.arcCentre
            << ", max |u| late / sqrt(sigma/(rho R0)) " << r.maxSpeedLate << ", " << r.guardBounces
            << " bounces off the guard\n";
  EXPECT_NEAR(r.angleDeg, thetaDeg, tolerance);
}

}  // namespace part_wettability
