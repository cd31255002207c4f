// The wall model's contact angle, taken apart (wall_film.hpp, docs/ARCHITECTURE.md, "The
// wall's Young balance"). A static drop's lateral balance across a cut through its axis reads
//   cos θ = cos θ_flat + f_line / σ,
// cos θ_flat = −τ_wall / σ_top from a flat film on the same wall (its fluid–fluid tension below and
// above mid-height) and f_line the wall's outward force on the drop per unit length of contact line,
// which a laterally uniform wall exerts only where the liquid ends. The identity is mechanics, not
// a model: it checks that the film and the line force are the whole of what sets the angle, so that
// each can be measured and improved on its own. 2D half drops at R0/dx = 16 and H_pf = 8 dx, the
// full-resolution set-up (H_pf = R0/2), about 30 s each on one core. One σ serves both terms: the
// film's σ_top (f_line is measured against the input σ and rescaled).
//
// The film's own parts are checked against the continuum where it is exact (seed eqs. 10–11):
// the first moment of the wall's pairwise pull is the work of adhesion σ(1 + cos θ0), and so is the
// fluid–wall pair energy per area; σ_top against the input σ (the continuum λ, 1.004 measured).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "sessile_drop.hpp"
#include "wall_film.hpp"

namespace {

constexpr double kDegree = std::numbers::pi / 180;

wall_film::FilmResult film(double targetDeg) {
  wall_film::FilmOptions o;
  o.dimension = 2;
  o.targetDeg = targetDeg;
  o.cutoffOverDx = 8;
  return wall_film::runWallFilm(o);
}

sessile::SessileResult drop(double targetDeg) {
  sessile::SessileOptions o;
  o.dimension = 2;
  o.cutoffOverDx = 8;
  return sessile::runSessileDrop(targetDeg, 16, 0.06, o);
}

void checkBalance(double targetDeg) {
  const auto f = film(targetDeg);
  const auto d = drop(targetDeg);
  const double adhesion = 1 + std::cos(targetDeg * kDegree);
  const double balance = f.flatCosine + (d.linePressureForce + d.linePairwiseForce) / f.topTension;
  const double measured = std::cos(d.equimolarAngleDeg * kDegree);
  std::cout << targetDeg << " deg: film cos " << f.flatCosine << " (" << std::acos(f.flatCosine) / kDegree << " deg), sigma_top "
            << f.topTension << ", pull moment " << f.pairwiseMoment << " and adhesion energy " << f.adhesionEnergy << " against "
            << -adhesion << " / " << adhesion << ", push moment " << f.pressureMoment << "; drop: equimolar " << d.equimolarAngleDeg
            << " deg (cos " << measured << "), line force " << d.linePressureForce << " (pressure) + " << d.linePairwiseForce
            << " (pairwise); film + line: cos " << balance << " (" << std::acos(balance) / kDegree << " deg)\n";
  EXPECT_NEAR(f.pairwiseMoment, -adhesion, 0.02 * adhesion);
  EXPECT_NEAR(f.adhesionEnergy, adhesion, 0.02 * adhesion);
  EXPECT_NEAR(f.topTension, 1, 0.03);
  EXPECT_LT(f.cosineSpread, 0.03);
  EXPECT_EQ(f.guardBounces, 0);
  // A laterally uniform wall's pairwise pull has no outward mean, at the line or anywhere.
  EXPECT_LT(std::abs(d.linePairwiseForce), 0.01);
  // The identity is a static one: the drop at rest (0.012–0.014 measured; its dynamic pressure is
  // then 1e-4 of the capillary one), nothing put back by the guard.
  EXPECT_LT(d.maxSpeedLate, 0.05);
  EXPECT_EQ(d.guardBounces, 0);
  // The balance to 0.03 in cos θ (1.7° at 90°, a third of the 5°: the scale at which a wall
  // model's error must be assigned to one of the two terms). The identity holds for a drop at rest whose two
  // line regions (each about H_pf wide) are apart: at 60° and 90° the base radius is 3.9 and 2.8 H_pf.
  // At 120° (1.9 H_pf) it reads 0.033 off, at 150° (1.0 H_pf) 0.086.
  EXPECT_NEAR(measured, balance, 0.03);
}

TEST(ContactLineBalance, TwoDimensionalDropAt60DegreesIsTheFilmsAnglePlusTheLineForce) { checkBalance(60); }

TEST(ContactLineBalance, TwoDimensionalDropAt90DegreesIsTheFilmsAnglePlusTheLineForce) { checkBalance(90); }

}  // namespace
