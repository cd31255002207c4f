#include "sph/kernels.hpp"

#include <cmath>

namespace sph {

namespace {
Real normalisation(KernelType type, int dim, Real h) {
  using std::numbers::pi;
  if (dim != 2 && dim != 3) throw std::invalid_argument("kernel dimension must be 2 or 3, got " + std::to_string(dim));
  if (!(h > 0)) throw std::invalid_argument("kernel smoothing length must be positive");
  if (type == KernelType::WendlandC2) {
    return dim == 3 ? 21.0 / (16.0 * pi * h * h * h) : 7.0 / (4.0 * pi * h * h);
  }
  return dim == 3 ? 1.0 / (pi * h * h * h) : 10.0 / (7.0 * pi * h * h);
}
}  // namespace

Kernel::Kernel(KernelType type, int dimension, Real smoothingLength)
    : type_(type), dim_(dimension), h_(smoothingLength), invH_(1 / smoothingLength),
      norm_(normalisation(type, dimension, smoothingLength)) {}

Real latticeKernelSum(const Kernel& kernel, Real dx) {
  const int n = static_cast<int>(std::ceil(kernel.supportRadius() / dx));
  const int nz = kernel.dimension() == 3 ? n : 0;
  Real sum = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -nz; k <= nz; ++k) sum += kernel.value(dx * std::sqrt(Real(i * i + j * j + k * k)));
  return sum * std::pow(dx, kernel.dimension());
}

LatticeOperatorScales latticeOperatorScales(const Kernel& kernel, Real dx, Real eta) {
  const int n = static_cast<int>(std::ceil(kernel.supportRadius() / dx));
  const int d = kernel.dimension();
  const int nz = d == 3 ? n : 0;
  Real gradientMoment = 0, laplacianMoment = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -nz; k <= nz; ++k) {
        const Real r = dx * std::sqrt(Real(i * i + j * j + k * k));
        if (r == 0) continue;
        const Real dW = kernel.derivative(r);
        gradientMoment -= r * dW;
        laplacianMoment -= r * r * r * dW / (r * r + eta * eta);
      }
  const Real cell = std::pow(dx, d);
  const Real S = latticeKernelSum(kernel, dx);
  return {gradientMoment * cell / d / (S * S), laplacianMoment * cell / d / (S * S)};
}

KernelType kernelTypeFromName(const std::string& name) {
  if (name == "wendland_c2") return KernelType::WendlandC2;
  if (name == "cubic_spline") return KernelType::CubicSpline;
  throw std::invalid_argument("unknown kernel '" + name + "' (expected wendland_c2 or cubic_spline)");
}

std::string kernelName(KernelType type) {
  return type == KernelType::WendlandC2 ? "wendland_c2" : "cubic_spline";
}

}  // namespace sph
