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
  // U(r) = ∫_r^H f = H [P(1) − P(q)], P(q) = q + a2 q³/3 + a3 q⁴/4 + a4 q⁵/5.
  const auto primitive = [this](double q) {
    return q * (1 + q * q * (quartic2_ / 3 + q * (quartic3_ / 4 + q * quartic4_ / 5)));
  };
  return cutoff_ * (primitive(1) - primitive(r * inverseCutoff_));
}

double PairForceLaw::lambda(int dimension) const {
  using std::numbers::pi;
  if (!(cutoff_ > 0)) throw std::invalid_argument("pairwise-force cutoff must be positive");
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("pairwise-force dimension must be 2 or 3, got " + std::to_string(dimension));
  const double H = cutoff_;
  if (profile_ == PairForceProfile::Cosine) {
    // 3D: H⁵ (1/12 − 4/(9π²) + 32/(81π⁴)) ≈ 0.0423574 H⁵;  2D: (8/(81π⁴)) H⁴ (9π³/4 − 6π − 4) ≈ 0.0475678 H⁴.
    if (dimension == 3) return std::pow(H, 5) * (1.0 / 12 - 4 / (9 * pi * pi) + 32 / (81 * pi * pi * pi * pi));
    return 8 / (81 * pi * pi * pi * pi) * std::pow(H, 4) * (9 * pi * pi * pi / 4 - 6 * pi - 4);
  }
  // ∫₀¹ q^m p(q) dq term by term, p = 1 + a2 q² + a3 q³ + a4 q⁴.
  const auto moment = [this](int m) {
    return 1.0 / (m + 1) + quartic2_ / (m + 3) + quartic3_ / (m + 4) + quartic4_ / (m + 5);
  };
  const double value = dimension == 3 ? -(pi / 8) * std::pow(H, 5) * moment(4) : -(1.0 / 3) * std::pow(H, 4) * moment(3);
  // A core so wide that repulsion outweighs attraction gives no cohesion: no σ to derive s from.
  if (!(value > 0))
    throw std::invalid_argument("the quartic pair force with its zero at " + std::to_string(repulsiveCore_) +
                                " H is net repulsive (lambda <= 0): it cannot carry a surface tension");
  return value;
}

}  // namespace sph
