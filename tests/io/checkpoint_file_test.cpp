// Checkpoint files and signal checkpointing (issue #5, "never lose work"): the file restores the
// solver state exactly, a SIGINT makes the run loop write a checkpoint and stop, and a failed write
// leaves the previous checkpoint intact.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "pfsph_io/checkpoint_file.hpp"
#include "run_loop.hpp"
#include "sph/lattice.hpp"
#include "wall/primitives.hpp"

using namespace sph;
namespace fs = std::filesystem;

namespace {

struct SmallTank {
  SmallTank() : tank("tank") {
    SolverSettings settings;
    settings.particleSpacing = 0.01;
    settings.densityUpdate = DensityUpdate::Continuity;
    Material water;
    water.soundSpeed = 10;
    solver = std::make_unique<Solver>(settings, MaterialTable({water}), Domain{});
    GlobalId id = 0;
    for (const auto& p : latticePoints(Vec3::Zero(), Vec3(0.06, 0.06, 0.1), 0.01, 3))
      solver->fluid().add(p, Vec3(0.1, 0, 0), latticeParticleMass(1000, 0.01, 3), 0, id++);
    wall::addTank(tank, Vec3::Zero(), Vec3(0.1, 0.06, 0.12), 3, 0.01, 3, true, 0);
    solver->addWall(tank);
  }
  wall::ParticleWall tank;
  std::unique_ptr<Solver> solver;
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "pfsph_checkpoint_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(CheckpointFile, RoundTripIsExact) {
  SmallTank run;
  for (int n = 0; n < 20; ++n) run.solver->step();
  const SolverCheckpoint saved = run.solver->checkpoint();
  const fs::path file = scratch("round_trip.h5");
  pfsph_io::writeCheckpoint(file, saved, "test provenance");
  std::string provenance;
  const SolverCheckpoint read = pfsph_io::readCheckpoint(file, &provenance);
  EXPECT_EQ(provenance, "test provenance");
  EXPECT_EQ(read.time, saved.time);
  EXPECT_EQ(read.steps, 20);
  EXPECT_EQ(read.lastReorderStep, saved.lastReorderStep);
  ASSERT_EQ(read.position.size(), saved.position.size());
  EXPECT_EQ(read.position, saved.position);
  EXPECT_EQ(read.velocity, saved.velocity);
  EXPECT_EQ(read.acceleration, saved.acceleration);
  EXPECT_EQ(read.density, saved.density);
  EXPECT_EQ(read.densityRate, saved.densityRate);
  EXPECT_EQ(read.mass, saved.mass);
  EXPECT_EQ(read.phase, saved.phase);
  EXPECT_EQ(read.id, saved.id);
  EXPECT_FALSE(fs::exists(file.string() + ".writing"));
}

TEST(CheckpointFile, FailedWriteKeepsThePreviousCheckpointAndBadFilesAreNamed) {
  SmallTank run;
  const fs::path file = scratch("kept.h5");
  pfsph_io::writeCheckpoint(file, run.solver->checkpoint(), "first");
  const auto size = fs::file_size(file);
  // A directory where the temporary file should go: the write fails, the old checkpoint stays.
  fs::create_directories(file.string() + ".writing");
  EXPECT_THROW(pfsph_io::writeCheckpoint(file, run.solver->checkpoint(), "second"), std::runtime_error);
  fs::remove_all(file.string() + ".writing");
  std::string provenance;
  pfsph_io::readCheckpoint(file, &provenance);
  EXPECT_EQ(provenance, "first");
  EXPECT_EQ(fs::file_size(file), size);
  try {
    pfsph_io::readCheckpoint(scratch("absent.h5"));
    ADD_FAILURE() << "no error for a missing checkpoint";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.h5' not found"), std::string::npos) << e.what();
  }
  const fs::path junk = scratch("junk.h5");
  std::ofstream(junk) << "not hdf5";
  EXPECT_THROW(pfsph_io::readCheckpoint(junk), std::runtime_error);
}

TEST(CheckpointFile, SignalMakesTheRunLoopCheckpointAndStop) {
  SmallTank run;
  pfsph_io::SnapshotWriter writer(scratch("signal_out"), "tank");
  pfsph_app::RunOptions options;
  options.endTime = 1.0;
  options.snapshotInterval = 0.01;
  options.quiet = true;
  options.checkpointFile = scratch("signal.h5");
  fs::remove(options.checkpointFile);
  pfsph_app::stopOnSignals();
  // SIGINT arrives during the run (here: right after the second snapshot).
  options.afterSnapshot = [](double, long long) {
    static int calls = 0;
    if (++calls == 2) std::raise(SIGINT);
  };
  const auto summary = pfsph_app::runToEnd(*run.solver, writer, options);
  EXPECT_TRUE(summary.interrupted);
  EXPECT_LT(run.solver->time(), 0.05);
  ASSERT_TRUE(fs::exists(options.checkpointFile));
  const auto saved = pfsph_io::readCheckpoint(options.checkpointFile);
  EXPECT_EQ(saved.time, run.solver->time());
  EXPECT_EQ(saved.steps, run.solver->stepCount());
  // The checkpoint holds the state the run stopped in.
  for (Index i = 0; i < run.solver->fluid().ownedCount(); ++i) ASSERT_EQ(saved.position[static_cast<std::size_t>(i)], run.solver->fluid().position[i]);
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace
