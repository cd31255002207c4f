#pragma once
//! Pairwise-force SPH (PF-SPH) constants: the cosine pair force of seed eq. (7),
//!   F_ij = s_ab cos(3π r / (2 H)) r̂_ij   for r ≤ H  (H: the pairwise-force cutoff, the seed's k h),
//! and the relations between the strengths s and the macroscopic surface tension and contact angle.
//!
//! References: Tartakovsky & Panchenko, J. Comput. Phys. 305 (2016) 1119 (the model and eq. 10);
//! ../shared/refs/physics.md §1.3–1.4 (λ in closed form; eq. 11 of the seed is garbled as printed,
//! the contact-angle relation here is the one that follows from eq. 10 and Young's law).
#include <cmath>
#include <numbers>

#include "sph/types.hpp"

namespace sph {

//! Magnitude of the pair force per unit strength at distance r (positive = repulsive).
inline Real pairwiseForceShape(Real r, Real cutoff) {
  return r <= cutoff ? std::cos(Real(1.5) * std::numbers::pi * r / cutoff) : Real(0);
}

//! λ of σ_ab = λ (n_a² s_aa + n_b² s_bb − 2 n_a n_b s_ab) (seed eq. 10), the continuum value for a
//! flat interface with pair correlation 1:
//!   3D: λ = −(π/8) ∫₀ᴴ r⁴ cos(3πr/2H) dr = H⁵ (1/12 − 4/(9π²) + 32/(81π⁴)) ≈ 0.0423574 H⁵,
//!   2D: λ = −(1/3) ∫₀ᴴ r³ cos(3πr/2H) dr = (8/(81π⁴)) H⁴ (9π³/4 − 6π − 4) ≈ 0.0475678 H⁴.
Real pairwiseForceLambda(int dimension, Real cutoff);

//! Strengths for a liquid (number density n_l) with a free surface (no gas particles) on a solid
//! (number density n_s): σ = λ n_l² s_ll and cos θ0 = 2 n_s s_ls / (n_l s_ll) − 1.
struct LiquidSolidStrengths {
  Real liquidLiquid;  //!< s_ll [N]
  Real liquidSolid;   //!< s_ls [N]
};
LiquidSolidStrengths freeSurfaceStrengths(Real surfaceTension, Real contactAngleRadians, Real liquidNumberDensity,
                                          Real solidNumberDensity, Real lambda);

}  // namespace sph
