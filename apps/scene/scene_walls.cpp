// The walls of a scene: meshes, the memory check from shapes, wall particles and their motions
// (scene_assembly.hpp).
#include <cmath>
#include <numbers>

#include <fmt/core.h>

#include "motion_kinds.hpp"
#include "scene_assembly.hpp"
#include "scene_file.hpp"
#include "scene_memory.hpp"

namespace pfsph_scene {

std::string wallKey(std::size_t k) { return "walls[" + std::to_string(k) + "]"; }

void failAt(const SceneDescription& s, int line, const std::string& key, const std::string& message) {
  throw SceneError(sceneMessage(s.file, line, key, message));
}

void loadWallMeshes(const SceneDescription& s, BuiltScene& built) {
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const WallSpec& w = s.walls[k];
    wall::Placement place;
    place.scale = w.scale;
    place.rotation = Eigen::AngleAxisd(w.rotationDegrees * std::numbers::pi / 180, w.rotationAxis.normalized()).toRotationMatrix();
    place.translation = w.translate;
    try {
      const wall::TriangleSoup soup = w.stl.empty() ? wall::boxSoup(w.boxLower, w.boxUpper) : wall::readStl(w.stl);
      built.meshes.push_back(std::make_unique<wall::WallMesh>(soup, place, w.stl.empty() ? w.name : w.stl.string()));
    } catch (const std::exception& e) {
      failAt(s, w.line, wallKey(k) + (w.stl.empty() ? ".box" : ".stl"), e.what());
    }
    const auto& mesh = *built.meshes.back();
    if (!mesh.isClosed() && !(w.thickness > 0))
      failAt(s, w.line, wallKey(k) + ".thickness", "the part is open (not watertight): give the sheet's wall thickness");
    const auto& names = mesh.surfaceNames();
    for (const auto& entry : w.surfaceContactAngleDegrees)
      if (std::find(names.begin(), names.end(), entry.first) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        failAt(s, w.line, wallKey(k) + ".surfaces." + entry.first, "the part has no surface of that name (it has: " + list + ")");
      }
  }
}

void refuseBeyondMemoryFromShapes(const SceneDescription& s, const BuiltScene& built) {
  // Placing 10⁹ particles would take minutes, then fail.
  std::vector<const wall::WallMesh*> meshes;
  for (const auto& m : built.meshes) meshes.push_back(m.get());
  const int layers = static_cast<int>(std::ceil(2 * s.smoothingLengthRatio));
  const auto least = estimateMemoryFromShapes(s, s.dx, layers, meshes);
  const double available = availableMemory(/*withSwap=*/true);
  if (available > 0 && least.bytes > available)
    failAt(s, s.resolutionLine, "resolution",
           fmt::format("about {:.3g} fluid and {:.3g} wall particles need at least {:.3g} GB, and this machine has {:.3g} GB of memory "
                       "and swap free: a coarser dx (there are 1/dx³ fluid and 1/dx² wall particles), or a smaller domain",
                       least.fluidRows, least.wallParticles, least.bytes / 1e9, available / 1e9));
}

namespace {

// A wall without a particle in the domain: where the part and the domain are, and a unit hint when
// the part is far larger than the domain.
[[noreturn]] void failOutsideDomain(const SceneDescription& s, std::size_t k, const wall::WallMesh& mesh, const sph::Domain& domain) {
  const auto& b = mesh.bounds();
  failAt(s, s.walls[k].line, wallKey(k),
         fmt::format("the part has no particle inside the domain: it spans [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m, the "
                     "domain [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m{}",
                     b.min().x(), b.max().x(), b.min().y(), b.max().y(), b.min().z(), b.max().z(), domain.lower.x(), domain.upper.x(),
                     domain.lower.y(), domain.upper.y(), domain.lower.z(), domain.upper.z(),
                     b.sizes().maxCoeff() > 100 * (domain.upper - domain.lower).maxCoeff() ? " (an STL in millimetres needs 'scale: 1.0e-3')" : ""));
}

}  // namespace

void addWallParticles(const SceneDescription& s, const sph::Domain& domain, int layers, const std::vector<wall::MassProperties>& freeMass,
                      BuiltScene& built) {
  int surfaceOffset = 0;
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const WallSpec& w = s.walls[k];
    const MotionKind* motion = motionKindOf(w.motion.kind);
    auto particles = std::make_unique<wall::ParticleWall>(w.name);
    wall::MeshWallOptions o;
    o.spacing = s.dx;
    o.layers = w.layers.value_or(layers);
    o.fluidSide = w.fluidInside ? wall::MeshWallOptions::FluidSide::Inside : wall::MeshWallOptions::FluidSide::Outside;
    o.openThickness = w.thickness;
    // A body the fluid moves needs all of its particles wherever it goes.
    if (!(motion && motion->body)) o.regionOfInterest = Eigen::AlignedBox3d(domain.lower, domain.upper);
    o.surfaceOffset = surfaceOffset;
    wall::MeshWallCount count;
    try {
      count = wall::addMeshWall(*particles, *built.meshes[k], o);
    } catch (const std::invalid_argument& e) {  // e.g. a part far too large for dx
      failAt(s, w.line, wallKey(k), e.what());
    }
    if (count.particles == 0) failOutsideDomain(s, k, *built.meshes[k], domain);
    surfaceOffset += static_cast<int>(built.meshes[k]->surfaceNames().size());
    if (motion && motion->law) particles->setMotion(motion->law(w.motion));
    else if (motion) attachBody(s, k, freeMass[k], *particles, built);
    built.solver->addWall(*particles);
    built.walls.push_back(std::move(particles));
  }
  // After the bodies' walls: in each phase of a step the system acts once they all have.
  if (built.bodies) {
    built.bodies->placeWalls();
    built.solver->addWall(*built.bodies);
  }
  if (built.solids) built.solver->addWall(*built.solids);
}

}  // namespace pfsph_scene
