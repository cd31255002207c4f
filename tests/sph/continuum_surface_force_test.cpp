// The continuum surface force (sph/continuum_surface_force.hpp) on lattice configurations: the
// curvature of a disc and a flat layer, and what it does to one particle raised out of a surface.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"

using namespace sph;

namespace {

constexpr Real kDx = 1e-4, kSigma = 0.0728;

SolverSettings csfSettings() {
  SolverSettings st;
  st.dimension = 2;
  st.particleSpacing = kDx;
  st.gravity = Vec3::Zero();
  st.densityUpdate = DensityUpdate::Continuity;
  st.surfaceForce.enabled = true;
  st.surfaceForce.surfaceTension = kSigma;
  return st;
}

Material water() {
  Material m;
  m.soundSpeed = 10;
  return m;
}

// One evaluation at rest (a step of 1e-12 s moves nothing measurably).
void evaluate(Solver& s) { s.step(1e-12); }

}  // namespace

namespace {
// The mean κ of the resolved surface particles of a lattice disc of radius R/dx, times their mean
// distance from the centre.
Real discCurvatureTimesRadius(Real radiusOverDx) {
  const Real R = radiusOverDx * kDx;
  Solver s(csfSettings(), MaterialTable({water()}), Domain{});
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3(-R, -R, 0), Vec3(R, R, 0), kDx, 2))
    if (p.norm() < R) s.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, kDx, 2), 0, id++);
  evaluate(s);
  const auto& kappa = s.surfaceCurvature();
  Real sum = 0, radius = 0;
  int count = 0;
  for (Index i = 0; i < s.fluid().ownedCount(); ++i)
    if (kappa[static_cast<std::size_t>(i)] != 0) {
      sum += kappa[static_cast<std::size_t>(i)];
      radius += s.fluid().position[i].norm();
      ++count;
    }
  return count > 0 ? sum / count * (radius / count) : 0;
}
}  // namespace

// A known miss (docs/validation.md): κ R reads 1.11, 1.25 and 1.54 at R/dx = 8, 16 and 32. The
// lattice disc's edge is a staircase, and the colour-gradient curvature answers its particle-scale
// steps with a curvature of its own that does not shrink with the spacing, so the error grows as 1/R
// falls below it.
TEST(ContinuumSurfaceForce, CurvatureOfADiscIsOneOverItsRadius) {
  for (const Real r : {16.0, 32.0}) EXPECT_NEAR(discCurvatureTimesRadius(r), 1.0, 0.1) << "R/dx = " << r;
}

TEST(ContinuumSurfaceForce, FlatLayerFeelsNoSurfaceForce) {
  const Real L = 32 * kDx;
  Domain domain;
  domain.upper = Vec3(L, 1, 0);
  domain.periodic = {true, false, false};
  Solver with(csfSettings(), MaterialTable({water()}), domain);
  SolverSettings plain = csfSettings();
  plain.surfaceForce.enabled = false;
  Solver without(plain, MaterialTable({water()}), domain);
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3::Zero(), Vec3(L, 12 * kDx, 0), kDx, 2)) {
    with.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, kDx, 2), 0, id);
    without.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, kDx, 2), 0, id++);
  }
  evaluate(with);
  evaluate(without);
  Real worst = 0;
  for (Index i = 0; i < with.fluid().ownedCount(); ++i)
    worst = std::max(worst, (with.fluid().acceleration[i] - without.fluid().acceleration[i]).norm());
  // The capillary acceleration of a curvature 1/L at the surface layer is about 2σ/(ρ L h) ≈ 300 m/s².
  EXPECT_LT(worst, 1e-6) << "m/s²";
}

// A known miss (docs/validation.md): one surface particle raised by half a spacing out of a flat
// surface should be pulled back, but its neighbours' colour normals lean towards it, their
// divergence is negative there and the force pushes it further out. At the particle scale the
// colour-gradient curvature of a free surface has the wrong sign, which is why free-surface runs at
// water's viscosity blow up.
TEST(ContinuumSurfaceForce, RaisedSurfaceParticleIsPulledBack) {
  const Real L = 16 * kDx;
  Domain domain;
  domain.upper = Vec3(L, 1, 0);
  domain.periodic = {true, false, false};
  SolverSettings st = csfSettings();
  Solver with(st, MaterialTable({water()}), domain);
  st.surfaceForce.enabled = false;
  Solver without(st, MaterialTable({water()}), domain);
  GlobalId id = 0, raised = -1;
  for (auto p : latticePoints(Vec3::Zero(), Vec3(L, 8 * kDx, 0), kDx, 2)) {
    if (p.y() > 7 * kDx && std::abs(p.x() - 8.5 * kDx) < 0.1 * kDx) {
      p.y() += 0.5 * kDx;
      raised = id;
    }
    with.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, kDx, 2), 0, id);
    without.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, kDx, 2), 0, id++);
  }
  ASSERT_GE(raised, 0);
  evaluate(with);
  evaluate(without);
  for (Index i = 0; i < with.fluid().ownedCount(); ++i)
    if (with.fluid().id[i] == raised) {
      EXPECT_LT(with.fluid().acceleration[i].y() - without.fluid().acceleration[i].y(), 0)
          << "the surface force on the raised particle [m/s²]";
    }
}
