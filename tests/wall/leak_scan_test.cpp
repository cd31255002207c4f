// Issue #4: where the wall boundary fails. Impact speeds at which particles start to cross the pipe
// wall with one wall layer and with the full three (label validation; the figures go in the note).
// The sound speed is held at 100 m/s: with c0 = 10 U the impact would be the same at every speed
// (no gravity or surface tension, viscosity negligible), so only a rising Mach number U/c0 (up to 0.48)
// makes the wall work harder.
#include <gtest/gtest.h>

#include <iostream>

#include "leak_impact.hpp"

// Measured (c0 = 100 m/s): one layer leaks from 6 m/s (0.62 dx deep) and lets particles through the
// wall from 12 m/s; three layers hold to 12 m/s and let 8 particles 0.07 dx in at 24 m/s; at 48 m/s
// (impact Mach 0.48) both runs exceed the sound speed locally and the stability guard stops them.
TEST(WallLeak, ImpactSpeedAtWhichLeakageStartsForOneAndThreeLayers) {
  double firstLeakOf[2] = {0, 0};
  for (const int layers : {1, 3}) {
    double firstLeak = 0;
    for (const double U : {3.0, 6.0, 12.0, 24.0, 48.0}) {
      try {
        const auto r = leak::shootDropletAtPipe(U, layers, 100.0);
        std::cout << "layers " << layers << ", U = " << U << " m/s: " << r.leaked << " particles inside the solid, the deepest "
                  << r.deepest << " dx, " << r.bounces << " bounces off the guard\n";
        if (r.leaked > 0 && firstLeak == 0) firstLeak = U;
      } catch (const sph::UnstableRunError& e) {
        // The impact's local speed passes the sound speed: the weakly compressible model ends there.
        std::cout << "layers " << layers << ", U = " << U << " m/s: unstable (" << e.what() << ")\n";
        if (firstLeak == 0) firstLeak = U;
      }
    }
    std::cout << "leakage starts at " << (firstLeak > 0 ? std::to_string(firstLeak) + " m/s" : "none up to 48 m/s")
              << " with " << layers << " layer(s)\n";
    firstLeakOf[layers == 3] = firstLeak;
  }
  // The full layer count holds at four times the 3 m/s, and a single layer gives way sooner.
  EXPECT_TRUE(firstLeakOf[1] == 0 || firstLeakOf[1] > 12.0);
  EXPECT_TRUE(firstLeakOf[0] > 0 && (firstLeakOf[1] == 0 || firstLeakOf[0] < firstLeakOf[1]));
}
