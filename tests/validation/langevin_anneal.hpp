// A settling anneal for the static PF-SPH drops (docs/ARCHITECTURE.md, "Hysteresis and the
// yield of the particle packing"). Without thermal motion a PF-SPH liquid is a particle packing with a
// yield stress, so a drop stops wherever that yield balances the capillary stress: its angle depends
// on where it started. A Langevin thermostat (friction time τ_L, random kicks of thermal speed v_T)
// shakes the packing loose, like the vibration that experimenters use to reach a reproducible
// equilibrium angle on a hysteretic surface (Della Volpe et al., Colloids Surf. A 206, 2002), and is
// cooled linearly to zero by the end of the anneal; the drop then settles without it before anything
// is measured. Measured: it narrows the window between advancing and receding starts
// but leaves the drop where the packing freezes, not at equilibrium, so the validation does not use
// it; a research switch of sessile_scan and the elliptic probe.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>

#include "sph/particles.hpp"

namespace anneal {

class LangevinAnneal {
 public:
  //! v_T starts at startSpeed [m/s] (0: no anneal) and falls linearly to 0 at endTime [s];
  //! frictionTime is τ_L [s].
  LangevinAnneal(sph::Real startSpeed, sph::Real endTime, sph::Real frictionTime = 5e-4)
      : startSpeed_(startSpeed), endTime_(endTime), frictionTime_(frictionTime) {}

  //! After a step of length dt ending at time t: u ← (1 − dt/τ_L) u + v_T √(2 dt/τ_L) ξ per component
  //! (ξ standard normal), the Euler form of the Ornstein–Uhlenbeck process with variance v_T².
  void apply(sph::FluidParticles& fluid, int dimension, sph::Real t, sph::Real dt) {
    const sph::Real thermal = startSpeed_ * std::max(sph::Real(0), 1 - t / endTime_);
    if (thermal <= 0) return;
    const sph::Real keep = 1 - dt / frictionTime_, kick = thermal * std::sqrt(2 * dt / frictionTime_);
    for (sph::Index i = 0; i < fluid.ownedCount(); ++i)
      for (int k = 0; k < dimension; ++k) fluid.velocity[i][k] = keep * fluid.velocity[i][k] + kick * normal_(rng_);
  }

 private:
  sph::Real startSpeed_, endTime_, frictionTime_;
  std::mt19937 rng_{3};
  std::normal_distribution<sph::Real> normal_{0, 1};
};

}  // namespace anneal
