// Flat liquid slab (issue #3, validation 3): σ from the pressure tensor. Label `validation`.
//
// A water slab 16 dx thick, periodic over 16 × 16 dx, free surfaces (no air), PF-SPH with the
// continuum λ (no calibration: this run is the calibration measurement), H_pf = 3.5 dx, Wendland C2 at
// h = 1.4 dx. Lattice start jittered by 0.1 dx so that the slab is a disordered liquid, not a crystal;
// μ raised to 0.02 Pa s and velocities damped (τ = 0.2 ms) to t = 4 ms, then free to 8 ms. σ is the
// Kirkwood–Buff integral of seed eq. (9) over the box, [W_zz − (W_xx + W_yy)/2] / (2A), with every
// pair force (SPH pressure and pairwise) and the kinetic term, averaged over the free half.
// Tolerance: within 3 % of the input σ (issue #3).
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"

using namespace sph;

TEST(FlatSlab, PressureTensorGivesTheInputSurfaceTension) {
  const Real dx = 1e-4, sigma = 0.0728, cutoff = 3.5 * dx, endTime = 0.008;
  const int across = 16, thick = 16;
  SolverSettings st;
  st.dimension = 3;
  st.particleSpacing = dx;
  st.gravity = Vec3::Zero();
  st.damping = {0, 0.5 * endTime, 2e-4};
  const Real n = 1 / (dx * dx * dx);
  st.pairwise = PairwiseForceTable(cutoff, 1, 0);
  st.pairwise.setFluidFluid(0, 0, sigma / (pairwiseForceLambda(3, cutoff) * n * n));
  st.pairwise.setSurfaceTension(sigma);
  Material water;
  water.soundSpeed = 20;
  water.dynamicViscosity = 0.02;
  Domain domain;
  domain.upper = Vec3(across * dx, across * dx, 1.0);
  domain.periodic = {true, true, false};
  Solver s(st, MaterialTable({water}), domain);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> jitter(-0.1 * dx, 0.1 * dx);
  GlobalId id = 0;
  for (auto p : latticePoints(Vec3::Zero(), Vec3(across * dx, across * dx, thick * dx), dx, 3)) {
    p += Vec3(jitter(rng), jitter(rng), jitter(rng));
    s.fluid().add(domain.wrap(p), Vec3::Zero(), latticeParticleMass(1000, dx, 3), 0, id++);
  }
  const Real area = across * dx * across * dx;
  Real sum = 0, lattice = 0;
  int samples = 0;
  Real next = 0.5 * endTime;
  lattice = slabSurfaceTension(s.pairVirial(), 2, area) / sigma;
  while (s.time() < endTime) {
    s.step();
    if (s.time() < next) continue;
    next += endTime / 40;
    sum += slabSurfaceTension(s.pairVirial(), 2, area) / sigma;
    ++samples;
  }
  const Real ratio = sum / samples;
  std::cout << "flat slab (" << s.fluid().size() << " particles, " << s.stepCount()
            << " steps): sigma_eff / sigma = " << ratio << " (disordered, free half, uncalibrated lambda); "
            << lattice << " on the initial jittered lattice\n";
  RecordProperty("sigma_ratio", std::to_string(ratio));
  EXPECT_NEAR(ratio, 1.0, 0.03);
}
