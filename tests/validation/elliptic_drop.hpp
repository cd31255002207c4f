// A free 2D drop started as an ellipse (does a PF-SPH drop relax to its Laplace
// equilibrium, a circle?). Quarter by two mirror planes, no wall, summation density, σ = 0.0728 N/m,
// R0 = 1 mm, H_pf = 4 dx, Wendland C2 at h = 1.4 dx, the continuum λ, lattice start inside the
// ellipse of semi-axes R0 (1 + e) and R0 / (1 + e), jittered by 0.1 dx. The aspect ratio is
// √(Σx² / Σy²) of the particles (1 for a circle). A liquid relaxes to 1; a particle packing with a
// yield stress stops short of it (docs/ARCHITECTURE.md, "Hysteresis and the yield of the particle
// packing"). An optional Langevin anneal kicks the velocities during the first half.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/surface_tension.hpp"
#include "langevin_anneal.hpp"

namespace elliptic_drop {

using namespace sph;

struct EllipticDropOptions {
  Real elongation = 0.05;       //!< e: semi-axes R0 (1 + e), R0 / (1 + e)
  Real radiusOverDx = 16;
  Real endTime = 0.04;          //!< [s]
  Real viscosity = 0.03;        //!< [Pa s]
  Real soundSpeed = 15;         //!< c0 [m/s]
  Real cutoffOverDx = 4;        //!< H_pf / dx
  Real anneal = 0;              //!< Langevin thermal speed / √(σ/(ρR0)), falling to 0 at endTime / 2
  DensityUpdate density = DensityUpdate::Summation;  //!< continuity runs without diffusion
  Real smoothingLengthRatio = 1.4;  //!< h / dx
  bool quarter = true;          //!< two mirror planes; false: the whole drop (do the planes hold it?)
  int dimension = 2;            //!< 3: a spheroid, semi-axes R0 (1 + e), R0, R0 / (1 + e), in octant or whole
  //! The pair force's profile; the quartic's zero at repulsiveCore × H_pf.
  PairForceProfile profile = PairForceProfile::Cosine;
  Real repulsiveCore = 1.0 / 3;
  Real shifting = 0;  //!< A of the particle shifting (sph/particle_shifting.hpp); 0: off
  Real timeStepScale = 1;  //!< multiplies every time-step coefficient
  //! A model of sph::builtInSurfaceTensionModels (its own calibration) instead of the profile above.
  const char* model = nullptr;
};

struct AspectSample {
  Real time = 0, aspect = 0, maxSpeed = 0;  //!< [s], –, / √(σ/(ρR0))
};

//! Aspect ratio and max speed at 20 times over the run; the last is the result.
inline std::vector<AspectSample> runEllipticDrop(const EllipticDropOptions& o) {
  const Real R0 = 1e-3, dx = R0 / o.radiusOverDx, sigma = 0.0728, cutoff = o.cutoffOverDx * dx;
  SolverSettings st;
  const int dim = o.dimension, last = dim - 1;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.smoothingLengthRatio = o.smoothingLengthRatio;
  st.gravity = Vec3::Zero();
  st.densityUpdate = o.density;
  st.timeStep.acoustic *= o.timeStepScale;
  st.timeStep.viscous *= o.timeStepScale;
  st.timeStep.force *= o.timeStepScale;
  st.timeStep.capillary *= o.timeStepScale;
  st.shifting.enabled = o.shifting > 0;
  st.shifting.strength = o.shifting;
  if (o.density == DensityUpdate::Continuity) st.densityDiffusion = 0;
  Material water;
  water.soundSpeed = o.soundSpeed;
  water.dynamicViscosity = o.viscosity;
  const Real n = 1 / std::pow(dx, dim);
  if (o.model) {
    SurfaceTensionInputs in;
    in.dimension = dim;
    in.smoothingOverSpacing = o.smoothingLengthRatio;
    in.spacing = dx;
    in.cutoffOverSpacing = o.cutoffOverDx;
    in.density = o.density;
    in.surfaceTension = sigma;
    SurfaceTensionSetup tension = builtInSurfaceTensionModels().model(o.model).build(in);
    st.pairwise = std::move(tension.pairwise);
    st.surfaceForce = tension.surfaceForce;
  } else {
    const PairForceLaw law(o.profile, cutoff, o.repulsiveCore);
    st.pairwise = PairwiseForceTable(law, 1, 0);
    st.pairwise.setFluidFluid(0, 0, sigma / (law.lambda(dim) * n * n));
    st.pairwise.setSurfaceTension(sigma);
  }
  Domain domain;
  if (o.quarter)
    for (int k = 0; k < dim; ++k) domain.symmetryPlanes.push_back({k, 0.0, +1});
  Solver s(st, MaterialTable({water}), domain);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  const Real a = R0 * (1 + o.elongation), b = R0 / (1 + o.elongation);
  GlobalId id = 0;
  const Real reach = a + dx, depth = dim == 3 ? reach : 0;
  const Vec3 lower = o.quarter ? Vec3::Zero() : Vec3(-reach, -reach, -depth);
  for (auto p : latticePoints(lower, Vec3(reach, reach, depth), dx, dim)) {
    const Real middle = dim == 3 ? p.y() / R0 : 0;
    if ((p.x() / a) * (p.x() / a) + middle * middle + (p[last] / b) * (p[last] / b) >= 1) continue;
    for (int k = 0; k < dim; ++k) p[k] = o.quarter ? std::abs(p[k] + jitter(rng)) : p[k] + jitter(rng);
    s.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, dx, dim), 0, id++);
  }
  const Real capillarySpeed = std::sqrt(sigma / (1000 * R0));
  anneal::LangevinAnneal shake{o.anneal * capillarySpeed, 0.5 * o.endTime};
  std::vector<AspectSample> out;
  Real next = o.endTime / 20;
  while (s.time() < o.endTime) {
    const Real dt = s.step();
    auto& f = s.fluid();
    shake.apply(f, dim, s.time(), dt);
    if (s.time() < next) continue;
    next += o.endTime / 20;
    Vec3 mean = Vec3::Zero();
    if (!o.quarter) {
      for (Index i = 0; i < f.ownedCount(); ++i) mean += f.position[i];
      mean /= static_cast<Real>(f.ownedCount());
    }
    Real xx = 0, yy = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      const Vec3 d = f.position[i] - mean;
      xx += d.x() * d.x(), yy += d[last] * d[last];
    }
    out.push_back({s.time(), std::sqrt(xx / yy), maxSpeed(f) / capillarySpeed});
  }
  return out;
}

}  // namespace elliptic_drop
