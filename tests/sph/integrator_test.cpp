// The predictor–corrector is second order: a damped oscillator (the acceleration depends on both
// position and velocity, as SPH's does) against its exact solution.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sph/integrator.hpp"

using namespace sph;

namespace {

// x'' = −ω² x − 2ζω x', x(0) = 1, x'(0) = 0, underdamped.
struct DampedOscillator {
  double omega = 2.0, zeta = 0.1;
  Vec3 acceleration(const Vec3& x, const Vec3& v) const { return -omega * omega * x - 2 * zeta * omega * v; }
  double exact(double t) const {
    const double wd = omega * std::sqrt(1 - zeta * zeta);
    return std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
  }
};

double errorAtEnd(double dt, double endTime) {
  const DampedOscillator osc;
  std::vector<Vec3> x{Vec3(1, 0, 0)}, v{Vec3::Zero()}, a(1);
  a[0] = osc.acceleration(x[0], v[0]);  // the start-up evaluation
  PredictorCorrector pc;
  const int steps = static_cast<int>(std::lround(endTime / dt));
  double t = 0;
  for (int s = 0; s < steps; ++s) {
    pc.step(x, v, a, t, dt, [&](double) { a[0] = osc.acceleration(x[0], v[0]); });
    t += dt;
  }
  return std::abs(x[0].x() - osc.exact(t));
}

TEST(PredictorCorrector, IsSecondOrderAccurate) {
  const double T = 5.0;
  const double e1 = errorAtEnd(0.02, T), e2 = errorAtEnd(0.01, T), e3 = errorAtEnd(0.005, T);
  const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  std::cout << "errors " << e1 << " " << e2 << " " << e3 << "; observed order " << order12 << ", " << order23 << "\n";
  RecordProperty("observed_order", std::to_string(order23));
  EXPECT_NEAR(order12, 2.0, 0.1);
  EXPECT_NEAR(order23, 2.0, 0.1);
  EXPECT_LT(e3, 1e-4);
}

}  // namespace
