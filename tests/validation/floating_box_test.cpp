// A box of half the water's density floats at its Archimedes draft (label `validation`:
// 2 s of a 2D tank, minutes on one core). Tolerance: 5 % on the draft.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/mass_properties.hpp"
#include "wall/primitives.hpp"
#include "wall/rigid_body_system.hpp"

using namespace sph;
using wall::ParticleWall;
using wall::RigidBodySystem;

namespace {

// A filled rectangle of wall particles in the x–y plane (2D), normals to the nearest edge.
ParticleWall rectangleBody(const Vec3& lower, const Vec3& upper, Real dx) {
  ParticleWall shape("box");
  for (const Vec3& p : latticePoints(lower, upper, dx, 2)) {
    const Real left = p.x() - lower.x(), right = upper.x() - p.x(), bottom = p.y() - lower.y(), top = upper.y() - p.y();
    const Real nearest = std::min({left, right, bottom, top});
    Vec3 n = Vec3::Zero();
    if (left == nearest) n.x() -= 1;
    if (right == nearest) n.x() += 1;
    if (bottom == nearest) n.y() -= 1;
    if (top == nearest) n.y() += 1;
    shape.add(p, n, dx * dx, 1);
  }
  return shape;
}

wall::ContactLaw quietContacts(Real dx) {
  wall::ContactLaw c;
  c.normalStiffness = 1e3;
  c.radius = 0.5 * dx;
  return c;
}

}  // namespace

TEST(FreeBodyCoupling, BoxOfHalfTheWatersDensityFloatsAtItsArchimedesDraft) {
  // 2D: a tank 60 dx wide with water 30 dx deep; a box 16 × 10 dx of density 500 kg/m³ set down on the
  // surface sinks and settles. Archimedes: draft d = (ρ_b/ρ_w) h = 5 dx below the water level.
  const Real dx = 5e-3, g = 9.81, W = 60 * dx, H = 30 * dx, b = 16 * dx, hb = 10 * dx, rhoBox = 500;
  SolverSettings settings;
  settings.dimension = 2;
  settings.particleSpacing = dx;
  settings.gravity = Vec3(0, -g, 0);
  settings.densityUpdate = DensityUpdate::Continuity;
  settings.damping = {0.2, 1.0, 0.05};
  Material water;
  water.soundSpeed = 10 * std::sqrt(2 * g * H);
  water.artificialViscosity = 0.05;
  Solver solver(settings, MaterialTable({water}), Domain{});
  const Real mass = latticeParticleMass(water.referenceDensity, dx, 2);
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3::Zero(), Vec3(W, H, 0), dx, 2)) solver.fluid().add(p, Vec3::Zero(), mass, 0, id++);
  ParticleWall tank("tank");
  wall::addTank(tank, Vec3::Zero(), Vec3(W, 2 * H, 0), 3, dx, 2, true, 0);
  solver.addWall(tank);
  const Vec3 lower(0.5 * (W - b), H, 0), upper(0.5 * (W + b), H + hb, 0);
  RigidBodySystem bodies(quietContacts(dx), settings.gravity);
  ParticleWall box = rectangleBody(lower, upper, dx);
  solver.addWall(box);  // the body's wall first, then the system that moves it
  bodies.addBody(wall::rectangleMassProperties(lower, upper, rhoBox), box);
  solver.addWall(bodies);
  const auto bottom = [&] { return bodies.body(0).state().centre.y() - 0.5 * hb; };
  // The water level: the top particle of each dx-wide column more than 4 dx from the box, + dx/2
  // (the surface lies dx/2 beyond the last particle layer, as a wall does).
  const auto level = [&] {
    Real sum = 0;
    int columns = 0;
    for (int c = 0; c * dx < W; ++c) {
      const Real x0 = c * dx;
      if (x0 > 0.5 * (W - b) - 4 * dx && x0 < 0.5 * (W + b) + 4 * dx) continue;
      Real top = -1;
      for (Index i = 0; i < solver.fluid().ownedCount(); ++i)
        if (solver.fluid().position[i].x() >= x0 && solver.fluid().position[i].x() < x0 + dx)
          top = std::max(top, solver.fluid().position[i].y());
      sum += top + 0.5 * dx;
      ++columns;
    }
    return sum / columns;
  };
  while (solver.time() < 2.0) solver.step();
  const Real draft = level() - bottom(), expected = rhoBox / water.referenceDensity * hb;
  // Cross-check: the level from the fluid's volume Σ m/ρ, (ΣV + b d)/W.
  Real volume = 0;
  for (Index i = 0; i < solver.fluid().ownedCount(); ++i) volume += solver.fluid().mass[i] / solver.fluid().density[i];
  const Real volumeDraft = (volume / W - bottom()) / (1 - b / W);
  const Real tilt = 2 * std::asin(bodies.body(0).state().orientation.z()) * 180 / 3.14159265358979;
  const Real support = bodies.fluidForce(0).y() / (-bodies.body(0).weight(settings.gravity).y());
  std::cout << "floating box: draft " << draft / dx << " dx against Archimedes " << expected / dx << " dx (from the fluid's volume "
            << volumeDraft / dx << " dx), fluid force / weight " << support << ", tilt " << tilt << " deg, heave speed "
            << bodies.body(0).centreVelocity().y() << " m/s\n";
  EXPECT_NEAR(draft / expected, 1.0, 0.05);  // the required 5 %
  EXPECT_LT(std::abs(tilt), 2.0);
}
