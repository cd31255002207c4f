// Scratch driver (not a ctest) for the contact-angle cases:
//   one sessile drop: `sessile_scan θ0 R0/dx end_time pairForceInWallPressure(0|1) continuity(0|1)
//                      [initial cap angle, deg] [dimension] [profile.csv] [viscosity, Pa s] [no-slip (0|1)] [wall spacing / dx] [c0, m/s] [guard (0|1)] [anneal / √(σ/ρR0)] [anneal friction time, s] [H_pf/dx] [h/dx] [time-step scale] [jitter seed]`;
//   one ridge on a tube (tests/wall/part_wettability.hpp): `sessile_scan ridge θ0 R0/dx end_time [H_pf/dx h/dx]`;
//   a free drop started as an ellipse, or in 3D a spheroid (elliptic_drop.hpp):
//     `sessile_scan ellipse e R0/dx end_time viscosity [anneal] [c0, m/s] [H_pf/dx] [continuity (0|1)] [quarter (1) | whole drop (0)] [h/dx] [dimension 2|3] [quartic zero q0 (0: cosine) | attractive | csf] [shifting A (0: off)] [time-step scale]`;
//   a standing capillary wave on a flat free surface (capillary_wave.hpp), printing t and a(t):
//     `sessile_scan wave L/dx periods [amplitude a0/L] [viscosity] [model] [H_pf/dx] [continuity (0|1)] [c0 factor] [h/dx] [shifting A] [gravity g: a gravity wave without surface tension] [wavelength, m] [settling time, s]`;
//   a periodic bulk under the Kolmogorov force (shear_creep.hpp), printing the response u0 over the
//   Newtonian one: `sessile_scan creep L/dx τ0/(σ/R) [pair forces (0|1)] [p_b, Pa (−1: the pair law's cohesion pressure)] [H_pf/dx] [h/dx] [c0, m/s (−1: scene rule)] [viscosity] [quartic zero q0 (0: cosine) | attractive] [viscous times] [jitter/dx] [dimension 2|3]`;
//   a flat slab with the continuum λ (flat_slab.hpp), which measures λ_eff/λ for
//   sph/pairwise_calibration.hpp: `sessile_scan slab dimension vacuum|gas|cohesive_gas H_pf/dx seed [summation (0|1)] [end time, s] [cosine|attractive]`
//   (a free-surface slab has continuity density unless summation is 1; with an end time every sample is printed);
//   a flat film on a wall (wall_film.hpp), the contact angle's flat-interface limit by the pressure tensor:
//     `sessile_scan film θ0 dimension H_pf/dx end_time [thickness/dx] [h/dx] [anneal speed, m/s] [jitter / dx] [pair force in the wall pressure (0|1)]`.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <numbers>

#include "../wall/part_wettability.hpp"
#include "capillary_wave.hpp"
#include "elliptic_drop.hpp"
#include "flat_slab.hpp"
#include "sessile_drop.hpp"
#include "shear_creep.hpp"
#include "wall_film.hpp"

// A profile argument: "attractive", a quartic's zero q0 > 0, or 0 for the cosine (left as it is).
static void readProfile(const char* arg, sph::PairForceProfile& profile, sph::Real& repulsiveCore) {
  if (std::strcmp(arg, "attractive") == 0) {
    profile = sph::PairForceProfile::Attractive;
  } else if (std::atof(arg) > 0) {
    profile = sph::PairForceProfile::Quartic;
    repulsiveCore = std::atof(arg);
  }
}

int main(int argc, char** argv) {
  if (argc >= 4 && std::strcmp(argv[1], "wave") == 0) {
    capillary_wave::WaveOptions o;
    o.wavelengthOverDx = std::atof(argv[2]);
    o.periods = std::atof(argv[3]);
    if (argc > 4) o.amplitude = std::atof(argv[4]);
    if (argc > 5) o.viscosity = std::atof(argv[5]);
    if (argc > 6) o.model = argv[6];
    if (argc > 7) o.cutoffOverDx = std::atof(argv[7]);
    if (argc > 8 && std::atoi(argv[8]) != 0) o.density = sph::DensityUpdate::Continuity;
    if (argc > 9) o.soundSpeedFactor = std::atof(argv[9]);
    if (argc > 10) o.smoothingOverDx = std::atof(argv[10]);
    if (argc > 11) o.shifting = std::atof(argv[11]);
    if (argc > 12) o.gravity = std::atof(argv[12]);
    if (argc > 13) o.wavelength = std::atof(argv[13]);
    if (argc > 14) o.settleTime = std::atof(argv[14]);
    const auto run = capillary_wave::runCapillaryWave(o);
    std::cout << "# omega0 " << run.omega0 << " calibration " << run.calibration << "\nt,a,kinetic,mode_kinetic,mean_ux,mean_uy\n";
    for (const auto& x : run.samples) std::cout << x.time << "," << x.amplitude << "," << x.kinetic << "," << x.modeKinetic << "," << x.meanVelocity.x() << "," << x.meanVelocity.y() << "\n";
    const auto w = capillary_wave::analyseWave(run.samples);
    std::cerr << "wave: " << w.zeroCrossings << " zero crossings, omega " << w.omega << " rad/s, decay " << w.decay
              << " 1/s, second half's mean a/a0 " << w.frozenAt << "\n";
    return 0;
  }
  if (argc >= 4 && std::strcmp(argv[1], "creep") == 0) {
    shear_creep::CreepOptions o;
    o.boxOverDx = std::atof(argv[2]);
    o.stress = std::atof(argv[3]);
    if (argc > 4) o.pairForces = std::atoi(argv[4]) != 0;
    if (argc > 5) o.bulkPressure = std::atof(argv[5]);
    if (argc > 6) o.cutoffOverDx = std::atof(argv[6]);
    if (argc > 7) o.smoothingOverDx = std::atof(argv[7]);
    if (argc > 8) o.soundSpeed = std::atof(argv[8]);
    if (argc > 9) o.viscosity = std::atof(argv[9]);
    if (argc > 10) readProfile(argv[10], o.profile, o.repulsiveCore);
    if (argc > 11) o.viscousTimes = std::atof(argv[11]);
    if (argc > 12) o.jitter = std::atof(argv[12]);
    if (argc > 13) o.dimension = std::atoi(argv[13]);
    const auto r = shear_creep::runShearCreep(o);
    std::cout << "response " << r.response << " noise " << r.noise << " newtonian_u0 " << r.newtonian << "\n";
    return 0;
  }
  if (argc >= 6 && std::strcmp(argv[1], "ellipse") == 0) {
    elliptic_drop::EllipticDropOptions o;
    o.elongation = std::atof(argv[2]);
    o.radiusOverDx = std::atof(argv[3]);
    o.endTime = std::atof(argv[4]);
    o.viscosity = std::atof(argv[5]);
    if (argc > 6) o.anneal = std::atof(argv[6]);
    if (argc > 7) o.soundSpeed = std::atof(argv[7]);
    if (argc > 8) o.cutoffOverDx = std::atof(argv[8]);
    if (argc > 9 && std::atoi(argv[9]) != 0) o.density = sph::DensityUpdate::Continuity;
    if (argc > 10) o.quarter = std::atoi(argv[10]) != 0;
    if (argc > 11) o.smoothingLengthRatio = std::atof(argv[11]);
    if (argc > 12) o.dimension = std::atoi(argv[12]);
    if (argc > 13 && std::strcmp(argv[13], "csf") == 0) o.model = argv[13];
    else if (argc > 13) readProfile(argv[13], o.profile, o.repulsiveCore);
    if (argc > 14) o.shifting = std::atof(argv[14]);
    if (argc > 15) o.timeStepScale = std::atof(argv[15]);
    for (const auto& a : elliptic_drop::runEllipticDrop(o))
      std::cout << "t " << a.time << " aspect " << a.aspect << " umax " << a.maxSpeed << "\n";
    return 0;
  }
  if (argc >= 6 && argc <= 11 && std::strcmp(argv[1], "film") == 0) {
    wall_film::FilmOptions o;
    o.targetDeg = std::atof(argv[2]);
    o.dimension = std::atoi(argv[3]);
    o.cutoffOverDx = std::atof(argv[4]);
    o.endTime = std::atof(argv[5]);
    if (argc > 6) o.thicknessOverDx = std::atoi(argv[6]);
    if (argc > 7) o.smoothingOverDx = std::atof(argv[7]);
    if (argc > 8) o.annealSpeed = std::atof(argv[8]);
    if (argc > 9) o.jitter = std::atof(argv[9]);
    if (argc > 10) o.pairForceInWallPressure = std::atoi(argv[10]) != 0;
    const auto r = wall_film::runWallFilm(o);
    for (const auto& x : r.samples)
      std::cout << "t " << x.time << " sigma_top/sigma " << x.topTension << " tau_wall/sigma " << x.wallTension << " cos_flat "
                << x.flatCosine << "\n";
    std::cout << "film theta0 " << argv[2] << " " << argv[3] << "D H_pf/dx " << argv[4] << ": cos_flat " << r.flatCosine << " (target "
              << r.targetCosine << ", samples within " << r.cosineSpread << ", angle "
              << std::acos(std::clamp(r.flatCosine, -1.0, 1.0)) * 180 / std::numbers::pi << " deg), sigma_top/sigma " << r.topTension
              << ", tau_wall/sigma " << r.wallTension << " (pairwise " << r.wallTensionPairwise << ", pressure " << r.wallTensionPressure
              << "), wall moments/sigma: pairwise " << r.pairwiseMoment << " pressure " << r.pressureMoment << ", adhesion energy/sigma "
              << r.adhesionEnergy << " (continuum " << 1 + r.targetCosine << "), bulk p_T/(sigma/H) " << r.bulkTangential
              << ", first layer at " << r.firstLayerHeight << " dx, " << r.particles << " particles, " << r.steps << " steps, guard bounces "
              << r.guardBounces << "\n";
    return 0;
  }
  if (argc >= 6 && argc <= 9 && std::strcmp(argv[1], "slab") == 0) {
    const auto around = std::strcmp(argv[3], "gas") == 0            ? sph::LiquidSurroundings::Gas
                        : std::strcmp(argv[3], "cohesive_gas") == 0 ? sph::LiquidSurroundings::CohesiveGas
                                                                    : sph::LiquidSurroundings::Vacuum;
    const auto density = argc > 6 && std::atoi(argv[6]) != 0 ? sph::DensityUpdate::Summation : sph::DensityUpdate::Continuity;
    const sph::Real endTime = argc > 7 ? std::atof(argv[7]) : 0.008;
    const auto r = slab::runSlab(around,
                                 static_cast<unsigned>(std::atoi(argv[5])), std::atoi(argv[2]), false, 1000, std::atof(argv[4]),
                                 density, endTime,
                                 argc > 8 && std::strcmp(argv[8], "attractive") == 0 ? sph::PairForceProfile::Attractive
                                                                                     : sph::PairForceProfile::Cosine);
    if (argc > 7)
      for (std::size_t k = 0; k < r.sampleTimes.size(); ++k)
        std::cout << "t " << r.sampleTimes[k] << " lambda_eff/lambda " << r.sampleRatios[k] << "\n";
    std::cout << "slab " << argv[2] << "D " << argv[3] << " H_pf/dx " << argv[4] << " seed " << argv[5]
              << ": lambda_eff/lambda = " << r.ratio << " (samples within " << r.spread << "), " << r.particles
              << " particles, " << r.steps << " steps\n";
    return 0;
  }
  if ((argc == 5 || argc == 7) && std::strcmp(argv[1], "ridge") == 0) {
    part_wettability::Supports supports;
    if (argc == 7) supports = {std::atof(argv[5]), std::atof(argv[6])};
    const auto r = part_wettability::runRidgeOnTube(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), supports);
    std::cout << "ridge theta0 " << argv[2] << " R0/dx " << argv[3] << " end " << argv[4] << ": " << r.angleDeg
              << " deg, contact at " << r.contactHalfAngleDeg << " (reference " << r.referenceHalfAngleDeg
              << "), arc radius/ref " << r.arcRadius << ", centre/ref " << r.arcCentre << ", umax " << r.maxSpeedLate
              << ", guard bounces " << r.guardBounces << "\n";
    return 0;
  }
  if (argc < 6) {
    std::cerr << "usage: sessile_scan theta0_deg R0_over_dx end_time_s pair_in_wall_pressure continuity\n";
    return 2;
  }
  sessile::SessileOptions o;
  o.pairForceInWallPressure = std::atoi(argv[4]) != 0;
  if (std::atoi(argv[5]) != 0) o.density = sph::DensityUpdate::Continuity;
  if (argc > 6) o.initialCapAngleDeg = std::atof(argv[6]);
  if (argc > 7) o.dimension = std::atoi(argv[7]);
  if (argc > 8 && std::strcmp(argv[8], "-") != 0) o.profileCsv = argv[8];
  if (argc > 9) o.viscosity = std::atof(argv[9]);
  if (argc > 10) o.wallNoSlip = std::atoi(argv[10]) != 0;
  if (argc > 11) o.wallSpacingRatio = std::atof(argv[11]);
  if (argc > 12) o.soundSpeed = std::atof(argv[12]);
  if (argc > 13) o.noPenetrationGuard = std::atoi(argv[13]) != 0;
  if (argc > 14) o.annealSpeed = std::atof(argv[14]);
  if (argc > 15) o.annealFrictionTime = std::atof(argv[15]);
  if (argc > 16) o.cutoffOverDx = std::atof(argv[16]);
  if (argc > 17) o.smoothingOverDx = std::atof(argv[17]);
  if (argc > 18) o.timeStepScale = std::atof(argv[18]);
  if (argc > 19) o.jitterSeed = static_cast<unsigned>(std::strtoul(argv[19], nullptr, 10));
  const auto r = sessile::runSessileDrop(std::atof(argv[1]), std::atof(argv[2]), std::atof(argv[3]), o);
  std::cout << "theta0 " << argv[1] << " fit " << r.fittedAngleDeg << " volume " << r.volumeAngleDeg << " equimolar " << r.equimolarAngleDeg << " a/R0 "
            << r.baseRadius << " fitted a/R0 " << r.fittedBaseRadius << " equimolar a/R0 " << r.equimolarBaseRadius << " offset/dx " << r.surfaceOffset << " target " << r.targetBaseRadius << " fit centre " << r.fitCentreUp << " fit radius " << r.fitRadius << " umax " << r.maxSpeedLate << " N " << r.particles << " line force/sigma: pressure " << r.linePressureForce << " pairwise " << r.linePairwiseForce
            << " guard bounces " << r.guardBounces << "\n";
}
