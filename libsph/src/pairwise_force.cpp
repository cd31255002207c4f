#include "sph/pairwise_force.hpp"

#include <stdexcept>
#include <string>

namespace sph {

Real pairwiseForceLambda(int dimension, Real cutoff) {
  using std::numbers::pi;
  if (!(cutoff > 0)) throw std::invalid_argument("pairwise-force cutoff must be positive");
  if (dimension == 3) return std::pow(cutoff, 5) * (1.0 / 12 - 4 / (9 * pi * pi) + 32 / (81 * pi * pi * pi * pi));
  if (dimension == 2) return 8 / (81 * pi * pi * pi * pi) * std::pow(cutoff, 4) * (9 * pi * pi * pi / 4 - 6 * pi - 4);
  throw std::invalid_argument("pairwise-force dimension must be 2 or 3, got " + std::to_string(dimension));
}

LiquidSolidStrengths freeSurfaceStrengths(Real sigma, Real theta, Real nl, Real ns, Real lambda) {
  if (!(sigma > 0)) throw std::invalid_argument("surface tension must be positive");
  if (!(theta >= 0 && theta <= std::numbers::pi)) throw std::invalid_argument("contact angle must lie in [0, 180] degrees");
  if (!(nl > 0 && ns > 0 && lambda > 0)) throw std::invalid_argument("number densities and lambda must be positive");
  const Real sll = sigma / (lambda * nl * nl);
  // cos θ0 = 2 n_s s_ls / (n_l s_ll) − 1  ⇔  s_ls = s_ll n_l (1 + cos θ0) / (2 n_s)
  const Real sls = sll * nl * (1 + std::cos(theta)) / (2 * ns);
  return {sll, sls};
}

}  // namespace sph
