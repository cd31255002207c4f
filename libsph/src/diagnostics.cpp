#include "sph/diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

Vec3 totalMomentum(const FluidParticles& f) {
  Vec3 p = Vec3::Zero();
  for (Index i = 0; i < f.ownedCount(); ++i) p += f.mass[i] * f.velocity[i];
  return p;
}

Real kineticEnergy(const FluidParticles& f) {
  Real e = 0;
  for (Index i = 0; i < f.ownedCount(); ++i) e += 0.5 * f.mass[i] * f.velocity[i].squaredNorm();
  return e;
}

Real maxSpeed(const FluidParticles& f) {
  Real v2 = 0;
  for (Index i = 0; i < f.ownedCount(); ++i) v2 = std::max(v2, f.velocity[i].squaredNorm());
  return std::sqrt(v2);
}

Real totalMass(const FluidParticles& f) {
  Real m = 0;
  for (Index i = 0; i < f.ownedCount(); ++i) m += f.mass[i];
  return m;
}

}  // namespace sph
