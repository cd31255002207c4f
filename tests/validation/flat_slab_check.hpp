// The flat-slab tests' check (flat_slab_test.cpp, flat_slab_reduced_test.cpp): print the run with its
// uncalibrated figure (σ_eff/σ times the factor used), and assert the 3 % on the calibrated σ.
#pragma once
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "flat_slab.hpp"

namespace slab {

inline void checkSlab(const char* name, const SlabResult& r) {
  std::cout << "flat slab, " << name << " (" << r.particles << " particles, " << r.steps << " steps): sigma_eff/sigma = "
            << r.ratio << " with lambda_eff = " << r.calibration << " lambda (samples within " << r.spread
            << "); uncalibrated " << r.ratio * r.calibration << "\n";
  EXPECT_TRUE(r.measured);
  testing::Test::RecordProperty("sigma_ratio", std::to_string(r.ratio));
  EXPECT_NEAR(r.ratio, 1.0, 0.03);
}

}  // namespace slab
