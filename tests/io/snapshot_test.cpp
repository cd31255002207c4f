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
  EXPECT_NE(s.find("case.h5:/step_00000001/fluid/position"), std::string::npos);
  EXPECT_NE(s.find("case.h5:/step_00000000/wall_0/pressure"), std::string::npos);
  EXPECT_NE(s.find("NumberOfElements=\"125\""), std::string::npos);
  EXPECT_THROW(pfsph_io::readFluidSnapshot(dir / "case.h5", 5), std::out_of_range);
  EXPECT_THROW(pfsph_io::SnapshotWriter("/proc/pfsph_cannot_write_here", "x"), std::runtime_error);
}
