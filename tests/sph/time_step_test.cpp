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
