// Snapshot output: an HDF5 file read back gives the values written; the XDMF index names them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pfsph_io/snapshot_writer.hpp"
#include "sph/lattice.hpp"
#include "wall/primitives.hpp"

using namespace sph;

TEST(SnapshotWriter, RoundTripsFluidArraysAndIndexesThemInXdmf) {
  const auto dir = std::filesystem::temp_directory_path() / "pfsph_snapshot_test";
  std::filesystem::remove_all(dir);
  SolverSettings settings;
  settings.particleSpacing = 0.01;
  Material water;
  Solver solver(settings, MaterialTable({water}), Domain{});
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3::Zero(), Vec3(0.05, 0.05, 0.05), 0.01, 3))
  {
    solver.fluid().add(p, Vec3(0.1 * static_cast<double>(id), 0, -0.2), latticeParticleMass(1000, 0.01, 3), 0, id);
    ++id;
  }
  wall::ParticleWall floor("floor");
  wall::addSlab(floor, Vec3(0, 0, -0.03), Vec3(0.05, 0.05, 0), Vec3::UnitZ(), 0.01, 3, 2);
  solver.addWall(floor);
  solver.evaluate();
  solver.updateOutputFields();
  {
    pfsph_io::SnapshotWriter writer(dir, "case");
    writer.write(solver);
    solver.step();
    solver.updateOutputFields();
    writer.write(solver);
    EXPECT_EQ(writer.snapshotCount(), 2);
  }
  const auto snap = pfsph_io::readFluidSnapshot(dir / "case.h5", 1);
  const auto& f = solver.fluid();
  ASSERT_EQ(snap.position.size(), static_cast<std::size_t>(f.size()));
  EXPECT_DOUBLE_EQ(snap.time, solver.time());
  for (Index i = 0; i < f.size(); ++i) {
    EXPECT_EQ(snap.position[i], f.position[i]);
    EXPECT_EQ(snap.velocity[i], f.velocity[i]);
    EXPECT_EQ(snap.density[i], f.density[i]);
    EXPECT_EQ(snap.pressure[i], f.pressure[i]);
    EXPECT_EQ(snap.phase[i], f.phase[i]);
    EXPECT_EQ(snap.id[i], f.id[i]);
  }
  EXPECT_GT(snap.density[0], 0);
  std::ifstream xmf(dir / "case.xmf");
  std::stringstream text;
  text << xmf.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(s.find("case_snapshots/step_00000001.h5:/fluid/position"), std::string::npos);
  EXPECT_NE(s.find("case_snapshots/step_00000000.h5:/wall_0/pressure"), std::string::npos);
  EXPECT_NE(s.find("NumberOfElements=\"125\""), std::string::npos);
  EXPECT_THROW(pfsph_io::readFluidSnapshot(dir / "case.h5", 5), std::out_of_range);
  // No temporary file stays behind: each output was renamed into place whole.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".writing") << entry.path();
  EXPECT_THROW(pfsph_io::SnapshotWriter("/proc/pfsph_cannot_write_here", "x"), std::runtime_error);
}

// STL faces with values per face (the wall loads on the part): written with each snapshot and indexed
// in the XDMF as a triangle mesh with cell data.
TEST(SnapshotWriter, WritesSurfacesWithFaceFields) {
  const auto dir = std::filesystem::temp_directory_path() / "pfsph_snapshot_surface_test";
  std::filesystem::remove_all(dir);
  SolverSettings settings;
  settings.particleSpacing = 0.01;
  Solver solver(settings, MaterialTable({Material{}}), Domain{});
  solver.fluid().add(Vec3::Zero(), Vec3::Zero(), latticeParticleMass(1000, 0.01, 3), 0, 0);
  {
    pfsph_io::SnapshotWriter writer(dir, "faces");
    writer.setSurfaceSource([] {
      pfsph_io::SurfaceSnapshot s;
      s.name = "plate_faces";
      s.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
      s.triangles = {{0, 1, 2}, {1, 3, 2}};
      s.surface = {0, 1};
      s.faceFields.emplace_back("pressure", std::vector<double>{10.0, 20.0});
      return std::vector<pfsph_io::SurfaceSnapshot>{s};
    });
    writer.write(solver);
    writer.setSurfaceSource([] {
      pfsph_io::SurfaceSnapshot s;
      s.name = "bad";
      s.triangles = {{0, 1, 2}};
      s.faceFields.emplace_back("pressure", std::vector<double>{1.0, 2.0});  // two values for one triangle
      return std::vector<pfsph_io::SurfaceSnapshot>{s};
    });
    EXPECT_THROW(writer.write(solver), std::invalid_argument);
  }
  std::ifstream xmf(dir / "faces.xmf");
  std::stringstream text;
  text << xmf.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("Grid Name=\"plate_faces\""), std::string::npos) << s;
  EXPECT_NE(s.find("TopologyType=\"Triangle\" NumberOfElements=\"2\""), std::string::npos) << s;
  EXPECT_NE(s.find("faces_snapshots/step_00000000.h5:/surface_0/triangles"), std::string::npos) << s;
  EXPECT_NE(s.find("Name=\"pressure\" AttributeType=\"Scalar\" Center=\"Cell\""), std::string::npos) << s;
}
