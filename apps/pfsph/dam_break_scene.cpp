#include "dam_break_scene.hpp"

#include <cmath>
#include <stdexcept>

#include "sph/lattice.hpp"
#include "sph/model_setup.hpp"
#include "wall/primitives.hpp"

namespace pfsph_app {

Scene makeDamBreak(const DamBreakParameters& p) {
  if (!(p.dx > 0) || p.dx > 0.25 * std::min(p.columnLength, p.columnHeight))
    throw std::invalid_argument("dam break: --dx must be positive and at most a quarter of the column size");
  const double g = 9.81;
  // The model as a scene file would set it up (sph/model_setup.hpp): no surface tension, so
  // continuity density; c0 = 10 × the free-fall speed from the column top (density error ~1 %).
  sph::ModelInputs model;
  model.spacing = p.dx;
  model.liquid = {"water", 1000, 1.0e-3, 0, p.artificialViscosity, std::nullopt};
  model.speeds = {{std::sqrt(2 * g * p.columnHeight), "the free-fall speed from the column top"}};
  model.gravity = sph::Vec3(0, 0, -g);
  const sph::ModelSetup setup = sph::setUpModel(model);
  const sph::Material& water = setup.materials.front();

  Scene scene;
  scene.solver = std::make_unique<sph::Solver>(setup.settings, sph::MaterialTable(setup.materials), sph::Domain{});
  const sph::Vec3 tankLower = sph::Vec3::Zero();
  const sph::Vec3 tankUpper(p.tankLength, p.tankWidth, p.tankHeight);
  const double mass = sph::latticeParticleMass(water.referenceDensity, p.dx, 3);
  sph::GlobalId id = 0;
  for (const auto& x : sph::latticePoints(tankLower, sph::Vec3(p.columnLength, p.tankWidth, p.columnHeight), p.dx, 3))
    scene.solver->fluid().add(x, sph::Vec3::Zero(), mass, 0, id++);
  scene.tank = std::make_unique<wall::ParticleWall>("tank");
  const int layers = static_cast<int>(std::ceil(scene.solver->kernel().supportRadius() / p.dx));
  wall::addTank(*scene.tank, tankLower, tankUpper, layers, p.dx, 3, /*openTop=*/true, 0);
  scene.solver->addWall(*scene.tank);
  return scene;
}

}  // namespace pfsph_app
