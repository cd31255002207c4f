// The reference construction of the ridge on a tube (tests/support/ridge_on_tube.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ridge_on_tube.hpp"
#include "sph/droplet_shape.hpp"

namespace {

using namespace ridge_on_tube;
constexpr Real kDegree = std::numbers::pi / 180;

TEST(RidgeOnTube, FlatWallLimitIsTheTwoDimensionalCap) {
  // On a tube much larger than the ridge the arc is the 2D cap of the same area, π R0².
  const Real R0 = 1e-3, Rt = 1e3;
  for (const Real theta : {30 * kDegree, 60 * kDegree, 120 * kDegree, 150 * kDegree}) {
    const Ridge r = equilibriumRidge(Rt, theta, std::numbers::pi * R0 * R0);
    const auto cap = sph::equilibriumCap(R0, theta, 2);
    EXPECT_NEAR(r.arcRadius / cap.sphereRadius, 1.0, 1e-5) << theta;
    EXPECT_NEAR(Rt * std::sin(r.contactHalfAngle) / cap.baseRadius, 1.0, 1e-5) << theta;
    EXPECT_NEAR((r.centreHeight + r.arcRadius - Rt) / cap.height, 1.0, 1e-5) << theta;
  }
}

TEST(RidgeOnTube, ConstructedArcMeetsTheTubeAtItsAngleAndHoldsItsArea) {
  // A 90° ridge on a tube of its own size: the contact point and the area by hand, and the measuring
  // function recovers θ and φ from the arc alone.
  const Real Rt = 2e-3;
  const Ridge quarter = ridgeFromContact(Rt, 90 * kDegree, 45 * kDegree);
  EXPECT_NEAR(quarter.arcRadius, Rt, 1e-15);  // sin 45° / sin 135°
  EXPECT_NEAR(quarter.centreHeight, Rt * std::sqrt(2.0), 1e-15);
  // Two radius-Rt discs √2 Rt apart: π Rt² less their lens, 2 Rt² acos(√2/2) − Rt² = (π/2 − 1) Rt².
  EXPECT_NEAR(ridgeArea(quarter, Rt), (std::numbers::pi - (std::numbers::pi / 2 - 1)) * Rt * Rt, 1e-6 * Rt * Rt);
  for (const Real theta : {60 * kDegree, 120 * kDegree}) {
    const Ridge r = equilibriumRidge(Rt, theta, std::numbers::pi * 1e-6);
    EXPECT_NEAR(ridgeArea(r, Rt), std::numbers::pi * 1e-6, 1e-9);
    const Meeting m = contactAngleWithTube(Vec3(0, r.centreHeight, 0), r.arcRadius, Rt);
    EXPECT_NEAR(m.contactAngle, theta, 1e-9);
    EXPECT_NEAR(m.contactHalfAngle, r.contactHalfAngle, 1e-9);
  }
  EXPECT_TRUE(std::isnan(contactAngleWithTube(Vec3(0, 10 * Rt, 0), Rt, Rt).contactAngle));
}

}  // namespace
