// Restart (on the state of docs/ARCHITECTURE.md, "never lose work"): a run never checkpointed and runs
// stopped, checkpointed and restored into a fresh solver give bit-identical particles, with
// walls, pairwise forces, a mirror plane, reordering, and either density method.
#include <gtest/gtest.h>

#include <memory>

#include "sph/lattice.hpp"
#include "sph/pairwise_force.hpp"
#include "sph/solver.hpp"
#include "wall/primitives.hpp"

using namespace sph;

namespace {

// A water droplet (R = 5 dx) thrown at a plate at 0.5 m/s, surface tension and a 60° wall, a mirror
// plane through its centre.
struct DropOnPlate {
  explicit DropOnPlate(DensityUpdate density, int reorderInterval = 1000) : plate("plate") {
    const Real dx = 1e-4, R = 5 * dx;
    SolverSettings settings;
    settings.particleSpacing = dx;
    settings.densityUpdate = density;
    // By default one reordering, at the start: the lists then live across the checkpoint, and only
    // the rebuild the checkpoint forces keeps the pair order of both runs the same.
    settings.reorderInterval = reorderInterval;
    WettingInputs in;
    in.cutoff = 4 * dx;
    in.surfaceTension = 0.0728;
    in.liquidNumberDensity = 1 / (dx * dx * dx);
    in.contactAngles = {60 * 3.14159265358979 / 180};
    in.wallNumberDensity = {1 / (dx * dx * dx)};
    in.lambda = pairwiseForceLambda(3, in.cutoff);
    settings.pairwise = wettingTable(in);
    Material water;
    water.soundSpeed = 10;
    Domain domain;
    domain.lower = Vec3(0, -2e-3, -1e-3);
    domain.upper = Vec3(2e-3, 2e-3, 2e-3);
    domain.symmetryPlanes.push_back({0, 0.0, +1});
    solver = std::make_unique<Solver>(settings, MaterialTable({water}), domain);
    const Vec3 centre(0, 0, R + 1.5 * dx);
    GlobalId id = 0;
    for (const auto& p : latticePoints(Vec3(0, -R, centre.z() - R), Vec3(R, R, centre.z() + R), dx, 3))
      if ((p - centre).norm() < R) solver->fluid().add(p, Vec3(0.05, 0.02, -0.5), latticeParticleMass(1000, dx, 3), 0, id++);
    wall::addSlab(plate, Vec3(0, -1.5e-3, -4 * dx), Vec3(1.5e-3, 1.5e-3, 0), Vec3::UnitZ(), dx, 3, 0);
    solver->addWall(plate);
  }
  wall::ParticleWall plate;
  std::unique_ptr<Solver> solver;
};

void expectIdentical(const FluidParticles& a, const FluidParticles& b) {
  ASSERT_EQ(a.ownedCount(), b.ownedCount());
  for (Index i = 0; i < a.ownedCount(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]) << i;
    ASSERT_EQ(a.position[i], b.position[i]) << "particle " << a.id[i];
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "particle " << a.id[i];
    ASSERT_EQ(a.acceleration[i], b.acceleration[i]) << "particle " << a.id[i];
    ASSERT_EQ(a.density[i], b.density[i]) << "particle " << a.id[i];
  }
}

// A run never checkpointed against runs stopped at steps that fall between list builds (a stop
// can come at any step), each restarted in a fresh scene.
void checkRestartIsBitIdentical(DensityUpdate density, int reorderInterval = 1000) {
  const int total = 80;
  DropOnPlate straight(density, reorderInterval);
  for (int n = 0; n < total; ++n) straight.solver->step();
  for (const int stop : {13, 40, 57}) {
    DropOnPlate first(density, reorderInterval);
    for (int n = 0; n < stop; ++n) first.solver->step();
    const SolverCheckpoint saved = first.solver->checkpoint();
    DropOnPlate restarted(density, reorderInterval);  // a fresh process: the scene rebuilt, then the checkpoint loaded
    restarted.solver->restore(saved);
    for (int n = stop; n < total; ++n) restarted.solver->step();
    SCOPED_TRACE("stopped at step " + std::to_string(stop));
    EXPECT_EQ(restarted.solver->time(), straight.solver->time());
    EXPECT_EQ(restarted.solver->stepCount(), total);
    expectIdentical(straight.solver->fluid(), restarted.solver->fluid());
  }
  // The droplet has reached the plate: the wall forces took part.
  EXPECT_GT(straight.plate.totalFluidForce().norm(), 0);
}

TEST(Checkpoint, RestartContinuesBitIdenticallyWithContinuityDensity) { checkRestartIsBitIdentical(DensityUpdate::Continuity); }
TEST(Checkpoint, RestartContinuesBitIdenticallyWithSummationDensity) { checkRestartIsBitIdentical(DensityUpdate::Summation); }

TEST(Checkpoint, RestartContinuesBitIdenticallyAcrossReorderings) { checkRestartIsBitIdentical(DensityUpdate::Continuity, 7); }

TEST(Checkpoint, InconsistentCheckpointIsRejected) {
  DropOnPlate scene(DensityUpdate::Continuity);
  SolverCheckpoint c = scene.solver->checkpoint();
  c.phase[3] = 4;
  EXPECT_THROW(scene.solver->restore(c), std::invalid_argument);
  c = scene.solver->checkpoint();
  c.mass.pop_back();
  EXPECT_THROW(scene.solver->restore(c), std::invalid_argument);
}

}  // namespace
