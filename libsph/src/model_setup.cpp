#include "sph/model_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph {

namespace {

template <class... Args>
std::string format(const char* pattern, Args... args) {
  const int n = std::snprintf(nullptr, 0, pattern, args...);
  std::string text(static_cast<std::size_t>(std::max(n, 0)), '\0');
  std::snprintf(text.data(), text.size() + 1, pattern, args...);
  return text;
}

// The strength_cutoff stability map (docs/validation.md): a drop holds while the cohesion's bulk
// pressure stays below about 0.15 of the Tait stiffness ρ c0²/γ; at 0.4 it clusters.
constexpr Real kMostCohesionOverStiffness = 0.15;

}  // namespace

ModelSetup setUpModel(const ModelInputs& in) {
  ModelSetup out;
  const LiquidInputs& liquid = in.liquid;
  const SurfaceTensionRegistry models = builtInSurfaceTensionModels();
  const bool tension = liquid.surfaceTension > 0;

  Material water;
  water.name = liquid.name;
  water.referenceDensity = liquid.density;
  water.dynamicViscosity = liquid.viscosity;
  water.artificialViscosity = liquid.artificialViscosity;
  water.bordersVacuum = !in.gas;

  // Numerical sound speed: ten times the fastest speed the scene can produce.
  Real fastest = 0;
  std::string reason;
  auto consider = [&](Real speed, const std::string& what) {
    if (speed > fastest) fastest = speed, reason = what;
  };
  for (const auto& s : in.speeds) consider(s.speed, s.what);
  if (tension && in.dropletRadius > 0)
    consider(std::sqrt(2 * liquid.surfaceTension / (liquid.density * in.dropletRadius)), "the capillary speed sqrt(2 sigma/(rho R))");
  // The model's cohesion holds the bulk at a pressure (7.06 σ/H_pf for the cosine) above any Laplace
  // jump at any resolution; c0 must keep the compression it causes near 1 %.
  SurfaceTensionInputs cohesion;
  cohesion.spacing = in.spacing;
  cohesion.cutoffOverSpacing = in.pairwiseCutoffRatio;
  cohesion.surfaceTension = liquid.surfaceTension;
  out.cohesionPressure = tension ? models.model(in.surfaceTensionModel).bulkPressure(cohesion) : 0;
  if (out.cohesionPressure > 0)
    consider(std::sqrt(out.cohesionPressure / liquid.density), "the speed of the cohesion's bulk pressure sqrt(p_cohesion/rho)");
  out.fastestSpeed = fastest;
  if (liquid.soundSpeed) {
    water.soundSpeed = *liquid.soundSpeed;
    out.soundSpeedReason = "given in the scene";
    const Real stiffness = liquid.density * water.soundSpeed * water.soundSpeed / water.taitExponent;
    if (out.cohesionPressure > kMostCohesionOverStiffness * stiffness)
      out.warnings.push_back(
          {"sound_speed",
           format("sound_speed = %g m/s is low for this surface tension: the PF-SPH cohesion's bulk pressure is %.2f of the "
                  "liquid's stiffness, and drops cluster from about 0.4 (raise it to %.3g m/s or more)",
                  water.soundSpeed, out.cohesionPressure / stiffness,
                  std::sqrt(out.cohesionPressure / kMostCohesionOverStiffness * water.taitExponent / liquid.density))});
  } else {
    water.soundSpeed = 10 * std::max(fastest, Real(0.1));
    out.soundSpeedReason = "10 x " + reason;
  }
  out.materials.push_back(water);
  if (in.gas) {
    Material gas;
    gas.name = in.gas->name;
    gas.referenceDensity = in.gas->density;
    gas.dynamicViscosity = in.gas->viscosity;
    gas.taitExponent = 1.4;
    gas.soundSpeed = equalStiffnessSoundSpeed(water, gas.referenceDensity, gas.taitExponent);
    gas.bordersVacuum = false;
    out.materials.push_back(gas);
  }

  SolverSettings& settings = out.settings;
  settings.dimension = in.dimension;
  settings.particleSpacing = in.spacing;
  settings.smoothingLengthRatio = in.smoothingLengthRatio;
  settings.timeStep.acoustic *= in.timeStepFactor;
  settings.timeStep.viscous *= in.timeStepFactor;
  settings.timeStep.force *= in.timeStepFactor;
  settings.timeStep.capillary *= in.timeStepFactor;
  settings.gravity = in.gravity;
  settings.wallNoSlip = in.wallNoSlip;
  // Without cohesion a free surface is best served by continuity density. Pair-force runs keep the
  // seed's summation (eq. 4): with continuity the Laplace jump is right once λ_eff is applied, but the
  // contact angles move far towards non-wetting (90° → 106°, 120° → 156°, measured), while summation
  // keeps them within a few degrees at 60°–90° (docs/ARCHITECTURE.md, "Surface tension"). With a gas,
  // summation with per-phase reference densities keeps both sides of a 1000:1 interface right. A
  // model may ask for its own free-surface density (the continuum surface force needs continuity).
  settings.densityUpdate = in.density  ? *in.density
                           : in.gas    ? DensityUpdate::Summation
                           : tension   ? models.model(in.surfaceTensionModel).freeSurfaceDensity()
                                       : DensityUpdate::Continuity;
  if (tension) {
    SurfaceTensionInputs t;
    t.dimension = in.dimension;
    t.kernel = settings.kernel;
    t.smoothingOverSpacing = settings.smoothingLengthRatio;
    t.spacing = in.spacing;
    t.cutoffOverSpacing = in.pairwiseCutoffRatio;
    t.density = settings.densityUpdate;
    t.surroundings = in.gas ? LiquidSurroundings::Gas : LiquidSurroundings::Vacuum;
    t.phases = in.gas ? 2 : 1;  // the gas, phase 1, carries no pairwise force
    t.surfaceTension = liquid.surfaceTension;
    t.contactAngles = in.contactAngles;
    SurfaceTensionSetup setup = models.model(in.surfaceTensionModel).build(t);
    if (!setup.calibration.measured)
      out.warnings.push_back(
          {"surface_tension",
           format("the surface tension is not calibrated for this set-up (%s, %s density, %s, h/dx = %g, H_pf/dx = %g): %s "
                  "(docs/ARCHITECTURE.md, 'Surface tension')",
                  in.surfaceTensionModel.c_str(), settings.densityUpdate == DensityUpdate::Summation ? "summation" : "continuity",
                  in.gas ? "in gas" : "free surface", settings.smoothingLengthRatio, in.pairwiseCutoffRatio,
                  in.gas || in.surfaceTensionModel != kDefaultSurfaceTensionModel
                      ? "sigma is not checked for it"
                      : "measured, the effective sigma is 0.95-1.06 x sigma on a flat slab and 1.05-1.07 x on the "
                        "validation's static droplets (R/dx = 10-16, mean of five packings; docs/validation.md, section 4)")});
    settings.pairwise = std::move(setup.pairwise);
    settings.surfaceForce = setup.surfaceForce;
  }
  return out;
}

}  // namespace sph
