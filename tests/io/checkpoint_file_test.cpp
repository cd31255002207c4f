// Checkpoint files and signal checkpointing ("never lose work"): the file restores the
// solver state exactly, a SIGINT makes the run loop write a checkpoint and stop, and a failed write
// leaves the previous checkpoint intact.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "pfsph_io/checkpoint_file.hpp"
#include "run_loop.hpp"
#include "thrown_water_block.hpp"
#include "sph/lattice.hpp"
#include "wall/deformable_body_system.hpp"
#include "wall/mass_properties.hpp"
#include "wall/mesh_wall.hpp"
#include "wall/primitives.hpp"
#include "wall/rigid_body_system.hpp"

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

// A free steel cube thrown onto a fixed plane it slides on, a block of water thrown at it from above: the
// fluid, a free body and open contact springs, all of which a restart must carry.
struct FreeCubeUnderWater {
  static constexpr Real dx = 5e-4;
  FreeCubeUnderWater() : cube("cube"), solver(pfsph_test::thrownWaterBlock(dx)) {
    const wall::WallMesh mesh(wall::boxSoup(Vec3(-2e-3, -2e-3, -2e-3), Vec3(2e-3, 2e-3, 0)), {}, "cube");
    wall::MeshWallOptions o;
    o.spacing = dx;
    o.layers = 3;
    wall::addMeshWall(cube, mesh, o);
    Real lowest = 0;
    for (const Vec3& x : cube.positions()) lowest = std::min(lowest, x.z());
    wall::ContactLaw law;
    law.normalStiffness = 60;  // a contact time of ~100 fluid steps: it is still open at the checkpoint
    law.restitution = 0.5;
    law.friction = 0.3;
    law.radius = 0.5 * dx;
    bodies = std::make_unique<wall::RigidBodySystem>(law, Vec3::Zero());
    solver->addWall(cube);
    bodies->addBody(wall::massPropertiesOf(mesh, 7800), cube);
    bodies->body(0).setVelocity(Vec3(0.3, 0, -0.3), Vec3::Zero());  // into the plane and along it
    bodies->placeWalls();
    // The plane touches the lowest contact spheres.
    bodies->addSurface(std::make_shared<wall::PlaneSurface>(Vec3(0, 0, lowest - 0.5 * dx), Vec3::UnitZ()));
    solver->addWall(*bodies);
  }
  wall::ParticleWall cube;
  std::unique_ptr<wall::RigidBodySystem> bodies;
  std::unique_ptr<Solver> solver;
};

TEST(CheckpointFile, FreeBodyAndItsContactSpringsRestartBitIdentically) {
  FreeCubeUnderWater straight;
  for (int n = 0; n < 40; ++n) straight.solver->step();
  ASSERT_GT(straight.bodies->openContacts(), 0u);
  const fs::path file = scratch("free_body.h5");
  pfsph_io::writeCheckpoint(file, straight.solver->checkpoint(), "free body");
  for (int n = 0; n < 40; ++n) straight.solver->step();

  FreeCubeUnderWater restarted;
  const SolverCheckpoint read = pfsph_io::readCheckpoint(file);
  ASSERT_EQ(read.walls.size(), 2u);  // the cube's wall keeps no state, the system of bodies does
  EXPECT_TRUE(read.walls[0].empty());
  EXPECT_EQ(read.walls[1].arrays.at("state").size(), 13u);
  restarted.solver->restore(read);
  for (int n = 0; n < 40; ++n) restarted.solver->step();
  EXPECT_EQ(restarted.solver->time(), straight.solver->time());
  EXPECT_EQ(restarted.bodies->body(0).state().centre, straight.bodies->body(0).state().centre);
  EXPECT_EQ(restarted.bodies->body(0).state().velocity, straight.bodies->body(0).state().velocity);
  EXPECT_EQ(restarted.bodies->body(0).state().angularMomentum, straight.bodies->body(0).state().angularMomentum);
  EXPECT_EQ(restarted.bodies->openContacts(), straight.bodies->openContacts());
  const auto& a = straight.solver->fluid();
  const auto& b = restarted.solver->fluid();
  ASSERT_EQ(a.ownedCount(), b.ownedCount());
  for (Index i = 0; i < a.ownedCount(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << "fluid particle " << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "fluid particle " << i;
  }

  // A checkpoint without the bodies' state (as files before it was saved) is refused, naming why.
  FreeCubeUnderWater other;
  SolverCheckpoint withoutWalls = read;
  withoutWalls.walls.clear();
  try {
    other.solver->restore(withoutWalls);
    ADD_FAILURE() << "a checkpoint without the free body's state was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall 1: the restart holds no state of the 1 free bodies"), std::string::npos) << e.what();
  }
}

// A block of water thrown at a free soft cube of quadratic tetrahedra: a deformable wall's solid
// (node positions, velocities, accelerations) is what a restart must carry.
struct SoftCubeUnderWater {
  static constexpr Real dx = 5e-4;
  SoftCubeUnderWater() : cube("cube"), solver(pfsph_test::thrownWaterBlock(dx)) {
    const Vec3 lower(-2e-3, -2e-3, -4e-3), upper(2e-3, 2e-3, 0);
    wall::MeshWallOptions o;
    o.spacing = dx;
    o.layers = 3;
    wall::addMeshWall(cube, wall::WallMesh(wall::boxSoup(lower, upper), {}, "cube"), o);
    wall::ElasticMaterial soft;
    soft.density = 1000;
    soft.youngModulus = 2e4;
    solver->addWall(cube);
    solids.addBody(wall::ElasticBody(wall::quadraticTetMesh(wall::boxTetMesh(lower, upper, {2, 2, 2})), soft), cube);
    solver->addWall(solids);
  }
  wall::ParticleWall cube;
  wall::DeformableBodySystem solids;
  std::unique_ptr<Solver> solver;
};

TEST(CheckpointFile, DeformableBodyRestartsBitIdentically) {
  SoftCubeUnderWater straight;
  for (int n = 0; n < 30; ++n) straight.solver->step();
  const fs::path file = scratch("soft_cube.h5");
  pfsph_io::writeCheckpoint(file, straight.solver->checkpoint(), "soft cube");
  for (int n = 0; n < 30; ++n) straight.solver->step();
  SoftCubeUnderWater restarted;
  restarted.solver->restore(pfsph_io::readCheckpoint(file));
  for (int n = 0; n < 30; ++n) restarted.solver->step();
  const auto& a = straight.solids.body(0);
  const auto& b = restarted.solids.body(0);
  for (std::size_t i = 0; i < a.nodeCount(); ++i) {
    ASSERT_EQ(a.positions()[i], b.positions()[i]) << "node " << i;
    ASSERT_EQ(a.velocities()[i], b.velocities()[i]) << "node " << i;
  }
  for (Index i = 0; i < straight.solver->fluid().ownedCount(); ++i)
    ASSERT_EQ(straight.solver->fluid().position[i], restarted.solver->fluid().position[i]) << "fluid particle " << i;
  EXPECT_GT(a.strainEnergy(), 0);  // the cube was squashed: there was something to carry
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
  options.sampleSeries = [](double, long long) {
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

TEST(RunLoop, SeriesOnItsOwnClockLandsOnEachSampleTimeWithoutExtraSnapshots) {
  SmallTank run;
  pfsph_io::SnapshotWriter writer(scratch("series_out"), "tank");
  pfsph_app::RunOptions options;
  options.endTime = 0.02;
  options.snapshotInterval = 0.01;
  options.seriesInterval = 0.0025;
  options.quiet = true;
  std::vector<double> times;
  options.sampleSeries = [&](double, long long) { times.push_back(run.solver->time()); };
  const auto summary = pfsph_app::runToEnd(*run.solver, writer, options);
  EXPECT_EQ(summary.snapshots, 3);  // t = 0, 0.01, 0.02
  ASSERT_EQ(times.size(), 9u);      // t = 0, 0.0025, ..., 0.02
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 0.0025 * k, 1e-12) << "series row " << k;
}

}  // namespace
