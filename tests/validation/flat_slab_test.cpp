// Flat liquid slab (issue #3, validation 3): σ from the pressure tensor. Label `validation`.
//
// A water slab 16 dx thick, periodic over 16 × 16 dx, PF-SPH with H_pf = 4 dx, Wendland C2 at
// h = 1.4 dx, c0 = 20 m/s, μ = 1e-3 Pa s, lattice start jittered by 0.1 dx (a disordered liquid, not a
// crystal), velocities damped (τ = 0.2 ms) to 4 ms, then free to 8 ms. σ is the Kirkwood–Buff integral
// of seed eq. (9) over the box, [W_zz − (W_xx + W_yy)/2] / (2A), with every pair force (SPH pressure and
// pairwise) and the kinetic term, averaged over the free half.
//   - Free surfaces (no gas): continuity density without diffusion (the free-surface set-up of
//     docs/ARCHITECTURE.md, "Surface tension").
//   - In gas: the slab between two gas layers 8 dx thick in a box periodic in z too; the gas has
//     water's density and EOS and no pairwise force (the project convention); summation density.
// The strengths use the measured λ_eff (sph/pairwise_calibration.hpp). Those factors came from runs
// with jitter seed 3; this test uses seed 5, so it checks that the calibration carries over to another
// disordered start. Tolerance: within 3 % of the input σ (issue #3). The uncalibrated figure, σ_eff/σ
// with the continuum λ, is the measured ratio times the factor (σ_eff is linear in s at this small
// compression) and is printed.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/pairwise_calibration.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"

using namespace sph;

namespace {

struct SlabResult {
  Real ratio = 0;        //!< σ_eff / σ with the calibrated λ, mean over the free half
  Real calibration = 0;  //!< λ_eff / λ used
  Real spread = 0;       //!< max − min of the sampled ratios
  int particles = 0;
  long long steps = 0;
};

SlabResult runSlab(LiquidSurroundings around, unsigned seed) {
  const bool gas = around == LiquidSurroundings::Gas;
  const Real dx = 1e-4, sigma = 0.0728, cutoff = 4 * dx, endTime = 0.008;
  const int across = 16, thick = 16, gasLayer = gas ? 8 : 0;
  SolverSettings st;
  st.dimension = 3;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  st.damping = {0, 0.5 * endTime, 2e-4};
  if (!gas) {
    st.densityUpdate = DensityUpdate::Continuity;
    st.densityDiffusion = 0;
  }
  const auto calibration = lambdaCalibration(3, st.kernel, st.smoothingLengthRatio, cutoff / dx, st.densityUpdate, around);
  EXPECT_TRUE(calibration.measured);
  const Real n = 1 / (dx * dx * dx);
  st.pairwise = PairwiseForceTable(cutoff, gas ? 2 : 1, 0);
  st.pairwise.setFluidFluid(0, 0, sigma / (calibration.factor * pairwiseForceLambda(3, cutoff) * n * n));
  st.pairwise.setSurfaceTension(sigma);
  Material water;
  water.soundSpeed = 20;
  water.dynamicViscosity = 1e-3;
  water.bordersVacuum = !gas;
  Material air = water;
  air.name = "gas at density ratio 1";
  air.bordersVacuum = false;
  Domain domain;
  const Real height = (thick + 2 * gasLayer) * dx;
  domain.upper = Vec3(across * dx, across * dx, gas ? height : 1.0);
  domain.periodic = {true, true, gas};
  Solver s(st, MaterialTable(gas ? std::vector<Material>{water, air} : std::vector<Material>{water}), domain);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  for (auto p : latticePoints(Vec3::Zero(), Vec3(across * dx, across * dx, height), dx, 3)) {
    const bool liquid = p.z() > gasLayer * dx && p.z() < (gasLayer + thick) * dx;
    p += Vec3(jitter(rng), jitter(rng), jitter(rng));
    s.fluid().add(domain.wrap(p), Vec3::Zero(), latticeParticleMass(1000, dx, 3), liquid ? 0 : 1, id++);
  }
  const Real area = across * dx * across * dx;
  SlabResult r;
  r.calibration = calibration.factor;
  r.particles = s.fluid().ownedCount();
  Real sum = 0, lowest = 1e9, highest = -1e9;
  int samples = 0;
  Real next = 0.5 * endTime;
  while (s.time() < endTime) {
    s.step();
    if (s.time() < next) continue;
    next += endTime / 40;
    const Real ratio = slabSurfaceTension(s.pairVirial(), 2, area) / sigma;
    sum += ratio;
    lowest = std::min(lowest, ratio);
    highest = std::max(highest, ratio);
    ++samples;
  }
  r.ratio = sum / samples;
  r.spread = highest - lowest;
  r.steps = s.stepCount();
  return r;
}

void report(const char* name, const SlabResult& r) {
  std::cout << "flat slab, " << name << " (" << r.particles << " particles, " << r.steps << " steps): sigma_eff/sigma = "
            << r.ratio << " with lambda_eff = " << r.calibration << " lambda (samples within " << r.spread
            << "); uncalibrated " << r.ratio * r.calibration << "\n";
}

}  // namespace

TEST(FlatSlab, FreeSurfacePressureTensorGivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Vacuum, 5);
  report("free surfaces, continuity density", r);
  RecordProperty("sigma_ratio", std::to_string(r.ratio));
  EXPECT_NEAR(r.ratio, 1.0, 0.03);
}

TEST(FlatSlab, InGasPressureTensorGivesTheInputSurfaceTension) {
  const auto r = runSlab(LiquidSurroundings::Gas, 5);
  report("in gas without pairwise force, summation density", r);
  RecordProperty("sigma_ratio", std::to_string(r.ratio));
  EXPECT_NEAR(r.ratio, 1.0, 0.03);
}
