// pfsph bench (bench.hpp): the benchmark scenes and their accounting.
#include "bench.hpp"
#include "omp_wait_policy.hpp"

#include <fmt/core.h>
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/lattice.hpp"
#include "sph/model_setup.hpp"
#include "sph/pairwise_calibration.hpp"
#include "sph/solver.hpp"
#include "sph/surface_tension.hpp"
#include "wall/particle_wall.hpp"
#include "wall/primitives.hpp"

namespace pfsph_app {

namespace {

using sph::Index;
using sph::Real;
using sph::Vec3;

struct BenchScene {
  std::unique_ptr<sph::Solver> solver;
  std::vector<std::unique_ptr<wall::ParticleWall>> walls;
  std::string description;
};

struct SceneRecipe {
  std::string name;
  int defaultSteps;
  std::function<BenchScene()> build;
};

// The SPHERIC dam break as the peer comparison runs it in LAMMPS (docs/performance.md): tank 3.22 x 1 m (open
// top, walls 1.2 m high as LAMMPS builds them), water 1.228 x 1 x 0.55 m in one corner, rho0 = 1000, c0 = 10 sqrt(2 g 0.55) = 32.85 m/s,
// gamma = 7, support 2.6 dx (h = 1.3 dx), 3 wall layers, no obstacle; alpha = 0.25 like both peers.
BenchScene damBreak(Real dx, sph::DensityUpdate density) {
  const Real g = 9.81;
  sph::SolverSettings settings;
  settings.dimension = 3;
  settings.particleSpacing = dx;
  settings.smoothingLengthRatio = 1.3;
  settings.gravity = Vec3(0, 0, -g);
  settings.densityUpdate = density;
  sph::Material water;
  water.referenceDensity = 1000;
  water.dynamicViscosity = 1e-3;
  water.soundSpeed = 10 * std::sqrt(2 * g * 0.55);
  water.taitExponent = 7;
  water.artificialViscosity = 0.25;
  water.bordersVacuum = true;
  BenchScene scene;
  scene.solver = std::make_unique<sph::Solver>(settings, sph::MaterialTable({water}), sph::Domain{});
  const Real mass = sph::latticeParticleMass(water.referenceDensity, dx, 3);
  sph::GlobalId id = 0;
  // LAMMPS's `lattice sc dx origin 0.5 0.5 0.5`: points (i + 1/2) dx inside the column, 41 x 33 x 18
  // at dx = 0.03 (24,354, as LAMMPS counts them).
  const Vec3 column(1.228, 1, 0.55);
  // LAMMPS regions include their faces: 0.55 m holds 28 layers at dx = 0.02 (85,400 particles).
  const auto inside = [&](int i, int axis) { return (i + 0.5) * dx <= column[axis] * (1 + 1e-12); };
  for (int i = 0; inside(i, 0); ++i)
    for (int j = 0; inside(j, 1); ++j)
      for (int k = 0; inside(k, 2); ++k)
        scene.solver->fluid().add(dx * Vec3(i + 0.5, j + 0.5, k + 0.5), Vec3::Zero(), mass, 0, id++);
  // LAMMPS's walls: 3 layers on the same lattice around the tank's floor and sides, 1.2 m high (the
  // region `outer` minus `inner` of in.dambreak3d; 48,261 particles at dx = 0.03).
  auto tank = std::make_unique<wall::ParticleWall>("tank");
  wall::addTank(*tank, Vec3::Zero(), Vec3(3.22, 1, 1.2), 3, dx, 3, /*openTop=*/true, 0);
  scene.solver->addWall(*tank);
  scene.walls.push_back(std::move(tank));
  scene.description = fmt::format("SPHERIC dam break (LAMMPS set-up), {} density, h = 1.3 dx, alpha = 0.25",
                                  density == sph::DensityUpdate::Summation ? "summation" : "continuity");
  return scene;
}

// A water droplet (R = 1 mm, 1 m/s down, We = 28) on a wetting wall (60 degrees), PF-SPH surface
// tension (sigma = 0.072 N/m, H_pf = 4 dx, h = 1.4 dx), summation density (the paper's scheme). Free
// surface: the drop and a plate 4R x 4R. With air: air fills a closed box 4R x 4R x 3R around the drop
// (equal Tait stiffness, gamma 1.4), so the gas sound speed sets the time step. Resting (free surface
// only): the drop is a hemisphere of radius R at rest on the plate, so that a large share of it lies
// within H_pf of the wall, as in a sessile drop, a spreading drop or a film (the wall passes' share).
BenchScene droplet(int radiusOverDx, bool withAir, bool resting = false) {
  const Real R = 1e-3, dx = R / radiusOverDx, U = resting ? 0 : 1;
  // The model as a scene file would set it up (sph/model_setup.hpp): c0 from the impact speed, the
  // capillary speed and the cohesion's, the wall strength for 60 degrees.
  sph::ModelInputs model;
  model.spacing = dx;
  model.smoothingLengthRatio = 1.4;
  model.pairwiseCutoffRatio = 4;
  model.liquid = {"water", 1000, 1e-3, 0.072, 0, std::nullopt};
  if (withAir) model.gas = sph::GasInputs{"air", 1.2, 1.8e-5};
  model.contactAngles = {60 * std::numbers::pi / 180};
  model.speeds = {{U, "the impact speed"}};
  model.dropletRadius = R;
  model.gravity = Vec3(0, 0, -9.81);
  model.density = sph::DensityUpdate::Summation;
  const sph::ModelSetup setup = sph::setUpModel(model);
  const sph::SolverSettings& settings = setup.settings;
  const std::vector<sph::Material>& phases = setup.materials;

  BenchScene scene;
  scene.solver = std::make_unique<sph::Solver>(settings, sph::MaterialTable(phases), sph::Domain{});
  const Real half = 2 * R, top = 3 * R;
  const Vec3 centre(0, 0, resting ? 0 : R + 2 * dx);
  const int layers = 4;  // ceil(max(support 2.8 dx, H 4 dx) / dx)
  sph::GlobalId id = 0;
  for (const auto& x : sph::latticePoints(Vec3(-half, -half, 0), Vec3(half, half, top), dx, 3)) {
    if ((x - centre).norm() < R)
      scene.solver->fluid().add(x, Vec3(0, 0, -U), sph::latticeParticleMass(1000, dx, 3), 0, id++);
    else if (withAir)
      scene.solver->fluid().add(x, Vec3::Zero(), sph::latticeParticleMass(1.2, dx, 3), 1, id++);
  }
  auto box = std::make_unique<wall::ParticleWall>(withAir ? "box" : "plate");
  if (withAir)
    wall::addTank(*box, Vec3(-half, -half, 0), Vec3(half, half, top), layers, dx, 3, /*openTop=*/false, 0);
  else
    wall::addSlab(*box, Vec3(-half, -half, -layers * dx), Vec3(half, half, 0), Vec3::UnitZ(), dx, 3, 0);
  scene.solver->addWall(*box);
  scene.walls.push_back(std::move(box));
  scene.description = fmt::format("droplet {}, PF-SPH, R/dx = {}, 60 degree wall, {}, summation density, h = 1.4 dx, "
                                  "H_pf = 4 dx", resting ? "resting as a hemisphere" : "impact", radiusOverDx,
                                  withAir ? "in air" : "free surface");
  return scene;
}

std::vector<SceneRecipe> recipes() {
  using sph::DensityUpdate;
  return {
      {"dambreak_summation_dx0.03", 100, [] { return damBreak(0.03, DensityUpdate::Summation); }},
      {"dambreak_summation_dx0.02", 100, [] { return damBreak(0.02, DensityUpdate::Summation); }},
      {"dambreak_continuity_dx0.03", 100, [] { return damBreak(0.03, DensityUpdate::Continuity); }},
      {"dambreak_continuity_dx0.02", 100, [] { return damBreak(0.02, DensityUpdate::Continuity); }},
      {"droplet_free_R10", 50, [] { return droplet(10, false); }},
      {"droplet_free_R15", 50, [] { return droplet(15, false); }},
      {"droplet_air_R10", 20, [] { return droplet(10, true); }},
      {"droplet_air_R15", 20, [] { return droplet(15, true); }},
      {"droplet_resting_R10", 50, [] { return droplet(10, false, true); }},
      {"droplet_resting_R15", 50, [] { return droplet(15, false, true); }},
  };
}

// Resident memory from /proc/self/status [bytes]: VmHWM (peak) or VmRSS (now).
double residentBytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key + ":", 0) == 0) return 1024.0 * std::stod(line.substr(key.size() + 1));
  return 0;
}

// Ordered pairs of the current lists that lie within `range`: fluid-fluid and fluid->wall of the
// owned particles, and wall->fluid. The lists hold every pair within the interaction radius + skin.
// With `nearOnly`, only the near parts of the rows, which the kernel passes read (NeighbourList::near).
struct PairCount {
  long long listed = 0, inRange = 0;
  double fraction() const { return listed > 0 ? double(inRange) / double(listed) : 0; }
};
PairCount countPairs(const sph::Solver& solver, Real range, bool nearOnly) {
  const auto& f = solver.fluid();
  const Index n = f.ownedCount();
  const Real range2 = range * range;
  PairCount c;
  auto visit = [&](const sph::NeighbourList& list, Index queries, auto&& queryPosition, auto&& targetPosition) {
    for (Index i = 0; i < std::min(queries, list.queryCount()); ++i)
      for (const Index j : nearOnly ? list.near(i) : list.of(i)) {
        ++c.listed;
        c.inRange += solver.domain().displacement(queryPosition(i), targetPosition(j)).squaredNorm() < range2;
      }
  };
  auto fluidAt = [&](Index i) { return f.position[i]; };
  visit(solver.fluidNeighbours(), n, fluidAt, fluidAt);
  for (const auto& w : solver.walls()) {
    auto wallAt = [&](Index k) { return w.view.position[k]; };
    visit(w.fluidToWall, n, fluidAt, wallAt);
    visit(w.wallToFluid, static_cast<Index>(w.view.size()), wallAt, fluidAt);
  }
  return c;
}

// Ordered pairs within `range` among all particles, fluid and wall alike, wall-wall pairs included:
// what a code that runs its pair loop over every particle (LAMMPS's sph/taitwater with sph/stationary
// walls) evaluates on the same particles.
long long countAllPairs(const sph::Solver& solver, Real range) {
  std::vector<Vec3> all(solver.fluid().position.begin(), solver.fluid().position.begin() + solver.fluid().ownedCount());
  for (const auto& w : solver.walls()) all.insert(all.end(), w.view.position.begin(), w.view.position.end());
  sph::CellGrid grid;
  grid.build(all, range, solver.domain(), solver.settings().dimension);
  long long pairs = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    grid.forEachNeighbour(all[i], all, [&](Index j, const Vec3&) { pairs += static_cast<std::size_t>(j) != i; });
  return pairs;
}

int runOne(const SceneRecipe& recipe, const BenchOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const double baseRss = residentBytes("VmRSS");
  BenchScene scene = recipe.build();
  sph::Solver& solver = *scene.solver;
  const long long fluid = solver.fluid().ownedCount();
  long long wallCount = 0;
  for (const auto& w : scene.walls) wallCount += static_cast<long long>(w->size());
  const long long total = fluid + wallCount;
  for (int k = 0; k < options.warmupSteps; ++k) solver.step();
  solver.resetStageStatistics();
  const int steps = options.steps > 0 ? options.steps : recipe.defaultSteps;
  const Real t0 = solver.time();
  const long long builds0 = solver.neighbourBuilds();
  const double start = omp_get_wtime();
  for (int k = 0; k < steps; ++k) solver.step();
  const double seconds = omp_get_wtime() - start;
  const Real simulated = solver.time() - t0;
  const double peakRss = residentBytes("VmHWM");

  // Pairs within the kernel support among the list entries, to turn visits into useful pairs: the
  // force pass reads whole rows, the kernel passes their near parts.
  const Real supportRadius = solver.kernel().supportRadius();
  const PairCount support = countPairs(solver, supportRadius, false), supportNear = countPairs(solver, supportRadius, true);
  auto usefulFraction = [&](sph::Stage stage) {
    return stage == sph::Stage::Forces || stage == sph::Stage::Neighbours ? support.fraction() : supportNear.fraction();
  };
  // The pairs a pass actually evaluates: the kernel passes those within the support, the force pass
  // with PF-SPH also every pair out to H_pf (each gets the cosine force of seed eq. 7).
  const Real reachRadius = std::max(supportRadius, solver.settings().pairwise.cutoff());
  const PairCount reach = countPairs(solver, reachRadius, false);
  auto reachFraction = [&](sph::Stage stage) { return stage == sph::Stage::Forces ? reach.fraction() : usefulFraction(stage); };
  long long visits = 0, passes = 0;
  double usefulPairs = 0, stageSeconds = 0;
  for (int st = 0; st < static_cast<int>(sph::Stage::Count); ++st) {
    const auto stage = static_cast<sph::Stage>(st);
    const auto& s = solver.stageStatistics(stage);
    if (stage != sph::Stage::Neighbours) {
      visits += s.pairVisits;
      usefulPairs += s.pairVisits * usefulFraction(stage);
      passes += s.calls;  // each stage other than the list build is one neighbour pass
    }
    stageSeconds += s.seconds;
  }
  const double evaluationsPerStep = double(solver.evaluations()) / steps;
  fmt::print("bench scene={} threads={} fluid={} wall={} total={} steps={} evals_per_step={:.2f} passes_per_step={:.2f} dt={:.4g} seconds={:.4g} "
             "particle_steps_per_s={:.4g} pair_visits_per_s={:.4g} support_pairs_per_s={:.4g} sim_s_per_wall_s={:.4g} "
             "peak_rss_bytes_per_particle={:.0f} rss_growth_bytes_per_particle={:.0f} neighbour_builds={} "
             "support_pairs_per_particle={:.1f} list_entries_per_particle={:.1f} all_support_pairs_per_particle={:.1f} "
             "other_seconds={:.3g} wait_policy={}\n",
             recipe.name, omp_get_max_threads(), fluid, wallCount, total, steps, evaluationsPerStep, double(passes) / steps, simulated / steps, seconds,
             double(total) * steps / seconds, visits / seconds, usefulPairs / seconds, simulated / seconds,
             peakRss / double(total), (peakRss - baseRss) / double(total), solver.neighbourBuilds() - builds0,
             double(support.inRange) / double(total), double(support.listed) / double(total),
             double(countAllPairs(solver, solver.kernel().supportRadius())) / double(total), seconds - stageSeconds,
             barrierWaitDescription());
  if (options.passes)
    for (int st = 0; st < static_cast<int>(sph::Stage::Count); ++st) {
      const auto stage = static_cast<sph::Stage>(st);
      const auto& s = solver.stageStatistics(stage);
      if (s.calls == 0) continue;
      fmt::print("pass scene={} threads={} pass={} calls_per_step={:.2f} seconds={:.4g} share={:.3f} pair_visits_per_s={:.4g} "
                 "support_pairs_per_s={:.4g} reach_pairs_per_s={:.4g}\n",
                 recipe.name, omp_get_max_threads(), sph::stageName(stage), double(s.calls) / steps, s.seconds,
                 s.seconds / seconds, s.pairVisits / s.seconds, s.pairVisits * usefulFraction(stage) / s.seconds,
                 s.pairVisits * reachFraction(stage) / s.seconds);
    }
  fmt::print("# {}: {}\n", recipe.name, scene.description);
  std::fflush(stdout);
  return 0;
}

}  // namespace

std::vector<std::string> benchSceneNames() {
  std::vector<std::string> names;
  for (const auto& r : recipes()) names.push_back(r.name);
  return names;
}

int runBench(const BenchOptions& options) {
  std::vector<SceneRecipe> selected;
  for (const auto& r : recipes()) {
    const bool wanted = options.scenes.empty() ||
                        std::any_of(options.scenes.begin(), options.scenes.end(),
                                    [&](const std::string& s) { return r.name.rfind(s, 0) == 0; });
    if (wanted) selected.push_back(r);
  }
  if (selected.empty()) {
    std::string all;
    for (const auto& n : benchSceneNames()) all += " " + n;
    fmt::print(stderr, "pfsph bench: no scene matches; the scenes are:{}\n", all);
    return 2;
  }
  // One scene runs in this process: its peak is its own, and a heap profiler sees it.
  if (selected.size() == 1) return runOne(selected.front(), options);
  int failures = 0;
  for (const auto& r : selected) {
    // A child process per scene: its peak resident memory is then that scene's own. The parent has
    // started no OpenMP threads, so the child may.
    std::fflush(stdout);
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error("pfsph bench: fork failed");
    if (child == 0) {
      int code = 1;
      try {
        code = runOne(r, options);
      } catch (const std::exception& e) {
        fmt::print(stderr, "pfsph bench: {}: {}\n", r.name, e.what());
      }
      std::fflush(stdout);
      _exit(code);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace pfsph_app
