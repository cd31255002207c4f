#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sph {

Solver::Solver(const SolverSettings& settings, MaterialTable materials, Domain domain)
    : settings_(settings), materials_(std::move(materials)), domain_(domain),
      kernel_(settings.kernel, settings.dimension, settings.smoothingLengthRatio * settings.particleSpacing) {
  if (!(settings.particleSpacing > 0)) throw std::invalid_argument("particle spacing must be positive");
  if (materials_.size() == 0) throw std::invalid_argument("the solver needs at least one fluid phase");
  const Real latticeSum = latticeKernelSum(kernel_, settings.particleSpacing);
  operatorScales_ = latticeOperatorScales(kernel_, settings.particleSpacing,
                                          settings.viscosityEtaRatio * kernel_.smoothingLength());
  for (int ph = 0; ph < materials_.size(); ++ph) restDensity_.push_back(materials_[ph].referenceDensity * latticeSum);
}

void Solver::addWall(WallCoupling& wall) {
  WallNeighbourhood w;
  w.wall = &wall;
  walls_.push_back(std::move(w));
  evaluated_ = false;
}

bool Solver::fluidMovedBeyondSkin() const {
  if (positionsAtBuild_.size() != fluid_.position.size()) return true;
  const Real limit = 0.5 * neighbourSkin();
  const Real limit2 = limit * limit;
  const Index n = fluid_.size();
  int beyond = 0;
#pragma omp parallel for reduction(| : beyond)
  for (Index i = 0; i < n; ++i)
    beyond |= domain_.displacement(fluid_.position[i], positionsAtBuild_[i]).squaredNorm() > limit2;
  return beyond != 0;
}

void Solver::updateNeighbourhoods() {
  // Verlet lists: pairs within support + skin, rebuilt only when some particle has moved more than
  // half the skin (or a wall moved); the loops then skip pairs beyond the support, where W = 0.
  const Real radius = kernel_.supportRadius() + neighbourSkin();
  const int dim = settings_.dimension;
  bool rebuild = fluidMovedBeyondSkin();
  for (auto& w : walls_) {
    const auto view = w.wall->wallParticles();
    const bool moved = w.wall->consumeMovedFlag() || w.view.position.data() != view.position.data() ||
                       w.view.size() != view.size();
    w.view = view;
    if (moved) {
      w.grid.build(w.view.position, radius, domain_, dim);
      rebuild = true;
    }
  }
  if (!rebuild) return;
  std::span<const Vec3> x = fluid_.position;
  fluidGrid_.build(x, radius, domain_, dim);
  fluidNeighbours_.build(fluidGrid_, x, x, /*excludeSelf=*/true);
  for (auto& w : walls_) {
    w.fluidToWall.build(w.grid, w.view.position, x, /*excludeSelf=*/false);
    w.wallToFluid.build(fluidGrid_, x, w.view.position, /*excludeSelf=*/false);
  }
  positionsAtBuild_.assign(fluid_.position.begin(), fluid_.position.end());
  ++neighbourBuilds_;
}

FluidState Solver::makeState(Real t) {
  const Real eta = settings_.viscosityEtaRatio * kernel_.smoothingLength();
  return FluidState{kernel_, domain_, materials_,    restDensity_,    fluid_,           fluidNeighbours_,
                    walls_,  gravityAt(t), eta * eta, operatorScales_.pressure, operatorScales_.viscous};
}

Vec3 Solver::gravityAt(Real t) const {
  const Real ramp = settings_.damping.gravityRamp;
  if (!(ramp > 0) || t >= ramp) return settings_.gravity;
  return settings_.gravity * (0.5 * (1 - std::cos(std::numbers::pi * t / ramp)));
}

FluidState Solver::prepareFields(Real t) {
  for (auto& x : fluid_.position) x = domain_.wrap(x);
  updateNeighbourhoods();
  FluidState s = makeState(t);
  sumDensity(s);
  computePressure(s);
  extrapolateFreeSurfacePressure(s, completeness_, scratch_);
  extrapolateWallValues(s);
  return s;
}

void Solver::updateOutputFields() { prepareFields(time_); }

void Solver::evaluateAt(Real t) {
  FluidState s = prepareFields(t);
  computeAccelerations(s);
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
  Real maxSpeed2 = 0, maxAccel2 = 0;
  const Index n = fluid_.ownedCount();
#pragma omp parallel for reduction(max : maxSpeed2, maxAccel2)
  for (Index i = 0; i < n; ++i) {
    maxSpeed2 = std::max(maxSpeed2, fluid_.velocity[i].squaredNorm());
    maxAccel2 = std::max(maxAccel2, fluid_.acceleration[i].squaredNorm());
  }
  TimeStepInputs in{kernel_.smoothingLength(), materials_.maxSoundSpeed(),          std::sqrt(maxSpeed2),
                    materials_.maxKinematicViscosity(), std::sqrt(maxAccel2), settings_.maxTimeStep};
  return sph::chooseTimeStep(in, settings_.timeStep);
}

void Solver::reorder() {
  // Particles that are close in space become close in memory: the neighbour loops then stream
  // through cache instead of jumping across the arrays.
  fluidGrid_.build(fluid_.position, kernel_.supportRadius(), domain_, settings_.dimension);
  const auto order = fluidGrid_.pointsInCellOrder();  // the lists are rebuilt right after this
  std::vector<Index> owned;
  owned.reserve(static_cast<std::size_t>(fluid_.ownedCount()));
  for (const Index i : order)
    if (i < fluid_.ownedCount()) owned.push_back(i);
  fluid_.permute(owned);
}

Real Solver::step(Real dt) {
  // Reorder only between steps: the integrator holds per-particle copies during a step.
  if (settings_.reorderInterval > 0 && fluid_.size() == fluid_.ownedCount() &&
      (lastReorderStep_ < 0 || steps_ - lastReorderStep_ >= settings_.reorderInterval)) {
    reorder();
    lastReorderStep_ = steps_;
    positionsAtBuild_.clear();  // indices changed: the lists must be rebuilt
  }
  if (!evaluated_) evaluate();
  if (!(dt > 0)) dt = chooseTimeStep().dt;
  const Index n = fluid_.ownedCount();
  std::span<Vec3> x(fluid_.position.data(), static_cast<std::size_t>(n));
  std::span<Vec3> u(fluid_.velocity.data(), static_cast<std::size_t>(n));
  std::span<const Vec3> a(fluid_.acceleration.data(), static_cast<std::size_t>(n));
  const Real t = time_;
  for (auto& w : walls_) w.wall->advanceToHalfStep(t, dt);
  integrator_.step(x, u, a, t, dt, [&](Real tHalf) { evaluateAt(tHalf); });
  for (auto& p : fluid_.position) p = domain_.wrap(p);
  for (auto& w : walls_) w.wall->completeStep(t, dt, w.force);
  time_ = t + dt;
  ++steps_;
  return dt;
}

}  // namespace sph
