#pragma once
//! Builds a solver and its walls from a checked SceneDescription (docs/scenes.md says which model each
//! key selects). Faults only the geometry can reveal (a droplet inside a wall, an STL that cannot be
//! repaired, a surface without a contact angle) raise SceneError naming the file, line and key.
#include <memory>
#include <string>
#include <vector>

#include "scene_description.hpp"
#include "scene_memory.hpp"
#include "sph/solver.hpp"
#include "wall/mesh_wall.hpp"
#include "wall/deformable_body_system.hpp"
#include "wall/rigid_body_system.hpp"

namespace pfsph_scene {

//! The dimensionless numbers of the first droplet (sphere body): D its diameter, U its speed.
struct SceneNumbers {
  bool haveDroplet = false;
  Real diameter = 0, speed = 0, particlesPerRadius = 0;
  Real weber = 0, reynolds = 0, ohnesorge = 0, bond = 0, capillary = 0;
  //! The droplet's particles are ids [firstId, firstId + particles); its axis runs through its initial
  //! centre along its initial velocity (or gravity when at rest, else z): the time series measures its
  //! lateral spread about that axis.
  sph::GlobalId firstId = 0;
  std::size_t particles = 0;
  Vec3 centre = Vec3::Zero(), axis = Vec3::UnitZ();
};

struct BuiltScene {
  std::unique_ptr<sph::Solver> solver;
  std::vector<std::unique_ptr<wall::WallMesh>> meshes;      //!< one per wall, same order as the scene
  std::vector<std::unique_ptr<wall::ParticleWall>> walls;   //!< coupled to the solver
  //! The free walls' bodies, coupled after all walls; null without free walls. The solver's wall k
  //! is walls[k] for every k < walls.size().
  std::unique_ptr<wall::RigidBodySystem> bodies;
  //! The deformable walls' solids, coupled after all walls; null without deformable walls.
  std::unique_ptr<wall::DeformableBodySystem> solids;
  std::vector<std::string> surfaceNames;   //!< "wall/surface" for each global surface id
  std::vector<Real> surfaceAreas;          //!< [m²] for each global surface id
  std::vector<std::size_t> fluidParticlesPerBody;
  std::size_t gasParticles = 0;            //!< phase 1, if the scene models the gas
  std::string soundSpeedReason;            //!< how c0 was chosen
  MemoryEstimate memory;                   //!< the run's peak memory, estimated before its lists exist
  SceneNumbers numbers;
  std::vector<std::string> warnings;
};

BuiltScene buildScene(const SceneDescription& scene);

}  // namespace pfsph_scene
