// Static contact angles, reduced runs for the default suite (label `physics`, tolerance 10°): quarter
// drops at R0/dx = 10 (the 30° cap at 8, to keep it within a minute: 544 particles) started as a
// sphere touching the wall, gravity off, the protocol of sessile_drop_test.cpp (sphere fit for
// θ0 ≥ 60°, volume and footprint for 30°). The base radius (the equimolar cap's for θ0 ≥ 60°, the
// footprint for 30°) is printed and recorded: 5 % is a full-resolution criterion
// (sessile_drop_test.cpp, R0/dx = 16). Measured, one thread: 26.8° (footprint +4.7 %), 55.4° (+2.6 %),
// 79.2° (+9.1 %), 114.9° (+10.0 %), 151.0° (+22.6 %: near 180° one dx of radius moves the base by
// about 12 %), 26–38 s each. The 90° drop is a known miss (docs/validation.md): 10.8° short.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "sessile_drop.hpp"

namespace {

void checkReducedAngle(double target, double radiusOverDx = 10) {
  constexpr double toleranceDeg = 10;
  const bool flatCap = target < 45;
  const auto r = sessile::runSessileDrop(target, radiusOverDx, flatCap ? 0.06 : 0.03);
  const double angle = flatCap ? r.volumeAngleDeg : r.fittedAngleDeg;
  const double base = flatCap ? r.baseRadius : r.equimolarBaseRadius;
  std::cout << "sessile drop theta0 = " << target << " deg, R0/dx = " << radiusOverDx << " (" << r.particles
            << " particles): " << (flatCap ? "volume/base " : "fit ") << angle << " deg, base a/R0 = " << base
            << " against " << r.targetBaseRadius << " (" << 100 * (base / r.targetBaseRadius - 1)
            << " %), max |u|/sqrt(sigma/(rho R0)) late = " << r.maxSpeedLate << "\n";
  testing::Test::RecordProperty("angle_deg", std::to_string(angle));
  testing::Test::RecordProperty("base_over_equilibrium", std::to_string(base / r.targetBaseRadius));
  EXPECT_NEAR(angle, target, toleranceDeg);
}

TEST(SessileDropReduced, ThirtyDegreeWallByVolumeAndBase) { checkReducedAngle(30, 8); }
TEST(SessileDropReduced, SixtyDegreeWall) { checkReducedAngle(60); }
TEST(SessileDropReduced, NinetyDegreeWall) { checkReducedAngle(90); }
TEST(SessileDropReduced, HundredTwentyDegreeWall) { checkReducedAngle(120); }
TEST(SessileDropReduced, HundredFiftyDegreeWall) { checkReducedAngle(150); }

}  // namespace
