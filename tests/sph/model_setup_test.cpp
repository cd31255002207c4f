// The model set-up's rules (sph/model_setup.hpp), each against the number it must give.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/model_setup.hpp"

using namespace sph;

namespace {

ModelInputs waterDrop(Real sigma) {
  ModelInputs in;
  in.spacing = 1e-4;
  in.liquid = {"water", 998.2, 1.002e-3, sigma, 0, std::nullopt};
  in.speeds = {{0.5, "the impact speed"}};
  in.dropletRadius = 1e-3;
  in.contactAngles = {60 * std::numbers::pi / 180};
  return in;
}

TEST(ModelSetup, WithoutSurfaceTensionContinuityDensityAndTenTimesTheFastestSpeed) {
  const ModelSetup m = setUpModel(waterDrop(0));
  EXPECT_EQ(m.settings.densityUpdate, DensityUpdate::Continuity);
  EXPECT_DOUBLE_EQ(m.materials.at(0).soundSpeed, 5.0);
  EXPECT_EQ(m.soundSpeedReason, "10 x the impact speed");
  EXPECT_FALSE(m.settings.pairwise.enabled());
  EXPECT_TRUE(m.warnings.empty());
}

TEST(ModelSetup, WithSurfaceTensionSummationAndTheCohesionSetsTheSoundSpeed) {
  const ModelSetup m = setUpModel(waterDrop(0.0728));
  EXPECT_EQ(m.settings.densityUpdate, DensityUpdate::Summation);
  EXPECT_TRUE(m.settings.pairwise.enabled());
  // The cosine's bulk pressure, about 7.06 σ/H_pf (H_pf = 4 dx), beats the impact (0.5 m/s) and the
  // capillary speed √(2σ/(ρR)) = 0.38 m/s.
  EXPECT_NEAR(m.cohesionPressure / (0.0728 / 4e-4), 7.06, 0.05);
  EXPECT_NEAR(m.materials[0].soundSpeed, 10 * std::sqrt(m.cohesionPressure / 998.2), 1e-12);
  EXPECT_NEAR(m.fastestSpeed, std::sqrt(m.cohesionPressure / 998.2), 1e-12);
  EXPECT_EQ(m.soundSpeedReason, "10 x the speed of the cohesion's bulk pressure sqrt(p_cohesion/rho)");
}

TEST(ModelSetup, AGivenSoundSpeedTooLowForTheCohesionIsWarnedOf) {
  ModelInputs in = waterDrop(0.0728);
  in.liquid.soundSpeed = 2.0;  // ρ c0²/7 = 570 Pa against a cohesion of about 1,300 Pa
  const ModelSetup m = setUpModel(in);
  EXPECT_DOUBLE_EQ(m.materials[0].soundSpeed, 2.0);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_EQ(m.warnings[0].about, "sound_speed");
  EXPECT_NE(m.warnings[0].message.find("is low for this surface tension"), std::string::npos) << m.warnings[0].message;
}

TEST(ModelSetup, TheGasGetsTheLiquidsTaitStiffnessAndSummationDensity) {
  ModelInputs in = waterDrop(0.0728);
  in.gas = GasInputs{"air", 1.204, 1.81e-5};
  const ModelSetup m = setUpModel(in);
  ASSERT_EQ(m.materials.size(), 2u);
  const Material &water = m.materials[0], &air = m.materials[1];
  EXPECT_NEAR(air.referenceDensity * air.soundSpeed * air.soundSpeed / air.taitExponent,
              water.referenceDensity * water.soundSpeed * water.soundSpeed / water.taitExponent,
              1e-9 * water.referenceDensity * water.soundSpeed * water.soundSpeed);
  EXPECT_DOUBLE_EQ(air.taitExponent, 1.4);
  EXPECT_FALSE(water.bordersVacuum);
  EXPECT_EQ(m.settings.densityUpdate, DensityUpdate::Summation);
}

TEST(ModelSetup, AnUncalibratedKernelRatioIsWarnedOf) {
  ModelInputs in = waterDrop(0.0728);
  in.smoothingLengthRatio = 2.0;
  const ModelSetup m = setUpModel(in);
  bool warned = false;
  for (const auto& w : m.warnings) warned |= w.about == "surface_tension" && w.message.find("not calibrated") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(ModelSetup, TheTimeStepFactorScalesEveryLimit) {
  ModelInputs in = waterDrop(0);
  const ModelSetup base = setUpModel(in);
  in.timeStepFactor = 0.5;
  const ModelSetup half = setUpModel(in);
  EXPECT_DOUBLE_EQ(half.settings.timeStep.acoustic, 0.5 * base.settings.timeStep.acoustic);
  EXPECT_DOUBLE_EQ(half.settings.timeStep.viscous, 0.5 * base.settings.timeStep.viscous);
  EXPECT_DOUBLE_EQ(half.settings.timeStep.force, 0.5 * base.settings.timeStep.force);
  EXPECT_DOUBLE_EQ(half.settings.timeStep.capillary, 0.5 * base.settings.timeStep.capillary);
}

}  // namespace
