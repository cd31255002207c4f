#pragma once
//! Adaptive time step: the smallest of the acoustic, viscous and force limits
//! (Monaghan 1992; Morris, Fox & Zhu 1997).
#include <string>

#include "sph/types.hpp"

namespace sph {

//! Named safety coefficients of the three limits.
struct TimeStepCoefficients {
  Real acoustic = 0.25;  //!< Δt ≤ C h / (c0 + |u|max)            (CFL)
  Real viscous = 0.125;  //!< Δt ≤ C h² / ν_max
  Real force = 0.25;     //!< Δt ≤ C √(h / |a|max)
};

enum class TimeStepLimit { Acoustic, Viscous, Force, Maximum };
std::string toString(TimeStepLimit limit);

struct TimeStepChoice {
  Real dt;
  TimeStepLimit limitedBy;
};

struct TimeStepInputs {
  Real smoothingLength;
  Real maxSoundSpeed;
  Real maxSpeed;
  Real maxKinematicViscosity;
  Real maxAcceleration;
  Real maxTimeStep;  //!< a user cap (infinity for none)
};

TimeStepChoice chooseTimeStep(const TimeStepInputs& in, const TimeStepCoefficients& c);

}  // namespace sph
