// Wall particles of STL parts: counts and volumes against the geometry, normals into the
// fluid, no wall particle on the fluid side, and the region of interest.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numbers>

#include "sph/cell_grid.hpp"
#include "sph/neighbour_list.hpp"
#include "wall/mesh_wall.hpp"

using namespace wall;

namespace {

Real distanceToUnitBox(const Vec3& p) { return (p - p.cwiseMax(Vec3::Zero()).cwiseMin(Vec3::Ones())).norm(); }

// For the particles `check` selects: not half-way through a thin wall, nor next to one of its edges,
// where two faces are equally near and the step along the normal approaches one but not the other.
void expectNormalsTowardsTheSurface(const ParticleWall& w, const WallMesh& mesh,
                                    const std::function<bool(const Vec3&)>& check = [](const Vec3&) { return true; }) {
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k], n = w.normals()[k];
    ASSERT_NEAR(n.norm(), 1.0, 1e-12);
    if (!check(p)) continue;
    // A step along the normal brings the particle closer to the surface at the full rate (at an edge or
    // corner several faces are nearest, and the normal points at one of them; on a polygonal pipe the
    // normal may be that of the neighbouring facet, 7.5° away).
    const Real step = 1e-3 * mesh.nearest(p).distance;
    ASSERT_LT(mesh.nearest(p + step * n).distance, mesh.nearest(p).distance - 0.98 * step) << p.transpose();
  }
}

TEST(MeshWall, ObstacleBoxGivesTheInnerShell) {
  const WallMesh box(boxSoup(Vec3::Zero(), Vec3::Ones()), {}, "unit box");
  ParticleWall w;
  MeshWallOptions o;
  o.spacing = 0.1;
  o.layers = 3;
  const auto count = addMeshWall(w, box, o);
  // Lattice points inside the unit cube within 3 dx of its surface: 10³ − 4³.
  EXPECT_EQ(count.particles, 936u);
  EXPECT_EQ(w.size(), 936u);
  EXPECT_NEAR(count.volume, 1.0 - std::pow(0.4, 3), 1e-12);
  for (const auto& p : w.positions()) ASSERT_TRUE(box.inside(p)) << "wall particle on the fluid side: " << p.transpose();
  expectNormalsTowardsTheSurface(w, box);
  // A face's particles point straight out of it.
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k];
    if (p.z() > 0.9 && p.x() > 0.3 && p.x() < 0.7 && p.y() > 0.3 && p.y() < 0.7) {
      EXPECT_NEAR(w.normals()[k].z(), 1.0, 1e-12);
    }
  }
}

TEST(MeshWall, VesselBoxGivesTheOuterShellAndTheRegionOfInterestCutsIt) {
  const WallMesh box(boxSoup(Vec3::Zero(), Vec3::Ones()), {}, "unit vessel");
  MeshWallOptions o;
  o.spacing = 0.1;
  o.layers = 3;
  o.fluidSide = MeshWallOptions::FluidSide::Inside;
  ParticleWall w;
  addMeshWall(w, box, o);
  std::size_t expected = 0, expectedBelowHalf = 0;
  for (int i = -4; i < 14; ++i)
    for (int j = -4; j < 14; ++j)
      for (int k = -4; k < 14; ++k) {
        const Vec3 p = 0.1 * Vec3(i + 0.5, j + 0.5, k + 0.5);
        const Real d = distanceToUnitBox(p);
        if (d > 0 && d < 0.3) {
          ++expected;
          expectedBelowHalf += p.z() < 0.5;
        }
      }
  EXPECT_EQ(w.size(), expected);
  for (const auto& p : w.positions()) ASSERT_FALSE(box.inside(p)) << p.transpose();
  expectNormalsTowardsTheSurface(w, box);

  // Only the lower half: a box region of interest.
  ParticleWall lower;
  o.regionOfInterest = Eigen::AlignedBox3d(Vec3(-1, -1, -1), Vec3(2, 2, 0.5));
  addMeshWall(lower, box, o);
  EXPECT_EQ(lower.size(), expectedBelowHalf);
  EXPECT_LT(lower.size(), w.size());
}

TEST(MeshWall, PipeWallVolumeMatchesTheMesh) {
  // meshes/pipe_straight.stl: inner diameter 10 mm, wall 1 mm, 20 mm long. Three layers of 0.2 mm
  // reach the middle of the wall from either surface, so the particles fill the whole pipe wall.
  const WallMesh pipe = WallMesh::fromFile(std::filesystem::path(PFSPH_MESH_DIR) / "pipe_straight.stl");
  MeshWallOptions o;
  o.spacing = 2e-4;
  o.layers = 3;
  ParticleWall w;
  const Real volume = addMeshWall(w, pipe, o).volume;
  std::cout << "pipe_straight.stl: " << w.size() << " wall particles at dx = 0.2 mm, volume " << volume
            << " m^3 against the mesh's " << pipe.volume() << "\n";
  EXPECT_NEAR(volume, pipe.volume(), 0.03 * pipe.volume());
  for (const auto& p : w.positions()) ASSERT_TRUE(pipe.inside(p));
  expectNormalsTowardsTheSurface(w, pipe, [&](const Vec3& p) {
    return p.x() > 2e-3 && p.x() < 18e-3 && pipe.nearest(p).distance < 1.5 * o.spacing;
  });
  // Conforming layers: the first layer lies dx/2 below the bore and the outside, not anywhere in [0, dx).
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k];
    const Real depth = pipe.nearest(p).distance;
    if (p.x() < 2e-3 || p.x() > 18e-3 || depth >= o.spacing) continue;
    ASSERT_NEAR(depth, 0.5 * o.spacing, 0.05 * o.spacing) << p.transpose();
  }
  // Each particle's depth takes it along its normal to the surface it stands for (the no-penetration
  // guard's tangent plane, sph/wall_crossing.hpp): within 3 % of dx on the 48-sided pipe.
  ASSERT_EQ(w.depths().size(), w.size());
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k];
    if (p.x() < 2e-3 || p.x() > 18e-3) continue;
    ASSERT_LT(pipe.nearest(p + w.depths()[k] * w.normals()[k]).distance, 0.03 * o.spacing) << p.transpose();
  }
  // Particles near the bore point at the axis, those near the outside away from it.
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k];
    const Real r = std::hypot(p.y(), p.z());
    if (p.x() < 2e-3 || p.x() > 18e-3) continue;  // away from the end rings
    const Real radial = w.normals()[k].dot(Vec3(0, p.y(), p.z()) / r);
    if (r < 5.25e-3) {
      ASSERT_LT(radial, -0.99);
    } else if (r > 5.75e-3) {
      ASSERT_GT(radial, 0.99);
    }
  }
  // Merging keeps the layers from crowding: no two wall particles closer than dx/2.
  sph::CellGrid grid;
  sph::NeighbourList close;
  grid.build(w.positions(), 0.5 * o.spacing, sph::Domain{}, 3);
  close.build(grid, w.positions(), w.positions(), /*excludeSelf=*/true);
  for (std::size_t k = 0; k < w.size(); ++k) ASSERT_TRUE(close.of(static_cast<sph::Index>(k)).empty()) << k;
  // Half the pipe's length: about half the particles.
  ParticleWall half;
  o.regionOfInterest = Eigen::AlignedBox3d(Vec3(-1, -1, -1), Vec3(10e-3, 1, 1));
  addMeshWall(half, pipe, o);
  EXPECT_NEAR(static_cast<Real>(half.size()) / w.size(), 0.5, 0.01);
}

TEST(MeshWall, OpenSheetGetsItsThicknessBehindTheNormal) {
  TriangleSoup sheet;
  sheet.surfaceNames = {"sheet"};
  sheet.add(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), 0);
  sheet.add(Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), 0);
  const WallMesh mesh(sheet, {}, "sheet");
  ASSERT_FALSE(mesh.isClosed());
  MeshWallOptions o;
  o.spacing = 0.1;
  o.layers = 4;
  ParticleWall w;
  EXPECT_THROW(addMeshWall(w, mesh, o), std::invalid_argument);  // no thickness given
  o.openThickness = 0.3;
  addMeshWall(w, mesh, o);
  EXPECT_EQ(w.size(), 300u);  // 10 × 10 under the sheet, 3 layers (thickness below 4 layers)
  for (std::size_t k = 0; k < w.size(); ++k) {
    EXPECT_LT(w.positions()[k].z(), 0);
    EXPECT_NEAR(w.normals()[k].z(), 1.0, 1e-12);
  }
}

TEST(MeshWall, SurfaceIdsFollowTheNearestFace) {
  // meshes/plate_two_surfaces.stl: 20 × 20 × 2 mm plate, top at z = 0; its top half x < 0 is the
  // surface "coated", everything else "bare_metal". Surface ids start at surfaceOffset.
  const WallMesh plate = WallMesh::fromFile(std::filesystem::path(PFSPH_MESH_DIR) / "plate_two_surfaces.stl");
  MeshWallOptions o;
  o.spacing = 2.5e-4;
  o.layers = 4;
  o.surfaceOffset = 5;
  ParticleWall w;
  const auto count = addMeshWall(w, plate, o);
  ASSERT_EQ(count.perSurface.size(), 2u);
  EXPECT_GT(count.perSurface[0], 0u);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 p = w.positions()[k];
    if (p.z() < -0.5e-3 || std::abs(p.x()) > 9e-3 || std::abs(p.y()) > 9e-3) continue;  // top layers, off the sides
    if (std::abs(p.x()) < 0.5e-3) continue;
    EXPECT_EQ(w.surfaces()[k], p.x() < 0 ? 5 : 6) << p.transpose();
  }
}

}  // namespace

namespace {

// A part far larger than dx is refused before its lattice is searched (about 1e15 points here).
TEST(MeshWall, PartFarLargerThanTheSpacingIsRefusedBeforeItsSearch) {
  const WallMesh floor(boxSoup(Vec3(-5e-3, -5e-3, -1e-2), Vec3(5e-3, 5e-3, 0)), {}, "floor");
  ParticleWall w("floor");
  MeshWallOptions o;
  o.spacing = 1e-7;
  o.layers = 3;
  try {
    addMeshWall(w, floor, o);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("blocks of 8^3 lattice points to search"), std::string::npos) << e.what();
  }
  EXPECT_EQ(w.size(), 0u);
}

}  // namespace
