// The bodies the fluid moves: free rigid bodies with DEM contact and deformable bodies
// (scene_assembly.hpp).
#include <algorithm>

#include "motion_kinds.hpp"
#include "scene_assembly.hpp"
#include "scene_file.hpp"
#include "wall/tet_mesher.hpp"

namespace pfsph_scene {

namespace {

// Wall k as a deformable body: its closed part meshed by Mesh_3 (quadratic tetrahedra), clamped by
// the nodes on the surfaces its `clamp` names, and its particles made to follow the solid.
void addDeformableBody(BuiltScene& built, const SceneDescription& s, std::size_t k, wall::ParticleWall& particles) {
  const WallSpec& w = s.walls[k];
  const MotionSpec& m = w.motion;
  const std::string key = wallKey(k) + ".motion";
  const wall::WallMesh& part = *built.meshes[k];
  wall::TetMeshOptions o;
  // By default the part's smallest extent, kept within [dx, 10 dx]: one quadratic element through a
  // plate or a strip, which bends it well (tests/wall/cantilever_test.cpp) at a solid step that is
  // not needlessly small.
  const Real smallest = part.bounds().sizes().minCoeff();
  o.size = m.elementSize > 0 ? m.elementSize : std::clamp(smallest, s.dx, 10 * s.dx);
  wall::ElasticMaterial material;
  material.density = m.density;
  material.youngModulus = m.youngModulus;
  material.poissonRatio = m.poissonRatio;
  material.massDamping = m.damping;
  try {
    wall::ElasticBody body(wall::tetMeshOf(part, o), material);
    const auto& names = part.surfaceNames();
    for (const auto& surface : m.clampSurfaces) {
      const auto found = std::find(names.begin(), names.end(), surface);
      if (found == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        throw SceneError(sceneMessage(s.file, w.line, key + ".clamp", "the part has no surface '" + surface + "' (it has: " + list + ")"));
      }
      body.clampNodes(wall::nodesOnSurface(body.mesh(), part, static_cast<int>(found - names.begin()), 1e-6 * o.size));
    }
    built.solids->addBody(std::move(body), particles);
  } catch (const wall::MeshError& e) {
    throw SceneError(sceneMessage(s.file, w.line, key, e.what()));
  } catch (const std::invalid_argument& e) {
    throw SceneError(sceneMessage(s.file, w.line, key, e.what()));
  }
}

}  // namespace

std::vector<wall::MassProperties> prepareBodies(const SceneDescription& s, Real fastestSpeed, BuiltScene& built) {
  const Real dx = s.dx;
  std::vector<wall::MassProperties> freeMass(s.walls.size());
  Real heaviest = 0;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const MotionKind* motion = motionKindOf(s.walls[k].motion.kind);
    if (!(motion && motion->body)) continue;
    if (!s.symmetry.empty())
      failAt(s, s.walls[k].line, wallKey(k) + ".motion",
             std::string(motion->body) + " cannot run with symmetry planes (its mirror images are not modelled); run the whole scene");
    if (!built.meshes[k]->isClosed())
      failAt(s, s.walls[k].line, wallKey(k) + ".motion",
             std::string(motion->body) + " needs a closed part (" + motion->whyClosed + ")");
    if (motion->kind == MotionSpec::Kind::Free) {
      freeMass[k] = wall::massPropertiesOf(*built.meshes[k], s.walls[k].motion.density);
      heaviest = std::max(heaviest, freeMass[k].mass);
    }
    if (motion->kind == MotionSpec::Kind::Deformable && !built.solids) built.solids = std::make_unique<wall::DeformableBodySystem>(s.gravity);
  }
  if (heaviest > 0) {
    wall::ContactLaw law;
    law.radius = 0.5 * dx;
    law.restitution = s.contact.restitution;
    law.friction = s.contact.friction;
    // Default stiffness: the heaviest body's weight, or its momentum at the scene's fastest speed
    // arriving on one particle contact, compresses it by about 1 % of dx.
    law.normalStiffness = s.contact.stiffness ? *s.contact.stiffness
                                              : heaviest * (s.gravity.norm() + fastestSpeed * fastestSpeed / dx) / (0.01 * dx);
    built.bodies = std::make_unique<wall::RigidBodySystem>(law, s.gravity);
    for (std::size_t k = 0; k < s.walls.size(); ++k)
      if (s.walls[k].motion.kind == MotionSpec::Kind::None)
        built.bodies->addSurface(std::make_shared<wall::MeshSurface>(*built.meshes[k], s.walls[k].fluidInside));
  }
  return freeMass;
}

void attachBody(const SceneDescription& s, std::size_t k, const wall::MassProperties& mass, wall::ParticleWall& particles, BuiltScene& built) {
  const WallSpec& w = s.walls[k];
  if (w.motion.kind == MotionSpec::Kind::Deformable) {
    addDeformableBody(built, s, k, particles);
    return;
  }
  wall::Joint joint;
  joint.point = w.motion.jointPoint;
  joint.axis = w.motion.jointAxis;
  joint.kind = w.motion.joint == MotionSpec::Joint::Hinge        ? wall::Joint::Kind::Hinge
               : w.motion.joint == MotionSpec::Joint::FixedPoint ? wall::Joint::Kind::FixedPoint
                                                                 : wall::Joint::Kind::Free;
  try {
    const std::size_t b = built.bodies->addBody(mass, particles, joint);
    built.bodies->body(b).setVelocity(w.motion.vector, w.motion.angularVelocity);
  } catch (const std::invalid_argument& e) {
    failAt(s, w.line, wallKey(k) + ".motion", e.what());
  }
}

}  // namespace pfsph_scene
