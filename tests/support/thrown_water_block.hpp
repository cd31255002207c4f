#pragma once
// A block of water 4 × 4 × 2.75 mm thrown down and sideways at 1 m/s, no gravity, above z = 0: the
// set-up of the momentum and restart tests (what the fluid loses against what a wall or a body takes).
#include <memory>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"

namespace pfsph_test {

inline std::unique_ptr<sph::Solver> thrownWaterBlock(sph::Real dx) {
  using namespace sph;
  SolverSettings settings;
  settings.particleSpacing = dx;
  settings.gravity = Vec3::Zero();
  Material water;
  water.soundSpeed = 20;
  water.dynamicViscosity = 1e-3;
  auto solver = std::make_unique<Solver>(settings, MaterialTable({water}), Domain{});
  const Real mass = latticeParticleMass(water.referenceDensity, dx, 3);
  GlobalId id = 0;
  for (const auto& p : latticePoints(Vec3(-2e-3, -2e-3, 0.5 * dx), Vec3(2e-3, 2e-3, 3e-3), dx, 3))
    solver->fluid().add(p, Vec3(0.3, 0.1, -1.0), mass, 0, id++);
  return solver;
}

}  // namespace pfsph_test
