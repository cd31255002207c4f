// Where the wall boundary fails. Impact speeds at which particles start to cross the pipe
// wall with one wall layer and with the full three (label validation; the figures go in the note).
// The sound speed is held at 100 m/s: with c0 = 10 U the impact would be the same at every speed
// (no gravity or surface tension, viscosity negligible), so only a rising Mach number U/c0 (up to 0.48)
// makes the wall work harder.
#include <gtest/gtest.h>

#include <iostream>

#include "leak_impact.hpp"

// Measured before the no-penetration guard (c0 = 100 m/s): one layer leaked from 6 m/s (0.62 dx deep)
// and let particles through the wall from 12 m/s; three layers held to 12 m/s and let 8 particles
// 0.07 dx in at 24 m/s; at 48 m/s (impact Mach 0.48) both runs exceeded the sound speed locally and
// the stability check stopped them. With the guard (sph/wall_crossing.hpp) no particle goes through the
// first layer at any speed the run survives; what the guard has to do shows how much the wall's
// pressure alone lets through, and it is less with more layers.
TEST(WallLeak, ImpactSpeedAtWhichLeakageStartsForOneAndThreeLayers) {
  long long bouncesOf[2][5] = {};
  bool stableOf[2][5] = {};
  const double speeds[5] = {3.0, 6.0, 12.0, 24.0, 48.0};
  for (const int layers : {1, 3}) {
    double firstLeak = 0;
    for (int k = 0; k < 5; ++k) {
      const double U = speeds[k];
      try {
        const auto r = leak::shootDropletAtPipe(U, layers, 100.0);
        std::cout << "layers " << layers << ", U = " << U << " m/s: " << r.leaked << " particles through the first layer, "
                  << r.inHollows << " in its hollows, the deepest " << r.deepest << " dx, " << r.bounces
                  << " bounces off the guard" << std::endl;
        if (r.leaked > 0 && firstLeak == 0) firstLeak = U;
        EXPECT_EQ(r.leaked, 0) << layers << " layer(s), " << U << " m/s";
        EXPECT_LE(r.deepest, 1.0 + leak::kFacetAllowance) << layers << " layer(s), " << U << " m/s";
        bouncesOf[layers == 3][k] = r.bounces;
        stableOf[layers == 3][k] = true;
      } catch (const sph::UnstableRunError& e) {
        // The impact's local speed passes the sound speed: the weakly compressible model ends there.
        std::cout << "layers " << layers << ", U = " << U << " m/s: unstable (" << e.what() << ")" << std::endl;
      }
    }
    std::cout << "leakage starts at " << (firstLeak > 0 ? std::to_string(firstLeak) + " m/s" : "none while stable")
              << " with " << layers << " layer(s)" << std::endl;
  }
  // The required 3 m/s and the next speed up are held by the wall alone, with either layer count.
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(stableOf[0][k] && stableOf[1][k]) << speeds[k] << " m/s";
    EXPECT_EQ(bouncesOf[1][k], 0) << "three layers, " << speeds[k] << " m/s";
  }
  // Where the guard acts, three layers leave it less to do than one.
  for (int k = 0; k < 5; ++k) {
    if (stableOf[0][k] && stableOf[1][k] && bouncesOf[0][k] > 0) {
      EXPECT_LT(bouncesOf[1][k], bouncesOf[0][k]) << speeds[k] << " m/s";
    }
  }
}
