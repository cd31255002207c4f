// Whether the pairwise-force liquid is a liquid: a periodic bulk at the drop interior's state under the
// Kolmogorov force (shear_creep.hpp) must take the Newtonian velocity u0 = f0/(ν k²) at every stress,
// down to a hundredth of the capillary stress σ/R of a drop of R = 16 dx. A packing with a yield
// stress stays at rest below it. Each run is 2 s.
#include <gtest/gtest.h>

#include "shear_creep.hpp"

namespace {

using shear_creep::CreepOptions;

// Plain SPH (no pair forces, no bulk pressure) reads 0.97 of u0 here: the operator-split forcing
// and the viscous operator on a 32-particle wavelength. 10 % leaves three times that margin.
constexpr double kTolerance = 0.10;

void expectNewtonian(CreepOptions o) {
  for (const double stress : {0.1, 0.03, 0.01}) {
    o.stress = stress;
    const auto r = shear_creep::runShearCreep(o);
    EXPECT_NEAR(r.response, 1.0, kTolerance) << "τ0 = " << stress << " σ/R: u0 " << r.response << " × Newtonian";
  }
}

}  // namespace

TEST(ShearCreep, PlainSphFlowsAtEveryStress) {
  CreepOptions o;
  o.pairForces = false;
  o.bulkPressure = 0;
  expectNewtonian(o);
}

// A pure attraction shaped like the kernel's gradient over the kernel's own support, at the bulk
// pressure it is balanced by: its bulk forces mirror the pressure's lattice forces and cancel them.
// The mechanism, not a model: over a cutoff of 3.1–4 dx the same attraction is again a solid, and
// at 2.8 dx a free 2D drop started as an ellipse creeps without oscillating and stalls at aspect
// 1.07 (sessile_scan ellipse … attractive), the signature of a surface tension mostly cancelled too.
TEST(ShearCreep, AttractionOverTheKernelSupportFlowsAtEveryStress) {
  CreepOptions o;
  o.profile = sph::PairForceProfile::Attractive;
  o.cutoffOverDx = 2.8;  // the kernel's support 2h
  expectNewtonian(o);
}

// The seed's cosine at the scene default H_pf = 4 dx: the pair forces' arrangement energy holds the
// bulk at rest up to about 0.2 σ/R (docs/validation.md, "Known misses").
TEST(ShearCreep, CosineAtFourSpacingsFlowsAtEveryStress) {
  CreepOptions o;
  expectNewtonian(o);
}
