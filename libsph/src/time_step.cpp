#include "sph/time_step.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace sph {

std::string toString(TimeStepLimit limit) {
  switch (limit) {
    case TimeStepLimit::Acoustic: return "acoustic";
    case TimeStepLimit::Viscous: return "viscous";
    case TimeStepLimit::Force: return "force";
    case TimeStepLimit::Capillary: return "capillary";
    case TimeStepLimit::Maximum: return "maximum";
  }
  return "?";
}

TimeStepChoice chooseTimeStep(const TimeStepInputs& in, const TimeStepCoefficients& c) {
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  const Real h = in.smoothingLength;
  TimeStepChoice best{in.maxTimeStep, TimeStepLimit::Maximum};
  auto consider = [&](Real dt, TimeStepLimit why) {
    if (dt < best.dt) best = {dt, why};
  };
  consider(c.acoustic * h / (in.maxSoundSpeed + in.maxSpeed), TimeStepLimit::Acoustic);
  consider(in.maxKinematicViscosity > 0 ? c.viscous * h * h / in.maxKinematicViscosity : inf, TimeStepLimit::Viscous);
  consider(in.maxAcceleration > 0 ? c.force * std::sqrt(h / in.maxAcceleration) : inf, TimeStepLimit::Force);
  if (in.surfaceTension > 0)
    consider(c.capillary * std::sqrt(in.capillaryDensity * h * h * h / (2 * std::numbers::pi * in.surfaceTension)),
             TimeStepLimit::Capillary);
  return best;
}

}  // namespace sph
