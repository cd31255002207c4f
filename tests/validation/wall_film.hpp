// A flat liquid film on a wall: the contact angle's flat-interface limit, by the pressure
// tensor. The film is periodic along the wall, with the free surface above it and no gas, so that
// no contact line and no curvature enter: what it measures is the wall model's Young balance.
//
// Why the fluid–fluid stress: in static equilibrium the wall's force on a liquid particle has no
// lateral mean, so the tension a liquid carries along the wall, per unit length of a cut through the
// film, is the fluid–fluid stress alone. For a cut through a sessile drop's middle that balance is
// Young's: the liquid's tension below the free surface, τ_wall, is −σ cos θ. The film thus gives
//   cos θ_flat = −τ_wall / σ_top,
// with τ_wall the fluid–fluid tension excess of the particles below mid-height and σ_top that of the
// particles above it (its free surface), each −W_tt / A from the per-particle virial (Irving–Kirkwood,
// seed eq. 9), W_tt the mean tangential diagonal. In the continuum of PF-SPH (seed eqs. 10–11) the
// fluid–fluid pair force gives σ at either face and the wall's pull, whose first moment about the
// wall plane is the work of adhesion σ(1 + cos θ0), takes that off at the wall: τ_wall = −σ cos θ0.
//
// Set-up as the sessile drops (sessile_drop.hpp): Wendland C2 at h = 1.4 dx, summation density,
// c0 = 15 m/s, μ = 0.03 Pa s, s from σ and θ0 by wettingTable with the continuum λ, the wall pressure
// with the pairwise force as a body force, a wall of ceil(max(H_pf, 2h)/dx) + 1 layers whose plane
// is the first layer + dx/2. Velocities are damped over the first half and the tensor sampled over
// the second.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"
#include "langevin_anneal.hpp"
#include "wall/primitives.hpp"

namespace wall_film {

using namespace sph;

struct FilmOptions {
  int dimension = 3;
  Real targetDeg = 90;
  Real cutoffOverDx = 8;
  Real smoothingOverDx = 1.4;
  Real endTime = 0.008;      //!< [s]
  int thicknessOverDx = 0;   //!< 0: three cutoffs, at least 16 dx
  unsigned seed = 3;         //!< the start lattice's jitter
  Real jitter = 0.1;         //!< its half-width / dx
  //! Langevin anneal (langevin_anneal.hpp): thermal speed [m/s] at the start, cooled to 0 at 0.35 of
  //! the run, so that the layers at the wall can change how many particles they hold (a packing
  //! started on the wall's lattice keeps its count per layer). 0 runs without it.
  Real annealSpeed = 0;
  bool pairForceInWallPressure = SolverSettings{}.pairForceInWallPressure;
};

struct FilmSample {
  Real time = 0;
  Real topTension = 0;   //!< σ_top / σ
  Real wallTension = 0;  //!< τ_wall / σ
  Real flatCosine = 0;   //!< −τ_wall / σ_top
};

struct FilmResult {
  Real topTension = 0, wallTension = 0;  //!< means over the samples (FilmSample)
  Real flatCosine = 0;                   //!< −(mean τ_wall) / (mean σ_top)
  //! τ_wall's pairwise and pressure-force parts / σ (the kinetic Σ m u u, about zero at rest, is
  //! counted with the pressure)
  Real wallTensionPairwise = 0, wallTensionPressure = 0;
  //! First moments of the wall's force on the fluid about the wall plane, Σ z_i F_i,up / (A σ): its
  //! pairwise pull (continuum: −(1 + cos θ0)) and its pressure push.
  Real pairwiseMoment = 0, pressureMoment = 0;
  Real adhesionEnergy = 0;   //!< −E_fluid–wall / (A σ) of the pair potential (continuum: 1 + cos θ0)
  Real bulkTangential = 0;   //!< the tangential mechanical stress of the middle band / (σ / H_pf): 0 in a relaxed film
  Real firstLayerHeight = 0; //!< mean height of the particles below 1 dx above the wall plane / dx
  Real cosineSpread = 0;     //!< max − min of the sampled flatCosine
  Real targetCosine = 0;
  int particles = 0;
  long long steps = 0;
  long long guardBounces = 0;
  std::vector<FilmSample> samples;
};

inline FilmResult runWallFilm(const FilmOptions& o) {
  if (!(o.endTime > 0)) throw std::invalid_argument("wall film: the end time must be positive");
  const int dim = o.dimension, up = dim - 1;
  const Real dx = 1e-4, sigma = 0.0728, cutoff = o.cutoffOverDx * dx, h = o.smoothingOverDx * dx;
  const Real theta = o.targetDeg * std::numbers::pi / 180;
  // Three interaction radii along each periodic side (the neighbour search's minimum); 2D: 64 dx, as
  // the 2D slab (a narrower one reads ±5 % from sample to sample).
  const int across = dim == 3 ? std::max(16, static_cast<int>(std::ceil(3.3 * o.cutoffOverDx))) : 64;
  const int thick = o.thicknessOverDx > 0 ? o.thicknessOverDx : std::max(16, static_cast<int>(std::ceil(3 * o.cutoffOverDx)));
  const int layers = static_cast<int>(std::ceil(std::max(cutoff, 2 * h) / dx)) + 1;
  SolverSettings st;
  st.dimension = dim;
  st.particleSpacing = dx;
  st.smoothingLengthRatio = o.smoothingOverDx;
  st.gravity = Vec3::Zero();
  st.damping = {0, 0.5 * o.endTime, 2e-4};
  Material water;
  water.soundSpeed = 15;
  water.dynamicViscosity = 0.03;
  WettingInputs in;
  in.dimension = dim;
  in.cutoff = cutoff;
  in.surfaceTension = sigma;
  in.liquidNumberDensity = 1 / std::pow(dx, dim);
  in.contactAngles = {theta};
  in.wallNumberDensity = {in.liquidNumberDensity};
  in.lambda = pairwiseForceLambda(dim, cutoff);
  st.pairwise = wettingTable(in);
  st.pairForceInWallPressure = o.pairForceInWallPressure;
  Domain domain;
  domain.lower[up] = -(layers + 1) * dx;
  domain.upper = Vec3::Constant(across * dx);
  domain.upper[up] = (thick + 8 * o.cutoffOverDx) * dx;
  if (dim == 2) domain.lower[2] = domain.upper[2] = 0;
  for (int k = 0; k < dim; ++k) domain.periodic[k] = k != up;
  Solver s(st, MaterialTable({water}), domain);

  wall::ParticleWall plate("plate");
  Vec3 plateLower = Vec3::Zero(), plateUpper = Vec3::Constant(across * dx), normal = Vec3::Zero();
  plateLower[up] = -layers * dx;
  plateUpper[up] = 0;
  normal[up] = 1;
  if (dim == 2) plateLower[2] = plateUpper[2] = 0;
  wall::addSlab(plate, plateLower, plateUpper, normal, dx, dim, 0);
  s.addWall(plate);

  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<Real> jitter(-o.jitter * dx, o.jitter * dx);
  Vec3 fillUpper = Vec3::Constant(across * dx);
  fillUpper[up] = thick * dx;
  if (dim == 2) fillUpper[2] = 0;
  GlobalId id = 0;
  for (auto p : latticePoints(Vec3::Zero(), fillUpper, dx, dim)) {
    for (int a = 0; a < dim; ++a) p[a] += jitter(rng);
    p[up] = std::max(Real(0.3) * dx, p[up]);
    s.fluid().add(domain.wrap(p), Vec3::Zero(), latticeParticleMass(1000, dx, dim), 0, id++);
  }

  FilmResult r;
  r.targetCosine = std::cos(theta);
  r.particles = static_cast<int>(s.fluid().ownedCount());
  const Real area = std::pow(across * dx, dim - 1);
  const Real middle = 0.5 * thick * dx;
  Real lowest = 1e9, highest = -1e9;
  int bandSamples = 0, firstSamples = 0;
  Real next = 0.5 * o.endTime;
  anneal::LangevinAnneal shake(o.annealSpeed, 0.35 * o.endTime);
  while (s.time() < o.endTime) {
    const Real dt = s.step();
    shake.apply(s.fluid(), dim, s.time(), dt);
    if (s.time() < next) continue;
    next += o.endTime / 40;
    const PairVirial v = s.pairVirial();
    const auto& f = s.fluid();
    auto tangential = [&](const Mat3& W) {
      Real t = 0;
      for (int k = 0; k < dim; ++k)
        if (k != up) t += W(k, k) / (dim - 1);
      return t;
    };
    Real topW = 0, wallPressureW = 0, wallPairwiseW = 0, bandW = 0, pairwiseMoment = 0, pressureMoment = 0, firstHeight = 0;
    int band = 0, first = 0;
    for (Index i = 0; i < f.ownedCount(); ++i) {
      const Real z = f.position[i][up];
      const Mat3 kinetic = f.mass[i] * f.velocity[i] * f.velocity[i].transpose();
      const Real pressureW = tangential(v.particlePressureVirial[i] + kinetic), pairwiseW = tangential(v.particlePairwiseVirial[i]);
      if (z > middle) {
        topW += pressureW + pairwiseW;
      } else {
        wallPressureW += pressureW;
        wallPairwiseW += pairwiseW;
      }
      if (std::abs(z - middle) < 2 * dx) {
        bandW += pressureW + pairwiseW;
        ++band;
      }
      pairwiseMoment += z * v.wallPairwiseForce[i][up];
      pressureMoment += z * v.wallPressureForce[i][up];
      if (z < dx) {
        firstHeight += z;
        ++first;
      }
    }
    FilmSample sample;
    sample.time = s.time();
    sample.topTension = -topW / (area * sigma);
    sample.wallTension = -(wallPressureW + wallPairwiseW) / (area * sigma);
    sample.flatCosine = -sample.wallTension / sample.topTension;
    r.samples.push_back(sample);
    r.topTension += sample.topTension;
    r.wallTension += sample.wallTension;
    r.wallTensionPressure += -wallPressureW / (area * sigma);
    r.wallTensionPairwise += -wallPairwiseW / (area * sigma);
    r.pairwiseMoment += pairwiseMoment / (area * sigma);
    r.pressureMoment += pressureMoment / (area * sigma);
    r.adhesionEnergy += -s.pairwiseEnergy().fluidWall / (area * sigma);
    // The band's mean stress per particle volume: its tangential pressure (0 when relaxed).
    if (band > 0) r.bulkTangential += bandW / (band * std::pow(dx, dim)) / (sigma / cutoff);
    if (first > 0) r.firstLayerHeight += firstHeight / first / dx;
    bandSamples += band > 0;
    firstSamples += first > 0;
    lowest = std::min(lowest, sample.flatCosine);
    highest = std::max(highest, sample.flatCosine);
  }
  const auto count = static_cast<Real>(r.samples.size());
  for (Real* m : {&r.topTension, &r.wallTension, &r.wallTensionPressure, &r.wallTensionPairwise, &r.pairwiseMoment, &r.pressureMoment,
                  &r.adhesionEnergy})
    *m /= count;
  r.flatCosine = -r.wallTension / r.topTension;
  if (bandSamples > 0) r.bulkTangential /= bandSamples;
  if (firstSamples > 0) r.firstLayerHeight /= firstSamples;
  r.cosineSpread = highest - lowest;
  r.steps = s.stepCount();
  r.guardBounces = s.wallReflections();
  return r;
}

}  // namespace wall_film
