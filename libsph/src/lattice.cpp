#include "sph/lattice.hpp"

#include <cmath>
#include <stdexcept>

namespace sph {

std::vector<Vec3> latticePoints(const Vec3& lower, const Vec3& upper, Real dx, int dimension) {
  if (!(dx > 0)) throw std::invalid_argument("lattice spacing must be positive");
  // The 1e-9 relative slack makes a box of exactly n dx hold n points despite rounding.
  auto count = [&](int k) {
    return std::max(0, static_cast<int>(std::floor((upper[k] - lower[k]) / dx + 1e-9)));
  };
  const int nx = count(0), ny = count(1), nz = dimension == 3 ? count(2) : 1;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        points.emplace_back(lower[0] + (i + 0.5) * dx, lower[1] + (j + 0.5) * dx,
                            dimension == 3 ? lower[2] + (k + 0.5) * dx : 0.0);
  return points;
}

Real latticeParticleMass(Real referenceDensity, Real dx, int dimension) {
  return referenceDensity * std::pow(dx, dimension);
}

}  // namespace sph
