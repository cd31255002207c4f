// What keeps fluid on its side of a particle wall's face (sph/wall_crossing.hpp). The face's
// repulsion: a particle behind the face is pushed out by a critically damped spring as stiff as the
// liquid's compression, never pulled, and the wall takes the reaction. The no-penetration guard: a
// particle that has gone through the wall's first layer (more than one spacing behind the surface) is
// mirrored back across that plane and bounces, the wall receives the momentum, and fluid in front of
// the surface, in the first layer's hollows and holes, or beside a convex edge is left alone.
#include <gtest/gtest.h>

#include <vector>

#include "sph/lattice.hpp"
#include "sph/cell_grid.hpp"
#include "sph/wall_crossing.hpp"

using namespace sph;

namespace {

constexpr Real dx = 0.01;

// Three layers of a plate whose top surface is z = 0 (particles at z = −dx/2, −3dx/2, −5dx/2) over
// x, y ∈ [0, 6 dx], with each particle's depth −z, and the lists of the given fluid particles.
struct Plate {
  std::vector<Vec3> position, normal, fluidPosition, fluidVelocity;
  std::vector<Real> volume, depth, fluidMass;
  std::vector<int> surface;
  Domain domain;
  WallNeighbourhood wall;

  explicit Plate(std::vector<Vec3> fluid, bool withDepth = true) : fluidPosition(std::move(fluid)) {
    for (const auto& p : latticePoints(Vec3(0, 0, -3 * dx), Vec3(6 * dx, 6 * dx, 0), dx, 3)) {
      position.push_back(p);
      normal.emplace_back(0, 0, 1);
      volume.push_back(dx * dx * dx);
      depth.push_back(-p.z());
      surface.push_back(0);
    }
    fluidVelocity.assign(fluidPosition.size(), Vec3(0.1, 0, -0.5));
    fluidMass.assign(fluidPosition.size(), 1e-3);
    wall.view = WallParticlesView{position, {}, {}, normal, volume, surface, withDepth ? std::span<const Real>(depth) : std::span<const Real>()};
    CellGrid grid;
    grid.build(position, 2 * dx, domain, 3);
    wall.fluidToWall.build(grid, position, fluidPosition, false, 0);
    wall.force.assign(position.size(), Vec3::Zero());
  }
  long long guard(Real dt = 1e-4) {
    return reflectOutOfWall(fluidPosition, fluidVelocity, fluidMass, wall, domain, 3, dt);
  }
  //! The face's repulsion at sound speed c0 for every particle; returns how many it pushed.
  long long repel(Real c0) {
    soundSpeed.assign(fluidPosition.size(), c0);
    acceleration.assign(fluidPosition.size(), Vec3::Zero());
    return addWallFaceRepulsion(fluidPosition, fluidVelocity, fluidMass, soundSpeed, acceleration, wall, domain, 3, reaction,
                                pushedBy);
  }
  std::vector<Real> soundSpeed;
  std::vector<Vec3> acceleration, reaction;
  std::vector<Index> pushedBy;
  Vec3 totalWallForce() const {
    Vec3 sum = Vec3::Zero();
    for (const auto& f : wall.force) sum += f;
    return sum;
  }
};

TEST(WallCrossing, AParticleBehindTheSurfaceIsMirroredAndBouncesAndTheWallTakesItsMomentum) {
  // Mirrored across the guard plane z = −dx.
  const Vec3 inside(3.2 * dx, 2.9 * dx, -1.3 * dx), deep(1.4 * dx, 4.6 * dx, -2.2 * dx);
  Plate plate({inside, deep});
  const Real dt = 1e-4;
  EXPECT_EQ(plate.guard(dt), 2);
  EXPECT_NEAR(plate.fluidPosition[0].z(), -0.7 * dx, 1e-15);
  EXPECT_NEAR(plate.fluidPosition[1].z(), 0.2 * dx, 1e-15);
  EXPECT_DOUBLE_EQ(plate.fluidPosition[0].x(), inside.x());  // along the surface nothing changes
  EXPECT_DOUBLE_EQ(plate.fluidVelocity[0].x(), 0.1);
  EXPECT_DOUBLE_EQ(plate.fluidVelocity[0].z(), 0.5);
  // Each particle's momentum change 2 m |u_z| goes into the wall within this step: F dt = −Δp.
  const Vec3 fluidGain = 2 * Vec3(0, 0, 2 * 1e-3 * 0.5);
  EXPECT_NEAR((plate.totalWallForce() * dt + fluidGain).norm(), 0, 1e-15);
}

TEST(WallCrossing, ParticlesInFrontOfTheSurfaceOrBesideAConvexEdgeAreLeftAlone) {
  // In front: half a spacing above the plate, and just above it. Over a hollow of the first layer, 0.42 dx
  // behind the surface, and in one of its holes, 0.58 dx behind it, where a wetting wall's contact line
  // rests. Beside: outside the plate's side face x = 0, below its top; its nearest wall particle is a
  // second-layer corner one, whose patch does not reach it.
  const std::vector<Vec3> fluid{Vec3(2.5 * dx, 2.5 * dx, 0.5 * dx), Vec3(4.1 * dx, 1.3 * dx, 1e-6 * dx),
                                Vec3(3.0 * dx, 4.0 * dx, -0.42 * dx), Vec3(2.0 * dx, 3.0 * dx, -0.58 * dx),
                                Vec3(-0.5 * dx, 3.5 * dx, -1.3 * dx)};
  Plate plate(fluid);
  EXPECT_EQ(plate.guard(), 0);
  for (std::size_t i = 0; i < fluid.size(); ++i) EXPECT_EQ(plate.fluidPosition[i], fluid[i]);
  EXPECT_EQ(plate.totalWallForce(), Vec3::Zero());
}

TEST(WallCrossing, AWallThatDoesNotKnowItsDepthsIsNotGuarded) {
  Plate plate({Vec3(3.2 * dx, 2.9 * dx, -1.3 * dx)}, /*withDepth=*/false);
  EXPECT_EQ(plate.guard(), 0);
  EXPECT_DOUBLE_EQ(plate.fluidPosition[0].z(), -1.3 * dx);
}

TEST(WallCrossing, AParticleLeavingTheWallIsMovedOutButKeepsItsVelocity) {
  Plate plate({Vec3(3.2 * dx, 2.9 * dx, -1.3 * dx)});
  plate.fluidVelocity[0] = Vec3(0, 0, 0.2);  // already on its way out: no impulse
  EXPECT_EQ(plate.guard(), 1);
  EXPECT_NEAR(plate.fluidPosition[0].z(), -0.7 * dx, 1e-15);
  EXPECT_DOUBLE_EQ(plate.fluidVelocity[0].z(), 0.2);
  EXPECT_EQ(plate.totalWallForce(), Vec3::Zero());
}

TEST(WallFaceRepulsion, AParticleBehindTheFaceIsPushedOutAsStiffAsTheLiquidAndTheWallTakesTheReaction) {
  // At rest 0.2 dx behind the face: a = ω² δ with ω = c0/dx. Approaching at 0.5 m/s: 2ω × 0.5 more.
  const Real c0 = 20, omega = c0 / dx;
  Plate plate({Vec3(3.2 * dx, 2.9 * dx, -0.2 * dx), Vec3(1.4 * dx, 4.6 * dx, -0.2 * dx)});
  plate.fluidVelocity[0] = Vec3(0.1, 0, 0);
  EXPECT_EQ(plate.repel(c0), 2);
  EXPECT_NEAR(plate.acceleration[0].z(), omega * omega * 0.2 * dx, 1e-9 * omega * omega * dx);
  EXPECT_NEAR(plate.acceleration[1].z(), omega * omega * 0.2 * dx + 2 * omega * 0.5, 1e-9 * omega * omega * dx);
  EXPECT_DOUBLE_EQ(plate.acceleration[0].x(), 0);  // along the face nothing changes
  EXPECT_DOUBLE_EQ(plate.acceleration[0].y(), 0);
  const Vec3 fluidForce = 1e-3 * (plate.acceleration[0] + plate.acceleration[1]);
  EXPECT_NEAR((plate.totalWallForce() + fluidForce).norm(), 0, 1e-12 * fluidForce.norm());
}

TEST(WallFaceRepulsion, NothingInFrontOfTheFaceBesideAConvexEdgeOrForAWallWithoutDepths) {
  const std::vector<Vec3> fluid{Vec3(2.5 * dx, 2.5 * dx, 0.5 * dx), Vec3(4.1 * dx, 1.3 * dx, 1e-6 * dx),
                                Vec3(-0.5 * dx, 3.5 * dx, -1.3 * dx)};
  Plate plate(fluid);
  EXPECT_EQ(plate.repel(20), 0);
  for (const auto& a : plate.acceleration) EXPECT_EQ(a, Vec3::Zero());
  EXPECT_EQ(plate.totalWallForce(), Vec3::Zero());
  Plate withoutDepths({Vec3(3.2 * dx, 2.9 * dx, -0.3 * dx)}, /*withDepth=*/false);
  EXPECT_EQ(withoutDepths.repel(20), 0);
}

TEST(WallFaceRepulsion, InAConcaveCornerThePushIsAlongTheFaceTheParticleHasGoneInto) {
  // A wall standing on the plate: its face x = 0 over z > 0 (solid x < 0), sampled at 1.5 dx with its
  // lowest row at z = 0.75 dx, as a curved part's rows need not meet the plate's. A particle 0.2 dx
  // behind that face and just above the plate has a plate particle as its nearest wall particle,
  // whose face it is in front of; the standing face's patch covers it, and its push is along +x.
  const Real c0 = 20, omega = c0 / dx, standing = 1.5 * dx;
  Plate plate({Vec3(-0.2 * dx, 3.5 * dx, 0.02 * dx)});
  for (Real y = 0.75 * dx; y < 6 * dx; y += standing)
    for (Real z = 0.75 * dx; z < 6 * dx; z += standing)
      for (int layer = 0; layer < 3; ++layer) {
        plate.position.emplace_back(-(0.75 + layer * 1.5) * dx, y, z);
        plate.normal.emplace_back(1, 0, 0);
        plate.volume.push_back(standing * standing * standing);
        plate.depth.push_back((0.75 + layer * 1.5) * dx);
        plate.surface.push_back(0);
      }
  plate.wall.view = WallParticlesView{plate.position, {}, {}, plate.normal, plate.volume, plate.surface, plate.depth};
  CellGrid grid;
  grid.build(plate.position, 2 * dx, plate.domain, 3);
  plate.wall.fluidToWall.build(grid, plate.position, plate.fluidPosition, false, 0);
  plate.wall.force.assign(plate.position.size(), Vec3::Zero());
  plate.fluidVelocity[0] = Vec3::Zero();
  const auto row = plate.wall.fluidToWall.near(0);
  Index nearest = row[0];
  for (const Index k : row)
    if ((plate.position[k] - plate.fluidPosition[0]).norm() < (plate.position[nearest] - plate.fluidPosition[0]).norm()) nearest = k;
  ASSERT_EQ(plate.normal[nearest], Vec3(0, 0, 1));  // the set-up: the plate's particle is the nearest
  EXPECT_EQ(plate.repel(c0), 1);
  const Real omegaOfStanding = c0 / standing;
  EXPECT_NEAR(plate.acceleration[0].x(), omegaOfStanding * omegaOfStanding * 0.2 * dx, 1e-9 * omega * omega * dx);
  EXPECT_DOUBLE_EQ(plate.acceleration[0].z(), 0);
}

TEST(WallFaceRepulsion, ItNeverPullsAParticleThatIsLeavingFastEnough) {
  // 0.1 dx behind, leaving at u_n > ω δ / 2: the damping would outweigh the spring, so no force.
  const Real c0 = 20, omega = c0 / dx;
  Plate plate({Vec3(3.2 * dx, 2.9 * dx, -0.1 * dx)});
  plate.fluidVelocity[0] = Vec3(0, 0, 0.6 * omega * 0.1 * dx);
  EXPECT_EQ(plate.repel(c0), 0);
  EXPECT_EQ(plate.acceleration[0], Vec3::Zero());
  EXPECT_EQ(plate.totalWallForce(), Vec3::Zero());
}

}  // namespace
