#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

Solver::Solver(const SolverSettings& settings, MaterialTable materials, Domain domain)
    : settings_(settings), materials_(std::move(materials)), domain_(domain),
      kernel_(settings.kernel, settings.dimension, settings.smoothingLengthRatio * settings.particleSpacing) {
  if (!(settings.particleSpacing > 0)) throw std::invalid_argument("particle spacing must be positive");
  if (materials_.size() == 0) throw std::invalid_argument("the solver needs at least one fluid phase");
  const Real latticeSum = latticeKernelSum(kernel_, settings.particleSpacing);
  for (int ph = 0; ph < materials_.size(); ++ph) restDensity_.push_back(materials_[ph].referenceDensity * latticeSum);
}

void Solver::addWall(WallCoupling& wall) {
  WallNeighbourhood w;
  w.wall = &wall;
  walls_.push_back(std::move(w));
  evaluated_ = false;
}

void Solver::updateNeighbourhoods() {
  const Real radius = kernel_.supportRadius();
  const int dim = settings_.dimension;
  std::span<const Vec3> x = fluid_.position;
  fluidGrid_.build(x, radius, domain_, dim);
  fluidNeighbours_.build(fluidGrid_, x, x, /*excludeSelf=*/true);
  for (auto& w : walls_) {
    const bool moved = w.wall->consumeMovedFlag();
    if (moved || w.view.position.data() == nullptr || w.view.size() != w.wall->wallParticles().size()) {
      w.view = w.wall->wallParticles();
      w.grid.build(w.view.position, radius, domain_, dim);
    } else {
      w.view = w.wall->wallParticles();
    }
    w.fluidToWall.build(w.grid, w.view.position, x, /*excludeSelf=*/false);
    w.wallToFluid.build(fluidGrid_, x, w.view.position, /*excludeSelf=*/false);
  }
}

FluidState Solver::makeState() {
  const Real eta = settings_.viscosityEtaRatio * kernel_.smoothingLength();
  return FluidState{kernel_, domain_, materials_, restDensity_, fluid_, fluidNeighbours_, walls_, settings_.gravity,
                    eta * eta};
}

void Solver::updateOutputFields() {
  for (auto& x : fluid_.position) x = domain_.wrap(x);
  updateNeighbourhoods();
  FluidState s = makeState();
  sumDensity(s);
  computePressure(s);
  extrapolateWallValues(s);
}

void Solver::evaluateAt(Real t) {
  for (auto& x : fluid_.position) x = domain_.wrap(x);
  updateNeighbourhoods();
  FluidState s = makeState();
  sumDensity(s);
  computePressure(s);
  extrapolateWallValues(s);
  computeAccelerations(s);
  if (t < settings_.damping.until) {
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
  const auto order = fluidGrid_.pointsInCellOrder();
  std::vector<Index> owned;
  owned.reserve(static_cast<std::size_t>(fluid_.ownedCount()));
  for (const Index i : order)
    if (i < fluid_.ownedCount()) owned.push_back(i);
  fluid_.permute(owned);
}

Real Solver::step(Real dt) {
  if (settings_.reorderInterval > 0 && steps_ % settings_.reorderInterval == 0 && fluid_.size() == fluid_.ownedCount()) {
    reorder();  // the accelerations move with their particles: no re-evaluation needed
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
