#include "sph/solver.hpp"
#include "sph/wall_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

namespace sph {

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Neighbours: return "neighbours";
    case Stage::Density: return "density";
    case Stage::Completeness: return "completeness";
    case Stage::FreeSurface: return "free_surface";
    case Stage::WallValues: return "wall_values";
    case Stage::Forces: return "forces";
    case Stage::DensityRate: return "density_rate";
    case Stage::Count: break;
  }
  return "?";
}

void Solver::account(Stage stage, double start, long long pairs) {
  auto& st = stages_[static_cast<std::size_t>(stage)];
  st.seconds += omp_get_wtime() - start;
  ++st.calls;
  st.pairVisits += pairs;
}

namespace {
// Entries of the first `queries` rows of a list, or of their near parts only.
long long entries(const NeighbourList& list, Index queries, bool nearOnly) {
  queries = std::min(queries, list.queryCount());
  if (!nearOnly || list.nearCount.empty()) return list.offsets[static_cast<std::size_t>(queries)];
  long long sum = 0;
  for (Index i = 0; i < queries; ++i) sum += list.nearCount[static_cast<std::size_t>(i)];
  return sum;
}
}  // namespace

long long Solver::fluidSidePairs(bool nearOnly) const {
  const Index n = fluid_.ownedCount();
  long long pairs = entries(fluidNeighbours_, n, nearOnly);
  for (const auto& w : walls_) pairs += entries(w.fluidToWall, n, nearOnly);
  return pairs;
}

long long Solver::wallSidePairs(bool nearOnly) const {
  long long pairs = 0;
  for (const auto& w : walls_) pairs += entries(w.wallToFluid, w.wallToFluid.queryCount(), nearOnly);
  return pairs;
}

Solver::Solver(const SolverSettings& settings, MaterialTable materials, Domain domain)
    : settings_(settings), materials_(std::move(materials)), domain_(domain),
      kernel_(settings.kernel, settings.dimension, settings.smoothingLengthRatio * settings.particleSpacing) {
  if (!(settings.particleSpacing > 0)) throw std::invalid_argument("particle spacing must be positive");
  if (materials_.size() == 0) throw std::invalid_argument("the solver needs at least one fluid phase");
  const Real latticeSum = latticeKernelSum(kernel_, settings.particleSpacing);
  operatorScales_ = latticeOperatorScales(kernel_, settings.particleSpacing,
                                          settings.viscosityEtaRatio * kernel_.smoothingLength());
  for (int ph = 0; ph < materials_.size(); ++ph) restDensity_.push_back(materials_[ph].referenceDensity * latticeSum);
  if (settings.pairwise.enabled() && settings.pairwise.phases() != materials_.size())
    throw std::invalid_argument("the pairwise-force table has " + std::to_string(settings.pairwise.phases()) +
                                " phases, the material table " + std::to_string(materials_.size()));
}

void Solver::addWall(WallCoupling& wall) {
  WallNeighbourhood w;
  w.wall = &wall;
  walls_.push_back(std::move(w));
  evaluated_ = false;
}

bool Solver::listsAreCurrent() const {
  return !positionsAtBuild_.empty() && particlesAtBuild_ == fluid_.position.size() &&
         positionsAtBuild_.size() == static_cast<std::size_t>(fluid_.ownedCount());
}

bool Solver::fluidMovedBeyondSkin() const {
  if (!listsAreCurrent()) return true;
  const Index n = fluid_.ownedCount();  // a mirror image moves exactly as its source
  const Real limit = 0.5 * neighbourSkin();
  const Real limit2 = limit * limit;
  int beyond = 0;
#pragma omp parallel for reduction(| : beyond)
  for (Index i = 0; i < n; ++i) beyond |= domain_.displacement(fluid_.position[i], positionsAtBuild_[i]).squaredNorm() > limit2;
  return beyond != 0;
}

void Solver::rememberPositionsAtBuild() {
  const Index n = fluid_.ownedCount();
  positionsAtBuild_.assign(fluid_.position.begin(), fluid_.position.begin() + n);
  particlesAtBuild_ = fluid_.position.size();
}

void Solver::updateNeighbourhoods() {
  // Verlet lists: pairs within the interaction radius + skin, rebuilt only when some particle has
  // moved more than half the skin (or a wall moved); each term then skips pairs beyond its own range.
  // The cell grids exist only while lists are built: between builds they would hold a copy of every
  // position (the coordinates the AVX2 scan reads) while the force pass holds its scratch.
  const Real radius = interactionRadius() + neighbourSkin();
  const int dim = settings_.dimension;
  bool rebuild = fluidMovedBeyondSkin();
  std::vector<WallNeighbourhood*> movedWalls;
  for (auto& w : walls_) {
    const auto view = w.wall->wallParticles();
    const bool moved = w.wall->consumeMovedFlag() || !w.listsBuilt || w.view.position.data() != view.position.data() ||
                       w.view.size() != view.size();
    w.view = view;
    if (moved) movedWalls.push_back(&w);
  }
  const Real nearRadius = interactionRadius() > kernel_.supportRadius() ? kernel_.supportRadius() + neighbourSkin() : 0;
  std::span<const Vec3> x = fluid_.position;
  auto buildWallLists = [&](WallNeighbourhood& w) {
    CellGrid grid;
    grid.build(w.view.position, radius, domain_, dim);
    w.fluidToWall.build(grid, w.view.position, x, /*excludeSelf=*/false, nearRadius);
    w.wallToFluid.transposeNear(w.fluidToWall, static_cast<Index>(w.view.size()));
    w.listsBuilt = true;
  };
  if (!rebuild && !movedWalls.empty() && neighbourBuilds_ > 0) {
    // Only walls moved (a prescribed or free wall moves every step): their lists with the fluid are
    // rebuilt, the fluid's own list stays. The fluid particles are less than half the skin from where
    // they were at the last build, which the list radius covers.
    const double start = omp_get_wtime();
    long long built = 0;
    for (WallNeighbourhood* w : movedWalls) {
      buildWallLists(*w);
      built += w->fluidToWall.totalPairs() + w->wallToFluid.totalPairs();
    }
    account(Stage::Neighbours, start, built);
    return;
  }
  rebuild = rebuild || !movedWalls.empty();
  if (!rebuild) return;
  const double start = omp_get_wtime();
  buildMirrorHalo(radius);
  x = fluid_.position;
  // The force pass's scratch is rebuilt at the next evaluation: not held while the lists grow.
  for (auto& w : walls_) w.releaseScratch();
  {
    CellGrid fluidGrid;
    fluidGrid.build(x, radius, domain_, dim);
    // With a pairwise-force cutoff beyond the kernel support, each row keeps the pairs within support +
    // skin first, so that the kernel passes read only those (NeighbourList::near).
    fluidNeighbours_.build(fluidGrid, x, x, /*excludeSelf=*/true, nearRadius);
  }
  for (auto& w : walls_) buildWallLists(w);
  rememberPositionsAtBuild();
  ++neighbourBuilds_;
  long long built = fluidNeighbours_.totalPairs() + wallSidePairs(false);
  for (const auto& w : walls_) built += w.fluidToWall.totalPairs();
  account(Stage::Neighbours, start, built);
}

Solver::ListSize Solver::countListEntries() {
  const Real radius = interactionRadius() + neighbourSkin();
  const Real nearRadius = interactionRadius() > kernel_.supportRadius() ? kernel_.supportRadius() + neighbourSkin() : 0;
  const int dim = settings_.dimension;
  buildMirrorHalo(radius);
  std::span<const Vec3> x = fluid_.position;
  ListSize size;
  size.fluidRows = static_cast<long long>(x.size());
  size.mirrorRows = static_cast<long long>(x.size()) - fluid_.ownedCount();
  CellGrid grid;
  grid.build(x, radius, domain_, dim);
  size.fluidEntries = NeighbourList::countEntries(grid, x, x, /*excludeSelf=*/true).first;
  for (auto& w : walls_) {
    const auto view = w.wall->wallParticles();
    CellGrid wallGrid;
    wallGrid.build(view.position, radius, domain_, dim);
    const auto [all, near] = NeighbourList::countEntries(wallGrid, view.position, x, /*excludeSelf=*/false, nearRadius);
    size.fluidWallEntries += all;
    size.fluidWallNearEntries += near;
  }
  dropMirrorHalo();
  return size;
}

std::size_t Solver::neighbourListBytes() const {
  std::size_t bytes = fluidNeighbours_.bytes();
  for (const auto& w : walls_) bytes += w.fluidToWall.bytes() + w.wallToFluid.bytes();
  return bytes;
}

FluidState Solver::makeState(Real t) {
  const Real eta = settings_.viscosityEtaRatio * kernel_.smoothingLength();
  FluidState s{kernel_, domain_, materials_,    restDensity_,    fluid_,           fluidNeighbours_,
               walls_,  gravityAt(t), eta * eta, operatorScales_.pressure, operatorScales_.viscous, settings_.pairwise,
               settings_.densitySummation, settings_.densityUpdate, settings_.densityDiffusion, &workspace_};
  s.wallNoSlip = settings_.wallNoSlip;
  return s;
}

Vec3 Solver::gravityAt(Real t) const {
  const Real ramp = settings_.damping.gravityRamp;
  if (!(ramp > 0) || t >= ramp) return settings_.gravity;
  return settings_.gravity * (0.5 * (1 - std::cos(std::numbers::pi * t / ramp)));
}

void Solver::buildMirrorHalo(Real radius) {
  // Images across each plane in turn, images of images included, so two planes give the corner
  // image and three the octant's seven. Only particles within `radius` (interaction + skin) of a
  // plane are imaged: an image farther away cannot reach the fluid before the next rebuild.
  dropMirrorHalo();
  const auto& planes = domain_.symmetryPlanes;
  for (std::size_t p = 0; p < planes.size(); ++p) {
    const Index count = fluid_.size();
    for (Index i = 0; i < count; ++i) {
      if (planes[p].distance(fluid_.position[i]) >= radius) continue;
      const bool isImage = i >= fluid_.ownedCount();
      const Index source = isImage ? mirrorSource_[static_cast<std::size_t>(i - fluid_.ownedCount())] : i;
      const unsigned mask = (isImage ? mirrorPlanes_[static_cast<std::size_t>(i - fluid_.ownedCount())] : 0u) | (1u << p);
      fluid_.addHalo(planes[p].reflect(fluid_.position[i]), planes[p].reflectVector(fluid_.velocity[i]), fluid_.mass[i],
                     fluid_.phase[i], fluid_.id[i]);
      mirrorSource_.push_back(source);
      mirrorPlanes_.push_back(mask);
    }
  }
}

void Solver::dropMirrorHalo() {
  fluid_.clearHalo();
  mirrorSource_.clear();
  mirrorPlanes_.clear();
}

void Solver::refreshMirrorKinematics() {
  const Index owned = fluid_.ownedCount();
  const auto& planes = domain_.symmetryPlanes;
  for (std::size_t h = 0; h < mirrorSource_.size(); ++h) {
    Vec3 x = fluid_.position[mirrorSource_[h]];
    for (std::size_t p = 0; p < planes.size(); ++p)
      if (mirrorPlanes_[h] & (1u << p)) x = planes[p].reflect(x);
    fluid_.position[owned + h] = x;
  }
  refreshMirrorVectors(fluid_.velocity);
}

void Solver::refreshMirrorVectors(std::vector<Vec3>& field) const {
  const Index owned = fluid_.ownedCount();
  const auto& planes = domain_.symmetryPlanes;
  for (std::size_t h = 0; h < mirrorSource_.size(); ++h) {
    Vec3 v = field[mirrorSource_[h]];
    for (std::size_t p = 0; p < planes.size(); ++p)
      if (mirrorPlanes_[h] & (1u << p)) v = planes[p].reflectVector(v);
    field[owned + h] = v;
  }
}

void Solver::refreshHalo(std::vector<Real>& field) const {
  const Index owned = fluid_.ownedCount();
  for (std::size_t h = 0; h < mirrorSource_.size(); ++h) field[owned + h] = field[mirrorSource_[h]];
}

void Solver::keepOnFluidSide() {
  // A particle that crossed a symmetry plane (it should not: its image repels it) is reflected back.
  const Index n = fluid_.ownedCount();
  for (const auto& plane : domain_.symmetryPlanes)
    for (Index i = 0; i < n; ++i)
      if (plane.distance(fluid_.position[i]) < 0) {
        fluid_.position[i] = plane.reflect(fluid_.position[i]);
        fluid_.velocity[i] = plane.reflectVector(fluid_.velocity[i]);
      }
}

void Solver::pushWallFacesBack() {
  const auto owned = static_cast<std::size_t>(fluid_.ownedCount());
  faceSoundSpeed_.resize(owned);
  for (std::size_t i = 0; i < owned; ++i) faceSoundSpeed_[i] = materials_[fluid_.phase[i]].soundSpeed;
  for (auto& w : walls_)
    addWallFaceRepulsion(std::span<const Vec3>(fluid_.position.data(), owned), std::span<const Vec3>(fluid_.velocity.data(), owned),
                         std::span<const Real>(fluid_.mass.data(), owned), faceSoundSpeed_,
                         std::span(fluid_.acceleration.data(), owned), w, domain_, settings_.dimension, faceReaction_,
                         facePushedBy_);
}

void Solver::keepOutOfWalls(Real dt) {
  const auto owned = static_cast<std::size_t>(fluid_.ownedCount());
  for (auto& w : walls_)
    wallReflections_ += reflectOutOfWall(std::span(fluid_.position.data(), owned), std::span(fluid_.velocity.data(), owned),
                                         std::span<const Real>(fluid_.mass.data(), owned), w, domain_, settings_.dimension, dt);
}

FluidState Solver::prepareFields(Real t) {
  wrapPositions();
  refreshMirrorKinematics();
  updateNeighbourhoods();
  FluidState s = makeState(t);
  if (settings_.densityUpdate == DensityUpdate::Summation) {
    double start = omp_get_wtime();
    sumDensity(s);
    refreshHalo(fluid_.density);
    computePressure(s);
    account(Stage::Density, start, fluidSidePairs(true));
    start = omp_get_wtime();
    const CompletenessPass completeness = computeKernelCompleteness(s, completeness_, /*densityJustSummed=*/true);
    const bool surfaceLayer = completeness.surfaceLayer;
    refreshHalo(completeness_);
    if (surfaceLayer) account(Stage::Completeness, start, completeness.pairVisits);
    start = omp_get_wtime();
    const long long surfacePairs = extrapolateFreeSurfacePressure(s, completeness_, scratch_);
    if (surfaceLayer) account(Stage::FreeSurface, start, surfacePairs);
  } else {
    // The integrated density is state; a particle that has none yet starts at rest density.
    for (Index i = 0; i < fluid_.ownedCount(); ++i)
      if (!(fluid_.density[i] > 0)) fluid_.density[i] = restDensity_[fluid_.phase[i]];
    refreshHalo(fluid_.density);
    computePressure(s);
    completeness_.assign(fluid_.position.size(), 1);
  }
  refreshHalo(fluid_.pressure);
  const double start = omp_get_wtime();
  if (settings_.pairForceInWallPressure && settings_.pairwise.enabled() && !walls_.empty()) {
    pairAccelerationsNearWalls(s, pairAcceleration_, &fluidPairForce_, &fluidPairForceKnown_);
    refreshMirrorVectors(pairAcceleration_);
    s.pairAcceleration = &pairAcceleration_;
    s.fluidPairForce = &fluidPairForce_;
    s.fluidPairForceKnown = &fluidPairForceKnown_;
  }
  extrapolateWallValues(s);
  if (!walls_.empty()) account(Stage::WallValues, start, wallSidePairs(true));
  return s;
}

void Solver::updateOutputFields() { prepareFields(time_); }

PairVirial Solver::pairVirial() { return sph::pairVirial(prepareFields(time_)); }

PairwiseEnergy Solver::pairwiseEnergy() { return sph::pairwiseEnergy(prepareFields(time_)); }

PhaseInterfaceSums Solver::samePhaseInterfaceSums() { return sph::samePhaseInterfaceSums(prepareFields(time_)); }

void Solver::evaluateAt(Real t) {
  FluidState s = prepareFields(t);
  ++evaluations_;
  double start = omp_get_wtime();
  long long forcePairs = computeAccelerations(s);
  if (settings_.wallFaceRepulsion) pushWallFacesBack();
  if (settings_.surfaceForce.enabled) {
    forcePairs += computeColourNormals(s, settings_.surfaceForce, colourNormal_);
    refreshMirrorVectors(colourNormal_);
    forcePairs += computeSurfaceCurvature(s, settings_.surfaceForce, colourNormal_, curvature_);
    refreshHalo(curvature_);
    forcePairs += addContinuumSurfaceForce(s, settings_.surfaceForce, colourNormal_, curvature_);
  }
  account(Stage::Forces, start, forcePairs);
  if (settings_.densityUpdate == DensityUpdate::Continuity) {
    start = omp_get_wtime();
    computeDensityRate(s);
    account(Stage::DensityRate, start, fluidSidePairs(true));
  }
  if (t < settings_.damping.dampUntil) {
    const Real rate = 1 / settings_.damping.timescale;
    const Index n = fluid_.ownedCount();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) fluid_.acceleration[i] -= rate * fluid_.velocity[i];
  }
}

void Solver::evaluate() {
  evaluateAt(time_);
  for (auto& w : walls_) w.wall->receiveForces(w.force);
  evaluated_ = true;
}

TimeStepChoice Solver::chooseTimeStep() const {
  Real maxSpeed2 = 0, maxAccel2 = 0, maxNu = 0;
  const Index n = fluid_.ownedCount();
  // ν = μ/ρ_i at each particle's own density, as the viscous term divides by it: a free surface's
  // summation density reads 20–40 % low, and its particles diffuse that much faster. The reference
  // ν = μ/ρ0 stays a floor (a compressed particle, a phase with no particle yet).
#pragma omp parallel for reduction(max : maxSpeed2, maxAccel2, maxNu)
  for (Index i = 0; i < n; ++i) {
    maxSpeed2 = std::max(maxSpeed2, fluid_.velocity[i].squaredNorm());
    maxAccel2 = std::max(maxAccel2, fluid_.acceleration[i].squaredNorm());
    const Real rho = fluid_.density[i];
    if (rho > 0) maxNu = std::max(maxNu, materials_[fluid_.phase[i]].dynamicViscosity / rho);
  }
  TimeStepInputs in{kernel_.smoothingLength(), materials_.maxSoundSpeed(), std::sqrt(maxSpeed2),
                    std::max(maxNu, materials_.maxKinematicViscosity()), std::sqrt(maxAccel2), settings_.maxTimeStep};
  if (settings_.pairwise.enabled() || settings_.surfaceForce.enabled) {
    in.surfaceTension = settings_.pairwise.enabled() ? settings_.pairwise.surfaceTension() : settings_.surfaceForce.surfaceTension;
    Real lightest = materials_[0].referenceDensity, heaviest = lightest;
    for (int ph = 1; ph < materials_.size(); ++ph) {
      lightest = std::min(lightest, materials_[ph].referenceDensity);
      heaviest = std::max(heaviest, materials_[ph].referenceDensity);
    }
    in.capillaryDensity = materials_.size() > 1 ? 0.5 * (lightest + heaviest) : heaviest;
  }
  return sph::chooseTimeStep(in, settings_.timeStep);
}

void Solver::reorder() {
  // Particles that are close in space become close in memory: the neighbour loops then stream
  // through cache instead of jumping across the arrays.
  CellGrid grid;
  grid.build(fluid_.position, kernel_.supportRadius(), domain_, settings_.dimension);
  const auto order = grid.pointsInCellOrder();  // the lists are rebuilt right after this
  std::vector<Index> owned;
  owned.reserve(static_cast<std::size_t>(fluid_.ownedCount()));
  for (const Index i : order)
    if (i < fluid_.ownedCount()) owned.push_back(i);
  fluid_.permute(owned);
}

void Solver::wrapPositions() {
  const Index count = fluid_.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < count; ++i) fluid_.position[i] = domain_.wrap(fluid_.position[i]);
}

void Solver::removeEscapedParticles() {
  if (!domain_.removeOutside) return;
  const Index n = fluid_.ownedCount();
  // Flags only once a particle has left: most steps lose none and then allocate nothing.
  int anyOutside = 0;
#pragma omp parallel for schedule(static) reduction(| : anyOutside)
  for (Index i = 0; i < n; ++i) anyOutside |= !domain_.inside(fluid_.position[i], settings_.dimension);
  if (!anyOutside) return;
  std::vector<char> keep(static_cast<std::size_t>(n), 1);
  for (Index i = 0; i < n; ++i) keep[static_cast<std::size_t>(i)] = domain_.inside(fluid_.position[i], settings_.dimension);
  dropMirrorHalo();
  removed_ += fluid_.removeOwned(keep);
  positionsAtBuild_.clear();
  evaluated_ = false;  // the remaining particles lost neighbours
}

void Solver::checkStability() const {
  const Index n = fluid_.ownedCount();
  auto fail = [&](Index i, const std::string& cause) {
    const Vec3 x = fluid_.position[i];
    char where[160];
    std::snprintf(where, sizeof where, "unstable run at step %lld (t = %.6g s): fluid particle %lld at (%.6g, %.6g, %.6g) m: ",
                  steps_, time_, static_cast<long long>(fluid_.id[i]), x[0], x[1], x[2]);
    throw UnstableRunError(where + cause, steps_, fluid_.id[i]);
  };
  // A healthy step (nearly every one) is proved so in parallel; only a failing one is searched, in
  // particle order, for the particle and cause to name.
  int unhealthy = 0;
#pragma omp parallel for schedule(static) reduction(| : unhealthy)
  for (Index i = 0; i < n; ++i) {
    const Real c0 = materials_[fluid_.phase[i]].soundSpeed;
    const bool finite = fluid_.position[i].allFinite() && fluid_.velocity[i].allFinite() &&
                        fluid_.acceleration[i].allFinite() && std::isfinite(fluid_.density[i]) && fluid_.density[i] > 0 &&
                        std::isfinite(fluid_.pressure[i]);
    unhealthy |= !finite || fluid_.velocity[i].squaredNorm() > c0 * c0;
  }
  if (!unhealthy) return;
  Index fastest = -1;
  Real worstMach2 = 1;
  for (Index i = 0; i < n; ++i) {
    const auto finite = [](const Vec3& v) { return v.allFinite(); };
    if (!finite(fluid_.position[i])) fail(i, "non-finite position");
    if (!finite(fluid_.velocity[i])) fail(i, "non-finite velocity");
    if (!finite(fluid_.acceleration[i])) fail(i, "non-finite acceleration");
    if (!std::isfinite(fluid_.density[i]) || !(fluid_.density[i] > 0)) fail(i, "non-finite or non-positive density");
    if (!std::isfinite(fluid_.pressure[i])) fail(i, "non-finite pressure");
    const Real c0 = materials_[fluid_.phase[i]].soundSpeed;
    const Real mach2 = fluid_.velocity[i].squaredNorm() / (c0 * c0);
    if (mach2 > worstMach2) {
      worstMach2 = mach2;
      fastest = i;
    }
  }
  if (fastest >= 0) {
    const Material& m = materials_[fluid_.phase[fastest]];
    char cause[200];
    std::snprintf(cause, sizeof cause,
                  "kinetic-energy blow-up: speed %.4g m/s exceeds the sound speed %.4g m/s of phase '%s' (Mach %.3g); "
                  "reduce the time-step coefficients or raise the sound speed",
                  fluid_.velocity[fastest].norm(), m.soundSpeed, m.name.c_str(), std::sqrt(worstMach2));
    fail(fastest, cause);
  }
}

SolverCheckpoint Solver::checkpoint() const {
  SolverCheckpoint c;
  c.time = time_;
  c.steps = steps_;
  c.lastReorderStep = lastReorderStep_;
  c.removed = removed_;
  c.evaluated = evaluated_;
  c.wallReflections = wallReflections_;
  const auto n = static_cast<std::size_t>(fluid_.ownedCount());
  auto owned = [n](const auto& field) { return std::vector(field.begin(), field.begin() + static_cast<std::ptrdiff_t>(n)); };
  c.position = owned(fluid_.position);
  c.velocity = owned(fluid_.velocity);
  c.acceleration = owned(fluid_.acceleration);
  c.density = owned(fluid_.density);
  c.densityRate = owned(fluid_.densityRate);
  c.mass = owned(fluid_.mass);
  c.phase = owned(fluid_.phase);
  c.id = owned(fluid_.id);
  if (listsAreCurrent()) c.positionsAtBuild = positionsAtBuild_;
  for (const auto& w : walls_) c.walls.push_back(w.wall->saveState());
  return c;
}

void Solver::restore(const SolverCheckpoint& c) {
  const std::size_t n = c.position.size();
  for (const std::size_t size : {c.velocity.size(), c.acceleration.size(), c.density.size(), c.densityRate.size(),
                                 c.mass.size(), c.phase.size(), c.id.size()})
    if (size != n) throw std::invalid_argument("checkpoint: per-particle arrays differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (c.phase[i] < 0 || c.phase[i] >= materials_.size())
      throw std::invalid_argument("checkpoint: particle " + std::to_string(c.id[i]) + " has phase " +
                                  std::to_string(c.phase[i]) + ", the run has " + std::to_string(materials_.size()));
  // Walls first: a misfit there must leave the fluid untouched. A checkpoint without wall states (an
  // older file) fits only walls that keep none.
  if (!c.walls.empty() && c.walls.size() != walls_.size())
    throw std::invalid_argument("checkpoint: it holds the state of " + std::to_string(c.walls.size()) + " walls, the run has " +
                                std::to_string(walls_.size()));
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const WallState none;
    try {
      walls_[k].wall->restoreState(c.walls.empty() ? none : c.walls[k]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("checkpoint: wall " + std::to_string(k) + ": " + e.what());
    }
  }
  dropMirrorHalo();
  fluid_ = FluidParticles();
  for (std::size_t i = 0; i < n; ++i) {
    const Index k = fluid_.add(c.position[i], c.velocity[i], c.mass[i], c.phase[i], c.id[i]);
    fluid_.acceleration[k] = c.acceleration[i];
    fluid_.density[k] = c.density[i];
    fluid_.densityRate[k] = c.densityRate[i];
  }
  time_ = c.time;
  steps_ = c.steps;
  lastReorderStep_ = c.lastReorderStep;
  removed_ = c.removed;
  wallReflections_ = c.wallReflections;
  positionsAtBuild_.clear();
  if (!c.positionsAtBuild.empty()) {
    if (c.positionsAtBuild.size() != n) throw std::invalid_argument("checkpoint: list-build positions differ in length");
    // The lists (their pairs, row order and mirror images) as the run built them: from where the
    // particles were then. The current positions come back after, as the run had them.
    std::copy(c.positionsAtBuild.begin(), c.positionsAtBuild.end(), fluid_.position.begin());
    updateNeighbourhoods();
    std::copy(c.position.begin(), c.position.end(), fluid_.position.begin());
    refreshMirrorKinematics();
  }
  evaluated_ = c.evaluated;
}

// The density rides the same predictor–corrector as the velocity: ρ* = ρ⁰ + Δt/2 ρ̇(previous), then
// ρ¹ = ρ⁰ + Δt ρ̇½. Pressure is recomputed from it at the next evaluation.
void Solver::predictDensity(Real dt) {
  const Index n = fluid_.ownedCount();
  density0_.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    density0_[i] = fluid_.density[i];
    fluid_.density[i] = density0_[i] + 0.5 * dt * fluid_.densityRate[i];
  }
}

void Solver::correctDensity(Real dt) {
  const Index n = fluid_.ownedCount();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) fluid_.density[i] = density0_[i] + dt * fluid_.densityRate[i];
}

void Solver::shiftParticles() {
  wrapPositions();
  refreshMirrorKinematics();
  const FluidState s = makeState(time_);
  computeParticleConcentration(s, concentration_);
  refreshHalo(concentration_);
  computeParticleShifts(s, settings_.shifting, settings_.particleSpacing, concentration_, shift_);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < fluid_.ownedCount(); ++i) fluid_.position[i] += shift_[static_cast<std::size_t>(i)];
}

Real Solver::step(Real dt) {
  removeEscapedParticles();
  // Reorder only between steps (the integrator holds per-particle copies during a step), and only when
  // the lists are due for a rebuild anyway: a reorder invalidates them, and forcing a build every
  // reorderInterval steps cost a settled drop, whose lists last hundreds of steps, one PF-SPH list build
  // (about three steps' work) per 25 steps.
  const bool reorderDue =
      settings_.reorderInterval > 0 && (lastReorderStep_ < 0 || steps_ - lastReorderStep_ >= settings_.reorderInterval);
  if (reorderDue && fluidMovedBeyondSkin()) {
    dropMirrorHalo();  // mirror images are rebuilt with the lists
    reorder();
    lastReorderStep_ = steps_;
    positionsAtBuild_.clear();  // indices changed: the lists must be rebuilt
  }
  if (!evaluated_) evaluate();
  if (!(dt > 0)) dt = chooseTimeStep().dt;
  // Fresh spans for each half: an evaluation may rebuild the mirror halo and move the arrays.
  auto owned = [this](auto& field) { return std::span(field.data(), static_cast<std::size_t>(fluid_.ownedCount())); };
  const Real t = time_;
  for (auto& w : walls_) w.wall->advanceToHalfStep(t, dt);
  integrator_.predict(owned(fluid_.position), owned(fluid_.velocity), owned(std::as_const(fluid_.acceleration)), dt);
  const bool continuity = settings_.densityUpdate == DensityUpdate::Continuity;
  if (continuity) predictDensity(dt);
  evaluateAt(t + 0.5 * dt);
  integrator_.correct(owned(fluid_.position), owned(fluid_.velocity), owned(std::as_const(fluid_.acceleration)), dt);
  if (continuity) correctDensity(dt);
  if (settings_.shifting.enabled) shiftParticles();
  keepOutOfWalls(dt);
  wrapPositions();
  keepOnFluidSide();
  for (auto& w : walls_) w.wall->completeStep(t, dt, w.force);
  time_ = t + dt;
  ++steps_;
  checkStability();
  return dt;
}

}  // namespace sph
