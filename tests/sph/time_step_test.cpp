// The adaptive time step takes the smallest limit and says which one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  // Brackbill et al. (1992): Δt ≤ C √(ρ̄ h³ / (2π σ)); with air ρ̄ = (ρ_l + ρ_g)/2 (refs/physics.md §0).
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
