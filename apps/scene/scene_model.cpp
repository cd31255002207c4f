// The model of a scene: the first droplet's dimensionless numbers and the solver's configuration
// from the scene's physical inputs (scene_assembly.hpp).
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/core.h>

#include "scene_assembly.hpp"

namespace pfsph_scene {

namespace {

// The drop radius over H_pf beyond which the packing's yield holds a resting drop short of its
// contact angle: at H_pf = 4 dx, R0/dx = 10 reads within 10° (the reduced validation), 12 leaves the
// 90° drop at 82.0° and 16 the 30° cap at 40.1° (docs/ARCHITECTURE.md, "A wide cutoff with the default kernel").
constexpr Real kYieldFreeRadiusOverCutoff = 2.5;

}  // namespace

void measureDroplet(const SceneDescription& s, BuiltScene& built) {
  const Real dx = s.dx;
  const FluidSpec& liquid = s.fluids.front();
  SceneNumbers& num = built.numbers;
  sph::GlobalId bodyFirstId = 0;
  for (std::size_t k = 0; k < s.bodies.size(); bodyFirstId += static_cast<sph::GlobalId>(built.fluidParticlesPerBody[k]), ++k) {
    const auto& b = s.bodies[k];
    if (b.shape != BodySpec::Shape::Sphere) continue;
    num.haveDroplet = true;
    num.firstId = bodyFirstId;  // the seeds are numbered body by body (below)
    num.particles = built.fluidParticlesPerBody[k];
    num.centre = b.centre;
    if (b.velocity.norm() > 0) num.axis = b.velocity.normalized();
    else if (s.gravity.norm() > 0) num.axis = s.gravity.normalized();
    num.diameter = b.diameter;
    num.speed = b.velocity.norm();
    num.particlesPerRadius = 0.5 * b.diameter / dx;
    const Real rho = liquid.density, mu = liquid.viscosity, sigma = liquid.surfaceTension, D = b.diameter, U = num.speed;
    if (sigma > 0) {
      num.weber = rho * U * U * D / sigma;
      num.ohnesorge = mu / std::sqrt(rho * sigma * D);
      num.bond = rho * s.gravity.norm() * D * D / sigma;
      num.capillary = mu * U / sigma;
    }
    num.reynolds = mu > 0 ? rho * U * D / mu : 0;
    break;
  }
  if (num.haveDroplet && num.particlesPerRadius < 10)
    built.warnings.push_back(fmt::format("the droplet has {:.1f} particles per radius; surface tension and contact angles "
                                         "need about 10 or more", num.particlesPerRadius));

}

sph::ModelSetup setUpSceneModel(const SceneDescription& s, const sph::Domain& domain, BuiltScene& built) {
  const FluidSpec& liquid = s.fluids.front();
  const SceneNumbers& num = built.numbers;
  // The speeds the scene can produce, from which the model set-up chooses the sound speed.
  sph::ModelInputs model;
  for (const auto& b : s.bodies) model.speeds.push_back({b.velocity.norm(), "the bodies' initial speed"});
  for (const auto& w : s.walls)
    if (w.motion.kind == MotionSpec::Kind::Free) model.speeds.push_back({w.motion.vector.norm(), "the free walls' initial speed"});
  model.speeds.push_back({std::sqrt(2 * s.gravity.norm() * (domain.upper - domain.lower).dot(s.gravity.normalized().cwiseAbs())),
                          "the free-fall speed over the domain's height"});
  if (num.haveDroplet) model.dropletRadius = 0.5 * num.diameter;
  // Surfaces: one global id per (wall, STL surface), each with its contact angle.
  std::vector<Real> angles;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const auto& mesh = *built.meshes[k];
    for (std::size_t m = 0; m < mesh.surfaceNames().size(); ++m) {
      const std::string& surface = mesh.surfaceNames()[m];
      built.surfaceNames.push_back(s.walls[k].name + "/" + surface);
      built.surfaceAreas.push_back(mesh.area(static_cast<int>(m)));
      const auto it = s.walls[k].surfaceContactAngleDegrees.find(surface);
      std::optional<Real> angle = it != s.walls[k].surfaceContactAngleDegrees.end() ? std::optional<Real>(it->second)
                                                                                       : s.walls[k].contactAngleDegrees;
      if (!angle && liquid.surfaceTension > 0)
        failAt(s, s.walls[k].line, wallKey(k) + ".contact_angle",
             "surface '" + surface + "' needs a contact angle (the liquid has surface tension)");
      angles.push_back((angle ? *angle : 90.0) * std::numbers::pi / 180);
    }
  }
  model.dimension = 3;
  model.spacing = s.dx;
  model.smoothingLengthRatio = s.smoothingLengthRatio;
  model.pairwiseCutoffRatio = s.pairwiseCutoffRatio;
  model.surfaceTensionModel = s.surfaceTensionModel;
  model.liquid = {liquid.name, liquid.density, liquid.viscosity, liquid.surfaceTension, liquid.artificialViscosity, liquid.soundSpeed};
  if (s.gas) model.gas = sph::GasInputs{s.gas->name, s.gas->density, s.gas->viscosity};
  model.contactAngles = angles;
  model.gravity = s.gravity;
  model.timeStepFactor = s.timeStepFactor;
  model.wallNoSlip = s.wallNoSlip;
  sph::ModelSetup setup;
  try {
    setup = sph::setUpModel(model);
  } catch (const std::invalid_argument& e) {
    failAt(s, s.surfaceTensionModelLine, "models.surface_tension", e.what());
  }
  built.soundSpeedReason = setup.soundSpeedReason;
  for (const auto& w : setup.warnings) built.warnings.push_back(w.about == "sound_speed" ? "fluids[0]." + w.message : w.message);
  if (liquid.surfaceTension > 0) {
    // A resting drop's shape is held by the particle packing's yield, whose hold grows with R/H_pf
    // (at H_pf = R/2 the 30° cap at R/dx = 16 reaches 30.7°).
    if (num.haveDroplet && !angles.empty() && num.particlesPerRadius > kYieldFreeRadiusOverCutoff * s.pairwiseCutoffRatio)
      built.warnings.push_back(fmt::format(
          "the droplet's radius is {:.1f} pairwise cutoffs (resolution.pairwise_cutoff_ratio = {}): a drop that comes to "
          "rest on a wall stops short of its contact angle beyond about {}; for static wetting, pairwise_cutoff_ratio = "
          "{:.1f} (half the particles per radius) lets it reach it, at {:.1f} x the pairwise cost (impacts are validated "
          "at 4)",
          num.particlesPerRadius / s.pairwiseCutoffRatio, s.pairwiseCutoffRatio, kYieldFreeRadiusOverCutoff,
          0.5 * num.particlesPerRadius, std::pow(0.5 * num.particlesPerRadius / s.pairwiseCutoffRatio, 3)));
  }

  return setup;
}

}  // namespace pfsph_scene
