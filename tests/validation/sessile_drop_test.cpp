// Static contact angles on a flat wall (issue #3, validation 2): label `validation`.
// Reduced runs, quarter drops at R0/dx = 8: |θ − θ0| ≤ 10° (the reduced tolerance); the
// sphere fit for θ0 ≥ 60°, volume and base radius for 30°; base radius within 10 % of the
// equilibrium cap (physics.md §3; the 5 % is for the full-resolution runs).
// Writes contact_angles.csv in the working directory.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "sessile_drop.hpp"

TEST(SessileDrop, ContactAnglesFollowYoungAtReducedResolution) {
  std::ofstream csv("contact_angles.csv");
  csv << "target_deg,fit_deg,volume_deg,base_radius_over_R0,target_base_radius_over_R0,max_speed_over_capillary,particles\n";
  for (const double target : {30.0, 60.0, 90.0, 120.0, 150.0}) {
    // The 30° cap spreads to twice the drop's radius and is still moving at 30 ms (a/R0 = 2.01 and
    // rising, max |u| 0.37 √(σ/ρR0)); 60 ms settles it.
    const auto r = sessile::runSessileDrop(target, 8, target < 45 ? 0.06 : 0.03);
    csv << target << ',' << r.fittedAngleDeg << ',' << r.volumeAngleDeg << ',' << r.baseRadius << ','
        << r.targetBaseRadius << ',' << r.maxSpeedLate << ',' << r.particles << '\n';
    std::cout << "sessile drop theta0 = " << target << " deg, R0/dx = 8 (" << r.particles << " particles): fit "
              << r.fittedAngleDeg << " deg, volume/base " << r.volumeAngleDeg << " deg, a/R0 = " << r.baseRadius
              << " (equilibrium " << r.targetBaseRadius << "), max |u|/sqrt(sigma/(rho R0)) late = " << r.maxSpeedLate
              << "\n";
    const double measured = target < 45 ? r.volumeAngleDeg : r.fittedAngleDeg;
    EXPECT_NEAR(measured, target, 10.0) << target;
    EXPECT_NEAR(r.baseRadius / r.targetBaseRadius, 1.0, 0.10) << target;
  }
}
