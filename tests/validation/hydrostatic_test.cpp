// Hydrostatic tank, 2D; the set-up and checks are in hydrostatic_column.hpp.
#include "hydrostatic_column.hpp"

using hydrostatic::runColumn;

TEST(HydrostaticTank, Column2DSettlesToHydrostaticPressure) {
  const auto r = runColumn(2);
  EXPECT_GT(r.checked, 50);
  // About 3 x what it reads (0.0031, 0.0052 dx, 0.025 dx, 1 - 1e-6).
  EXPECT_LE(r.worstPressureError, 0.01);
  EXPECT_LE(r.maxDrift, 0.015);
  EXPECT_LE(r.maxSurfaceDisplacement, 0.075);
  // The tank carries the water's weight through the wall coupling (equal and opposite pair forces).
  EXPECT_NEAR(r.floorLoadOverWeight, 1.0, 1e-5);
}

