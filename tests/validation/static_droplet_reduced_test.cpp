// Static droplets, reduced runs for the default suite ("reduced runs, octant-symmetric 3D at
// about R/dx = 8, each under 60 s, 10 %"): the free-surface octant of static_droplet.hpp at R/dx = 8
// for 8 ms (damped to 1.3 ms; the interior pressure is steady from about 2 ms), label `physics`.
// Tolerance: σ_eff within 10 % of σ; the interior pressure's per-particle spread and the spurious
// speed are printed.
#include <gtest/gtest.h>

#include <iostream>

#include "elliptic_drop.hpp"
#include "static_droplet.hpp"

TEST(StaticDropletReduced, FreeSurfaceOctantAtEightParticlesPerRadiusFollowsLaplace) {
  const auto r = droplet::runStaticDroplet(3, 8.0, 0.008);
  std::cout << "static droplet 3D octant, free surface, R/dx = 8 (" << r.particles << " particles): sigma_eff/sigma = "
            << r.laplaceRatio << ", per-particle spread " << r.relativeSpread << ", max |u| / sqrt(sigma/(rho R)) = "
            << r.spuriousSpeed << "\n";
  RecordProperty("sigma_ratio", std::to_string(r.laplaceRatio));
  EXPECT_NEAR(r.laplaceRatio, 1.0, 0.10);
}

// Water/air at density ratio 1000 (the seed's Fig. 2 case), reduced: a 2D quarter at R/dx = 8
// for 24 ms (about 40 s), air without pairwise force, summation density (seed eq. 4), the 2D λ_eff of a
// liquid in gas. Tolerance 10 %. Measured: 1.004, spurious speed 0.50 √(σ/(ρR)).
TEST(StaticDropletReduced, TwoDimensionalInAirAtDensityRatio1000FollowsLaplace) {
  const auto r = droplet::runStaticDroplet(2, 8.0, 0.024, droplet::Surroundings::AirAtDensityRatio1000);
  std::cout << "static droplet 2D quarter in air at density ratio 1000, R/dx = 8 (" << r.particles
            << " particles): sigma_eff/sigma = " << r.laplaceRatio << ", per-particle spread " << r.relativeSpread
            << ", max |u| / sqrt(sigma/(rho R)) = " << r.spuriousSpeed << "\n";
  RecordProperty("sigma_ratio", std::to_string(r.laplaceRatio));
  EXPECT_NEAR(r.laplaceRatio, 1.0, 0.10);
}

// A free 2D drop started as an ellipse (aspect 1.09 on the lattice) relaxes to its Laplace
// equilibrium, a circle (elliptic_drop.hpp): R0/dx = 8, c0 = 15 m/s, 40 ms (about 10 s). Tolerance:
// aspect within 0.02 of 1, a fifth of the start's elongation; a drop held by the packing's yield
// stays near its start (1.085–1.095 from R0/dx = 12 on at this c0). Measured: 0.995.
TEST(EllipticDrop, RelaxesToACircleAtEightParticlesPerRadius) {
  elliptic_drop::EllipticDropOptions o;
  o.radiusOverDx = 8;
  const auto history = elliptic_drop::runEllipticDrop(o);
  std::cout << "elliptic drop, R0/dx = 8, c0 = 15 m/s: aspect " << history.front().aspect << " at "
            << history.front().time << " s, " << history.back().aspect << " at " << history.back().time << " s\n";
  EXPECT_NEAR(history.back().aspect, 1.0, 0.02);
}
