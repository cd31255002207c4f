// The surface-tension seam (sph/surface_tension.hpp): models chosen by name, each building the
// strengths of seed eq. (10) and the contact-angle relation from σ and θ, with its own pair law and
// the calibration measured for it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sph/surface_tension.hpp"

using namespace sph;

namespace {

SurfaceTensionInputs freeSurfaceDrop() {
  SurfaceTensionInputs in;
  in.dimension = 3;
  in.spacing = 1e-4;
  in.cutoffOverSpacing = 4;
  in.density = DensityUpdate::Continuity;  // the free-surface set-up with a measured factor
  in.surfaceTension = 0.0728;
  in.contactAngles = {std::numbers::pi / 3, 2 * std::numbers::pi / 3};
  return in;
}

}  // namespace

TEST(SurfaceTension, RegistryNamesItsModelsAndRefusesOthers) {
  const SurfaceTensionRegistry registry = builtInSurfaceTensionModels();
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"pairwise_cosine", "pairwise_quartic", "csf"}));
  EXPECT_EQ(registry.model(kDefaultSurfaceTensionModel).name(), "pairwise_cosine");
  try {
    registry.model("css");
    FAIL() << "an unknown model was found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pairwise_quartic"), std::string::npos) << e.what();
  }
  SurfaceTensionRegistry twice;
  twice.add(std::make_unique<PairwiseSurfaceTension>("pf", PairForceProfile::Cosine));
  EXPECT_THROW(twice.add(std::make_unique<PairwiseSurfaceTension>("pf", PairForceProfile::Quartic)), std::invalid_argument);
}

TEST(SurfaceTension, EachModelBuildsSigmaAndTheContactAnglesFromItsOwnLaw) {
  const SurfaceTensionRegistry registry = builtInSurfaceTensionModels();
  const SurfaceTensionInputs in = freeSurfaceDrop();
  const Real n = 1 / std::pow(in.spacing, 3), H = in.cutoffOverSpacing * in.spacing;
  for (const auto& [name, profile] : {std::pair{"pairwise_cosine", PairForceProfile::Cosine},
                                      std::pair{"pairwise_quartic", PairForceProfile::Quartic}}) {
    const SurfaceTensionSetup setup = registry.model(name).build(in);
    EXPECT_EQ(setup.model, name);
    const PairwiseForceTable& t = setup.pairwise;
    ASSERT_TRUE(t.enabled()) << name;
    EXPECT_EQ(t.law().profile(), profile) << name;
    EXPECT_DOUBLE_EQ(t.cutoff(), H) << name;
    // σ = λ_eff n² s_ll (seed eq. 10), λ_eff = the law's λ × the measured factor.
    const Real lambda = setup.calibration.factor * PairForceLaw(profile, H).lambda(3);
    EXPECT_NEAR(lambda * n * n * t.fluidFluid(0, 0) / in.surfaceTension, 1, 1e-12) << name;
    // cos θ = 2 n_s s_ls / (n_l s_ll) − 1, n_s = n_l on the lattice.
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(2 * t.fluidWall(0, k) / t.fluidFluid(0, 0) - 1, std::cos(in.contactAngles[k]), 1e-12) << name << " " << k;
    EXPECT_DOUBLE_EQ(t.surfaceTension(), in.surfaceTension);
  }
  // Only the cosine has a measured slab factor (0.785 for this set-up); the quartic says it has none.
  EXPECT_TRUE(registry.model("pairwise_cosine").build(in).calibration.measured);
  EXPECT_NEAR(registry.model("pairwise_cosine").build(in).calibration.factor, 0.785, 1e-12);
  EXPECT_FALSE(registry.model("pairwise_quartic").build(in).calibration.measured);
  EXPECT_EQ(registry.model("pairwise_quartic").build(in).calibration.factor, 1.0);
}

TEST(SurfaceTension, BulkPressureIsEachLawsContinuumCohesion) {
  // The cosine's 7.06 σ/H_pf in 3D (the sound-speed rule's scale); the quartic with its zero at H/3,
  // p = 1 − 18q² + 32q³ − 15q⁴, by its moments: (2π/3) ∫q³p / ((π/8) ∫q⁴p) = 7.5 σ/H_pf.
  const SurfaceTensionRegistry registry = builtInSurfaceTensionModels();
  const SurfaceTensionInputs in = freeSurfaceDrop();
  const Real H = in.cutoffOverSpacing * in.spacing;
  EXPECT_NEAR(registry.model("pairwise_cosine").bulkPressure(in) * H / in.surfaceTension, 7.0561, 1e-4);
  const Real m3 = 1.0 / 4 - 18.0 / 6 + 32.0 / 7 - 15.0 / 8, m4 = 1.0 / 5 - 18.0 / 7 + 32.0 / 8 - 15.0 / 9;
  EXPECT_NEAR(registry.model("pairwise_quartic").bulkPressure(in) * H / in.surfaceTension, 16.0 / 3 * m3 / m4, 1e-9);
  EXPECT_NEAR(16.0 / 3 * m3 / m4, 7.5, 1e-12);
}

TEST(SurfaceTension, ContinuumSurfaceForceHasNoPairsNoBulkPressureAndNoWalls) {
  const SurfaceTensionRegistry registry = builtInSurfaceTensionModels();
  SurfaceTensionInputs in = freeSurfaceDrop();
  const SurfaceTensionModel& csf = registry.model("csf");
  EXPECT_EQ(csf.bulkPressure(in), 0.0);
  EXPECT_EQ(csf.freeSurfaceDensity(), DensityUpdate::Continuity);
  EXPECT_EQ(registry.model(kDefaultSurfaceTensionModel).freeSurfaceDensity(), DensityUpdate::Summation);
  // The drop's two wall surfaces need contact angles, which the model cannot impose.
  try {
    csf.build(in);
    FAIL() << "csf accepted wall surfaces";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact angle"), std::string::npos) << e.what();
  }
  in.contactAngles.clear();
  const SurfaceTensionSetup setup = csf.build(in);
  EXPECT_FALSE(setup.pairwise.enabled());
  EXPECT_TRUE(setup.surfaceForce.enabled);
  EXPECT_EQ(setup.surfaceForce.surfaceTension, in.surfaceTension);
  EXPECT_TRUE(setup.surfaceForce.freeSurface);
  in.surroundings = LiquidSurroundings::Gas;
  EXPECT_FALSE(csf.build(in).surfaceForce.freeSurface);
}

TEST(SurfaceTension, ImpossibleInputsAreRefused) {
  const SurfaceTensionRegistry registry = builtInSurfaceTensionModels();
  SurfaceTensionInputs in = freeSurfaceDrop();
  in.spacing = 0;
  EXPECT_THROW(registry.model("pairwise_cosine").build(in), std::invalid_argument);
  in = freeSurfaceDrop();
  in.contactAngles = {4.0};  // beyond π
  EXPECT_THROW(registry.model("pairwise_quartic").build(in), std::invalid_argument);
  EXPECT_THROW(PairwiseSurfaceTension("wide", PairForceProfile::Quartic, 0.9), std::invalid_argument);
}
