// Wall primitives: particle counts, normals into the fluid, no wall particle inside the fluid region.
#include <gtest/gtest.h>

#include "wall/primitives.hpp"

using namespace wall;

TEST(Tank, CountsAndNormals3D) {
  const Real dx = 0.1;
  const Vec3 lo(0, 0, 0), hi(1.0, 0.5, 0.8);
  ParticleWall w;
  addTank(w, lo, hi, 3, dx, 3, /*openTop=*/true, 0);
  // Shell: (10+6)(5+6)(8+3) − 10·5·8 lattice cells.
  EXPECT_EQ(w.size(), static_cast<std::size_t>(16 * 11 * 11 - 10 * 5 * 8));
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k], n = w.normals()[k];
    const bool inside = (p.array() > lo.array()).all() && (p.array() < hi.array()).all();
    EXPECT_FALSE(inside) << p.transpose();
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    // Stepping along the normal brings the particle closer to the fluid region.
    const Vec3 nearest = p.cwiseMax(lo).cwiseMin(hi);
    EXPECT_LT((p + 0.01 * n - nearest).norm(), (p - nearest).norm());
    EXPECT_LE(p.z(), hi.z());
  }
  // The floor's particles point straight up.
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k];
    if (p.z() < 0 && p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 0.5) {
      EXPECT_NEAR(w.normals()[k].z(), 1.0, 1e-12);
    }
  }
}

TEST(Tank, ClosedTwoDimensionalBoxAndSlab) {
  const Real dx = 0.05;
  ParticleWall w;
  addTank(w, Vec3(0, 0, 0), Vec3(1, 1, 0), 2, dx, 2, /*openTop=*/false, 3);
  EXPECT_EQ(w.size(), static_cast<std::size_t>(24 * 24 - 20 * 20));
  for (auto p : w.positions()) EXPECT_EQ(p.z(), 0.0);
  for (auto s : w.surfaces()) EXPECT_EQ(s, 3);
  ParticleWall slab;
  addSlab(slab, Vec3(0, -3 * dx, 0), Vec3(1, 0, 0), Vec3(0, 2, 0), dx, 2, 1);
  EXPECT_EQ(slab.size(), 60u);
  for (auto n : slab.normals()) EXPECT_EQ(n, Vec3(0, 1, 0));
}

TEST(ParticleWall, RejectsBadParticlesAndSumsForcePerSurface) {
  ParticleWall w("plate");
  EXPECT_THROW(w.add(Vec3::Zero(), Vec3::Zero(), 1.0, 0), std::invalid_argument);
  EXPECT_THROW(w.add(Vec3::Zero(), Vec3::UnitZ(), 0.0, 0), std::invalid_argument);
  w.add(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0);
  w.add(Vec3::Ones(), Vec3::UnitZ(), 1.0, 1);
  std::vector<Vec3> f{Vec3(1, 0, 0), Vec3(0, 2, 0)};
  w.receiveForces(f);
  EXPECT_EQ(w.totalFluidForce(), Vec3(1, 2, 0));
  EXPECT_EQ(w.totalFluidForce(1), Vec3(0, 2, 0));
  EXPECT_TRUE(w.consumeMovedFlag());
  EXPECT_FALSE(w.consumeMovedFlag());
}
