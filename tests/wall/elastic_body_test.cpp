// Deformable walls: the finite-element solid without fluid. Meshes of a box, the patch
// checks (a rotation strains nothing, a stretch stores ½ ε:C:ε), free fall and the energy over 10 000
// undamped steps. The cantilever against Euler–Bernoulli is tests/wall/cantilever_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include <Eigen/Geometry>

#include "wall/elastic_body.hpp"

#include <filesystem>

#include "cantilever.hpp"
#include "wall/deformable_body_system.hpp"
#include "wall/tet_mesher.hpp"

using namespace wall;
using namespace pfsph_test;

TEST(TetMesh, BoxSplitsIntoPositiveTetrahedraThatFillIt) {
  const TetMesh linear = boxTetMesh(Vec3(0, 0, 0), Vec3(2, 1, 0.5), {2, 1, 1});
  EXPECT_EQ(linear.elements.size(), 12u);
  EXPECT_EQ(linear.nodes.size(), 12u);
  EXPECT_NEAR(linear.volume(), 1.0, 1e-14);
  const TetMesh quadratic = quadraticTetMesh(linear);
  // The Kuhn split's edges are the cube edges, one diagonal per face and the body diagonal: their
  // middles are the points of the half-spaced grid, each once.
  EXPECT_EQ(quadratic.nodes.size(), 5u * 3u * 3u);
  EXPECT_NEAR(quadratic.volume(), 1.0, 1e-14);
  for (const auto& e : quadratic.elements)
    for (std::size_t m = 0; m < kTetEdges.size(); ++m) {
      const Vec3 middle = 0.5 * (quadratic.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(kTetEdges[m][0])])] +
                                 quadratic.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(kTetEdges[m][1])])]);
      EXPECT_LT((quadratic.nodes[static_cast<std::size_t>(e[4 + m])] - middle).norm(), 1e-15);
    }
  EXPECT_THROW(boxTetMesh(Vec3::Zero(), Vec3(1, 1, 1), {0, 1, 1}), std::invalid_argument);
}

TEST(ElasticBody, RotationStrainsNothingAndAStretchStoresTheElasticEnergy) {
  const ElasticMaterial m = rubber();
  const Real E = m.youngModulus, nu = m.poissonRatio;
  const Real lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  for (const bool quadratic : {false, true}) {
    TetMesh mesh = boxTetMesh(Vec3::Zero(), Vec3(0.02, 0.01, 0.01), {2, 1, 1});
    if (quadratic) mesh = quadraticTetMesh(mesh);
    ElasticBody body(mesh, m);
    // A rigid turn of 60° about a skew axis, then a shift: no strain, no force.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(std::numbers::pi / 3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (std::size_t i = 0; i < body.nodeCount(); ++i) body.setPosition(i, R * mesh.nodes[i] + Vec3(0.1, -0.2, 0.3));
    EXPECT_LT(body.strainEnergy(), 1e-20);
    for (const Vec3& f : body.internalForces()) EXPECT_LT(f.norm(), 1e-9);
    // Uniaxial strain ε along x, then turned: energy ½ (λ + 2μ) ε² V whatever the turn.
    const Real strain = 1e-3;
    for (std::size_t i = 0; i < body.nodeCount(); ++i)
      body.setPosition(i, R * Vec3(mesh.nodes[i].x() * (1 + strain), mesh.nodes[i].y(), mesh.nodes[i].z()));
    const Real expected = 0.5 * (lambda + 2 * mu) * strain * strain * mesh.volume();
    EXPECT_NEAR(body.strainEnergy() / expected, 1.0, 1e-9) << (quadratic ? "quadratic" : "linear");
    // The internal forces balance (no net force or torque on a free body).
    Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
    for (std::size_t i = 0; i < body.nodeCount(); ++i) {
      net += body.internalForces()[i];
      torque += body.positions()[i].cross(body.internalForces()[i]);
    }
    EXPECT_LT(net.norm(), 1e-9);
    EXPECT_LT(torque.norm(), 1e-10);
  }
}

TEST(ElasticBody, FreeBodyFallsWithoutDeforming) {
  ElasticBody body(beamMesh(4, 1), rubber());
  body.setGravity(Vec3(0, 0, -9.81));
  const Real t = 0.01;
  body.advance(t);
  for (std::size_t i = 0; i < body.nodeCount(); ++i) EXPECT_NEAR(body.displacement(i).z(), -0.5 * 9.81 * t * t, 1e-12);
  EXPECT_LT(body.strainEnergy(), 1e-15);
}

TEST(ElasticBody, UndampedEnergyStaysBoundedOver10000Steps) {
  // The clamped beam struck at its tip swings with no damping; velocity Verlet at the stable step
  // keeps the total energy within a small band and does not drift.
  ElasticBody beam(beamMesh(10, 1), rubber());
  beam.clamp(atTheWall);
  for (std::size_t i = 0; i < beam.nodeCount(); ++i)
    if (!beam.clamped(i)) beam.setVelocity(i, Vec3(0, 0, 0.2 * beam.mesh().nodes[i].x() / kLength));
  const Real initial = beam.kineticEnergy() + beam.strainEnergy();
  Real lowest = initial, highest = initial;
  const Real h = beam.stableTimeStep();
  for (int s = 0; s < 10000; ++s) {
    beam.step(h);
    if (s % 10 == 0) {
      const Real e = beam.kineticEnergy() + beam.strainEnergy();
      lowest = std::min(lowest, e);
      highest = std::max(highest, e);
    }
  }
  const Real final = beam.kineticEnergy() + beam.strainEnergy();
  std::cout << "undamped beam: " << 10000 * h / (1 / eulerBernoulliFrequency(rubber())) << " periods, energy band "
            << (highest - lowest) / initial << ", drift " << (final - initial) / initial << " (step " << h << " s)\n";
  EXPECT_LT((highest - lowest) / initial, 0.01);
  EXPECT_LT(std::abs(final - initial) / initial, 0.01);
}


TEST(TetMesher, BoxPartMeshesToItsVolumeWithItsCornersKept) {
  const Vec3 lower(0, 0, 0), upper(0.04, 0.02, 0.01);
  const WallMesh box(boxSoup(lower, upper), {}, "box");
  TetMeshOptions o;
  o.size = 0.005;
  const TetMesh mesh = tetMeshOf(box, o);
  EXPECT_TRUE(mesh.quadratic);
  EXPECT_GT(mesh.elements.size(), 20u);
  // Sharp edges are features: the meshed solid is the box itself, corners included.
  EXPECT_NEAR(mesh.volume() / box.volume(), 1.0, 1e-9);
  Eigen::AlignedBox3d bounds;
  for (const Vec3& x : mesh.nodes) bounds.extend(x);
  EXPECT_LT((bounds.min() - lower).norm(), 1e-12);
  EXPECT_LT((bounds.max() - upper).norm(), 1e-12);
  // Every node of the x = 0 face is found there (the face a cantilever is clamped by).
  const auto clamped = nodesOnSurface(mesh, box, 0, 1e-9);
  std::size_t onFace = 0;
  for (const Vec3& x : mesh.nodes) onFace += x.x() < 1e-12;
  EXPECT_GE(clamped.size(), onFace);
  o.size = -1;
  EXPECT_THROW(tetMeshOf(box, o), std::invalid_argument);
}

TEST(TetMesher, CurvedPartMeshesToTheVolumeItEncloses) {
  const WallMesh ball = WallMesh::fromFile(std::filesystem::path(PFSPH_MESH_DIR) / "sphere_4mm.stl");
  TetMeshOptions o;
  o.size = 0.5e-3;
  const TetMesh mesh = tetMeshOf(ball, o);
  // Mesh_3 keeps its boundary within facet_distance d = size/10 of the part's surface, so the volume
  // is within d × area of the part's: 3 d / R of a ball of radius R = 2 mm (7.5 %).
  const Real bound = 3 * 0.1 * o.size / 2e-3;
  std::cout << "meshed ball: volume " << mesh.volume() / ball.volume() << " of the STL's (bound " << 1 - bound << "), "
            << mesh.elements.size() << " quadratic tetrahedra\n";
  EXPECT_NEAR(mesh.volume() / ball.volume(), 1.0, bound);
  const ElasticBody body(mesh, rubber());  // every element positive, every node massive
  EXPECT_GT(body.stableTimeStep(), 0);
}

TEST(DeformableBodySystem, FluidForcesReachTheNodesWithTheirTotalForceAndMoment) {
  // Wall particles inside the solid's elements and below it (outside every element, as a thin
  // plate's lower layers): forces on them, spread to the nodes as N_a f, keep Σ f and Σ x × f.
  const Real dx = 1e-3;
  ElasticBody solid(quadraticTetMesh(boxTetMesh(Vec3(0, 0, -2e-3), Vec3(6e-3, 4e-3, 0), {3, 2, 1})), rubber());
  ParticleWall wall("plate");
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) wall.add(Vec3((i + 0.5) * dx, (j + 0.5) * dx, -(k + 0.5) * dx), Vec3::UnitZ(), dx * dx * dx, 0);
  DeformableBodySystem system;
  system.addBody(std::move(solid), wall);
  std::vector<Vec3> force(wall.size());
  Vec3 total = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t p = 0; p < force.size(); ++p) {
    force[p] = Vec3(std::sin(1.7 * p), std::cos(0.3 * p), std::sin(2.9 * p + 1));
    total += force[p];
    moment += wall.positions()[p].cross(force[p]);
  }
  wall.receiveForces(force);
  const auto& body = system.body(0);
  const std::vector<Vec3> reference(body.positions().begin(), body.positions().end());
  system.completeStep(0, 1e-9, {});
  Vec3 nodeTotal = Vec3::Zero(), nodeMoment = Vec3::Zero();
  for (std::size_t i = 0; i < body.nodeCount(); ++i) {
    nodeTotal += body.loads()[i];
    nodeMoment += reference[i].cross(body.loads()[i]);
  }
  EXPECT_LT((nodeTotal - total).norm(), 1e-12 * force.size());
  EXPECT_LT((nodeMoment - moment).norm(), 1e-14 * force.size());
  // The particles moved with the solid's nodes: after a tiny step they are where they were.
  EXPECT_LT((wall.positions()[0] - Vec3(0.5 * dx, 0.5 * dx, -0.5 * dx)).norm(), 1e-12);
  // Output points (the part's vertices) follow the solid too: shifted and sheared with it, inside
  // and outside the elements alike (a linear field is reproduced exactly by both weightings).
  auto& moved = system.body(0);
  const auto place = [](const Vec3& X) { return Vec3(X.x() + 0.1 * X.z() + 1e-3, X.y(), X.z()); };
  for (std::size_t i = 0; i < moved.nodeCount(); ++i) moved.setPosition(i, place(moved.mesh().nodes[i]));
  const std::vector<Vec3> corners{Vec3(0, 0, 0), Vec3(6e-3, 4e-3, -2e-3), Vec3(3e-3, 1e-3, -3.5e-3)};
  const auto now = wall.deformation()->deformedPoints(corners);
  for (std::size_t k = 0; k < corners.size(); ++k) EXPECT_LT((now[k] - place(corners[k])).norm(), 1e-15) << "point " << k;
}
