// The discrete equations on a lattice: density by summation, pressure force, viscous term, EOS.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "lattice_fixture.hpp"
#include "sph/material.hpp"

using namespace sph;
using testsupport::LatticeFluid;

namespace {

Material water() { return testsupport::enclosedWater(); }

TEST(DensitySummation, PeriodicLatticeGivesReferenceTimesLatticeSum) {
  for (const int dim : {2, 3}) {
    for (const auto type : {KernelType::WendlandC2, KernelType::CubicSpline}) {
      const Real dx = 0.01;
      Domain domain;
      domain.upper = Vec3(10 * dx, 10 * dx, dim == 3 ? 10 * dx : 0.0);
      domain.periodic = {true, true, dim == 3};
      LatticeFluid lf(dim, dx, domain.lower, domain.upper, domain, water(), type);
      auto s = lf.state();
      sumDensity(s);
      const Real expected = 1000 * latticeKernelSum(lf.kernel, dx);
      for (Index i = 0; i < lf.fluid.size(); ++i) ASSERT_NEAR(lf.fluid.density[i], expected, 1e-12 * expected) << i;
      // ... and that rest state has zero gauge pressure.
      computePressure(s);
      for (Index i = 0; i < lf.fluid.size(); ++i) ASSERT_NEAR(lf.fluid.pressure[i], 0.0, 1e-6);
    }
  }
}

TEST(DensitySummation, PerPhaseReferenceDensityIgnoresTheOtherPhasesMass) {
  // Seed eq. (4): a light particle among heavy ones still reads its own reference density.
  const Real dx = 0.01;
  Domain domain;
  domain.upper = Vec3(10 * dx, 10 * dx, 10 * dx);
  domain.periodic = {true, true, true};
  Material air = water();
  air.name = "air";
  air.referenceDensity = 1.2;
  LatticeFluid lf(3, dx, domain.lower, domain.upper, domain, water());
  lf.materials.add(air);
  lf.restDensity.push_back(1.2 * latticeKernelSum(lf.kernel, dx));
  lf.fluid.phase[0] = 1;
  lf.fluid.mass[0] = latticeParticleMass(1.2, dx, 3);
  auto s = lf.state();
  sumDensity(s);
  EXPECT_NEAR(lf.fluid.density[0], lf.restDensity[1], 1e-12 * lf.restDensity[1]);
  EXPECT_NEAR(lf.fluid.density[1], lf.restDensity[0], 1e-12 * lf.restDensity[0]);
}

TEST(TaitEquationOfState, PressureAndClipping) {
  Material m = water();
  const Real B = m.soundSpeed * m.soundSpeed * m.referenceDensity / 7;
  EXPECT_NEAR(taitPressure(m, 1010, 1000), B * (std::pow(1.01, 7) - 1), 1e-9);
  EXPECT_LT(taitPressure(m, 990, 1000), 0);
  m.bordersVacuum = true;
  EXPECT_EQ(taitPressure(m, 990, 1000), 0);
  m.taitExponent = 1;
  EXPECT_NEAR(taitPressure(m, 1010, 1000), m.soundSpeed * m.soundSpeed * 1000 * 0.01, 1e-9);
  Material bad = water();
  bad.dynamicViscosity = -1;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

// Pressure force of a linear pressure field p = p0 + G·x: a = −G/ρ in the interior.
// Interior: far enough from the block's faces that neither i nor its neighbours miss neighbours.
bool isInterior(const Vec3& x, int dim, Real margin, Real L) {
  for (int k = 0; k < dim; ++k)
    if (x[k] < margin || x[k] > L - margin) return false;
  return true;
}

// The momentum equation divides the pressure-gradient and viscous operators by their values on the
// rest lattice, κ_p and κ_v (sph::latticeOperatorScales), as the density is compared with the lattice
// kernel sum. A quadratic field checks that normalisation (exact on the lattice); a sine field of
// wavelength λ = 20 dx checks the normalised operator itself, which is then accurate to O((k h)²).
// (On a disordered set the SPH operators are not consistent at all, so no such test is meaningful
// there: accuracy comes from the particles' own ordering, checked by the hydrostatic and Poiseuille
// validation cases.)
struct Field {
  enum Kind { Quadratic, Sine } kind;
  Real k = 0;  // wavenumber for Sine
  Real value(Real y) const { return kind == Quadratic ? y * y : std::sin(k * y); }
  Real second(Real y) const { return kind == Quadratic ? 2 : -k * k * std::sin(k * y); }
  Real first(Real y) const { return kind == Quadratic ? 2 * y : k * std::cos(k * y); }
};

constexpr Real kDx = 0.01, kSide = 24 * kDx;

// Largest error of the viscous term against ν u''(y), relative to max |ν u''|, over interior particles.
Real viscousError(int dim, const Field& field, Real hOverDx) {
  Domain domain;
  domain.upper = Vec3(kSide, kSide, dim == 3 ? kSide : 0.0);
  LatticeFluid lf(dim, kDx, domain.lower, domain.upper, domain, water(), KernelType::WendlandC2, hOverDx);
  auto s = lf.state();
  sumDensity(s);
  for (Index i = 0; i < lf.fluid.size(); ++i) {
    lf.fluid.velocity[i] = Vec3(field.value(lf.fluid.position[i].y()), 0, 0);
    lf.fluid.pressure[i] = 0;
  }
  computeAccelerations(s);
  const Real nu = water().dynamicViscosity / water().referenceDensity;
  const Real scale = nu * (field.kind == Field::Quadratic ? 2 : field.k * field.k);
  Real worst = 0;
  for (Index i = 0; i < lf.fluid.size(); ++i) {
    if (!isInterior(lf.fluid.position[i], dim, 2 * lf.kernel.supportRadius(), kSide)) continue;
    const Real expected = nu * field.second(lf.fluid.position[i].y());
    worst = std::max(worst, std::abs(lf.fluid.acceleration[i].x() - expected) / scale);
    EXPECT_LT(std::abs(lf.fluid.acceleration[i].y()), 1e-9 * scale);
  }
  return worst;
}

// Largest error of the pressure acceleration against −∇p/ρ0 for p = p0 + P(y) (with a large offset p0,
// which the symmetric form must cancel), relative to max |∇p|/ρ0.
Real pressureError(const Field& field, Real hOverDx) {
  Domain domain;
  domain.upper = Vec3(kSide, kSide, kSide);
  Material inviscid = water();
  inviscid.dynamicViscosity = 0;
  LatticeFluid lf(3, kDx, domain.lower, domain.upper, domain, inviscid, KernelType::WendlandC2, hOverDx);
  auto s = lf.state();
  sumDensity(s);
  const Real amplitude = 1000;  // Pa (per metre² for the quadratic field)
  for (Index i = 0; i < lf.fluid.size(); ++i) lf.fluid.pressure[i] = 5000 + amplitude * field.value(lf.fluid.position[i].y());
  computeAccelerations(s);
  const Real scale = amplitude * (field.kind == Field::Quadratic ? 2 * kSide : field.k) / inviscid.referenceDensity;
  Real worst = 0;
  for (Index i = 0; i < lf.fluid.size(); ++i) {
    if (!isInterior(lf.fluid.position[i], 3, 2 * lf.kernel.supportRadius(), kSide)) continue;
    const Vec3 expected(0, -amplitude * field.first(lf.fluid.position[i].y()) / inviscid.referenceDensity, 0);
    worst = std::max(worst, (lf.fluid.acceleration[i] - expected).norm() / scale);
  }
  return worst;
}

TEST(LatticeOperatorScales, ReportedValuesAtTheDefaultSupport) {
  const Real h = SolverSettings{}.smoothingLengthRatio;
  const Kernel k(KernelType::WendlandC2, 3, h * kDx);
  const auto scales = latticeOperatorScales(k, kDx, 0.1 * h * kDx);
  const auto scales2d = latticeOperatorScales(Kernel(KernelType::WendlandC2, 2, h * kDx), kDx, 0.1 * h * kDx);
  std::cout << "lattice operator scales at h = " << h << " dx: 3D pressure " << scales.pressure << ", viscous "
            << scales.viscous << "; 2D pressure " << scales2d.pressure << ", viscous " << scales2d.viscous << "\n";
  RecordProperty("pressure_3d", std::to_string(scales.pressure));
  RecordProperty("viscous_3d", std::to_string(scales.viscous));
  // Independent numpy lattice sums (h = 1.4 dx, 3D): the moments over S are 0.9870 and 0.9773 with
  // S = 1.00454, so κ_p = 0.9870/S = 0.9825 and κ_v = 0.9773/S = 0.9729.
  EXPECT_NEAR(scales.pressure, 0.9870 / 1.00454, 2e-4);
  EXPECT_NEAR(scales.viscous, 0.9773 / 1.00454, 2e-4);
}

// Fourier transform of the 3D kernel at wavenumber k: ∫ W(r) sin(kr)/(kr) 4π r² dr. The SPH gradient
// of a sine is the gradient of the kernel-smoothed sine, so it is short by the factor Ŵ(k).
Real kernelTransform(const Kernel& kernel, Real k) {
  const int n = 4000;
  const Real step = kernel.supportRadius() / n;
  Real sum = 0;
  for (int i = 0; i < n; ++i) {
    const Real r = (i + 0.5) * step;
    sum += kernel.value(r) * std::sin(k * r) / (k * r) * 4 * std::numbers::pi * r * r * step;
  }
  return sum;
}

TEST(PressureForce, LinearAndSinePressureFields) {
  const Real h = SolverSettings{}.smoothingLengthRatio;
  const Real linear = pressureError({Field::Quadratic}, h);  // p = y² has the linear gradient 2y
  const Real linear13 = pressureError({Field::Quadratic}, 1.3);  // the peers' support, 2.6 dx
  const Real k = 2 * std::numbers::pi / (20 * kDx);
  const Real sine = pressureError({Field::Sine, k}, h);
  const Real smoothing = 1 - kernelTransform(Kernel(KernelType::WendlandC2, 3, h * kDx), k);
  std::cout << "pressure force: worst error " << linear << " for p = y^2 (linear gradient), " << linear13
            << " for the same at h = 1.3 dx, " << sine
            << " for a sine of wavelength 20 dx, whose kernel smoothing alone is 1 - W^(k) = " << smoothing << "\n";
  RecordProperty("sine_error", std::to_string(sine));
  EXPECT_LT(linear, 1e-9);
  EXPECT_LT(linear13, 1e-9);
  // The discrete gradient is the smoothed one to within 0.5 % of the amplitude.
  EXPECT_NEAR(sine, smoothing, 0.005);
}

// The viscous term of u_x = y² gives ν∇²u = 2ν within 2 % in the interior.
TEST(ViscousForce, QuadraticAndSineVelocityProfiles) {
  const Real h = SolverSettings{}.smoothingLengthRatio;
  for (const int dim : {2, 3}) {
    const Real quadratic = viscousError(dim, {Field::Quadratic}, h);
    const Real sine = viscousError(dim, {Field::Sine, 2 * std::numbers::pi / (20 * kDx)}, h);
    const Real quadratic13 = viscousError(dim, {Field::Quadratic}, 1.3);
    std::cout << dim << "D viscous term: worst error " << quadratic << " for u = y^2, " << sine
              << " for a sine of wavelength 20 dx; " << quadratic13 << " for u = y^2 at h = 1.3 dx\n";
    RecordProperty("sine_error_" + std::to_string(dim) + "d", std::to_string(sine));
    EXPECT_LT(quadratic, 0.02) << dim << "D";
    EXPECT_LT(quadratic13, 0.02) << dim << "D";
    EXPECT_LT(sine, 0.02) << dim << "D";
  }
}

}  // namespace
