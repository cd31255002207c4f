#include "wall/primitives.hpp"

#include <algorithm>
#include <cmath>

#include "sph/lattice.hpp"

namespace wall {

void addSlab(ParticleWall& wall, const Vec3& lower, const Vec3& upper, const Vec3& normal, Real dx, int dimension,
             int surface) {
  const Real volume = std::pow(dx, dimension);
  const Vec3 n = normal.normalized();
  // The box's corner furthest along the normal lies on the face the fluid touches.
  Vec3 front;
  for (int a = 0; a < 3; ++a) front[a] = n[a] > 0 ? upper[a] : lower[a];
  for (const auto& p : sph::latticePoints(lower, upper, dx, dimension))
    wall.add(p, normal, volume, surface, std::max<Real>(0, n.dot(front - p)));
}

void addTank(ParticleWall& wall, const Vec3& lower, const Vec3& upper, int layers, Real dx, int dimension,
             bool openTop, int surface) {
  const int up = dimension == 3 ? 2 : 1;
  const Vec3 grow = Vec3::Constant(layers * dx);
  Vec3 outerLower = lower - grow, outerUpper = upper + grow;
  if (dimension == 2) {
    outerLower[2] = outerUpper[2] = 0;
  }
  if (openTop) outerUpper[up] = upper[up];
  const Real volume = std::pow(dx, dimension);
  for (const auto& p : sph::latticePoints(outerLower, outerUpper, dx, dimension)) {
    // Nearest point of the fluid region; the normal points from the particle towards it.
    Vec3 nearest = p.cwiseMax(lower).cwiseMin(upper);
    if (dimension == 2) nearest[2] = 0;
    const Vec3 toFluid = nearest - p;
    if (toFluid.squaredNorm() == 0) continue;  // inside the fluid region
    wall.add(p, toFluid, volume, surface, toFluid.norm());
  }
}

}  // namespace wall
