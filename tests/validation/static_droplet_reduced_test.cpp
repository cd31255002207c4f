// Static droplet, reduced run for the default suite (issue #3: "reduced runs, octant-symmetric 3D at
// about R/dx = 8, each under 60 s, 10 %"): the free-surface octant of static_droplet.hpp at R/dx = 8
// for 8 ms (damped to 1.3 ms; the interior pressure is steady from about 2 ms), label `physics`.
// Tolerance: σ_eff within 10 % of σ; the interior pressure's per-particle spread and the spurious
// speed are printed.
#include <gtest/gtest.h>

#include <iostream>

#include "static_droplet.hpp"

TEST(StaticDropletReduced, FreeSurfaceOctantAtEightParticlesPerRadiusFollowsLaplace) {
  const auto r = droplet::runStaticDroplet(3, 8.0, 0.008);
  std::cout << "static droplet 3D octant, free surface, R/dx = 8 (" << r.particles << " particles): sigma_eff/sigma = "
            << r.laplaceRatio << ", per-particle spread " << r.relativeSpread << ", max |u| / sqrt(sigma/(rho R)) = "
            << r.spuriousSpeed << "\n";
  RecordProperty("sigma_ratio", std::to_string(r.laplaceRatio));
  EXPECT_NEAR(r.laplaceRatio, 1.0, 0.10);
}
