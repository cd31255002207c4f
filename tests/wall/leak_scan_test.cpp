// Issue #4: where the wall boundary fails. Impact speeds at which particles start to cross the pipe
// wall with one wall layer and with the full three (label validation; the figures go in the note).
// The sound speed is held at 100 m/s: with c0 = 10 U the impact would be the same at every speed
// (no gravity or surface tension, viscosity negligible), so only a rising Mach number U/c0 (up to 0.48)
// makes the wall work harder.
#include <gtest/gtest.h>

#include <iostream>

#include "leak_impact.hpp"

TEST(WallLeak, ImpactSpeedAtWhichLeakageStartsForOneAndThreeLayers) {
  for (const int layers : {1, 3}) {
    double firstLeak = 0;
    for (const double U : {3.0, 6.0, 12.0, 24.0, 48.0}) {
      try {
        const auto r = leak::shootDropletAtPipe(U, layers, 100.0);
        std::cout << "layers " << layers << ", U = " << U << " m/s: " << r.leaked << " particles inside the solid, the deepest "
                  << r.deepest << " dx\n";
        if (r.leaked > 0 && firstLeak == 0) firstLeak = U;
      } catch (const sph::UnstableRunError& e) {
        // Particles through the wall meet the wall's far side at speed: the guard stops the run.
        std::cout << "layers " << layers << ", U = " << U << " m/s: unstable (" << e.what() << ")\n";
        if (firstLeak == 0) firstLeak = U;
        if (layers == 3) ADD_FAILURE() << "three layers went unstable at " << U << " m/s";
      }
    }
    std::cout << "leakage starts at " << (firstLeak > 0 ? std::to_string(firstLeak) + " m/s" : "none up to 48 m/s")
              << " with " << layers << " layer(s)\n";
    if (layers == 3) {
      EXPECT_TRUE(firstLeak == 0 || firstLeak > 3.0);
    }
  }
}
