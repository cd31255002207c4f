// Is the particle packing a liquid? A periodic 2D box (or 3D slab) of bulk liquid (no surface) driven by the
// Kolmogorov body force f(y) = f0 sin(ky) x̂, k = 2π/L. A Newtonian liquid settles to
//   u_x(y) = u0 sin(ky),  u0 = f0 / (ν k²),
// whatever f0; a packing with a yield stress does not move until the stress amplitude
// τ0 = ρ f0 / k passes its yield. The box is the drop interior of the scene defaults: the same kernel,
// pair forces (their sum vanishes on average in a bulk without surface) and the bulk pressure that a
// surface's cohesion holds it at, given here as the Tait background pressure p_b; each part can be
// switched off to tell which one makes the packing solid. τ0 is given in units of σ/R of a drop, the
// capillary stress that drives a drop's shape.
#pragma once
#include <cmath>
#include <numbers>
#include <random>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/pair_force_law.hpp"

namespace shear_creep {

using namespace sph;

struct CreepOptions {
  Real boxOverDx = 32;          //!< L / dx
  Real dropRadiusOverDx = 16;   //!< R/dx of the drop whose σ/R is the stress unit
  Real stress = 0.1;            //!< τ0 / (σ/R)
  Real viscosity = 0.03;        //!< μ [Pa s]
  Real cutoffOverDx = 4;        //!< H_pf / dx
  bool pairForces = true;       //!< the liquid–liquid pair forces of the model
  //! The pair force's profile; the quartic's zero at repulsiveCore × H_pf.
  PairForceProfile profile = PairForceProfile::Cosine;
  Real repulsiveCore = 1.0 / 3;
  Real bulkPressure = -1;       //!< p_b [Pa]; < 0: the pair law's cohesion pressure −s n² virial
  Real smoothingOverDx = 1.4;
  Real soundSpeed = -1;         //!< c0 [m/s]; < 0: the scene rule 10 √(7.06 σ/(ρ H_pf))
  Real viscousTimes = 4;        //!< run length in 1/(ν k²)
  Real jitter = 0.1;            //!< random start offsets / dx
  int dimension = 2;            //!< 3: a periodic slab L × L × depthOverDx dx
  Real depthOverDx = 14;  //!< at least three interaction radii at H_pf = 4 dx
};

struct CreepResult {
  Real response = 0;  //!< the measured u0 over the Newtonian one, mean over the last quarter
  Real newtonian = 0; //!< f0 / (ν k²) [m/s]
  Real noise = 0;     //!< rms of u − u0 sin(ky) over the last quarter, / u0 of the Newtonian
};

inline CreepResult runShearCreep(const CreepOptions& o) {
  const Real rho = 1000, sigma = 0.0728, R = 1e-3, dx = R / o.dropRadiusOverDx, L = o.boxOverDx * dx;
  const Real k = 2 * std::numbers::pi / L, nu = o.viscosity / rho;
  const Real cutoff = o.cutoffOverDx * dx;
  const PairForceLaw law(o.profile, cutoff, o.repulsiveCore);
  const int dim = o.dimension;
  const Real n = 1 / std::pow(dx, dim);
  const Real strength = sigma / (law.lambda(dim) * n * n);
  const Real cohesion = -strength * n * n * law.virial(dim);
  SolverSettings st;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.smoothingLengthRatio = o.smoothingOverDx;
  st.gravity = Vec3::Zero();
  if (o.pairForces) {
    // The continuum strength s = σ / (λ n²) (seed eq. 10): a calibration factor would only scale the
    // stress unit by a few per cent.
    st.pairwise = PairwiseForceTable(law, 1, 0);
    st.pairwise.setFluidFluid(0, 0, strength);
    st.pairwise.setSurfaceTension(sigma);
  }
  Material water;
  water.referenceDensity = rho;
  water.dynamicViscosity = o.viscosity;
  water.soundSpeed = o.soundSpeed > 0 ? o.soundSpeed : 10 * std::sqrt(cohesion / rho);
  water.backgroundPressure = o.bulkPressure >= 0 ? o.bulkPressure : cohesion;
  Domain domain;
  domain.lower = Vec3::Zero();
  const Real depth = dim == 3 ? o.depthOverDx * dx : 0;
  domain.upper = Vec3(L, L, depth);
  domain.periodic = {true, true, dim == 3};
  Solver s(st, MaterialTable({water}), domain);
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> jitter(-o.jitter * dx, o.jitter * dx);
  GlobalId id = 0;
  for (auto p : latticePoints(Vec3::Zero(), Vec3(L, L, depth), dx, dim)) {
    p += Vec3(jitter(rng), jitter(rng), dim == 3 ? jitter(rng) : 0);
    s.fluid().add(domain.wrap(p), Vec3::Zero(), latticeParticleMass(rho, dx, dim), 0, id++);
  }
  const Real tau0 = o.stress * sigma / R, f0 = tau0 * k / rho;
  CreepResult out;
  out.newtonian = f0 / (nu * k * k);
  const Real end = o.viscousTimes / (nu * k * k);
  Real sumResponse = 0, sumNoise = 0;
  long long samples = 0;
  while (s.time() < end) {
    const Real dt = s.step();
    auto& f = s.fluid();
    // The forcing, split from the step: u_x += f(y) dt.
    for (Index i = 0; i < f.ownedCount(); ++i) f.velocity[i].x() += f0 * std::sin(k * f.position[i].y()) * dt;
    if (s.time() < 0.75 * end) continue;
    Real projection = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) projection += f.velocity[i].x() * std::sin(k * f.position[i].y());
    const Real u0 = 2 * projection / static_cast<Real>(f.ownedCount());
    Real residual = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      const Vec3 wave(u0 * std::sin(k * f.position[i].y()), 0, 0);
      residual += (f.velocity[i] - wave).squaredNorm();
    }
    sumResponse += u0 / out.newtonian;
    sumNoise += std::sqrt(residual / static_cast<Real>(f.ownedCount())) / out.newtonian;
    ++samples;
  }
  out.response = sumResponse / static_cast<Real>(samples);
  out.noise = sumNoise / static_cast<Real>(samples);
  return out;
}

}  // namespace shear_creep
