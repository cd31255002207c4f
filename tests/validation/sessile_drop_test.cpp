// Static contact angles on a flat wall (validation 2): label `validation`.
// Quarter drops started as a sphere touching the wall; the sphere fit for θ0 ≥ 60°, volume and base
// radius for 30° (a spherical cap of the drop's volume). Tolerances:
// - full resolution, R0/dx = 16: |θ − θ0| ≤ 5° at 60°, 90°, 120°, ≤ 8° at 150°, ≤ 4.5° at 30°; base
//   radius within 5 % of the equilibrium cap. These run with the pairwise cutoff at half the drop's
//   radius, H_pf = 8 dx (h stays 1.4 dx), one test per angle; see below.
// - reduced, R0/dx = 8: |θ − θ0| ≤ 10°, base radius within 10 % (misses, an earlier round: the 90° drop
//   reads 79.9°, 10.1° off, and the equimolar bases +8.6 % (90°), +13 % (120°) and +32 % (150°)).
// The default suite's reduced runs (≤ 10°) are at R0/dx = 10 (sessile_drop_reduced_test.cpp).
// Base radius: where the equimolar cap (concentric with the fit, holding the drop's volume) meets the
// wall plane for θ0 ≥ 60°; the first fluid layer's footprint for 30° (the figure its angle comes
// from). The footprint is the cross-section of the layer 0 < z < dx, widest at its top above 90°, so
// it overstates the base there by up to cot(180° − θ) dx (150° at R0/dx = 8: 0.72 R0 against 0.50);
// the fitted sphere's own base lies about dx/(2 sin θ) short. All three are written. Writes
// contact_angles_R<n>.csv (contact_angles_R<n>_<θ0>.csv for a test of one angle) and each drop's
// particles, sessile_profile_R<n>_<θ0>.csv, in the working directory (scripts/plot_contact_angles.py
// draws them).
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <string>

#include "sessile_drop.hpp"

namespace {

struct Tolerances {
  double angleDeg[5];  // for 30, 60, 90, 120, 150
  double baseRadius;
};

// `only`: run just that target (0: all five), written to contact_angles_R<n>_<θ0>.csv; `endTime` > 0
// replaces the end time below; `cutoffOverDx`: H_pf / dx.
void runContactAngles(double radiusOverDx, const Tolerances& tol, double only = 0, double endTimeOverride = 0,
                      double cutoffOverDx = sessile::SessileOptions{}.cutoffOverDx) {
  // Appended rather than "R" + to_string(...): GCC 12's -Wrestrict misfires on that concatenation.
  std::string resolution = "R";
  resolution += std::to_string(static_cast<int>(radiusOverDx));
  std::string table = "contact_angles_";
  table += resolution;
  if (only != 0) {
    table += '_';
    table += std::to_string(static_cast<int>(only));
  }
  std::ofstream csv(table + ".csv");
  csv << sessile::contactAngleCsvHeader() << "\n";
  const double targets[5] = {30, 60, 90, 120, 150};
  for (int n = 0; n < 5; ++n) {
    const double target = targets[n];
    if (only != 0 && target != only) continue;
    // The 30° cap spreads to twice the drop's radius and is still moving at 30 ms (R0/dx = 8:
    // a/R0 = 2.01 and rising, max |u| 0.37 √(σ/ρR0)); 60 ms settles it at R0/dx = 8, but not at 12
    // (38.8° by volume, max |u| 0.35 √(σ/ρR0)), so finer runs get 120 ms.
    const double endTime = endTimeOverride > 0 ? endTimeOverride : (target < 45 ? (radiusOverDx > 10 ? 0.12 : 0.06) : 0.03);
    sessile::SessileOptions options;
    options.cutoffOverDx = cutoffOverDx;
    options.profileCsv = "sessile_profile_";
    options.profileCsv += resolution + "_" + std::to_string(static_cast<int>(target)) + ".csv";
    const auto r = sessile::runSessileDrop(target, radiusOverDx, endTime, options);
    sessile::writeContactAngleRow(csv, target, r, options.profileCsv);
    csv << std::endl;
    std::cout << "sessile drop theta0 = " << target << " deg, R0/dx = " << radiusOverDx << ", H_pf/dx = " << cutoffOverDx
              << " (" << r.particles << " particles): fit " << r.fittedAngleDeg << " deg, volume/base " << r.volumeAngleDeg
              << " deg, equimolar " << r.equimolarAngleDeg << " deg, a/R0 = " << r.baseRadius << " (equimolar cap " << r.equimolarBaseRadius << ", fitted " << r.fittedBaseRadius << ", equilibrium " << r.targetBaseRadius
              << "), max |u|/sqrt(sigma/(rho R0)) late = " << r.maxSpeedLate << ", " << r.guardBounces
              << " bounces off the guard\n";
    const bool flatCap = target < 45;
    EXPECT_NEAR(flatCap ? r.volumeAngleDeg : r.fittedAngleDeg, target, tol.angleDeg[n]) << target;
    EXPECT_NEAR((flatCap ? r.baseRadius : r.equimolarBaseRadius) / r.targetBaseRadius, 1.0, tol.baseRadius) << target;
  }
}

// The earlier reduced set at R0/dx = 8 (10°, base 10 %), kept as it stands: it misses at 90° (79.9°)
// and on the bases above 90°. The default suite's reduced runs are at R0/dx = 10.
TEST(SessileDrop, ContactAnglesFollowYoungAtReducedResolution) {
  runContactAngles(8, {{10, 10, 10, 10, 10}, 0.10});
}

// Full resolution with H_pf = R0/2 = 8 dx. The drop's shape is held by the particle packing's yield
// (docs/ARCHITECTURE.md, "A wide cutoff with the default kernel"): the cohesion that drives a drop to its angle
// grows with the pairs inside H_pf, and its ratio to the yield scales with H_pf / R0. At H_pf = 4 dx
// the 30° cap stops at 40.1° (footprint −10 %), a miss; R0/dx = 8 with the default 4 dx has the same
// ratio. Measured at 8 dx (one core): 30.7° by volume and footprint −0.6 % (6,439 s), 55.8° / +2.7 %
// (1,603 s), 85.4° / +4.0 % (1,432 s), 118.4° / +4.6 %, 150.5° but the equimolar base +15.1 % (778 s), a miss of the 5 % as at 4 dx (+13.6 %): at R0/dx = 16 one dx of radius moves
// the 150° base by 12 %, which the R0/dx = 28 test below resolves; its equimolar angle is 145.1°, the
// wall's wetting bias (+0.04–0.07 in cos θ at 60–150°), which the centre fit's tilt hides there.
// Every angle passed as a ctest run (the 30° cap in 7,060 s on a shared core, the same 30.66°). The wide cutoff costs about 8× the pairs. One test per angle, so that `ctest -j2` runs two
// at a time.
constexpr double kFullResolution = 16, kFullResolutionCutoff = kFullResolution / 2;
const Tolerances kFullTolerances{{4.5, 5, 5, 5, 8}, 0.05};
TEST(SessileDrop, ThirtyDegreeCapAtFullResolution) { runContactAngles(kFullResolution, kFullTolerances, 30, 0, kFullResolutionCutoff); }
TEST(SessileDrop, SixtyDegreeDropAtFullResolution) { runContactAngles(kFullResolution, kFullTolerances, 60, 0, kFullResolutionCutoff); }
TEST(SessileDrop, NinetyDegreeDropAtFullResolution) { runContactAngles(kFullResolution, kFullTolerances, 90, 0, kFullResolutionCutoff); }
TEST(SessileDrop, HundredTwentyDegreeDropAtFullResolution) { runContactAngles(kFullResolution, kFullTolerances, 120, 0, kFullResolutionCutoff); }
TEST(SessileDrop, HundredFiftyDegreeDropAtFullResolution) { runContactAngles(kFullResolution, kFullTolerances, 150, 0, kFullResolutionCutoff); }

// Near 180° the base is a small difference of nearly equal lengths (a ≈ √(2R(R − z_c))): at 150° one
// dx of radius moves it by about 12 % at R0/dx = 16. Its equimolar base converges (an earlier round: +32,
// +13.6, +5.9, +3.9 % at R0/dx = 8, 16, 24, 28; fit 148.4, 151.6, 152.5, 152.7°), so the 150° drop
// is checked at the resolution where the base resolves, R0/dx = 28 (23,024 particles, 60 ms as the
// series was run, about 1 h on one core), with the default H_pf = 4 dx. Writes contact_angles_R28_150.csv.
// Run as this test (5,078 s on a shared core): fit 152.7°, equimolar 148.8°, equimolar
// base +3.8 %, as the earlier scan.
TEST(SessileDrop, HundredFiftyDegreeDropAtTwentyEightParticlesPerRadius) {
  runContactAngles(28, {{4.5, 5, 5, 5, 8}, 0.05}, 150, 0.06);
}

// No pinning: the 90° drop at R0/dx = 16 with the scene defaults (H_pf = 4 dx), started once as a 60°
// cap (spread wider than its equilibrium) and once as a 120° cap (narrower), both of the drop's
// volume, should settle within 3° of each other by the sphere fit at 30 ms. A known miss: 60.9° and
// 87.1° (84.8° from a sphere), the wider start does not pull back; about 4 min per start on one core.
TEST(SessileDrop, NinetyDegreeDropSettlesAlikeFromWiderAndNarrowerStarts) {
  double angle[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    sessile::SessileOptions options;
    options.initialCapAngleDeg = k == 0 ? 60 : 120;
    const auto r = sessile::runSessileDrop(90, 16, 0.03, options);
    angle[k] = r.fittedAngleDeg;
    std::cout << "90 deg wall, R0/dx = 16, started as a " << options.initialCapAngleDeg << " deg cap: fit " << r.fittedAngleDeg
              << " deg, equimolar a/R0 = " << r.equimolarBaseRadius << " (equilibrium " << r.targetBaseRadius
              << "), max |u|/sqrt(sigma/(rho R0)) late = " << r.maxSpeedLate << "\n";
  }
  EXPECT_NEAR(angle[0], angle[1], 3.0);
}

}  // namespace
