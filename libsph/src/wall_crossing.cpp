#include "sph/wall_crossing.hpp"

#include <cmath>
#include <limits>

namespace sph {

long long reflectOutOfWall(std::span<Vec3> position, std::span<Vec3> velocity, std::span<const Real> mass,
                           WallNeighbourhood& wall, const Domain& domain, int dimension, Real dt) {
  const WallParticlesView& view = wall.view;
  if (view.depth.empty() || view.size() == 0) return 0;
  const Index n = static_cast<Index>(position.size());
  const Real inverseDimension = Real(1) / dimension;
  long long reflected = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : reflected)
  for (Index i = 0; i < n; ++i) {
    const auto row = wall.fluidToWall.near(i);
    if (row.empty()) continue;
    const Vec3 x = position[static_cast<std::size_t>(i)];
    Index nearest = -1;
    Real closest = std::numeric_limits<Real>::infinity();
    Vec3 fromNearest = Vec3::Zero();
    for (const Index k : row) {
      const Vec3 d = domain.displacement(x, view.position[k]);
      const Real d2 = d.squaredNorm();
      if (d2 < closest) {
        closest = d2;
        nearest = k;
        fromNearest = d;
      }
    }
    const Vec3 normal = view.normal[nearest];
    const Vec3 fromSurface = fromNearest - view.depth[nearest] * normal;
    const Real spacing = std::pow(view.volume[nearest], inverseDimension);
    // Height above the guard plane, one spacing behind the surface (past the first layer).
    const Real height = fromSurface.dot(normal) + spacing;
    if (height >= 0) continue;
    const Vec3 tangential = fromSurface - fromSurface.dot(normal) * normal;
    if (tangential.squaredNorm() > 0.5625 * spacing * spacing) continue;  // (0.75 spacing)²
    position[static_cast<std::size_t>(i)] = x - 2 * height * normal;
    Vec3& u = velocity[static_cast<std::size_t>(i)];
    const Real approach = (u - view.velocityOf(static_cast<std::size_t>(nearest))).dot(normal);
    if (approach < 0) {
      u -= 2 * approach * normal;
      // Rare (a few per thousand particle-steps where it acts at all): a critical section is cheap.
#pragma omp critical(pfsph_wall_crossing)
      wall.force[static_cast<std::size_t>(nearest)] += (2 * mass[static_cast<std::size_t>(i)] * approach / dt) * normal;
    }
    ++reflected;
  }
  return reflected;
}

}  // namespace sph
