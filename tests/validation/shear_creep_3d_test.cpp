// The Kolmogorov creep of shear_creep_test.cpp in 3D (label validation).
#include <gtest/gtest.h>

#include "shear_creep.hpp"

namespace {
using shear_creep::CreepOptions;
constexpr double kTolerance = 0.10;  // as in 2D
}  // namespace

// The same bulk in 3D (a periodic slab 32 × 32 × 14 dx, label validation: 1–3 min per run), at one
// stress, a tenth of the capillary stress: plain SPH takes 0.97 of the Newtonian velocity.
TEST(ShearCreep3D, PlainSphFlows) {
  CreepOptions o;
  o.dimension = 3;
  o.pairForces = false;
  o.bulkPressure = 0;
  const auto r = shear_creep::runShearCreep(o);
  EXPECT_NEAR(r.response, 1.0, kTolerance) << "u0 " << r.response << " × Newtonian";
}

// The cosine at H_pf = 4 dx holds still in 3D too: 0.012 of the Newtonian velocity at 0.1 σ/R
// (docs/validation.md, "Known misses").
TEST(ShearCreep3D, CosineAtFourSpacingsFlows) {
  CreepOptions o;
  o.dimension = 3;
  const auto r = shear_creep::runShearCreep(o);
  EXPECT_NEAR(r.response, 1.0, kTolerance) << "u0 " << r.response << " × Newtonian";
}
