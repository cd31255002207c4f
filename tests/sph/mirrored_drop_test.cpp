// The drop-shape helpers of the contact-angle validations (tests/support/mirrored_drop.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mirrored_drop.hpp"
#include "sph/lattice.hpp"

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

// A quarter of a 150° cap of radius 16 dx on a lattice (cells filled whose centre is inside the
// sphere, wall plane at up = 0), its outermost shell as the interface. The centre fit runs about dx/2
// inside the surface and so reads the angle high; the equimolar sphere (the same centre, the cap's
// volume) meets the wall plane at the cap's own angle and base, the figures the sessile drops report.
TEST(MirroredDrop, EquimolarAngleOfALatticeCapIsTheCapsAngle) {
  const Real dx = 1, R = 16, theta = 150 * pi / 180, centreHeight = -R * std::cos(theta);
  const Vec3 centre(0, 0, centreHeight);
  sph::FluidParticles f;
  std::vector<Index> interface;
  for (const Vec3& p : sph::latticePoints(Vec3::Zero(), Vec3(R + 1, R + 1, centreHeight + R + 1), dx, 3)) {
    const Real distance = (p - centre).norm();
    if (distance >= R) continue;
    const Index i = f.add(p, Vec3::Zero(), 1.0, 0, static_cast<sph::GlobalId>(f.size()));
    if (distance > R - dx) interface.push_back(i);
  }
  const CapSample c = sampleCap(f, interface, Vec3::Zero(), 3, dx, 4 * dx, 1.0, [](Index) { return true; });
  EXPECT_NEAR(c.equimolarAngle * 180 / pi, 150, 1.0);
  EXPECT_NEAR(c.equimolarBaseRadius / (R * std::sin(theta)), 1, 0.03);
  EXPECT_GT(c.fittedAngle, c.equimolarAngle + 1 * pi / 180);  // the centre fit's tilt away from 90°
  EXPECT_NEAR(c.surfaceOffset, 0.5 * dx, 0.25 * dx);
}

}  // namespace
