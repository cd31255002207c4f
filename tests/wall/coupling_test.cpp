// Fluid–wall coupling through libwall's walls: a vessel made from a mesh carries the
// water's weight, fluid and wall momentum balance, and a moving wall drives Couette flow with the
// viscous shear force μU/L. A free body takes the fluid's momentum to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <random>

#include "sph/diagnostics.hpp"
#include "thrown_water_block.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "sph/virial.hpp"
#include "wall/mesh_wall.hpp"
#include "wall/primitives.hpp"
#include "wall/deformable_body_system.hpp"
#include "wall/rigid_body_system.hpp"
#include "wall/mass_properties.hpp"

using namespace sph;
using wall::MeshWallOptions;
using wall::ParticleWall;
using wall::WallMesh;

namespace {

TEST(MeshWallCoupling, VesselFromAMeshCarriesTheWatersWeight) {
  // A closed box mesh 8 × 8 × 16 dx holding water 10 dx deep (the lid is out of the kernel's reach).
  const Real dx = 0.01, g = 9.81, H = 10 * dx, width = 8 * dx;
  SolverSettings settings;
  settings.particleSpacing = dx;
  settings.gravity = Vec3(0, 0, -g);
  settings.damping = {0.3, 0.6, 0.05};
  settings.densityUpdate = DensityUpdate::Continuity;
  Material water;
  water.soundSpeed = 10 * std::sqrt(2 * g * H);
  water.artificialViscosity = 0.05;
  Solver solver(settings, MaterialTable({water}), Domain{});
  const Real mass = latticeParticleMass(water.referenceDensity, dx, 3);
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3::Zero(), Vec3(width, width, H), dx, 3))
    solver.fluid().add(p, Vec3::Zero(), mass, 0, id++);
  const WallMesh vessel(wall::boxSoup(Vec3::Zero(), Vec3(width, width, 16 * dx)), {}, "vessel");
  ParticleWall walls("vessel");
  MeshWallOptions o;
  o.spacing = dx;
  o.layers = static_cast<int>(std::ceil(solver.kernel().supportRadius() / dx));
  o.fluidSide = MeshWallOptions::FluidSide::Inside;
  wall::addMeshWall(walls, vessel, o);
  solver.addWall(walls);
  while (solver.time() < 0.9) solver.step();
  const Real load = -walls.totalFluidForce()[2] / (totalMass(solver.fluid()) * g);
  // Mean normal stress on the floor: the wall particles below the floor's plane (those at the floor's
  // edges, with slanted normals, carry part of its load).
  Real floorForce = 0;
  for (std::size_t k = 0; k < walls.size(); ++k)
    if (walls.positions()[k].z() < 0) floorForce -= walls.fluidForce()[k].z();
  const Real floorPressure = floorForce / (width * width);
  std::cout << "mesh vessel (" << walls.size() << " wall particles): vertical load / weight = " << load
            << ", floor pressure / rho g H = " << floorPressure / (water.referenceDensity * g * H) << "\n";
  EXPECT_NEAR(load, 1.0, 0.03);
  // The side walls carry no vertical load to first order, so the floor alone sees ρ g H.
  EXPECT_NEAR(floorPressure / (water.referenceDensity * g * H), 1.0, 0.03);
}

using pfsph_test::thrownWaterBlock;

TEST(MeshWallCoupling, FluidAndWallMomentumBalanceWithoutGravity) {
  // A block of water thrown at the flat plate of meshes/ (top face at z = 0): the momentum the
  // fluid loses is what the wall receives, step by step, to round-off.
  const Real dx = 5e-4;
  const auto owned = thrownWaterBlock(dx);
  Solver& solver = *owned;
  const WallMesh plate = WallMesh::fromFile(std::filesystem::path(PFSPH_MESH_DIR) / "flat_plate.stl");
  ParticleWall walls("plate");
  MeshWallOptions o;
  o.spacing = dx;
  o.layers = 3;
  wall::addMeshWall(walls, plate, o);
  solver.addWall(walls);
  const Vec3 initial = totalMomentum(solver.fluid());
  Vec3 impulseOnWall = Vec3::Zero();
  for (int n = 0; n < 300; ++n) {
    const Real dt = solver.step();
    impulseOnWall += dt * walls.totalFluidForce();
  }
  const Vec3 lost = initial - totalMomentum(solver.fluid());
  const Real scale = totalMass(solver.fluid()) * 1.0;
  std::cout << "momentum lost by the fluid " << lost.transpose() << " kg m/s, impulse on the wall "
            << impulseOnWall.transpose() << "\n";
  EXPECT_LT(lost.z(), -0.1 * scale);  // the plate has taken a good part of the downward momentum
  EXPECT_LT((lost - impulseOnWall).norm(), 1e-10 * scale);
}

TEST(WallVirial, WallForcesOfThePairVirialAreTheMomentumEquationsWallTerms) {
  // A jittered water block at rest on a plate of 60° wettability, with the pairwise force: the force
  // the virial gives each fluid particle from the walls (pressure plus pairwise, wall_film.hpp's and
  // the sessile drops' measurement) adds up to what the wall receives from the force pass, and the
  // per-particle fluid–fluid tensors add up to the totals.
  const Real dx = 1e-4, cutoff = 4 * dx;
  SolverSettings settings;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  WettingInputs in;
  in.dimension = 3;
  in.cutoff = cutoff;
  in.surfaceTension = 0.0728;
  in.liquidNumberDensity = 1 / (dx * dx * dx);
  in.wallNumberDensity = {in.liquidNumberDensity};
  in.contactAngles = {60 * std::numbers::pi / 180};
  in.lambda = pairwiseForceLambda(3, cutoff);
  settings.pairwise = wettingTable(in);
  Material water;
  water.soundSpeed = 15;
  Domain domain;
  domain.lower = Vec3::Constant(-1);
  Solver solver(settings, MaterialTable({water}), domain);
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> jitter(-0.15 * dx, 0.15 * dx);
  GlobalId id = 0;
  for (auto p : latticePoints(Vec3::Zero(), Vec3(8 * dx, 8 * dx, 6 * dx), dx, 3)) {
    for (int k = 0; k < 3; ++k) p[k] += jitter(rng);
    solver.fluid().add(p, Vec3::Zero(), latticeParticleMass(1000, dx, 3), 0, id++);
  }
  ParticleWall plate("plate");
  wall::addSlab(plate, Vec3(-5 * dx, -5 * dx, -5 * dx), Vec3(13 * dx, 13 * dx, 0), Vec3::UnitZ(), dx, 3, 0);
  solver.addWall(plate);
  solver.evaluate();
  const PairVirial v = solver.pairVirial();
  Vec3 fromVirial = Vec3::Zero(), pairwisePart = Vec3::Zero();
  Mat3 pressureSum = Mat3::Zero(), pairwiseSum = Mat3::Zero();
  for (Index i = 0; i < solver.fluid().ownedCount(); ++i) {
    fromVirial += v.wallPressureForce[i] + v.wallPairwiseForce[i];
    pairwisePart += v.wallPairwiseForce[i];
    pressureSum += v.particlePressureVirial[i];
    pairwiseSum += v.particlePairwiseVirial[i];
  }
  const Vec3 received = plate.totalFluidForce();
  std::cout << "wall force from the virial " << fromVirial.transpose() << " N, received by the wall " << received.transpose()
            << " N (pairwise part " << pairwisePart.transpose() << ")\n";
  EXPECT_LT(pairwisePart.z(), 0);  // the wettable plate pulls the block down
  EXPECT_GT((fromVirial - pairwisePart).z(), 0);  // and its pressure pushes it up
  EXPECT_LT((fromVirial + received).norm(), 1e-10 * pairwisePart.norm());
  EXPECT_LT((pressureSum - v.pressure).norm(), 1e-12 * v.pressure.norm());
  EXPECT_LT((pairwiseSum - v.pairwise).norm(), 1e-12 * v.pairwise.norm());
}

TEST(MovingWallCoupling, CouetteFlowSettlesToTheLinearProfileAndShearForce) {
  // 2D: water-like fluid (ν = 1e-4 m²/s) between a fixed wall at y = 0 and a wall at y = L that moves
  // at U along x through a periodic box. Steady state: u = U y / L, shear on the moving wall μ U / L.
  const Real dx = 1e-4, L = 20 * dx, Lx = 12 * dx, U = 0.01;
  SolverSettings settings;
  settings.dimension = 2;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  Material fluid;
  fluid.dynamicViscosity = 0.1;
  fluid.soundSpeed = 0.5;  // 50 U
  fluid.bordersVacuum = false;
  Domain domain;
  domain.upper = Vec3(Lx, L, 0);
  domain.periodic = {true, false, false};
  Solver solver(settings, MaterialTable({fluid}), domain);
  const Real mass = latticeParticleMass(fluid.referenceDensity, dx, 2);
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3::Zero(), Vec3(Lx, L, 0), dx, 2)) solver.fluid().add(p, Vec3::Zero(), mass, 0, id++);
  const int layers = static_cast<int>(std::ceil(solver.kernel().supportRadius() / dx));
  ParticleWall bottom("bottom"), top("top");
  wall::addSlab(bottom, Vec3(0, -layers * dx, 0), Vec3(Lx, 0, 0), Vec3::UnitY(), dx, 2, 0);
  wall::addSlab(top, Vec3(0, L, 0), Vec3(Lx, L + layers * dx, 0), -Vec3::UnitY(), dx, 2, 1);
  top.wrapInto(domain);
  top.setMotion(std::make_shared<wall::ConstantVelocity>(Vec3(U, 0, 0)));
  solver.addWall(bottom);
  solver.addWall(top);
  const Real nu = fluid.dynamicViscosity / fluid.referenceDensity;
  while (solver.time() < 0.8 * L * L / nu) solver.step();  // slowest mode decays by e^{-π² 0.8}

  Real err2 = 0, ref2 = 0;
  for (Index i = 0; i < solver.fluid().size(); ++i) {
    const Real expected = U * solver.fluid().position[i].y() / L;
    err2 += std::pow(solver.fluid().velocity[i].x() - expected, 2);
    ref2 += expected * expected;
  }
  const Real profileError = std::sqrt(err2 / ref2);
  const Real shear = -top.totalFluidForce().x() / (fluid.dynamicViscosity * U / L * Lx);
  const Real bottomShear = bottom.totalFluidForce().x() / (fluid.dynamicViscosity * U / L * Lx);
  std::cout << "Couette: L2 profile error " << profileError << ", shear on the moving wall / (mu U/L A) = " << shear
            << ", on the fixed wall " << bottomShear << "\n";
  // About 3 x what it reads (6.8e-4; 0.9979 and 0.9963).
  EXPECT_LT(profileError, 0.002);
  EXPECT_NEAR(shear, 1.0, 0.01);
  EXPECT_NEAR(bottomShear, 1.0, 0.01);
}

TEST(FreeBodyCoupling, FluidAndFreeBodyKeepTheirMomentumWithoutGravity) {
  // A block of water thrown at a free steel cube (3 wall layers): whatever the fluid loses, the
  // cube gains, step by step, to round-off.
  const Real dx = 5e-4;
  const auto owned = thrownWaterBlock(dx);
  Solver& solver = *owned;
  const wall::WallMesh cube(wall::boxSoup(Vec3(-2e-3, -2e-3, -4e-3), Vec3(2e-3, 2e-3, 0)), {}, "cube");
  ParticleWall shape("cube");
  MeshWallOptions o;
  o.spacing = dx;
  o.layers = 3;
  wall::addMeshWall(shape, cube, o);
  wall::ContactLaw contact;  // no contact happens here; any valid law will do
  contact.normalStiffness = 1e3;
  contact.radius = 0.5 * dx;
  wall::RigidBodySystem bodies(contact, Vec3::Zero());
  solver.addWall(shape);  // the body's wall first, then the system that moves it
  bodies.addBody(wall::massPropertiesOf(cube, 7800), shape);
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

TEST(DeformableBodyCoupling, FluidAndSoftCubeKeepTheirMomentumAndTheCubeDeforms) {
  // The same block of water thrown at a free soft cube (quadratic tetrahedra, E = 20 kPa): whatever
  // the fluid loses the cube's nodes gain, to round-off, and the cube is squashed where it was hit.
  const Real dx = 5e-4;
  const auto owned = thrownWaterBlock(dx);
  Solver& solver = *owned;
  const Vec3 lower(-2e-3, -2e-3, -4e-3), upper(2e-3, 2e-3, 0);
  const wall::WallMesh cube(wall::boxSoup(lower, upper), {}, "cube");
  ParticleWall shape("cube");
  MeshWallOptions o;
  o.spacing = dx;
  o.layers = 3;
  wall::addMeshWall(shape, cube, o);
  wall::ElasticMaterial soft;
  soft.density = 1000;
  soft.youngModulus = 2e4;
  soft.poissonRatio = 0.3;
  wall::DeformableBodySystem solids;
  solver.addWall(shape);  // the body's wall first, then the system that moves it
  solids.addBody(wall::ElasticBody(wall::quadraticTetMesh(wall::boxTetMesh(lower, upper, {4, 4, 4})), soft), shape);
  solver.addWall(solids);
  const auto solidMomentum = [&] {
    Vec3 p = Vec3::Zero();
    const auto& body = solids.body(0);
    for (std::size_t i = 0; i < body.nodeCount(); ++i) p += body.masses()[i] * body.velocities()[i];
    return p;
  };
  // The cube is squashed, not just pushed: its top face moves down further than its bottom.
  const auto& solid = solids.body(0);
  const auto squash = [&] {
    Real top = 0, bottom = 0;
    int tops = 0, bottoms = 0;
    for (std::size_t i = 0; i < solid.nodeCount(); ++i) {
      const Real z = solid.mesh().nodes[i].z();
      if (z > upper.z() - 1e-9) top += solid.displacement(i).z(), ++tops;
      if (z < lower.z() + 1e-9) bottom += solid.displacement(i).z(), ++bottoms;
    }
    return bottom / bottoms - top / tops;
  };
  const Vec3 initial = totalMomentum(solver.fluid()) + solidMomentum();
  Real mostSquashed = 0;
  for (int n = 0; n < 300; ++n) {
    solver.step();
    mostSquashed = std::max(mostSquashed, squash());
  }
  const Vec3 body = solidMomentum(), total = totalMomentum(solver.fluid()) + body;
  const Real scale = totalMass(solver.fluid()) * 1.0;
  std::cout << "soft cube: momentum taken from the fluid " << body.transpose() << " kg m/s, fluid + cube changed by "
            << (total - initial).norm() / scale << " relative; squashed by up to " << mostSquashed / dx << " dx; "
            << solids.lastSubsteps() << " solid sub-steps per step\n";
  EXPECT_LT(body.z(), -0.05 * scale);
  EXPECT_LT((total - initial).norm(), 1e-10 * scale);
  EXPECT_GT(mostSquashed, 0.05 * dx);
}

}  // namespace
