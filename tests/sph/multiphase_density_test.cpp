// Water/air at density ratio 1000 (multiphase): per-phase reference density (seed eq. 4)
// keeps the interface densities right, and mass-weighted summation (eq. 3) fails there, which is the
// reason for eq. 4. A periodic 2D box, water in the middle third, air around, gravity off, no
// surface tension, every particle at rest on the lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"

using namespace sph;

namespace {

constexpr Real kDx = 1e-3;
constexpr int kCells = 24;

struct Layers {
  SolverSettings settings;
  MaterialTable materials;
  Domain domain;
  explicit Layers(DensitySummation summation) {
    settings.dimension = 2;
    settings.particleSpacing = kDx;
    settings.gravity = Vec3::Zero();
    settings.densitySummation = summation;
    Material water;
    water.soundSpeed = 20;
    water.bordersVacuum = false;
    Material air;
    air.name = "air";
    air.referenceDensity = 1.0;
    air.dynamicViscosity = 1.8e-5;
    air.taitExponent = 1.4;
    air.soundSpeed = equalStiffnessSoundSpeed(water, air.referenceDensity, air.taitExponent);
    air.bordersVacuum = false;
    materials = MaterialTable({water, air});
    domain.upper = Vec3(kCells * kDx, kCells * kDx, 0);
    domain.periodic = {true, true, false};
  }
  static bool isWater(const Vec3& p) { return p.y() > kCells * kDx / 3 && p.y() < 2 * kCells * kDx / 3; }
  void fill(Solver& s) const {
    GlobalId id = 0;
    for (const auto& p : latticePoints(domain.lower, domain.upper, kDx, 2)) {
      const int phase = isWater(p) ? 0 : 1;
      s.fluid().add(p, Vec3::Zero(), latticeParticleMass(materials[phase].referenceDensity, kDx, 2), phase, id++);
    }
  }
};

// Largest |ρ/ρrest − 1| over the air particles after one evaluation.
Real worstAirDensityError(DensitySummation summation) {
  Layers setup(summation);
  Solver s(setup.settings, setup.materials, setup.domain);
  setup.fill(s);
  s.evaluate();
  Real worst = 0;
  const auto& f = s.fluid();
  for (Index i = 0; i < f.ownedCount(); ++i)
    if (f.phase[i] == 1) worst = std::max(worst, std::abs(f.density[i] / s.restDensity()[1] - 1));
  return worst;
}

}  // namespace

TEST(MultiphaseDensity, PerPhaseReferenceKeepsAirNextToWaterAtItsDensity) {
  // Eq. 4 on the rest lattice: each neighbour counts with its own phase's volume, so air next to
  // water sums the same volumes as air in the bulk: exact to round-off.
  EXPECT_LT(worstAirDensityError(DensitySummation::PerPhaseReference), 1e-12);
}

TEST(MultiphaseDensity, MassWeightedSummationOverestimatesAirAtTheInterfaceByOrdersOfMagnitude) {
  // Eq. 3 counts the water's mass in the air particle's density: next to the interface the air
  // reads hundreds of times its reference density.
  const Real error = worstAirDensityError(DensitySummation::MassWeighted);
  std::cout << "eq. 3: worst air density error at ratio 1000 = " << error << " x rho_air\n";
  EXPECT_GT(error, 100);
}

TEST(MultiphaseDensity, MassWeightedSummationBlowsUpWhereTheReferenceDensityHolds) {
  // The same layers at rest, 200 steps. Eq. 4 stays at rest (a state of uniform pressure);
  // eq. 3 gives the interface air a pressure far above the water's and the run is stopped by the
  // stability guard (or at least flies apart at a large fraction of the water's sound speed).
  for (const auto summation : {DensitySummation::PerPhaseReference, DensitySummation::MassWeighted}) {
    Layers setup(summation);
    Solver s(setup.settings, setup.materials, setup.domain);
    setup.fill(s);
    bool stopped = false;
    try {
      for (int k = 0; k < 200; ++k) s.step();
    } catch (const UnstableRunError&) {
      stopped = true;
    }
    const Real speed = stopped ? std::numeric_limits<Real>::infinity() : maxSpeed(s.fluid());
    std::cout << (summation == DensitySummation::MassWeighted ? "eq. 3" : "eq. 4") << ": after "
              << s.stepCount() << " steps max |u| = " << speed << " m/s" << (stopped ? " (stopped by the guard)" : "")
              << "\n";
    if (summation == DensitySummation::PerPhaseReference) {
      EXPECT_FALSE(stopped);
      EXPECT_LT(speed, 1e-6);
    } else {
      EXPECT_TRUE(stopped || speed > 1.0);
    }
  }
}
