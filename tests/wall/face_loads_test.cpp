// Wall loads on an STL part's own faces: first-layer particles give each face its mean
// pressure, all particles give its normal stress, and the stresses times the face areas add up to the
// normal force on the part.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wall/face_loads.hpp"
#include "wall/mesh_wall.hpp"
#include "wall/wall_motion.hpp"

using namespace wall;

namespace {

struct UnitBoxWall {
  WallMesh mesh{boxSoup(Vec3::Zero(), Vec3::Ones()), {}, "unit box"};
  ParticleWall wall;
  UnitBoxWall() {
    MeshWallOptions o;
    o.spacing = 0.1;
    o.layers = 3;
    addMeshWall(wall, mesh, o);
  }
};

}  // namespace

TEST(FaceLoads, UniformPressureAndANormalPushAddUpOnTheFaces) {
  UnitBoxWall box;
  const FaceLoads loads(box.mesh, box.wall, 0.1);
  ASSERT_EQ(loads.faces().size(), 12u);  // the box's 12 triangles
  // A uniform wall pressure: every face reads it.
  const std::vector<Real> pressure(box.wall.size(), 250.0);
  for (const double p : loads.meanPressure(pressure)) EXPECT_NEAR(p, 250.0, 1e-12);
  // Every particle pushed down by 1 mN: a top face (normal +z) carries +1 mN per particle booked on
  // it, a bottom face −1 mN, a side face nothing; the stress times the area gives those back exactly.
  box.wall.receiveForces(std::vector<Vec3>(box.wall.size(), Vec3(0, 0, -1e-3)));
  const auto stress = loads.normalStress(box.wall, 0.0);
  std::vector<double> expected(12, 0.0);
  for (const Vec3& x : box.wall.positions()) {
    const auto near = box.mesh.nearest(x);
    expected[near.face] += 1e-3 * near.normal.z();
  }
  int loaded = 0;
  for (std::size_t t = 0; t < 12; ++t) {
    EXPECT_NEAR(stress[t] * 0.5, expected[t], 1e-15) << t;  // each triangle is half a unit face
    loaded += std::abs(expected[t]) > 0;
  }
  EXPECT_EQ(loaded, 4);  // the two top and the two bottom triangles
}

TEST(FaceLoads, VerticesFollowThePrescribedMotion) {
  UnitBoxWall box;
  box.wall.setMotion(std::make_shared<ConstantVelocity>(Vec3(2, 0, 0)));
  const FaceLoads loads(box.mesh, box.wall, 0.1);
  const auto moved = loads.verticesAt(box.wall, 0.5);
  ASSERT_EQ(moved.size(), loads.faces().vertices.size());
  for (std::size_t v = 0; v < moved.size(); ++v) EXPECT_NEAR((moved[v] - loads.faces().vertices[v] - Vec3(1, 0, 0)).norm(), 0, 1e-12);
}
