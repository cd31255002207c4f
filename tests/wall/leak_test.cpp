// Leak test at the named speed, with the full layer count (default suite).
#include <gtest/gtest.h>

#include <iostream>

#include "leak_impact.hpp"

TEST(WallLeak, DropletAt3MetresPerSecondDoesNotCrossThePipeWall) {
  const auto r = leak::shootDropletAtPipe(3.0, 3);
  std::cout << "droplet at 3 m/s into the pipe wall (3 layers, " << r.wallParticles << " wall, " << r.fluidParticles
            << " fluid particles): " << r.leaked << " through the first layer, " << r.inHollows << " in its hollows, the deepest "
            << r.deepest << " dx, " << r.bounces << " bounces off the guard\n";
  EXPECT_EQ(r.leaked, 0) << "first at " << r.firstLeak.transpose() << " m, t = " << r.firstLeakTime << " s";
  // Without cohesion nothing pulls a particle into the hollows: the wall's pressure alone keeps the
  // whole drop in front of the surface, and the guard has nothing to do.
  EXPECT_EQ(r.inHollows, 0);
  EXPECT_EQ(r.bounces, 0);
}
