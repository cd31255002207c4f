// The pair law of PF-SPH (sph/pair_force_law.hpp): each profile's shape, its potential and its λ
// against their definitions, by quadrature and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sph/pair_force_law.hpp"

using namespace sph;

namespace {

// Composite Simpson rule of f on [0, H] with n (even) intervals.
template <class F>
double simpson(F f, double H, int n) {
  const double step = H / n;
  double sum = f(0) + f(H);
  for (int i = 1; i < n; ++i) sum += f(i * step) * (i % 2 ? 4 : 2);
  return sum * step / 3;
}

const PairForceProfile kProfiles[] = {PairForceProfile::Cosine, PairForceProfile::Quartic, PairForceProfile::Attractive};

}  // namespace

TEST(PairForceLaw, CosineMatchesTheLibraryCosine) {
  // The cosine is evaluated without libm: on a fine sweep of [0, H] it must agree with std::cos to a
  // few units in the last place of 1.
  for (const double H : {1.0, 3.0, 4e-4}) {
    const PairForceLaw law(PairForceProfile::Cosine, H);
    double worst = 0;
    for (int k = 0; k <= 200000; ++k) {
      const double r = H * k / 200000.0;
      worst = std::max(worst, std::abs(law.shape(r) - std::cos(1.5 * std::numbers::pi * r / H)));
    }
    EXPECT_LT(worst, 1e-15) << H;
  }
}

TEST(PairForceLaw, CosineRepelsInsideAThirdOfTheCutoffAndAttractsBeyond) {
  const double H = 3.0;
  const PairForceLaw law(PairForceProfile::Cosine, H);
  EXPECT_GT(law.shape(0.9), 0);
  EXPECT_NEAR(law.shape(1.0), 0, 1e-15);
  EXPECT_LT(law.shape(2.0), 0);
  EXPECT_NEAR(law.shape(H), 0, 1e-15);
  EXPECT_EQ(law.forceOverDistance(1.0, 3.01), 0.0);  // beyond the cutoff
}

TEST(PairForceLaw, QuarticHasItsZerosAndAFlatEndAtTheCutoff) {
  const double H = 2.5;
  for (const double q0 : {0.25, 1.0 / 3, 0.5}) {
    const PairForceLaw law(PairForceProfile::Quartic, H, q0);
    const double c = -(1 + 2 * q0) / (q0 * q0);
    for (int k = 0; k <= 1000; ++k) {
      const double q = k / 1000.0;
      EXPECT_NEAR(law.shape(q * H), (1 - q) * (1 - q) * (1 + 2 * q + c * q * q), 1e-14) << q;
    }
    const double d = 1e-6 * H;
    EXPECT_NEAR(law.shape(0.0), 1, 1e-15);
    EXPECT_NEAR(law.shape(q0 * H), 0, 1e-14) << q0;
    EXPECT_NEAR(law.shape(H), 0, 1e-14);
    EXPECT_NEAR((law.shape(H) - law.shape(H - d)) / d, 0, 1e-5) << "slope at the cutoff, q0 = " << q0;
    EXPECT_NEAR((law.shape(d) - law.shape(0.0)) / d, 0, 1e-4) << "slope at contact, q0 = " << q0;
    EXPECT_GT(law.shape(0.5 * q0 * H), 0);
    EXPECT_LT(law.shape(0.5 * (1 + q0) * H), 0);
  }
  // The published example with its zero at H/2: 1 − 11q² + 18q³ − 8q⁴.
  const PairForceLaw half(PairForceProfile::Quartic, 1.0, 0.5);
  for (const double q : {0.1, 0.3, 0.7, 0.9})
    EXPECT_NEAR(half.shape(q), 1 - 11 * q * q + 18 * q * q * q - 8 * q * q * q * q, 1e-14) << q;  // terms up to 18: round-off
}

TEST(PairForceLaw, AttractiveIsTheWendlandGradientWithoutACore) {
  const double H = 2.8;
  const PairForceLaw law(PairForceProfile::Attractive, H);
  for (int k = 0; k <= 1000; ++k) {
    const double q = k / 1000.0;
    EXPECT_NEAR(law.shape(q * H), -q * (1 - q) * (1 - q) * (1 - q), 1e-15) << q;
    if (k > 0 && k < 1000) {
      EXPECT_LT(law.shape(q * H), 0) << "attraction everywhere inside, q = " << q;
    }
  }
  // The Wendland C2 kernel (1 − q)⁴ (1 + 4q) has the derivative −20 q (1 − q)³.
  const double d = 1e-6;
  for (const double q : {0.1, 0.25, 0.5, 0.8}) {
    const auto wendland = [](double x) { return std::pow(1 - x, 4) * (1 + 4 * x); };
    EXPECT_NEAR((wendland(q + d) - wendland(q - d)) / (2 * d), 20 * law.shape(q * H), 1e-8) << q;
  }
  // Its λ in closed form: 3D (π/8) B(6, 4) H⁵ = π H⁵ / 4032, 2D B(5, 4) H⁴ / 3 = H⁴ / 840.
  EXPECT_NEAR(PairForceLaw(PairForceProfile::Attractive, 1.0).lambda(3), std::numbers::pi / 4032, 1e-15);
  EXPECT_NEAR(PairForceLaw(PairForceProfile::Attractive, 1.0).lambda(2), 1.0 / 840, 1e-15);
}

TEST(PairForceLaw, VirialIsTheCohesionPressureOverStrengthAndDensitySquared) {
  // p = (1/2d) ∫ r f(r) dV per unit s n², by quadrature, for every profile.
  for (const auto profile : kProfiles) {
    const double H = 0.7;
    const PairForceLaw law(profile, H);
    const double v3 = 2 * std::numbers::pi / 3 * simpson([&](double r) { return r * r * r * law.shape(r); }, H, 20000);
    const double v2 = std::numbers::pi / 2 * simpson([&](double r) { return r * r * law.shape(r); }, H, 20000);
    EXPECT_NEAR(law.virial(3) / v3, 1.0, 1e-10);
    EXPECT_NEAR(law.virial(2) / v2, 1.0, 1e-10);
  }
  // The cosine's bulk pressure, 7.056 σ/H in 3D: virial/λ with σ = λ s n² (seed eq. 10).
  const PairForceLaw cosine(PairForceProfile::Cosine, 1.0);
  EXPECT_NEAR(cosine.virial(3) / cosine.lambda(3), -7.0561, 1e-4);
  // The attraction's, 3D: (2π/3) B(5, 4) / (π/4032) = 9.6 σ/H; 2D: (π/2) B(4, 4) · 840 = 3π σ/H.
  const PairForceLaw attraction(PairForceProfile::Attractive, 1.0);
  EXPECT_NEAR(attraction.virial(3) / attraction.lambda(3), -9.6, 1e-12);
  EXPECT_NEAR(attraction.virial(2) / attraction.lambda(2), -3 * std::numbers::pi, 1e-12);
}

TEST(PairForceLaw, ForceOverDistanceIsZeroOutsideTheOpenSupport) {
  for (const auto profile : kProfiles) {
    const double H = 4e-4, s = 3e-7;
    const PairForceLaw law(profile, H);
    EXPECT_EQ(law.forceOverDistance(s, 0.0), 0.0);
    EXPECT_EQ(law.forceOverDistance(s, H), 0.0);
    EXPECT_EQ(law.forceOverDistance(s, 1.01 * H), 0.0);
    for (const double q : {0.05, 0.3, 0.6, 0.95}) EXPECT_DOUBLE_EQ(law.forceOverDistance(s, q * H), s * law.shape(q * H) / (q * H));
  }
}

TEST(PairForceLaw, PotentialDerivesTheForce) {
  for (const auto profile : kProfiles) {
    const double H = 4e-4;
    const PairForceLaw law(profile, H);
    EXPECT_NEAR(law.potential(H), 0.0, 1e-18);
    EXPECT_EQ(law.potential(1.01 * H), 0.0);
    for (double r = 0.01 * H; r < 0.99 * H; r += 0.07 * H) {
      const double d = 1e-6 * H;
      const double derivative = (law.potential(r + d) - law.potential(r - d)) / (2 * d);
      EXPECT_NEAR(-derivative, law.shape(r), 1e-8) << r / H;
    }
  }
}

TEST(PairForceLaw, LambdaMatchesQuadrature) {
  for (const auto profile : kProfiles)
    for (const double H : {1.0, 3.5e-5, 0.2}) {
      const PairForceLaw law(profile, H);
      const double q3 = -std::numbers::pi / 8 * simpson([&](double r) { return std::pow(r, 4) * law.shape(r); }, H, 20000);
      const double q2 = -1.0 / 3 * simpson([&](double r) { return std::pow(r, 3) * law.shape(r); }, H, 20000);
      EXPECT_NEAR(law.lambda(3) / q3, 1.0, 1e-10) << H;
      EXPECT_NEAR(law.lambda(2) / q2, 1.0, 1e-10) << H;
    }
  // The cosine's closed forms, 0.0423574 H⁵ and 0.0475678 H⁴; the quartic with its zero at H/3:
  // −(π/8)(1/5 − 18/7 + 4 − 15/9) H⁵ in 3D.
  EXPECT_NEAR(PairForceLaw(PairForceProfile::Cosine, 1.0).lambda(3), 0.0423574, 1e-7);
  EXPECT_NEAR(PairForceLaw(PairForceProfile::Cosine, 1.0).lambda(2), 0.0475678, 1e-7);
  EXPECT_NEAR(PairForceLaw(PairForceProfile::Quartic, 1.0).lambda(3),
              -std::numbers::pi / 8 * (1.0 / 5 - 18.0 / 7 + 4 - 15.0 / 9), 1e-15);
  EXPECT_THROW(PairForceLaw(PairForceProfile::Cosine, 1.0).lambda(1), std::invalid_argument);
}

TEST(PairForceLaw, RefusesLawsWithoutCohesionOrOutOfRange) {
  EXPECT_THROW(PairForceLaw(PairForceProfile::Quartic, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(PairForceLaw(PairForceProfile::Quartic, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(PairForceLaw(PairForceProfile::Cosine, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(PairForceLaw(PairForceProfile::Cosine, -1.0), std::invalid_argument);
  // A core of 0.9 H: repulsion outweighs attraction, λ ≤ 0, no surface tension to derive s from.
  EXPECT_THROW(PairForceLaw(PairForceProfile::Quartic, 1.0, 0.9).lambda(3), std::invalid_argument);
  EXPECT_NO_THROW(PairForceLaw(PairForceProfile::Quartic, 1.0, 0.5).lambda(3));
}
