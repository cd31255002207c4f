// Scene builder (scene_builder.hpp): the steps of scene_assembly.hpp in order.
#include "scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "scene_assembly.hpp"
#include "scene_memory.hpp"
#include "sph/lattice.hpp"

namespace pfsph_scene {

BuiltScene buildScene(const SceneDescription& s) {
  BuiltScene built;
  // Walls as meshes first: the fluid is placed against them.
  loadWallMeshes(s, built);
  refuseBeyondMemoryFromShapes(s, built);
  SeededLiquid liquid = seedLiquid(s, built);
  measureDroplet(s, built);
  sph::Domain domain = sceneDomain(s, built, liquid.seeds);
  const std::vector<Vec3> gasSeeds = s.gas ? seedGas(s, liquid, domain, built) : std::vector<Vec3>{};
  const sph::ModelSetup setup = setUpSceneModel(s, domain, built);

  built.solver = std::make_unique<sph::Solver>(setup.settings, sph::MaterialTable(setup.materials), domain);
  const Real mass = sph::latticeParticleMass(s.fluids.front().density, s.dx, 3);
  sph::GlobalId id = 0;
  for (const auto& seed : liquid.seeds) built.solver->fluid().add(seed.x, seed.u, mass, 0, id++);
  const Real gasMass = s.gas ? sph::latticeParticleMass(setup.materials[1].referenceDensity, s.dx, 3) : 0;
  for (const auto& x : gasSeeds) built.solver->fluid().add(x, Vec3::Zero(), gasMass, 1, id++);

  const std::vector<wall::MassProperties> freeMass = prepareBodies(s, setup.fastestSpeed, built);
  const int layers = static_cast<int>(std::ceil(std::max(built.solver->kernel().supportRadius(), setup.settings.pairwise.cutoff()) / s.dx));
  addWallParticles(s, domain, layers, freeMass, built);

  double wallParticles = 0;
  for (const auto& w : built.walls) wallParticles += static_cast<double>(w->size());
  built.memory = estimateMemory(*built.solver, wallParticles);
  // The lists index their entries with 32-bit integers.
  if (std::max({built.memory.listEntries, built.memory.fluidWallEntries}) >= static_cast<double>(std::numeric_limits<sph::Index>::max()))
    failAt(s, s.resolutionLine, "resolution",
         fmt::format("the neighbour lists would hold {:.3g} entries, more than the {:.3g} they can index: a coarser dx, or smaller "
                     "smoothing_length_ratio or pairwise_cutoff_ratio (the entries per particle grow as their cube)",
                     std::max(built.memory.listEntries, built.memory.fluidWallEntries),
                     static_cast<double>(std::numeric_limits<sph::Index>::max())));
  return built;
}

}  // namespace pfsph_scene
