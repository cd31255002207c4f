// Hydrostatic tank, 3D; the set-up and checks are in hydrostatic_column.hpp.
#include "hydrostatic_column.hpp"

using hydrostatic::runColumn;

TEST(HydrostaticTank3D, Column3DSettlesToHydrostaticPressure) {
  const auto r = runColumn(3);
  RecordProperty("worst_pressure_error", std::to_string(r.worstPressureError));
  RecordProperty("max_drift_dx", std::to_string(r.maxDrift));
  EXPECT_GT(r.checked, 300);
  // About 3 x what it reads (0.0033, 0.010 dx, 0.042 dx, 1 - 1e-6).
  EXPECT_LE(r.worstPressureError, 0.01);
  EXPECT_LE(r.maxDrift, 0.03);
  EXPECT_LE(r.maxSurfaceDisplacement, 0.1);
  // The tank carries the water's weight through the wall coupling (equal and opposite pair forces).
  EXPECT_NEAR(r.floorLoadOverWeight, 1.0, 1e-5);
}

