#pragma once
//! Continuum surface force (Brackbill, Kothe & Zemach 1992; in SPH Morris 2000, with the curvature
//! of Adami, Hu & Adams 2010): surface tension as a body force on the particles near an interface,
//!   a_i = −(σ/ρ_i) κ̄_i n_i,
//! n_i = −Σ_j V_j c_j ∇_i W_ij the outward gradient of the liquid's colour c (1 in the liquid, 0
//! elsewhere; its magnitude is the interface's delta function), κ_i = ∇·n̂ its curvature,
//!   κ_i = (d − 1) Σ_j V_j (n̂_j − n̂_i)·∇_i W_ij / Σ_j V_j |∇_i W_ij| (r_ij² − (r_ij·n̂_i)²)/r_ij,
//! and κ̄_i its Shepard mean over the neighbours; the sums run over the neighbours with a resolved
//! normal (|n_j| h above a threshold). The denominator is the same sum for the surface's own
//! tangential field, whose divergence is d − 1 (Adami's normalisation projected onto the surface):
//! exact for a sphere whatever the shape of the band of resolved neighbours, which at a free surface
//! is one layer thin. Unlike a pair force it adds no cohesive pressure to the bulk, which sits at the
//! Laplace pressure only.
//!
//! At a free surface only the liquid side of the colour's jump carries particles: the layers there
//! hold half the jump's integral (the other half lies in the vacuum), so the force is doubled
//! (`freeSurface`). Walls do not take part: no contact angle is imposed.
//!
//! Known limits (docs/validation.md, "Known misses"): at a free surface the colour normals of a
//! particle's neighbours lean towards it when it is raised out of the surface, so the curvature of
//! particle-scale steps has the wrong sign; a lattice disc's staircase edge reads κR = 1.25 at
//! R/dx = 16 and more when finer, and free-surface runs at water's viscosity blow up.
#include <vector>

#include "sph/fluid_equations.hpp"

namespace sph {

struct ContinuumSurfaceForceSettings {
  bool enabled = false;
  int liquidPhase = 0;
  Real surfaceTension = 0;  //!< σ [N/m]
  //! The liquid borders vacuum (no gas particles): the force carries the whole jump, see above.
  bool freeSurface = true;
  //! |n| h below which a particle's normal counts as unresolved (the bulk's lattice noise, Morris 2000).
  Real normalThreshold = 0.3;
};

//! n_i of every owned particle into `normal` (sized to the particles, halo included; the halo's
//! copies are the caller's to refresh). Returns the neighbour-list entries visited.
long long computeColourNormals(const FluidState& s, const ContinuumSurfaceForceSettings& o, std::vector<Vec3>& normal);

//! κ_i of every owned particle with a resolved normal into `curvature` (sized to the particles; 0
//! where the normal is unresolved). `normal` must be current for the halo copies.
long long computeSurfaceCurvature(const FluidState& s, const ContinuumSurfaceForceSettings& o, const std::vector<Vec3>& normal,
                                  std::vector<Real>& curvature);

//! Adds −(σ/ρ_i) κ̄_i n_i × (2 at a free surface) to the acceleration of the owned particles with a
//! resolved normal (liquid and, with a gas, the gas side too), κ̄ the Shepard mean of κ over the
//! resolved neighbours. `normal` and `curvature` must be current for the halo copies.
long long addContinuumSurfaceForce(const FluidState& s, const ContinuumSurfaceForceSettings& o, const std::vector<Vec3>& normal,
                                   const std::vector<Real>& curvature);

}  // namespace sph
