// Deformable walls: a soft square plate, clamped along its edges, is the floor of a water
// column. Settled, its centre deflects as Kirchhoff plate theory says under the column's weight and
// its own, w = 0.00126 q a⁴ / D (clamped square plate, ν = 0.3; Timoshenko & Woinowsky-Krieger 1959,
// table 35), within the required 15 %. And the solid sub-cycled inside the fluid step moves as it does
// when the fluid steps at the solid's own step, within 1 %. Label validation: about 4 + 3 min.
//
// Set-up: water 60 × 60 × 60 mm (dx = 5 mm) on a plate 60 × 60 × 3 mm (a/t = 20) of E = 6 MPa,
// ρ = 1000 kg/m³: w ≈ 0.6 mm = t/5, small enough for linear plate theory. Rigid side walls. The
// plate: 8 × 8 × 1 cubes of quadratic tetrahedra; the fluid's three wall layers under it lie in its
// elements or below them (extended from the nearest). The fluid settles as in the hydrostatic
// tank (gravity ramp 0.3 s, velocity damping to 0.6 s); the plate is damped at 2 ω1 of its dry
// first mode, which its wet modes see as overdamping.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "sph/diagnostics.hpp"
#include "sph/lattice.hpp"
#include "sph/solver.hpp"
#include "wall/deformable_body_system.hpp"
#include "wall/primitives.hpp"

using namespace sph;

namespace {

constexpr Real kDx = 5e-3, kSide = 0.06, kDepth = 0.06, kThickness = 3e-3, kG = 9.81;

wall::ElasticMaterial plateMaterial() {
  wall::ElasticMaterial m;
  m.density = 1000;
  m.youngModulus = 6e6;
  m.poissonRatio = 0.3;
  return m;
}
Real flexuralRigidity(const wall::ElasticMaterial& m) {
  return m.youngModulus * std::pow(kThickness, 3) / (12 * (1 - m.poissonRatio * m.poissonRatio));
}

struct WaterOnPlate {
  //! solidStepsPerFluidStep > 0 caps the fluid's step at that many solid steps (1: lock-step).
  WaterOnPlate(bool settle, bool dampPlate, int solidStepsPerFluidStep = 0) : sides("sides"), floor("plate") {
    wall::ElasticMaterial m = plateMaterial();
    // Dry first mode of a clamped square plate: ω1 = 35.99 / a² √(D / (ρ t)).
    const Real omega1 = 35.99 / (kSide * kSide) * std::sqrt(flexuralRigidity(m) / (m.density * kThickness));
    m.massDamping = dampPlate ? 2 * omega1 : 0;
    wall::ElasticBody plate(wall::quadraticTetMesh(wall::boxTetMesh(Vec3(0, 0, -kThickness), Vec3(kSide, kSide, 0), {8, 8, 1})), m);
    plate.clamp([](const Vec3& X) {
      return X.x() < 1e-9 || X.y() < 1e-9 || X.x() > kSide - 1e-9 || X.y() > kSide - 1e-9;
    });
    SolverSettings settings;
    settings.particleSpacing = kDx;
    settings.gravity = Vec3(0, 0, -kG);
    settings.densityUpdate = DensityUpdate::Continuity;
    if (settle) settings.damping = {0.3, 0.6, 0.05};
    if (solidStepsPerFluidStep > 0) settings.maxTimeStep = solidStepsPerFluidStep * plate.stableTimeStep();
    Material water;
    water.soundSpeed = 10 * std::sqrt(2 * kG * kDepth);
    water.artificialViscosity = 0.05;
    solver = std::make_unique<Solver>(settings, MaterialTable({water}), Domain{});
    GlobalId id = 0;
    const Real mass = latticeParticleMass(water.referenceDensity, kDx, 3);
    for (const auto& p : latticePoints(Vec3::Zero(), Vec3(kSide, kSide, kDepth), kDx, 3)) solver->fluid().add(p, Vec3::Zero(), mass, 0, id++);
    const int layers = static_cast<int>(std::ceil(solver->kernel().supportRadius() / kDx));
    const Real below = -layers * kDx, out = layers * kDx;
    // Rigid side walls, down past the plate's wall layers; the plate's particles fill the floor.
    wall::addSlab(sides, Vec3(-out, -out, below), Vec3(0, kSide + out, kDepth + out), Vec3::UnitX(), kDx, 3, 0);
    wall::addSlab(sides, Vec3(kSide, -out, below), Vec3(kSide + out, kSide + out, kDepth + out), -Vec3::UnitX(), kDx, 3, 0);
    wall::addSlab(sides, Vec3(0, -out, below), Vec3(kSide, 0, kDepth + out), Vec3::UnitY(), kDx, 3, 0);
    wall::addSlab(sides, Vec3(0, kSide, below), Vec3(kSide, kSide + out, kDepth + out), -Vec3::UnitY(), kDx, 3, 0);
    wall::addSlab(floor, Vec3(0, 0, below), Vec3(kSide, kSide, 0), Vec3::UnitZ(), kDx, 3, 1);
    solids = std::make_unique<wall::DeformableBodySystem>(settings.gravity);
    solver->addWall(sides);
    solver->addWall(floor);
    solids->addBody(std::move(plate), floor);
    solver->addWall(*solids);
    for (std::size_t i = 0; i < solids->body(0).nodeCount(); ++i) {
      const Vec3& X = solids->body(0).mesh().nodes[i];
      if (std::abs(X.x() - 0.5 * kSide) < 1e-9 && std::abs(X.y() - 0.5 * kSide) < 1e-9 && std::abs(X.z()) < 1e-9) centre = i;
    }
  }
  Real centreDeflection() const { return -solids->body(0).displacement(centre).z(); }
  wall::ParticleWall sides, floor;
  std::unique_ptr<wall::DeformableBodySystem> solids;
  std::unique_ptr<Solver> solver;
  std::size_t centre = 0;
};

}  // namespace

TEST(SoftPlate, WaterColumnBendsItAsPlateTheorySays) {
  WaterOnPlate run(/*settle=*/true, /*dampPlate=*/true);
  while (run.solver->time() < 0.8) run.solver->step();
  Real sum = 0;
  int samples = 0;
  while (run.solver->time() < 1.0) {
    run.solver->step();
    sum += run.centreDeflection();
    ++samples;
  }
  const Real w = sum / samples;
  const wall::ElasticMaterial m = plateMaterial();
  // q: the water's weight over the plate's area, and the plate's own.
  const Real q = totalMass(run.solver->fluid()) * kG / (kSide * kSide) + m.density * kG * kThickness;
  const Real theory = 0.00126 * q * std::pow(kSide, 4) / flexuralRigidity(m);
  const Real carried = run.floor.totalFluidForce().z() / (totalMass(run.solver->fluid()) * kG);
  std::cout << "soft plate under a water column: centre deflection " << w * 1e3 << " mm, plate theory " << theory * 1e3
            << " mm (ratio " << w / theory << "); the plate carries " << -carried << " of the water's weight; "
            << run.solids->lastSubsteps() << " solid sub-steps per fluid step, " << run.solver->stepCount() << " steps\n";
  EXPECT_NEAR(w / theory, 1.0, 0.15);
}

namespace {

// The plate's centre deflection at 10, 20 and 30 ms after the water is let go, with the fluid's step
// capped at `cap` solid steps (0: the fluid's own step), against lock-step (cap 1): their ratios.
std::vector<Real> againstLockStep(bool damp, int cap) {
  WaterOnPlate subCycled(false, damp, cap), lockStep(false, damp, 1);
  std::vector<Real> a, b;
  for (const Real t : {0.01, 0.02, 0.03}) {
    for (WaterOnPlate* run : {&subCycled, &lockStep})
      while (run->solver->time() < t - 1e-12) run->solver->step(std::min(run->solver->chooseTimeStep().dt, t - run->solver->time()));
    a.push_back(subCycled.centreDeflection());
    b.push_back(lockStep.centreDeflection());
  }
  std::cout << (damp ? "damped" : "undamped") << " plate, sub-cycled (" << subCycled.solids->lastSubsteps() << " solid steps per fluid step, "
            << subCycled.solver->stepCount() << " fluid steps) against lock-step (" << lockStep.solver->stepCount()
            << " steps): centre deflection";
  std::vector<Real> ratio;
  for (std::size_t k = 0; k < a.size(); ++k) {
    std::cout << " " << a[k] * 1e3 << "/" << b[k] * 1e3 << " mm";
    ratio.push_back(a[k] / b[k]);
  }
  std::cout << " at 10, 20, 30 ms\n";
  return ratio;
}

}  // namespace

TEST(SoftPlate, SubCyclingTheSolidDoesNotChangeTheAnswer) {
  // Water let go on the plate for 30 ms while it sags and swings. (1) Undamped, the fluid stepping at
  // 4 solid steps (3-4 sub-steps each) against 1: sub-cycling alone. (2) Damped at 2 ω1 as above, the
  // fluid at its own step (18 solid steps). Undamped at the fluid's own step the two drift apart in
  // phase (0.3 %, 1.5 %, 5 % at 10, 20, 30 ms, as measured when this test was written): the fluid's
  // step, 18 times the lock-step's, then sets the phase, not the sub-cycling.
  for (const Real r : againstLockStep(/*damp=*/false, 4)) EXPECT_NEAR(r, 1.0, 0.01) << "undamped, 4 solid steps per fluid step";
  for (const Real r : againstLockStep(/*damp=*/true, 0)) EXPECT_NEAR(r, 1.0, 0.01) << "damped, the fluid's own step";
}
