// The static droplets: two stability maps (scripts/validation/stability.py) and the
// Laplace case of its report (scripts/validation/static.py), one run per call, as one CSV row on stdout:
//   static_droplet_scan DIM R/dx END_TIME GAS_RATIO SUMMATION STRENGTH H_PF/DX [continuity|summation [PROFILE.csv|- [SEED [RADIUS]]]]
// GAS_RATIO 0: a free surface (no gas), whose density model the last argument picks (default
// continuity without diffusion); `cohesive`: the seed's ratio-1 case, a second fluid with the
// liquid's density and cohesion (s_gg = s_ll); otherwise ρ_l/ρ_g of a light gas without pairwise force.
// SUMMATION: eq4 (per-phase reference density, the default) or eq3 (mass-weighted). STRENGTH: s and σ
// times water's. A run that the solver's stability guard stops prints its message as the outcome,
// so a map never records a number from a run that went unstable. PROFILE.csv: the radial pressure
// profile of a completed run (droplet::writeProfileCsv; scripts/validation/static.py draws it), "-" for
// none. SEED: the start lattice's jitter (default 3), for the spread of σ_eff over packings. RADIUS: the
// drop's radius in m (default 1e-3); at one dx, three radii give the interior pressure against 1/R.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "static_droplet.hpp"

namespace {

const char* kHeader =
    "outcome,laplace_ratio,relative_spread,spurious_speed,closest_liquid_pair_dx,worst_gas_density_error,particles,steps,"
    "message,interior_pressure_pa,laplace_pressure_pa";

std::string csvQuoted(std::string text) {
  for (auto& c : text)
    if (c == '"' || c == '\n') c = '\'';
  return '"' + text + '"';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 8 || argc > 12 || (std::strcmp(argv[5], "eq3") != 0 && std::strcmp(argv[5], "eq4") != 0) ||
      (argc >= 9 && std::strcmp(argv[8], "continuity") != 0 && std::strcmp(argv[8], "summation") != 0)) {
    std::cerr << "usage: static_droplet_scan DIM R/dx END_TIME GAS_RATIO eq3|eq4 STRENGTH H_PF/DX "
                 "[continuity|summation [PROFILE.csv|- [SEED [RADIUS]]]]\n";
    return 2;
  }
  const int dim = std::atoi(argv[1]);
  const bool cohesiveGas = std::strcmp(argv[4], "cohesive") == 0;
  const double radiusOverDx = std::atof(argv[2]), endTime = std::atof(argv[3]), gasRatio = cohesiveGas ? 1 : std::atof(argv[4]);
  droplet::StaticDropletVariation vary;
  vary.gasDensityRatio = gasRatio > 0 ? gasRatio : 1000;
  vary.summation = std::strcmp(argv[5], "eq3") == 0 ? sph::DensitySummation::MassWeighted
                                                     : sph::DensitySummation::PerPhaseReference;
  vary.strengthFactor = std::atof(argv[6]);
  vary.cutoffOverDx = std::atof(argv[7]);
  if (argc >= 9 && std::strcmp(argv[8], "summation") == 0) vary.vacuumDensity = sph::DensityUpdate::Summation;
  if (argc >= 11) vary.jitterSeed = static_cast<unsigned>(std::strtoul(argv[10], nullptr, 10));
  const double radius = argc == 12 ? std::atof(argv[11]) : 1e-3;
  const bool writeProfile = argc >= 10 && std::strcmp(argv[9], "-") != 0;
  if ((dim != 2 && dim != 3) || !(radiusOverDx >= 2) || !(endTime > 0) || (gasRatio < 1 && gasRatio != 0) ||
      !(vary.strengthFactor > 0) || !(vary.cutoffOverDx >= 2) || !(radius > 0)) {
    std::cerr << "static_droplet_scan: DIM 2 or 3, R/dx >= 2, END_TIME > 0, GAS_RATIO 0, >= 1 or cohesive, STRENGTH > 0, "
                 "H_PF/DX >= 2, RADIUS > 0\n";
    return 2;
  }
  const auto around = cohesiveGas    ? droplet::Surroundings::AirAtDensityRatio1
                      : gasRatio > 0 ? droplet::Surroundings::AirAtDensityRatio1000
                                     : droplet::Surroundings::Vacuum;
  std::cout << kHeader << "\n";
  try {
    const auto r = droplet::runStaticDroplet(dim, radiusOverDx, endTime, around, radius, vary);
    std::cout << "completed," << r.laplaceRatio << ',' << r.relativeSpread << ',' << r.spuriousSpeed << ','
              << r.closestLiquidPair << ',' << r.worstGasDensityError << ',' << r.particles << ',' << r.steps << ",\"\"," << r.interiorPressure << ','
              << r.laplacePressure << "\n";
    if (writeProfile) droplet::writeProfileCsv(r, argv[9]);
  } catch (const sph::UnstableRunError& e) {
    std::cout << "unstable,,,,,,," << e.step() << ',' << csvQuoted(e.what()) << ",,\n";
  }
  return 0;
}
