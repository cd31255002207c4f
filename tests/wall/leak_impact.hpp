#pragma once
// Leak test: a water droplet (R = 1 mm, R/dx = 8) shot at the bore of meshes/pipe_straight.stl
// (inner radius 5 mm) at speed U, gravity off, no surface tension, continuity density, c0 (10 U unless given),
// artificial viscosity α = 0.1 (an impact needs some). Only the part of the pipe wall within
// the droplet's reach is made: its initial extent grown by its travel, 3R, and the kernel support
// (the region of interest). A particle leaks if it ends up inside the pipe's solid by more than one
// spacing, through the first layer (nearer, it sits in the layer's hollows and holes, as on any wetting
// wall; sph/wall_crossing.hpp), plus kFacetAllowance; the count is the most found at once, checked
// every 10 steps until t = 3 R / U.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/mesh_wall.hpp"

namespace leak {

using namespace sph;

//! The guard's plane is the tangent plane of the nearest wall particle, and depth here is measured to
//! the mesh. pipe_straight.stl has 48 facets around its bore, 7.5° apart, so beside a facet edge, within
//! the guard's patch of 0.75 dx, the two differ by up to 0.75 sin 7.5° = 0.098 dx [dx].
constexpr Real kFacetAllowance = 0.75 * 0.1305;

struct LeakResult {
  int leaked = 0;            // most fluid particles through the first layer at one check
  int inHollows = 0;         // most inside the solid by up to one spacing (+ the allowance) at one check
  std::size_t wallParticles = 0;
  std::size_t fluidParticles = 0;
  Real deepest = 0;                // farthest a particle got into the solid [dx]
  Vec3 firstLeak = Vec3::Zero();  // where and when the first leaked particle was found
  Real firstLeakTime = 0;
  long long bounces = 0;           // particles the no-penetration guard put back (sph/wall_crossing.hpp)
};

inline LeakResult shootDropletAtPipe(Real U, int layers, Real soundSpeed = 0) {
  const Real R = 1e-3, dx = R / 8, bore = 5e-3;
  const wall::WallMesh pipe = wall::WallMesh::fromFile(std::filesystem::path(PFSPH_MESH_DIR) / "pipe_straight.stl");
  SolverSettings settings;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  settings.densityUpdate = DensityUpdate::Continuity;
  Material water;
  water.soundSpeed = soundSpeed > 0 ? soundSpeed : 10 * U;
  water.dynamicViscosity = 1e-3;
  water.artificialViscosity = 0.1;
  Domain domain;
  domain.lower = Vec3(-1e-3, -7e-3, -7e-3);
  domain.upper = Vec3(21e-3, 7e-3, 7e-3);
  domain.removeOutside = true;  // a splash out of the pipe's ends
  Solver solver(settings, MaterialTable({water}), domain);
  // The droplet just above the bottom of the bore (z = −5 mm), half-way along, moving down.
  const Vec3 centre(10e-3, 0, -bore + R + dx);
  const Real mass = latticeParticleMass(water.referenceDensity, dx, 3);
  GlobalId id = 0;
  for (const auto& p : latticePoints(centre - Vec3::Constant(R), centre + Vec3::Constant(R), dx, 3))
    if ((p - centre).norm() < R) solver.fluid().add(p, Vec3(0, 0, -U), mass, 0, id++);
  wall::ParticleWall wall("pipe");
  wall::MeshWallOptions o;
  o.spacing = dx;
  o.layers = layers;
  const Real reach = 3 * R + solver.kernel().supportRadius();
  o.regionOfInterest = Eigen::AlignedBox3d(centre - Vec3::Constant(R + reach), centre + Vec3::Constant(R + reach));
  wall::addMeshWall(wall, pipe, o);
  solver.addWall(wall);
  LeakResult r;
  r.wallParticles = wall.size();
  r.fluidParticles = static_cast<std::size_t>(solver.fluid().size());
  while (solver.time() < 3 * R / U) {
    for (int n = 0; n < 10; ++n) solver.step();
    int inside = 0, hollows = 0;
    for (Index i = 0; i < solver.fluid().ownedCount(); ++i) {
      const Vec3 x = solver.fluid().position[i];
      if (!pipe.inside(x)) continue;
      const Real depth = pipe.nearest(x).distance / dx;
      r.deepest = std::max(r.deepest, depth);
      if (depth <= 1 + kFacetAllowance) {
        ++hollows;
        continue;
      }
      ++inside;
      if (r.leaked == 0 && inside == 1) r.firstLeak = x, r.firstLeakTime = solver.time();
    }
    r.leaked = std::max(r.leaked, inside);
    r.inHollows = std::max(r.inHollows, hollows);
  }
  r.bounces = solver.wallReflections();
  return r;
}

}  // namespace leak
