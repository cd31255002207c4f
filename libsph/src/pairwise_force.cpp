#include "sph/pairwise_force.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sph {

Real pairwiseForceLambda(int dimension, Real cutoff) {
  if (!(cutoff > 0)) throw std::invalid_argument("pairwise-force cutoff must be positive");
  return PairForceLaw(PairForceProfile::Cosine, cutoff).lambda(dimension);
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

PairwiseForceTable::PairwiseForceTable(PairForceLaw law, int phases, int surfaces)
    : law_(law), phases_(phases), surfaces_(surfaces),
      fluidFluid_(static_cast<std::size_t>(phases * phases), 0), fluidWall_(static_cast<std::size_t>(phases * surfaces), 0) {
  if (phases < 1 || surfaces < 0) throw std::invalid_argument("pairwise-force table needs at least one phase");
}

void PairwiseForceTable::checkPhase(int a) const {
  if (a < 0 || a >= phases_)
    throw std::out_of_range("pairwise-force table: phase " + std::to_string(a) + " outside 0.." + std::to_string(phases_ - 1));
}

void PairwiseForceTable::setFluidFluid(int a, int b, Real s) {
  checkPhase(a);
  checkPhase(b);
  fluidFluid_[static_cast<std::size_t>(a * phases_ + b)] = s;
  fluidFluid_[static_cast<std::size_t>(b * phases_ + a)] = s;
}

bool PairwiseForceTable::actsBetweenFluids(int a) const {
  for (int b = 0; b < phases_; ++b)
    if (fluidFluid(a, b) != 0) return true;
  return false;
}

bool PairwiseForceTable::acts(int a) const {
  for (int surface = 0; surface < surfaces_; ++surface)
    if (fluidWall(a, surface) != 0) return true;
  return actsBetweenFluids(a);
}

int PairwiseForceTable::wallStrengthRows(int phases, std::span<const int> surfaces, std::vector<Real>& rows) const {
  const int ids = surfaces.empty() ? 1 : *std::max_element(surfaces.begin(), surfaces.end()) + 1;
  rows.assign(static_cast<std::size_t>(phases) * ids, 0);
  if (enabled())
    for (int a = 0; a < phases; ++a)
      for (int id = 0; id < ids; ++id) rows[static_cast<std::size_t>(a) * ids + id] = fluidWall(a, id);
  return ids;
}

void PairwiseForceTable::setFluidWall(int a, int surface, Real s) {
  checkPhase(a);
  if (surface < 0 || surface >= surfaces_)
    throw std::out_of_range("pairwise-force table: surface " + std::to_string(surface) + " outside 0.." +
                            std::to_string(surfaces_ - 1));
  fluidWall_[static_cast<std::size_t>(a * surfaces_ + surface)] = s;
}

PairwiseForceTable wettingTable(const WettingInputs& in) {
  if (in.contactAngles.size() != in.wallNumberDensity.size())
    throw std::invalid_argument("wetting inputs: one wall number density per contact angle is needed");
  if (!(in.cutoff > 0)) throw std::invalid_argument("wetting inputs: the pairwise-force cutoff must be positive");
  PairwiseForceTable table(PairForceLaw(in.profile, in.cutoff, in.repulsiveCore), in.phases, static_cast<int>(in.contactAngles.size()));
  if (in.liquidPhase < 0 || in.liquidPhase >= in.phases) throw std::invalid_argument("wetting inputs: no such liquid phase");
  const Real ns0 = in.wallNumberDensity.empty() ? in.liquidNumberDensity : in.wallNumberDensity[0];
  const auto ll = freeSurfaceStrengths(in.surfaceTension, std::numbers::pi / 2, in.liquidNumberDensity, ns0, in.lambda);
  table.setFluidFluid(in.liquidPhase, in.liquidPhase, ll.liquidLiquid);
  table.setSurfaceTension(in.surfaceTension);
  for (std::size_t k = 0; k < in.contactAngles.size(); ++k) {
    const Real theta = in.contactAngles[k];
    if (!(theta >= 0 && theta <= std::numbers::pi))
      throw std::invalid_argument("wetting inputs: contact angle of surface " + std::to_string(k) +
                                  " must lie in [0, 180] degrees");
    const auto s = freeSurfaceStrengths(in.surfaceTension, theta, in.liquidNumberDensity, in.wallNumberDensity[k], in.lambda);
    table.setFluidWall(in.liquidPhase, static_cast<int>(k), s.liquidSolid);
  }
  return table;
}

}  // namespace sph
