#include "sph/pair_force_law.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace sph {

double PairForceLaw::potential(double r) const {
  if (!(r <= cutoff_)) return 0;
  if (profile_ == PairForceProfile::Cosine) {
    const double k = 1.5 * std::numbers::pi * inverseCutoff_;
    return -(1 + std::sin(k * r)) / k;
  }
  // U(r) = ∫_r^H f = H [P(1) − P(q)], P(q) = Σ a_k q^(k+1)/(k+1).
  const auto primitive = [this](double q) {
    double value = 0;
    for (int k = 4; k >= 0; --k) value = (value + polynomial_[k] / (k + 1)) * q;
    return value;
  };
  return cutoff_ * (primitive(1) - primitive(r * inverseCutoff_));
}

double PairForceLaw::moment(int m) const {
  if (profile_ != PairForceProfile::Cosine) {
    double value = 0;  // term by term
    for (int k = 0; k <= 4; ++k) value += polynomial_[k] / (m + k + 1);
    return value;
  }
  // Composite Simpson: the integrand is smooth, 2000 intervals are within 1e-13.
  constexpr int intervals = 2000;
  double sum = 0;
  for (int i = 0; i <= intervals; ++i) {
    const double q = static_cast<double>(i) / intervals;
    const double weight = i == 0 || i == intervals ? 1 : (i % 2 == 1 ? 4 : 2);
    sum += weight * std::pow(q, m) * std::cos(1.5 * std::numbers::pi * q);
  }
  return sum / (3.0 * intervals);
}

double PairForceLaw::virial(int dimension) const {
  using std::numbers::pi;
  checkMoments(dimension);
  return dimension == 3 ? (2 * pi / 3) * std::pow(cutoff_, 4) * moment(3) : (pi / 2) * std::pow(cutoff_, 3) * moment(2);
}

void PairForceLaw::checkMoments(int dimension) const {
  if (!(cutoff_ > 0)) throw std::invalid_argument("pairwise-force cutoff must be positive");
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("pairwise-force dimension must be 2 or 3, got " + std::to_string(dimension));
}

double PairForceLaw::lambda(int dimension) const {
  using std::numbers::pi;
  checkMoments(dimension);
  const double H = cutoff_;
  if (profile_ == PairForceProfile::Cosine) {
    // 3D: H⁵ (1/12 − 4/(9π²) + 32/(81π⁴)) ≈ 0.0423574 H⁵;  2D: (8/(81π⁴)) H⁴ (9π³/4 − 6π − 4) ≈ 0.0475678 H⁴.
    if (dimension == 3) return std::pow(H, 5) * (1.0 / 12 - 4 / (9 * pi * pi) + 32 / (81 * pi * pi * pi * pi));
    return 8 / (81 * pi * pi * pi * pi) * std::pow(H, 4) * (9 * pi * pi * pi / 4 - 6 * pi - 4);
  }
  const double value = dimension == 3 ? -(pi / 8) * std::pow(H, 5) * moment(4) : -(1.0 / 3) * std::pow(H, 4) * moment(3);
  // A core so wide that repulsion outweighs attraction gives no cohesion: no σ to derive s from.
  if (!(value > 0))
    throw std::invalid_argument("the quartic pair force with its zero at " + std::to_string(repulsiveCore_) +
                                " H is net repulsive (lambda <= 0): it cannot carry a surface tension");
  return value;
}

}  // namespace sph
