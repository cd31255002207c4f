#include "sph/surface_tension.hpp"

#include <cmath>
#include <stdexcept>

namespace sph {

PairwiseSurfaceTension::PairwiseSurfaceTension(std::string name, PairForceProfile profile, Real repulsiveCore)
    : name_(std::move(name)), profile_(profile), repulsiveCore_(repulsiveCore) {
  PairForceLaw(profile, 1, repulsiveCore).lambda(3);  // refuses a law without cohesion now, not at the first scene
}

std::string PairwiseSurfaceTension::summary() const {
  if (profile_ == PairForceProfile::Cosine)
    return "pairwise force cos(3 pi r / 2H) (Tartakovsky & Panchenko 2016, the seed paper's eq. 7)";
  if (profile_ == PairForceProfile::Attractive)
    return "pairwise attraction -q (1 - q)^3, no repulsive core (Nugent & Posch 2000)";
  return "pairwise force (1 - q)^2 (1 + 2q + c q^2), zero at q = " + std::to_string(repulsiveCore_) +
         " and flat at the cutoff (Whebell et al. 2025)";
}

SurfaceTensionSetup PairwiseSurfaceTension::build(const SurfaceTensionInputs& in) const {
  if (!(in.spacing > 0)) throw std::invalid_argument("surface tension: the particle spacing must be positive");
  if (!(in.cutoffOverSpacing > 0)) throw std::invalid_argument("surface tension: the pairwise cutoff ratio must be positive");
  SurfaceTensionSetup out;
  out.model = name_;
  out.calibration = lambdaCalibration(in.dimension, in.kernel, in.smoothingOverSpacing, in.cutoffOverSpacing, in.density,
                                      in.surroundings, profile_);
  const Real latticeDensity = 1 / std::pow(in.spacing, in.dimension);
  WettingInputs w;
  w.dimension = in.dimension;
  w.cutoff = in.cutoffOverSpacing * in.spacing;
  w.profile = profile_;
  w.repulsiveCore = repulsiveCore_;
  w.phases = in.phases;
  w.liquidPhase = in.liquidPhase;
  w.surfaceTension = in.surfaceTension;
  w.liquidNumberDensity = latticeDensity;
  w.contactAngles = in.contactAngles;
  w.wallNumberDensity = in.wallNumberDensity.empty() ? std::vector<Real>(in.contactAngles.size(), latticeDensity)
                                                     : in.wallNumberDensity;
  w.lambda = out.calibration.factor * PairForceLaw(profile_, w.cutoff, repulsiveCore_).lambda(in.dimension);
  out.pairwise = wettingTable(w);
  return out;
}

Real PairwiseSurfaceTension::bulkPressure(const SurfaceTensionInputs& in) const {
  if (!(in.spacing > 0)) throw std::invalid_argument("surface tension: the particle spacing must be positive");
  const PairForceLaw law(profile_, in.cutoffOverSpacing * in.spacing, repulsiveCore_);
  return -in.surfaceTension * law.virial(in.dimension) / law.lambda(in.dimension);
}

std::string ContinuumSurfaceTension::summary() const {
  return "continuum surface force -sigma kappa n on the colour gradient (Brackbill et al. 1992, Morris 2000; curvature "
         "normalised as in Adami et al. 2010), continuity density, no contact angle at walls; at a free surface it "
         "needs a viscous liquid (unstable at water's viscosity, docs/validation.md)";
}

SurfaceTensionSetup ContinuumSurfaceTension::build(const SurfaceTensionInputs& in) const {
  if (!(in.spacing > 0)) throw std::invalid_argument("surface tension: the particle spacing must be positive");
  if (!in.contactAngles.empty())
    throw std::invalid_argument("surface tension: the csf model imposes no contact angle at walls; a scene with wall "
                                "surfaces needs a pairwise model (" + std::string(kDefaultSurfaceTensionModel) + ")");
  SurfaceTensionSetup out;
  out.model = name();
  out.surfaceForce.enabled = in.surfaceTension > 0;
  out.surfaceForce.liquidPhase = in.liquidPhase;
  out.surfaceForce.surfaceTension = in.surfaceTension;
  out.surfaceForce.freeSurface = in.surroundings == LiquidSurroundings::Vacuum;
  return out;
}

void SurfaceTensionRegistry::add(std::unique_ptr<SurfaceTensionModel> model) {
  for (const auto& m : models_)
    if (m->name() == model->name()) throw std::invalid_argument("surface-tension model '" + model->name() + "' is registered twice");
  models_.push_back(std::move(model));
}

const SurfaceTensionModel& SurfaceTensionRegistry::model(std::string_view name) const {
  for (const auto& m : models_)
    if (m->name() == name) return *m;
  std::string known;
  for (const auto& m : models_) known += (known.empty() ? "" : ", ") + m->name();
  throw std::invalid_argument("unknown surface-tension model '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> SurfaceTensionRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& m : models_) out.push_back(m->name());
  return out;
}

SurfaceTensionRegistry builtInSurfaceTensionModels() {
  SurfaceTensionRegistry registry;
  registry.add(std::make_unique<PairwiseSurfaceTension>(kDefaultSurfaceTensionModel, PairForceProfile::Cosine));
  registry.add(std::make_unique<PairwiseSurfaceTension>("pairwise_quartic", PairForceProfile::Quartic));
  registry.add(std::make_unique<ContinuumSurfaceTension>());
  return registry;
}

}  // namespace sph
