// Google Benchmark micro-benchmarks of the hot loops of one force evaluation (docs/performance.md):
// neighbour-list build, density summation, continuity rate, wall values, the force pass with and
// without the PF-SPH pairwise force. Each reports neighbour-list entries per second (items_per_second)
// and, as the counter support_pairs_per_s, the pairs within the kernel support per second
// (cutoff_pairs_per_s: within the pairwise-force cutoff H_pf).
// Scene: a jittered lattice block of water (cell-ordered, as the solver keeps it) on a wall slab, at the
// dam break's support (h = 1.3 dx) or the PF-SPH one (h = 1.4 dx, H_pf = 4 dx). Argument: threads.
// Not part of ctest: timing never goes into tests. Run: build/release/tests/bench/pfsph_hot_loops.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "sph/fluid_equations.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/particle_wall.hpp"
#include "wall/primitives.hpp"

using namespace sph;

namespace {

enum class Model { DamBreak, PairwiseForce };

struct Block {
  Real dx = 0.01;
  Kernel kernel;
  Domain domain;
  MaterialTable materials;
  std::vector<Real> restDensity;
  PairwiseForceTable pairwise;
  FluidParticles fluid;
  wall::ParticleWall slab{"slab"};
  CellGrid grid;
  NeighbourList neighbours;
  std::vector<WallNeighbourhood> walls;
  Real radius = 0;
  LatticeOperatorScales scales;

  explicit Block(Model model, int side)
      : kernel(KernelType::WendlandC2, 3, (model == Model::DamBreak ? 1.3 : 1.4) * dx) {
    Material water;
    water.soundSpeed = 30;
    water.artificialViscosity = model == Model::DamBreak ? 0.25 : 0;
    materials = MaterialTable({water});
    restDensity = {1000 * latticeKernelSum(kernel, dx)};
    radius = kernel.supportRadius();
    if (model == Model::PairwiseForce) {
      WettingInputs in;
      in.cutoff = 4 * dx;
      in.surfaceTension = 0.072;
      in.liquidNumberDensity = 1 / (dx * dx * dx);
      in.contactAngles = {std::numbers::pi / 3};
      in.wallNumberDensity = {1 / (dx * dx * dx)};
      in.lambda = pairwiseForceLambda(3, in.cutoff);
      pairwise = wettingTable(in);
      radius = in.cutoff;
    }
    radius += 0.15 * kernel.supportRadius();  // the solver's skin
    // Jittered lattice (±0.1 dx) with small random velocities and density perturbations.
    std::mt19937 random(1);
    std::uniform_real_distribution<Real> jitter(-0.1, 0.1);
    const Real L = side * dx;
    GlobalId id = 0;
    for (const auto& x : latticePoints(Vec3::Zero(), Vec3(L, L, L), dx, 3)) {
      const Index i = fluid.add(x + dx * Vec3(jitter(random), jitter(random), jitter(random)),
                                Vec3(jitter(random), jitter(random), jitter(random)), latticeParticleMass(1000, dx, 3), 0, id++);
      fluid.density[i] = restDensity[0] * (1 + 0.01 * jitter(random));
    }
    wall::addSlab(slab, Vec3(0, 0, -4 * dx), Vec3(L, L, 0), Vec3::UnitZ(), dx, 3, 0);
    grid.build(fluid.position, radius, domain, 3);
    const auto order = grid.pointsInCellOrder();
    fluid.permute(std::vector<Index>(order.begin(), order.end()));
    buildLists();
    auto s = state();
    computePressure(s);
    extrapolateWallValues(s);
  }

  // As the solver builds them: with a pairwise cutoff beyond the support, rows keep the pairs within
  // support + skin first (NeighbourList::near), which the kernel passes read.
  void buildLists() {
    const Real skin = 0.15 * kernel.supportRadius();
    const Real nearRadius = pairwise.enabled() ? kernel.supportRadius() + skin : 0;
    grid.build(fluid.position, radius, domain, 3);
    neighbours.build(grid, fluid.position, fluid.position, true, nearRadius);
    walls.resize(1);
    auto& w = walls[0];
    w.wall = &slab;
    w.view = slab.wallParticles();
    CellGrid wallGrid;
    wallGrid.build(w.view.position, radius, domain, 3);
    w.fluidToWall.build(wallGrid, w.view.position, fluid.position, false, nearRadius);
    w.wallToFluid.transposeNear(w.fluidToWall, static_cast<Index>(w.view.size()));
  }

  FluidState state() {
    const Real eta = 0.1 * kernel.smoothingLength();
    return FluidState{kernel, domain, materials, restDensity, fluid, neighbours, walls, Vec3(0, 0, -9.81), eta * eta,
                      1, 1, pairwise, DensitySummation::PerPhaseReference, DensityUpdate::Summation, 0.1};
  }

  static long long entries(const NeighbourList& list, bool nearOnly) {
    long long sum = 0;
    for (Index i = 0; i < list.queryCount(); ++i) sum += static_cast<long long>(nearOnly ? list.near(i).size() : list.of(i).size());
    return sum;
  }
  // List entries a pass visits: whole rows (force pass, list build) or their near parts (kernel passes).
  long long fluidSide(bool nearOnly) const { return entries(neighbours, nearOnly) + entries(walls[0].fluidToWall, nearOnly); }
  long long wallSide(bool nearOnly) const { return entries(walls[0].wallToFluid, nearOnly); }
  // Fraction of the fluid-fluid entries a pass visits that lie within `range`.
  double fractionWithin(Real range, bool nearOnly) const {
    long long in = 0, all = 0;
    const Real s2 = range * range;
    for (Index i = 0; i < fluid.size(); ++i)
      for (const Index j : nearOnly ? neighbours.near(i) : neighbours.of(i)) {
        in += (fluid.position[i] - fluid.position[j]).squaredNorm() < s2;
        ++all;
      }
    return double(in) / double(all);
  }
};

constexpr int kSide = 40;  // 64,000 fluid particles, 6,400 wall particles

Block& block(Model model) {
  static std::unique_ptr<Block> dam, pf;
  auto& b = model == Model::DamBreak ? dam : pf;
  if (!b) b = std::make_unique<Block>(model, kSide);
  return *b;
}

void report(benchmark::State& state, const Block& b, long long pairsPerIteration, bool nearOnly) {
  state.SetItemsProcessed(state.iterations() * pairsPerIteration);
  const double pairs = double(state.iterations()) * pairsPerIteration;
  state.counters["support_pairs_per_s"] =
      benchmark::Counter(pairs * b.fractionWithin(b.kernel.supportRadius(), nearOnly), benchmark::Counter::kIsRate);
  if (b.pairwise.enabled() && !nearOnly)
    state.counters["cutoff_pairs_per_s"] =
        benchmark::Counter(pairs * b.fractionWithin(b.pairwise.cutoff(), nearOnly), benchmark::Counter::kIsRate);
  state.counters["threads"] = omp_get_max_threads();
}

template <Model M>
void NeighbourListBuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& b = block(M);
  for (auto _ : state) {
    b.buildLists();
    benchmark::DoNotOptimize(b.neighbours.indices.data());
  }
  report(state, b, b.fluidSide(false) + b.wallSide(false), false);
}

template <Model M>
void DensitySummationPass(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& b = block(M);
  auto s = b.state();
  const std::vector<Real> density = b.fluid.density;
  for (auto _ : state) {
    sumDensity(s);
    benchmark::DoNotOptimize(b.fluid.density.data());
  }
  b.fluid.density = density;
  report(state, b, b.fluidSide(true), true);
}

template <Model M>
void ContinuityRatePass(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& b = block(M);
  auto s = b.state();
  s.densityUpdate = DensityUpdate::Continuity;
  for (auto _ : state) {
    computeDensityRate(s);
    benchmark::DoNotOptimize(b.fluid.densityRate.data());
  }
  report(state, b, b.fluidSide(true), true);
}

template <Model M>
void WallValuesPass(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& b = block(M);
  auto s = b.state();
  for (auto _ : state) {
    extrapolateWallValues(s);
    benchmark::DoNotOptimize(b.walls[0].pressureForPhase.data());
  }
  report(state, b, b.wallSide(true), true);
}

// The force pass: pressure, viscosity, artificial viscosity (dam break) or the pairwise force (PF-SPH),
// fluid-fluid and fluid-wall, plus the reaction gathered on each wall particle (the wall coupling).
template <Model M>
void ForcePass(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& b = block(M);
  auto s = b.state();
  for (auto _ : state) {
    computeAccelerations(s);
    benchmark::DoNotOptimize(b.fluid.acceleration.data());
  }
  report(state, b, b.fluidSide(false) + b.wallSide(false), false);
}

}  // namespace

#define PFSPH_HOT_LOOP(fn)                                                           \
  BENCHMARK_TEMPLATE(fn, Model::DamBreak)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime(); \
  BENCHMARK_TEMPLATE(fn, Model::PairwiseForce)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()
PFSPH_HOT_LOOP(NeighbourListBuild);
PFSPH_HOT_LOOP(DensitySummationPass);
PFSPH_HOT_LOOP(ContinuityRatePass);
PFSPH_HOT_LOOP(WallValuesPass);
PFSPH_HOT_LOOP(ForcePass);

BENCHMARK_MAIN();
