#include "sph/material.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph {

MaterialTable::MaterialTable(std::vector<Material> phases) : phases_(std::move(phases)) {
  for (const auto& m : phases_) validate(m);
}

int MaterialTable::add(const Material& m) {
  validate(m);
  phases_.push_back(m);
  return size() - 1;
}

Real MaterialTable::maxSoundSpeed() const {
  Real c = 0;
  for (const auto& m : phases_) c = std::max(c, m.soundSpeed);
  return c;
}

Real MaterialTable::maxKinematicViscosity() const {
  Real nu = 0;
  for (const auto& m : phases_) nu = std::max(nu, m.kinematicViscosity());
  return nu;
}

void validate(const Material& m) {
  auto fail = [&](const std::string& field, const std::string& why) {
    throw std::invalid_argument("phase '" + m.name + "': " + field + " " + why);
  };
  if (!(m.referenceDensity > 0) || !std::isfinite(m.referenceDensity)) fail("reference density", "must be positive");
  if (!(m.dynamicViscosity >= 0) || !std::isfinite(m.dynamicViscosity)) fail("dynamic viscosity", "must be non-negative");
  if (!(m.soundSpeed > 0) || !std::isfinite(m.soundSpeed)) fail("sound speed", "must be positive");
  if (!(m.taitExponent >= 1) || !std::isfinite(m.taitExponent)) fail("Tait exponent", "must be at least 1");
  if (!std::isfinite(m.backgroundPressure)) fail("background pressure", "must be finite");
  if (!(m.artificialViscosity >= 0) || !std::isfinite(m.artificialViscosity))
    fail("artificial viscosity", "must be non-negative");
}

Real taitPressure(const Material& m, Real density, Real restDensity) {
  const Real ratio = density / restDensity;
  // γ = 7 is by far the common case: integer powers are exact and several times faster than pow.
  Real powered;
  if (m.taitExponent == 7) {
    const Real r2 = ratio * ratio;
    powered = r2 * r2 * r2 * ratio;
  } else {
    powered = std::pow(ratio, m.taitExponent);
  }
  const Real p = m.taitStiffness() * (powered - 1) + m.backgroundPressure;
  return m.bordersVacuum ? std::max(p, Real(0)) : p;
}

Real taitDensity(const Material& m, Real pressure, Real restDensity) {
  // Below −B the Tait law has no density (it would need a negative one): floor at a near-vacuum.
  const Real ratio = std::max((pressure - m.backgroundPressure) / m.taitStiffness() + 1, Real(1e-6));
  return restDensity * (m.taitExponent == 1 ? ratio : std::pow(ratio, 1 / m.taitExponent));
}

Real equalStiffnessSoundSpeed(const Material& liquid, Real gasDensity, Real gasExponent) {
  if (!(gasDensity > 0 && gasExponent > 0)) throw std::invalid_argument("gas density and exponent must be positive");
  return liquid.soundSpeed * std::sqrt(liquid.referenceDensity * gasExponent / (gasDensity * liquid.taitExponent));
}

}  // namespace sph
