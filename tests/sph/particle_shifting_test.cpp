// Particle shifting (sph/particle_shifting.hpp): a particle off its lattice site is moved back down
// the concentration gradient, an even lattice is left alone, and at a free surface the shift has no
// part across the surface.
#include <gtest/gtest.h>

#include <vector>

#include "lattice_fixture.hpp"
#include "sph/particle_shifting.hpp"

using namespace sph;
using testsupport::LatticeFluid;

namespace {

constexpr Real kDx = 1e-4;

// Shifts of every particle of the lattice, densities at ρ0, the concentration summed first.
std::vector<Vec3> shiftsOf(LatticeFluid& lattice, const ParticleShiftingSettings& settings) {
  auto& f = lattice.fluid;
  for (Index i = 0; i < f.size(); ++i) f.density[i] = 1000;
  const FluidState s = lattice.state();
  std::vector<Real> concentration;
  computeParticleConcentration(s, concentration);
  std::vector<Vec3> shift;
  computeParticleShifts(s, settings, kDx, concentration, shift);
  return shift;
}

// A 2D lattice 12 dx wide, periodic in x, and in y too unless `freeTop`.
LatticeFluid block(bool freeTop) {
  Domain domain;
  domain.lower = Vec3(0, 0, 0);
  domain.upper = Vec3(12 * kDx, 12 * kDx, 0);
  domain.periodic = {true, !freeTop, false};
  const Vec3 top = freeTop ? Vec3(12 * kDx, 8 * kDx, 0) : domain.upper;
  return LatticeFluid(2, kDx, Vec3(0, 0, 0), top, domain, testsupport::enclosedWater());  // sites at (k + 1/2) dx
}

}  // namespace

TEST(ParticleShifting, LeavesAnEvenLatticeAlone) {
  LatticeFluid lattice = block(false);
  ParticleShiftingSettings settings;
  settings.enabled = true;
  for (const Vec3& d : shiftsOf(lattice, settings)) EXPECT_LT(d.norm(), 1e-12 * kDx);
}

TEST(ParticleShifting, MovesADisplacedParticleBackTowardsItsSite) {
  LatticeFluid lattice = block(false);
  const Index moved = 40;
  const Vec3 offset(0.2 * kDx, -0.1 * kDx, 0);
  lattice.fluid.position[moved] += offset;
  lattice.jitter(0, 1);  // rebins the lists
  ParticleShiftingSettings settings;
  settings.enabled = true;
  settings.maxShiftOverSpacing = 1;  // no cap: the direction and size as the formula gives them
  const auto shift = shiftsOf(lattice, settings);
  const Vec3 d = shift[static_cast<std::size_t>(moved)];
  EXPECT_LT(d.dot(offset), -0.9 * d.norm() * offset.norm()) << "the shift should point back to the site";
  EXPECT_LT(d.norm(), offset.norm()) << "one step should not overshoot";
  settings.maxShiftOverSpacing = 0.01;
  EXPECT_NEAR(shiftsOf(lattice, settings)[static_cast<std::size_t>(moved)].norm(), 0.01 * kDx, 1e-15);
}

TEST(ParticleShifting, KeepsFreeSurfaceParticlesFromMovingAcrossTheSurface) {
  LatticeFluid lattice = block(true);
  ParticleShiftingSettings settings;
  settings.enabled = true;
  settings.maxShiftOverSpacing = 1;
  const auto kept = shiftsOf(lattice, settings);
  settings.surfaceConcentration = 0;  // no free-surface treatment
  const auto plain = shiftsOf(lattice, settings);
  const auto& f = lattice.fluid;
  Real outward = 0;
  for (Index i = 0; i < f.ownedCount(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    // On an even lattice with a flat top every shift is along the normal: all of it is removed.
    EXPECT_LT(kept[k].norm(), 1e-12 * kDx) << "particle at height " << f.position[i].y() / kDx << " dx";
    outward = std::max(outward, plain[k].y());
  }
  EXPECT_GT(outward, 0.01 * kDx) << "without the treatment the top layer is pushed out of the liquid";
}
