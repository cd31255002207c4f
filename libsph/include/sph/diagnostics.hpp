#pragma once
//! Whole-system quantities for conservation checks and progress output.
#include "sph/particles.hpp"

namespace sph {

Vec3 totalMomentum(const FluidParticles& fluid);      //!< Σ m u over owned particles [kg m/s]
Real kineticEnergy(const FluidParticles& fluid);      //!< Σ ½ m |u|² [J]
Real maxSpeed(const FluidParticles& fluid);           //!< max |u| [m/s]
Real totalMass(const FluidParticles& fluid);          //!< Σ m [kg]

}  // namespace sph
