#include "scene_memory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sph/solver.hpp"
#include "wall/wall_mesh.hpp"

namespace pfsph_scene {

namespace {
double bytesOf(const MemoryEstimate& e) {
  return kProcessBytes + kBytesPerFluidParticle * (e.fluidRows - e.mirrorRows) + kBytesPerMirrorImage * e.mirrorRows + kBytesPerWallParticle * e.wallParticles + kBytesPerListEntry * e.listEntries +
         kBytesPerFluidWallEntry * e.fluidWallEntries + kBytesPerNearFluidWallEntry * e.fluidWallNearEntries;
}
}  // namespace

MemoryEstimate estimateMemoryFromShapes(const SceneDescription& s, double dx, int wallLayers,
                                        const std::vector<const wall::WallMesh*>& meshes) {
  MemoryEstimate e;
  const double cell = dx * dx * dx;
  // The share of a body's bounding box on the fluid side of every symmetry plane (the rest is
  // mirror images, which cost far less).
  auto keptShare = [&](const Vec3& lower, const Vec3& upper) {
    double share = 1;
    for (const auto& q : s.symmetry) {
      const double span = upper[q.axis] - lower[q.axis];
      if (!(span > 0)) continue;
      const double kept = q.fluidSide > 0 ? upper[q.axis] - std::max(q.position, lower[q.axis]) : std::min(q.position, upper[q.axis]) - lower[q.axis];
      share *= std::clamp(kept / span, 0.0, 1.0);
    }
    return share;
  };
  for (const auto& b : s.bodies) {
    switch (b.shape) {
      case BodySpec::Shape::Sphere: {
        const Vec3 half = Vec3::Constant(0.5 * b.diameter);
        e.fluidRows += std::numbers::pi / 6 * b.diameter * b.diameter * b.diameter / cell * keptShare(b.centre - half, b.centre + half);
        break;
      }
      case BodySpec::Shape::Box:
        e.fluidRows += (b.upper - b.lower).cwiseMax(0.0).prod() / cell * keptShare(b.lower, b.upper);
        break;
      case BodySpec::Shape::Film:
        for (std::size_t k = 0; k < s.walls.size(); ++k)
          if (s.walls[k].name == b.wall && k < meshes.size() && meshes[k]) e.fluidRows += meshes[k]->area() * b.thickness / cell;
        break;
    }
  }
  if (s.gas && s.domainLower && s.domainUpper) e.fluidRows += (*s.domainUpper - *s.domainLower).prod() / cell;
  // Wall particles exist inside the domain only: a part's area is taken by the share of its bounds
  // that lies in the domain, axis by axis (a flat part's thin axis counts as in or out).
  for (const auto* mesh : meshes) {
    if (!mesh) continue;
    double share = 1;
    if (s.domainLower && s.domainUpper) {
      const auto bounds = mesh->bounds();
      for (int k = 0; k < 3; ++k) {
        const double lo = bounds.min()[k], hi = bounds.max()[k];
        const double inLo = std::max(lo, (*s.domainLower)[k]), inHi = std::min(hi, (*s.domainUpper)[k]);
        if (hi - lo > dx) share *= std::clamp((inHi - inLo) / (hi - lo), 0.0, 1.0);
        else if (inHi < inLo - dx) share = 0;
      }
    }
    e.wallParticles += mesh->area() * share * wallLayers / (dx * dx);
  }
  e.bytes = bytesOf(e);
  return e;
}

MemoryEstimate estimateMemory(sph::Solver& solver, double wallParticles) {
  const auto lists = solver.countListEntries();
  MemoryEstimate e;
  e.fluidRows = static_cast<double>(lists.fluidRows);
  e.mirrorRows = static_cast<double>(lists.mirrorRows);
  e.wallParticles = wallParticles;
  e.listEntries = static_cast<double>(lists.fluidEntries);
  e.fluidWallEntries = static_cast<double>(lists.fluidWallEntries);
  e.fluidWallNearEntries = static_cast<double>(lists.fluidWallNearEntries);
  e.bytes = bytesOf(e);
  return e;
}

double availableMemory(bool withSwap) {
  std::ifstream in("/proc/meminfo");
  if (!in) return -1;
  double available = -1, swap = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    double kib = 0;
    words >> key >> kib;
    if (key == "MemAvailable:") available = kib * 1024;
    if (key == "SwapFree:") swap = kib * 1024;
  }
  return available < 0 ? -1 : available + (withSwap ? swap : 0);
}

}  // namespace pfsph_scene
