// The adaptive time step takes the smallest limit and says which one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sph/pairwise_force.hpp"
#include "sph/solver.hpp"
#include "sph/time_step.hpp"

using namespace sph;

TEST(TimeStep, SmallestLimitWins) {
  const TimeStepCoefficients c;
  TimeStepInputs in{0.013, 30.0, 2.0, 1e-6, 10.0, std::numeric_limits<double>::infinity()};
  auto choice = chooseTimeStep(in, c);
  EXPECT_EQ(choice.limitedBy, TimeStepLimit::Acoustic);
  EXPECT_DOUBLE_EQ(choice.dt, 0.25 * 0.013 / 32.0);

  in.maxKinematicViscosity = 1.0;  // very viscous
  choice = chooseTimeStep(in, c);
  EXPECT_EQ(choice.limitedBy, TimeStepLimit::Viscous);
  EXPECT_DOUBLE_EQ(choice.dt, 0.125 * 0.013 * 0.013 / 1.0);

  in.maxKinematicViscosity = 0;
  in.maxAcceleration = 1e8;  // violent forces
  choice = chooseTimeStep(in, c);
  EXPECT_EQ(choice.limitedBy, TimeStepLimit::Force);
  EXPECT_DOUBLE_EQ(choice.dt, 0.25 * std::sqrt(0.013 / 1e8));

  in.maxTimeStep = 1e-9;
  EXPECT_EQ(chooseTimeStep(in, c).limitedBy, TimeStepLimit::Maximum);
}

TEST(TimeStep, CapillaryLimitUsesTheMeanDensity) {
  // Brackbill et al. (1992): Δt ≤ C √(ρ̄ h³ / (2π σ)); with air ρ̄ = (ρ_l + ρ_g)/2.
  const TimeStepCoefficients c;
  const double h = 1.4e-4, sigma = 0.0728, rhoBar = 0.5 * (1000 + 1.2);
  TimeStepInputs in{h, 1.0, 0.0, 0.0, 0.0, std::numeric_limits<double>::infinity(), sigma, rhoBar};
  const auto choice = chooseTimeStep(in, c);
  EXPECT_EQ(choice.limitedBy, TimeStepLimit::Capillary);
  EXPECT_DOUBLE_EQ(choice.dt, 0.25 * std::sqrt(rhoBar * h * h * h / (2 * 3.14159265358979323846 * sigma)));
  EXPECT_EQ(toString(choice.limitedBy), "capillary");
  in.surfaceTension = 0;  // no surface tension: no capillary limit
  EXPECT_NE(chooseTimeStep(in, c).limitedBy, TimeStepLimit::Capillary);
}

// The force limit counts the PF-SPH pair accelerations a_i = F_i / m_i (seed eq. 7), not
// only the SPH forces. Two particles at rest, 0.2 H_pf apart, with continuity density (no pressure at
// the start) and no gravity: their only acceleration is the pair force, and it sets Δt.
TEST(TimeStep, ForceLimitCountsThePairwiseAcceleration) {
  const Real dx = 1e-4, cutoff = 4 * dx, r = 0.2 * cutoff, strength = 1e-6, mass = 1e-9;
  SolverSettings settings;
  settings.dimension = 3;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  settings.densityUpdate = DensityUpdate::Continuity;
  Material water;
  water.soundSpeed = 1e-3;  // the acoustic limit out of the way
  Domain domain;
  domain.upper = Vec3::Constant(20 * dx);
  const auto pairOfParticles = [&](bool withPairForce) {
    SolverSettings s = settings;
    if (withPairForce) {
      s.pairwise = PairwiseForceTable(cutoff, 1, 0);
      s.pairwise.setFluidFluid(0, 0, strength);
    }
    auto solver = std::make_unique<Solver>(s, MaterialTable({water}), domain);
    solver->fluid().add(Vec3::Constant(10 * dx), Vec3::Zero(), mass, 0, 0);
    solver->fluid().add(Vec3::Constant(10 * dx) + Vec3(r, 0, 0), Vec3::Zero(), mass, 0, 1);
    solver->evaluate();
    return solver;
  };
  const auto with = pairOfParticles(true);
  const Real acceleration = strength * std::cos(1.5 * 3.14159265358979323846 * r / cutoff) / mass;
  EXPECT_NEAR(with->fluid().acceleration[0].norm(), acceleration, 1e-9 * acceleration);
  const auto choice = with->chooseTimeStep();
  EXPECT_EQ(choice.limitedBy, TimeStepLimit::Force);
  const Real h = settings.smoothingLengthRatio * dx;
  EXPECT_NEAR(choice.dt, TimeStepCoefficients{}.force * std::sqrt(h / acceleration), 1e-9 * choice.dt);
  // Without the pair force nothing accelerates them, and the force limit does not bind.
  EXPECT_NE(pairOfParticles(false)->chooseTimeStep().limitedBy, TimeStepLimit::Force);
}

// The viscous limit holds for any viscosity, surface tension on: a free drop (R = 5 dx, summation
// density, whose surface layer reads 20–40 % below ρ0) steps stably from water's viscosity to 1e6 Pa s.
// With ν taken at ρ0 instead of each particle's own density the surface diffused past the integrator's
// limit (λΔt ≤ 1 for the largest eigenvalue of the viscous term) and blew up within 300 steps at
// 10 Pa s and above.
TEST(TimeStep, ViscousLimitHoldsFromWaterToAMillionPascalSecondsWithSurfaceTension) {
  const Real dx = 1e-4, cutoff = 4 * dx, sigma = 0.0728, radius = 5 * dx;
  for (const Real mu : {1e-3, 1.0, 10.0, 1e3, 1e6}) {
    SolverSettings settings;
    settings.dimension = 3;
    settings.particleSpacing = dx;
    settings.gravity = Vec3::Zero();
    const Real n = 1 / (dx * dx * dx);
    settings.pairwise = PairwiseForceTable(cutoff, 1, 0);
    settings.pairwise.setFluidFluid(0, 0, sigma / (pairwiseForceLambda(3, cutoff) * n * n));
    settings.pairwise.setSurfaceTension(sigma);
    Material water;
    water.dynamicViscosity = mu;
    water.soundSpeed = 15;
    Domain domain;
    domain.lower = Vec3::Constant(-20 * dx);
    domain.upper = Vec3::Constant(20 * dx);
    Solver solver(settings, MaterialTable({water}), domain);
    GlobalId id = 0;
    for (int i = -6; i <= 6; ++i)
      for (int j = -6; j <= 6; ++j)
        for (int k = -6; k <= 6; ++k) {
          const Vec3 x = dx * Vec3(i, j, k);
          if (x.norm() < radius) solver.fluid().add(x, Vec3::Zero(), 1000 * dx * dx * dx, 0, id++);
        }
    Real fastest = 0;
    for (int step = 0; step < 400; ++step) {
      ASSERT_NO_THROW(solver.step()) << "mu = " << mu << " Pa s, step " << step;
      for (Index i = 0; i < solver.fluid().ownedCount(); ++i) fastest = std::max(fastest, solver.fluid().velocity[i].norm());
    }
    // A drop at rest stays near rest: its spurious currents are a small fraction of the sound speed.
    EXPECT_LT(fastest, 0.1 * water.soundSpeed) << "mu = " << mu << " Pa s";
  }
}
