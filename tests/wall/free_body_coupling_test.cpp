// Free rigid bodies in a fluid (issue #8): the fluid and a free body exchange momentum to round-off.
// The floating box is a validation case (tests/validation/floating_box_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/mass_properties.hpp"
#include "wall/mesh_wall.hpp"
#include "wall/primitives.hpp"
#include "wall/rigid_body_system.hpp"

using namespace sph;
using wall::ParticleWall;
using wall::RigidBodySystem;

namespace {

wall::ContactLaw quietContacts(Real dx) {
  wall::ContactLaw c;
  c.normalStiffness = 1e3;
  c.radius = 0.5 * dx;
  return c;
}

}  // namespace

TEST(FreeBodyCoupling, FluidAndFreeBodyKeepTheirMomentumWithoutGravity) {
  // A block of water thrown at a free steel cube (3 wall layers): whatever the fluid loses, the
  // cube gains, step by step, to round-off.
  const Real dx = 5e-4;
  SolverSettings settings;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  Material water;
  water.soundSpeed = 20;
  water.dynamicViscosity = 1e-3;
  Solver solver(settings, MaterialTable({water}), Domain{});
  const Real mass = latticeParticleMass(water.referenceDensity, dx, 3);
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3(-2e-3, -2e-3, 0.5 * dx), Vec3(2e-3, 2e-3, 3e-3), dx, 3))
    solver.fluid().add(p, Vec3(0.3, 0.1, -1.0), mass, 0, id++);
  const wall::WallMesh cube(wall::boxSoup(Vec3(-2e-3, -2e-3, -4e-3), Vec3(2e-3, 2e-3, 0)), {}, "cube");
  ParticleWall shape("cube");
  wall::MeshWallOptions o;
  o.spacing = dx;
  o.layers = 3;
  wall::addMeshWall(shape, cube, o);
  RigidBodySystem bodies(quietContacts(dx), Vec3::Zero());
  bodies.addBody("cube", wall::massPropertiesOf(cube, 7800), shape);
  solver.addWall(bodies);
  const Vec3 initial = totalMomentum(solver.fluid()) + bodies.body(0).momentum();
  for (int n = 0; n < 300; ++n) solver.step();
  const Vec3 body = bodies.body(0).momentum(), total = totalMomentum(solver.fluid()) + body;
  const Real scale = totalMass(solver.fluid()) * 1.0;
  std::cout << "free cube: momentum taken from the fluid " << body.transpose() << " kg m/s, fluid + cube changed by "
            << (total - initial).norm() / scale << " relative\n";
  EXPECT_LT(body.z(), -0.05 * scale);  // the cube has taken a good part of the downward momentum
  EXPECT_LT((total - initial).norm(), 1e-10 * scale);
}

