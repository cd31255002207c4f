// STL files and their repair into a WallMesh: round trips, surface ids, repair, placement
// and a clear error for each kind of malformed file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>

#include "wall/wall_mesh.hpp"

using namespace wall;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "pfsph_stl_test";
  fs::create_directories(dir);
  return dir / name;
}

// The box [lo, hi] with two surfaces: 0 for the top (+z) face (boxSoup's first two triangles), 1 for the rest.
TriangleSoup twoSurfaceBox(const Vec3& lo, const Vec3& hi) {
  TriangleSoup soup = boxSoup(lo, hi);
  soup.surfaceNames = {"top", "sides"};
  for (std::size_t t = 2; t < soup.size(); ++t) soup.surface[t] = 1;
  return soup;
}

void writeText(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(StlFile, BinaryAndAsciiRoundTrip) {
  const TriangleSoup box = twoSurfaceBox(Vec3(0, 0, 0), Vec3(1, 0.5, 0.25));  // exact in float
  const fs::path bin = scratch("box_binary.stl"), ascii = scratch("box_ascii.stl");
  writeBinaryStl(bin, box);
  writeAsciiStl(ascii, box);
  EXPECT_EQ(fs::file_size(bin), 84u + 50u * 12u);
  const TriangleSoup fromBinary = readStl(bin), fromAscii = readStl(ascii);
  ASSERT_EQ(fromBinary.size(), 12u);
  ASSERT_EQ(fromAscii.size(), 12u);
  for (std::size_t v = 0; v < box.vertices.size(); ++v) {
    EXPECT_EQ(fromBinary.vertices[v], box.vertices[v]);
    EXPECT_EQ(fromAscii.vertices[v], box.vertices[v]);
  }
  // Binary STL has one solid; ASCII keeps one solid per surface, in order.
  EXPECT_EQ(fromBinary.surfaceNames.size(), 1u);
  EXPECT_EQ(fromAscii.surfaceNames, (std::vector<std::string>{"top", "sides"}));
  EXPECT_EQ(fromAscii.surface, box.surface);
}

TEST(StlFile, AsciiSurfaceIdsCarryIntoTheMesh) {
  const fs::path file = scratch("box_two_surfaces.stl");
  writeAsciiStl(file, twoSurfaceBox(Vec3(0, 0, 0), Vec3(2, 1, 1)));
  const WallMesh mesh = WallMesh::fromFile(file);
  ASSERT_TRUE(mesh.isClosed());
  EXPECT_EQ(mesh.surfaceNames(), (std::vector<std::string>{"top", "sides"}));
  EXPECT_NEAR(mesh.area(0), 2.0, 1e-12);
  EXPECT_NEAR(mesh.area(1), 10.0 - 2.0, 1e-12);
  const auto top = mesh.nearest(Vec3(1, 0.5, 1.2));
  EXPECT_EQ(top.surface, 0);
  EXPECT_NEAR(top.distance, 0.2, 1e-12);
  EXPECT_NEAR(top.normal.z(), 1.0, 1e-12);
  EXPECT_EQ(mesh.nearest(Vec3(1, -0.3, 0.5)).surface, 1);
}

TEST(WallMesh, RepairsFlippedDuplicatedAndDegenerateTriangles) {
  TriangleSoup soup = twoSurfaceBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  std::swap(soup.vertices[1], soup.vertices[2]);                              // flip triangle 0
  soup.add(soup.vertices[9], soup.vertices[10], soup.vertices[11], 1);         // duplicate triangle 3
  soup.add(Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(1, 0, 0), 1);                 // zero area (collinear)
  const WallMesh mesh(soup, {}, "box with defects");
  EXPECT_TRUE(mesh.isClosed());
  EXPECT_EQ(mesh.triangleCount(), 12u);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.repair().duplicateTriangles, 1u);
  EXPECT_EQ(mesh.repair().degenerateTriangles, 1u);
  EXPECT_EQ(mesh.repair().reorientedTriangles, 1u);
  EXPECT_NEAR(mesh.volume(), 1.0, 1e-12);  // positive: oriented outward
  EXPECT_TRUE(mesh.inside(Vec3(0.5, 0.5, 0.5)));
  EXPECT_FALSE(mesh.inside(Vec3(1.5, 0.5, 0.5)));
}

TEST(WallMesh, InsideOutBoxIsTurnedOutward) {
  TriangleSoup soup = twoSurfaceBox(Vec3(0, 0, 0), Vec3(1, 2, 3));
  for (auto& t : soup.triangles) std::swap(t[1], t[2]);
  const WallMesh mesh(soup, {}, "inverted box");
  EXPECT_NEAR(mesh.volume(), 6.0, 1e-12);
  EXPECT_EQ(mesh.repair().reorientedTriangles, 12u);
  EXPECT_NEAR(mesh.nearest(Vec3(0.5, 1, 3.1)).normal.z(), 1.0, 1e-12);
}

TEST(WallMesh, ScaleAndPlacementAreApplied) {
  // A 10 × 20 × 30 mm box exported in mm, rotated 90° about z and moved.
  Placement place;
  place.scale = 1e-3;
  place.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  place.translation = Vec3(1, 2, 3);
  const WallMesh mesh(twoSurfaceBox(Vec3(0, 0, 0), Vec3(10, 20, 30)), place, "mm box");
  EXPECT_NEAR(mesh.volume(), 6e-6, 1e-15);
  const auto b = mesh.bounds();
  EXPECT_NEAR(b.min().x(), 1 - 0.020, 1e-12);
  EXPECT_NEAR(b.max().x(), 1.0, 1e-12);
  EXPECT_NEAR(b.max().y(), 2.010, 1e-12);
  EXPECT_NEAR(b.max().z(), 3.030, 1e-12);
  Placement mirror;
  mirror.rotation = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW(WallMesh(twoSurfaceBox(Vec3(0, 0, 0), Vec3(1, 1, 1)), mirror, "mirrored"), MeshError);
}

TEST(StlFile, MalformedFilesGiveErrorsNamingFileAndFault) {
  const fs::path empty = scratch("empty.stl");
  writeText(empty, "");
  EXPECT_NE(errorOf([&] { readStl(empty); }).find("empty.stl': is empty"), std::string::npos);
  EXPECT_NE(errorOf([&] { readStl(scratch("missing.stl")); }).find("missing.stl': not found"), std::string::npos);

  // Binary whose header promises more triangles than the file holds.
  const fs::path whole = scratch("whole.stl"), truncated = scratch("truncated.stl");
  writeBinaryStl(whole, twoSurfaceBox(Vec3(0, 0, 0), Vec3(1, 1, 1)));
  fs::copy_file(whole, truncated, fs::copy_options::overwrite_existing);
  fs::resize_file(truncated, fs::file_size(whole) - 30);
  const std::string cut = errorOf([&] { readStl(truncated); });
  EXPECT_NE(cut.find("truncated.stl"), std::string::npos) << cut;
  EXPECT_NE(cut.find("says 12 triangles"), std::string::npos) << cut;

  const fs::path noTriangles = scratch("no_triangles.stl");
  writeText(noTriangles, "solid nothing\nendsolid nothing\n");
  EXPECT_NE(errorOf([&] { readStl(noTriangles); }).find("contains no triangles"), std::string::npos);

  const fs::path badVertex = scratch("bad_vertex.stl");
  writeText(badVertex, "solid a\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n");
  const std::string bad = errorOf([&] { readStl(badVertex); });
  EXPECT_NE(bad.find("bad_vertex.stl', line 5: a vertex needs three numbers"), std::string::npos) << bad;

  const fs::path twoVertices = scratch("two_vertices.stl");
  writeText(twoVertices, "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid a\n");
  EXPECT_NE(errorOf([&] { readStl(twoVertices); }).find("line 7: the facet that starts on line 2 has 2 vertices"),
            std::string::npos);

  const fs::path unterminated = scratch("unterminated.stl");
  writeText(unterminated, "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n");
  EXPECT_NE(errorOf([&] { readStl(unterminated); }).find("missing 'endsolid'"), std::string::npos);
}

TEST(WallMesh, IrreparableMeshesAreRejectedWithTheFault) {
  // Three triangles on one edge: non-manifold.
  TriangleSoup fin;
  fin.surfaceNames = {"fin"};
  fin.add(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), 0);
  fin.add(Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(0.5, -1, 0), 0);
  fin.add(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0, 1), 0);
  const std::string nonManifold = errorOf([&] { WallMesh(fin, {}, "fin.stl"); });
  EXPECT_NE(nonManifold.find("'fin.stl': non-manifold"), std::string::npos) << nonManifold;

  // Two boxes that overlap: self-intersecting.
  TriangleSoup two = twoSurfaceBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const TriangleSoup other = twoSurfaceBox(Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 1.5));
  for (std::size_t t = 0; t < other.size(); ++t)
    two.add(other.vertices[other.triangles[t][0]], other.vertices[other.triangles[t][1]],
            other.vertices[other.triangles[t][2]], 1);
  const std::string crossing = errorOf([&] { WallMesh(two, {}, "two_boxes.stl"); });
  EXPECT_NE(crossing.find("'two_boxes.stl': self-intersecting"), std::string::npos) << crossing;

  TriangleSoup flat;
  flat.surfaceNames = {"line"};
  flat.add(Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), 0);
  EXPECT_NE(errorOf([&] { WallMesh(flat, {}, "line.stl"); }).find("no triangle left"), std::string::npos);
}

TEST(WallMesh, MeshesDirectoryPartsLoadClosedWithTheirVolume) {
  // The parts of meshes/ (scripts/make_meshes.py documents their dimensions).
  const fs::path dir = PFSPH_MESH_DIR;
  const Real ri = 5e-3, ro = 6e-3, n = 48;
  const Real annulus = 0.5 * n * std::sin(2 * std::numbers::pi / n) * (ro * ro - ri * ri);
  const WallMesh plate = WallMesh::fromFile(dir / "flat_plate.stl");
  EXPECT_TRUE(plate.isClosed());
  EXPECT_NEAR(plate.volume(), 20e-3 * 20e-3 * 2e-3, 1e-6 * 8e-7);
  const WallMesh pipe = WallMesh::fromFile(dir / "pipe_straight.stl");
  EXPECT_TRUE(pipe.isClosed());
  EXPECT_NEAR(pipe.volume(), annulus * 20e-3, 1e-6 * pipe.volume());
  const WallMesh elbow = WallMesh::fromFile(dir / "pipe_elbow_90.stl");
  EXPECT_TRUE(elbow.isClosed());
  EXPECT_NEAR(elbow.volume(), annulus * std::numbers::pi / 2 * 15e-3, 1e-3 * elbow.volume());  // 24 flat segments
  const WallMesh twoSurfaces = WallMesh::fromFile(dir / "plate_two_surfaces.stl");
  EXPECT_TRUE(twoSurfaces.isClosed());
  EXPECT_EQ(twoSurfaces.surfaceNames(), (std::vector<std::string>{"coated", "bare_metal"}));
  EXPECT_NEAR(twoSurfaces.area(0), 10e-3 * 20e-3, 1e-15);
  // Tube sheet 36 × 12 × 4 mm with three fused tubes (32-gons of circumradius 4 mm, 20 mm tall).
  const WallMesh bundle = WallMesh::fromFile(dir / "sg_tube_bundle.stl");
  EXPECT_TRUE(bundle.isClosed());
  EXPECT_EQ(bundle.surfaceNames(), (std::vector<std::string>{"tubesheet", "tubes"}));
  const Real tubeSection = 0.5 * 32 * std::sin(2 * std::numbers::pi / 32) * 4e-3 * 4e-3;
  EXPECT_NEAR(bundle.volume(), 36e-3 * 12e-3 * 4e-3 + 3 * tubeSection * 20e-3, 1e-6 * bundle.volume());
}

}  // namespace

TEST(WallMesh, CylinderSoupIsAClosedOutwardPrism) {
  // A tilted cylinder: the mesh is closed, needs no reorientation, and has the prism's volume and
  // area, N/2 sin(2π/N) R² L and N 2 sin(π/N) R L + 2 (N/2 sin(2π/N) R²), to round-off.
  const int N = 64;
  const Real R = 0.002, L = 0.01;
  const Vec3 start(0.001, -0.002, 0.003), end = start + L * Vec3(1, 2, 2).normalized();
  const WallMesh tube(cylinderSoup(start, end, R, N, "tube"), {}, "tube");
  const Real capArea = 0.5 * N * std::sin(2 * std::numbers::pi / N) * R * R;
  EXPECT_TRUE(tube.isClosed());
  EXPECT_EQ(tube.repair().reorientedTriangles, 0u);
  EXPECT_EQ(tube.triangleCount(), 4u * N);
  EXPECT_NEAR(tube.volume(), capArea * L, 1e-12 * capArea * L);
  EXPECT_NEAR(tube.area(), N * 2 * std::sin(std::numbers::pi / N) * R * L + 2 * capArea, 1e-12 * R * L);
  // A point on the axis is inside, one just beyond the side is not; the side's normal is radial.
  const Vec3 middle = 0.5 * (start + end), radial = (end - start).normalized().unitOrthogonal();
  EXPECT_TRUE(tube.inside(middle));
  EXPECT_FALSE(tube.inside(middle + 1.01 * R * radial));
  EXPECT_GT(tube.nearest(middle + 1.01 * R * radial).normal.dot(radial), std::cos(std::numbers::pi / N) - 1e-12);
  EXPECT_THROW(cylinderSoup(start, start, R, N), std::invalid_argument);
}
