// The drop-shape helpers of the contact-angle validations (tests/support/mirrored_drop.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mirrored_drop.hpp"

namespace {

using namespace mirrored_drop;
constexpr Real pi = std::numbers::pi;

TEST(MirroredDrop, CapVolumeOfKnownCaps) {
  const Real R = 2.0;
  EXPECT_NEAR(capVolume(0, R, 3), 2 * pi * R * R * R / 3, 1e-12);  // hemisphere
  EXPECT_NEAR(capVolume(R, R, 3), 4 * pi * R * R * R / 3, 1e-12);  // whole sphere resting on the wall
  EXPECT_NEAR(capVolume(-R, R, 3), 0, 1e-12);
  EXPECT_NEAR(capVolume(-1, R, 3), pi * 1 * 1 * (3 * R - 1) / 3, 1e-12);  // cap of height 1
  EXPECT_NEAR(capVolume(0, R, 2), pi * R * R / 2, 1e-12);  // half disc
  EXPECT_NEAR(capVolume(R, R, 2), pi * R * R, 1e-12);
  // 2D segment of height R − R cos 60° below the top: R² (π/3 − sin(π/3) cos(π/3)).
  EXPECT_NEAR(capVolume(-R * 0.5, R, 2), R * R * (pi / 3 - std::sin(pi / 3) * 0.5), 1e-12);
}

TEST(MirroredDrop, EquimolarRadiusHoldsTheVolume) {
  // The sphere of radius 1.3 centred 0.4 above the wall: its cap volume gives back 1.3 from any guess.
  for (const int dim : {2, 3}) {
    const Real volume = capVolume(0.4, 1.3, dim);
    EXPECT_NEAR(equimolarRadius(0.4, volume, dim, 1.0), 1.3, 1e-12) << dim;
    EXPECT_NEAR(equimolarRadius(0.4, volume, dim, 1.6), 1.3, 1e-12) << dim;
  }
}

}  // namespace
