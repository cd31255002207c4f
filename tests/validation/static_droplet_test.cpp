// Static droplet, 3D octant, free surface (validation 1): label `validation`.
// Tolerance: σ_eff within 10 % of σ at R/dx = 8 (the reduced resolution's tolerance), 5 % at R/dx = 12, for
// the single seed-3 drop; and the same for the mean over five start packings at R/dx = 8, 10, 12, 16.
// In air at density ratio 1 (s_gg = s_ll): R/dx = 10, 5 %. In air at density ratio 1000 (no pairwise
// force on the gas): 3D octants at R/dx = 8 (10 %) and 10 (5 %); the 2D quarter at R/dx = 8 runs in
// the default suite (static_droplet_reduced_test.cpp). The interior pressure against 1/R over three
// radii at 4 dx with continuity (R/dx = 8–12, and 10–16), and over five at the wide cutoff (H_pf = 8 dx, summation): 5 %.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "elliptic_drop.hpp"
#include "static_droplet.hpp"

namespace {
// One line per run: the figures a run reports.
void report(const std::string& what, const droplet::StaticDropletResult& r) {
  std::cout << "static droplet " << what << " (" << r.particles << " particles): interior mechanical pressure "
            << r.interiorPressure << " Pa, sigma_eff/sigma = " << r.laplaceRatio << ", per-particle spread "
            << r.relativeSpread << ", max |u| / sqrt(sigma/(rho R)) = " << r.spuriousSpeed << "\n";
}

// Least-squares p_in = p0 + σ_s x over the radii (x = 2/R): the curvature cross-check's fit.
struct CurvatureFit {
  double slope = 0, offset = 0;
};
CurvatureFit fitCurvature(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  const double n = static_cast<double>(x.size());
  CurvatureFit fit;
  fit.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  fit.offset = (sy - fit.slope * sx) / n;
  return fit;
}
}  // namespace

// σ_eff of one run depends on its packing: five jitter seeds of the start lattice at R/dx = 12 read
// 0.937–1.005, a spread of ±0.03 about a mean of 0.963. Two checks, both at the required
// tolerance: the single seed-3 drop (the one the other tests and the report run) at R/dx = 8 and 12,
// as this test always checked it, and the mean over five packings (seeds 1–5) at 8, 10, 12 and 16.
// Measured, mean and range: R/dx = 8: 1.004 (0.956–1.067); 10: 0.962 (0.927–0.979);
// 12: 0.963 (0.937–1.005); 16: 0.984 (0.946–1.022). The seed-3 drop at R/dx = 12 misses (0.937, 6.3 %
// against 5 %); the means pass. About 15 min on one core for the twenty runs.
TEST(StaticDroplet, FreeSurfaceOctantFollowsLaplace) {
  for (const double resolution : {8.0, 10.0, 12.0, 16.0}) {
    double sum = 0;
    const unsigned seeds[] = {1, 2, 3, 4, 5};
    for (const unsigned seed : seeds) {
      droplet::StaticDropletVariation vary;
      vary.jitterSeed = seed;
      const auto r = droplet::runStaticDroplet(3, resolution, 0.024, droplet::Surroundings::Vacuum, 1e-3, vary);
      report("3D octant, free surface, R/dx = " + std::to_string(resolution) + ", seed " + std::to_string(seed), r);
      if (seed == 3) {
        droplet::writeProfileCsv(r, "static_droplet_profile_R" + std::to_string(static_cast<int>(resolution)) + ".csv");
        if (resolution == 8 || resolution == 12) {
          EXPECT_NEAR(r.laplaceRatio, 1.0, resolution >= 10 ? 0.05 : 0.10) << resolution;
        }
      }
      sum += r.laplaceRatio;
    }
    const double mean = sum / std::size(seeds);
    std::cout << "static droplet, free surface, R/dx = " << resolution << ": sigma_eff/sigma over five packings = " << mean << "\n";
    EXPECT_NEAR(mean, 1.0, resolution >= 10 ? 0.05 : 0.10) << resolution;
  }
}

// In air at density ratio 1, the seed's table: the gas has the liquid's density, EOS and cohesion
// (s_gg = s_ll, s_lg = s_ll/2 from seed eq. 10), summation density, the λ_eff of the same table's
// slab (1.164, FlatSlab.InCohesiveGasPressureTensorGivesTheInputSurfaceTension). Measured (5832
// particles, about 3 min on a shared core): 0.996, per-particle spread 0.18, max |u| 0.42 √(σ/ρR);
// with the continuum λ it reads 1.215, a miss the slab's factor explains.
TEST(StaticDroplet, InAirAtDensityRatio1FollowsLaplace) {
  const double resolution = 10;
  const auto r = droplet::runStaticDroplet(3, resolution, 0.024, droplet::Surroundings::AirAtDensityRatio1);
  report("3D octant in air at density ratio 1, R/dx = 10", r);
  droplet::writeProfileCsv(r, "static_droplet_air_profile_R10.csv");
  EXPECT_NEAR(r.laplaceRatio, 1.0, 0.05);
}

// Water/air at density ratio 1000 in 3D (the seed's Fig. 2 case): octants at R/dx = 8 (10 %) and 10
// (5 %), air without pairwise force, summation density, the 3D λ_eff of a liquid in gas (measured at
// density ratio 1; the ratio-1000 slab reads 1.021 with it). Measured: R/dx = 8, 0.976 (about 45 min
// on one core when first run); R/dx = 10, 0.957 (112 min then; 13 min, after the
// neighbour-list and row speed-ups, the same 0.957 in 145,628 steps).
namespace {
void checkDropletInAirAtDensityRatio1000(double resolution, double tolerance) {
  const auto r = droplet::runStaticDroplet(3, resolution, 0.024, droplet::Surroundings::AirAtDensityRatio1000);
  report("3D octant in air at density ratio 1000, R/dx = " + std::to_string(resolution), r);
  droplet::writeProfileCsv(r, "static_droplet_air1000_profile_R" + std::to_string(static_cast<int>(resolution)) + ".csv");
  EXPECT_NEAR(r.laplaceRatio, 1.0, tolerance) << resolution;
}
}  // namespace

TEST(StaticDroplet, InAirAtDensityRatio1000FollowsLaplaceAtEightParticlesPerRadius) {
  checkDropletInAirAtDensityRatio1000(8.0, 0.10);
}

TEST(StaticDroplet, InAirAtDensityRatio1000FollowsLaplaceAtTenParticlesPerRadius) {
  checkDropletInAirAtDensityRatio1000(10.0, 0.05);
}

// The cross-check: interior pressure against 1/R over three radii at one dx (0.125 mm),
// free-surface octants with the calibrated λ, 12 ms each. A least-squares fit p_in = p0 + 2 σ_s / R
// separates the curvature term from a curvature-independent offset p0. Two sets of radii, each
// asserted at 5 %:
// - R/dx = 8, 10, 12. Measured (interior pressures 153.5, 112.9 and 91.9 Pa, the same on a rerun): σ_s/σ = 1.279 (1.004 with the continuum λ) and
//   p0 = −33.6 Pa, a miss. The R/dx = 8 drop, whose interior r < R − H_pf is one cutoff wide,
//   reads 5 % high (the reduced resolution, asserted at 10 %) where the finer drops read 3–5 %
//   low, and that one point makes both the slope and the offset.
// - R/dx = 10, 12, 16, the range where σ_eff is required within 5 %. Measured (seed 3):
//   p_in 112.9, 91.9 and 70.0 Pa; σ_s/σ = 0.978 (0.768 with the continuum λ, against the slab's
//   0.785), p0 = −1.75 Pa, 0.2 % of the 7.06 σ/H bulk pressure.
namespace {
void checkCurvatureAtFourDx(const std::vector<double>& resolutions) {
  const double dx = 1.25e-4;
  std::vector<double> x, y;
  for (const double resolution : resolutions) {
    const auto r = droplet::runStaticDroplet(3, resolution, 0.012, droplet::Surroundings::Vacuum, resolution * dx);
    x.push_back(2 / (resolution * dx));
    y.push_back(r.interiorPressure);
    std::cout << "R/dx = " << resolution << " at dx = " << dx << ": interior mechanical pressure " << y.back() << " Pa\n";
  }
  const auto [slope, offset] = fitCurvature(x, y);
  const double sigma = 0.0728, factor = sph::lambdaCalibration(3, sph::KernelType::WendlandC2, 1.4, 4.0, sph::DensityUpdate::Continuity,
                                                               sph::LiquidSurroundings::Vacuum).factor;
  std::cout << "three radii: sigma_s/sigma = " << slope / sigma << " (continuum lambda: " << slope / sigma * factor
            << "), p0 = " << offset << " Pa = " << offset / (7.06 * sigma / (4 * dx)) << " of 7.06 sigma/H\n";
  EXPECT_NEAR(slope / sigma, 1.0, 0.05);
}
}  // namespace

TEST(StaticDroplet, InteriorPressureAgainstCurvatureOverThreeRadii) { checkCurvatureAtFourDx({8, 10, 12}); }

TEST(StaticDroplet, InteriorPressureAgainstCurvatureFromTenParticlesPerRadius) { checkCurvatureAtFourDx({10, 12, 16}); }

// The same cross-check in the set-up of the full-resolution contact angles (sessile_drop_test.cpp):
// H_pf = 8 dx, free-surface summation density (what scene files use) with the slab's factor at 8 dx
// (1.008, `FlatSlab.FreeSurfaceSummationAtAWideCutoffGivesTheInputSurfaceTension`), R/dx = 12, 16, 20,
// 24 and 32 at one dx (62.5 µm), 24 ms each. Every drop's σ_eff within the required 5 %, and σ_s of the
// fit p_in = p0 + 2 σ_s / R within 5 % as well. Measured (seed 3, one core): σ_eff/σ =
// 1.026, 1.007, 1.013, 1.001 and 1.008 (95, 252, 525, 962 and 2,436 s); σ_s/σ = 1.037 and p0 = −2.9 Pa,
// 0.3 % of the bulk pressure (without R/dx = 12, whose interior r < R − H_pf is 4 dx: 1.010 and −0.25 Pa).
// At 4 dx with continuity over R/dx = 8–12 p0 was ten times larger, from the R/dx = 8 drop (the test above). Five packings (seeds 1–5) read
// 0.982–1.026 at R/dx = 12 and 1.001–1.014 at 16; seeds 1–3 0.999–1.025 at 20.
TEST(StaticDroplet, AtAWideCutoffInteriorPressureFollowsCurvature) {
  const double dx = 6.25e-5, sigma = 0.0728;
  droplet::StaticDropletVariation vary;
  vary.cutoffOverDx = 8;
  vary.vacuumDensity = sph::DensityUpdate::Summation;
  std::vector<double> x, y;
  for (const double resolution : {12.0, 16.0, 20.0, 24.0, 32.0}) {
    const auto r = droplet::runStaticDroplet(3, resolution, 0.024, droplet::Surroundings::Vacuum, resolution * dx, vary);
    report("3D octant, free surface, summation, H_pf = 8 dx, R/dx = " + std::to_string(resolution), r);
    EXPECT_NEAR(r.laplaceRatio, 1.0, 0.05) << resolution;
    x.push_back(r.laplacePressure / sigma);  // 2/R_eff
    y.push_back(r.interiorPressure);
  }
  const auto [slope, offset] = fitCurvature(x, y);
  std::cout << "five radii at H_pf = 8 dx: sigma_s/sigma = " << slope / sigma << ", p0 = " << offset << " Pa = "
            << offset / (7.06 * sigma / (8 * dx)) << " of 7.06 sigma/H\n";
  EXPECT_NEAR(slope / sigma, 1.0, 0.05);
}

// The elliptic drop at R0/dx = 16 (elliptic_drop.hpp; tolerance as in the reduced test, aspect within
// 0.02 of 1): with c0 = 15 m/s, what the sessile validation uses, 40 and 60 m/s. Measured: 1.085 with
// 15 m/s, a miss (the packing's yield, docs/ARCHITECTURE.md); 0.996 with 40 m/s, where a violent start
// happens to leave it near round; 0.947 with 60 m/s (and 1.086 with 25 or 30 m/s): where the drop
// stops depends on its start, the mark of a yield stress.
TEST(EllipticDrop, RelaxesToACircleAtSixteenParticlesPerRadius) {
  for (const double soundSpeed : {15.0, 40.0, 60.0}) {
    elliptic_drop::EllipticDropOptions o;
    o.radiusOverDx = 16;
    o.soundSpeed = soundSpeed;
    const auto history = elliptic_drop::runEllipticDrop(o);
    std::cout << "elliptic drop, R0/dx = 16, c0 = " << soundSpeed << " m/s: aspect " << history.back().aspect << " at "
              << history.back().time << " s, max |u| " << history.back().maxSpeed << " sqrt(sigma/(rho R0))\n";
    EXPECT_NEAR(history.back().aspect, 1.0, 0.02) << soundSpeed;
  }
}

// The same drop with wider supports, H_pf and h widened together about as √(R0/dx) (docs/ARCHITECTURE.md,
// "Wider supports free the packing"): the yield that holds it at the defaults is gone. Same tolerance.
// Measured: 1.000 at R0/dx = 16 (H_pf = 6 dx, h = 2.1 dx), 1.004 at 24 and 0.998 at 32
// (8 dx, 2.8 dx); with 6 dx and 2.1 dx at 24 it stays at 1.017.
TEST(EllipticDrop, RelaxesToACircleAtFineResolutionWithWiderSupports) {
  struct Case {
    double radiusOverDx, cutoffOverDx, smoothingOverDx;
  };
  for (const Case c : {Case{16, 6, 2.1}, Case{24, 8, 2.8}, Case{32, 8, 2.8}}) {
    elliptic_drop::EllipticDropOptions o;
    o.radiusOverDx = c.radiusOverDx;
    o.cutoffOverDx = c.cutoffOverDx;
    o.smoothingLengthRatio = c.smoothingOverDx;
    const auto history = elliptic_drop::runEllipticDrop(o);
    std::cout << "elliptic drop, R0/dx = " << c.radiusOverDx << ", H_pf/dx = " << c.cutoffOverDx << ", h/dx = "
              << c.smoothingOverDx << ": aspect " << history.back().aspect << " at " << history.back().time
              << " s, max |u| " << history.back().maxSpeed << " sqrt(sigma/(rho R0))\n";
    EXPECT_NEAR(history.back().aspect, 1.0, 0.02) << c.radiusOverDx;
  }
}
