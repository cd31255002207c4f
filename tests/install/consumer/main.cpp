// An outside program using the installed pfsph: one evaluation of a small periodic block.
#include <cmath>
#include <cstdio>

#include "sph/lattice.hpp"
#include "sph/solver.hpp"

int main() {
  sph::SolverSettings settings;
  settings.particleSpacing = 0.01;
  settings.gravity = sph::Vec3::Zero();
  sph::Material water;
  water.bordersVacuum = false;
  sph::Domain domain;
  domain.upper = sph::Vec3(0.1, 0.1, 0.1);
  domain.periodic = {true, true, true};
  sph::Solver solver(settings, sph::MaterialTable({water}), domain);
  sph::GlobalId id = 0;
  for (const auto& p : sph::latticePoints(domain.lower, domain.upper, 0.01, 3))
    solver.fluid().add(p, sph::Vec3::Zero(), sph::latticeParticleMass(1000, 0.01, 3), 0, id++);
  solver.evaluate();
  const double expected = solver.restDensity()[0];
  std::printf("particles %d, density %.6f (expected %.6f)\n", solver.fluid().size(), solver.fluid().density[0], expected);
  return std::abs(solver.fluid().density[0] - expected) < 1e-9 * expected ? 0 : 1;
}
