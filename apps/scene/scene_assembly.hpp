#pragma once
//! The steps of buildScene, one job each, in the order scene_builder.cpp runs them: the walls' meshes,
//! the fluid's seeds and the domain, the model set-up, the bodies the fluid moves, the wall particles.
//! Each raises SceneError naming the file, line and key of what it cannot build.
#include <array>
#include <set>
#include <string>
#include <vector>

#include "scene_builder.hpp"
#include "scene_description.hpp"
#include "sph/domain.hpp"
#include "sph/model_setup.hpp"
#include "wall/mass_properties.hpp"

namespace pfsph_scene {

//! "walls[k]", as messages name a wall.
std::string wallKey(std::size_t k);
//! Throws SceneError "FILE:LINE: KEY: MESSAGE" for the scene `s`.
[[noreturn]] void failAt(const SceneDescription& s, int line, const std::string& key, const std::string& message);

// scene_walls.cpp

//! One mesh per wall (an STL part or a box, placed), each surface the scene names checked to exist.
void loadWallMeshes(const SceneDescription& s, BuiltScene& built);
//! Refuses a scene that cannot fit in memory and swap even without its neighbour lists, before a
//! particle is placed.
void refuseBeyondMemoryFromShapes(const SceneDescription& s, const BuiltScene& built);
//! Each wall's particles (in the domain, or all of a body's), its motion, and its coupling to the solver.
void addWallParticles(const SceneDescription& s, const sph::Domain& domain, int layers, const std::vector<wall::MassProperties>& freeMass,
                      BuiltScene& built);

// scene_seeding.cpp

//! A fluid particle to be: place, velocity, and the body it comes from.
struct FluidSeed {
  Vec3 x, u;
  int body;
};
struct SeededLiquid {
  std::vector<FluidSeed> seeds;
  std::set<std::array<long, 3>> taken;  //!< the lattice points the liquid holds
};
//! The liquid bodies on the global lattice (i + ½) dx; overlapping bodies share their common points.
//! Sets built.fluidParticlesPerBody; refuses a body inside a wall, behind an open sheet's faces,
//! behind the symmetry planes, overlapping another or holding no particle.
SeededLiquid seedLiquid(const SceneDescription& s, BuiltScene& built);
//! The domain (given, or the bodies and walls grown by 10 dx), its symmetry planes; refuses a body
//! outside a given domain.
sph::Domain sceneDomain(const SceneDescription& s, const BuiltScene& built, const std::vector<FluidSeed>& seeds);
//! The gas on the domain's lattice outside the liquid and the walls; the domain's faces become mirror
//! planes (moved onto the lattice). Sets built.gasParticles.
std::vector<Vec3> seedGas(const SceneDescription& s, const SeededLiquid& liquid, sph::Domain& domain, BuiltScene& built);

// scene_model.cpp

//! The first droplet's dimensionless numbers (built.numbers), with a warning at low resolution.
void measureDroplet(const SceneDescription& s, BuiltScene& built);
//! The scene's physical inputs through sph::setUpModel: surfaces and their contact angles (built's
//! surface names and areas), the speeds the scene can produce, the model's warnings.
sph::ModelSetup setUpSceneModel(const SceneDescription& s, const sph::Domain& domain, BuiltScene& built);

// scene_bodies.cpp

//! The systems of the bodies the fluid moves: the free bodies' masses and their DEM contact, the
//! deformable bodies' solver. Returns each wall's mass properties (empty but for free bodies).
std::vector<wall::MassProperties> prepareBodies(const SceneDescription& s, Real fastestSpeed, BuiltScene& built);
//! Wall k's particles as the body its motion names (free or deformable).
void attachBody(const SceneDescription& s, std::size_t k, const wall::MassProperties& mass, wall::ParticleWall& particles, BuiltScene& built);

}  // namespace pfsph_scene
