#pragma once
//! Particle shifting: after each step every liquid particle moves a little down the gradient of the
//! particle concentration C_i = Σ_j V_j W_ij, so that the particles keep an even, isotropic spacing
//! while the liquid flows (Lind, Xu, Stansby & Rogers, J. Comput. Phys. 231, 2012; the anti-clumping
//! weight of Sun, Colagrossi, Marrone, Antuono & Zhang, Comput. Methods Appl. Mech. Eng. 315, 2017):
//!   δr_i = −A h² Σ_j V_j [1 + R (W_ij / W(dx))⁴] ∇_i W_ij      (wall particles included),
//! limited to a fraction of dx per step. Within a kernel support of a free surface only the part
//! along the surface is kept, δr ← (I − n nᵀ) δr with n = −∇C/|∇C|, so that shifting does not
//! push the surface particles out of the liquid. Positions only: velocities are left as they are, and
//! summation density follows the particles at the next evaluation.
#include <vector>

#include "sph/fluid_equations.hpp"

namespace sph {

struct ParticleShiftingSettings {
  bool enabled = false;
  Real strength = 0.5;              //!< A of δr = −A h² ∇C (per step)
  Real antiClumping = 0.2;          //!< R of the weight 1 + R (W/W(dx))⁴
  Real maxShiftOverSpacing = 0.05;  //!< |δr| ≤ this × dx per step
  Real surfaceConcentration = kFreeSurfaceCompleteness;  //!< C below it: a free-surface particle
};

//! C_i = Σ_j V_j W_ij (self, fluid of every phase and walls) of the owned particles, into
//! `concentration` (sized to all particles; the halo entries are the caller's to refresh).
void computeParticleConcentration(const FluidState& s, std::vector<Real>& concentration);

//! δr of each owned fluid particle into `shift` (sized to the owned particles), over the latest lists
//! (their near parts: the kernel's support) with the fluid's current positions, halo copies included;
//! `concentration` must be current for the halo copies too. A particle is at the free surface when it
//! or one of its fluid neighbours has C below the surface threshold. Returns the largest |δr|.
Real computeParticleShifts(const FluidState& s, const ParticleShiftingSettings& settings, Real spacing,
                           const std::vector<Real>& concentration, std::vector<Vec3>& shift);

}  // namespace sph
