#pragma once
//! The weakly compressible SPH equations, one function per stage of a force evaluation. The solver
//! calls them in this order; each reads what the earlier ones wrote.
#include <span>
#include <vector>

#include "sph/domain.hpp"
#include "sph/kernels.hpp"
#include "sph/material.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/pairwise_force.hpp"
#include "sph/parallel_rows.hpp"
#include "sph/particles.hpp"
#include "sph/wall_neighbourhood.hpp"

namespace sph {

//! How density is summed. Seed eq. (4) is the default; eq. (3) is kept to show where it fails: at an
//! interface with a density ratio of 1000 a gas particle next to the liquid sums the liquid's mass
//! and reads a density far above its own (tests/validation/multiphase_density_test.cpp).
enum class DensitySummation {
  PerPhaseReference,  //!< ρ_i = ρref_i Σ_j (m_j/ρref_j) W_ij   (seed eq. 4)
  MassWeighted,       //!< ρ_i = Σ_j m_j W_ij                    (seed eq. 3)
};

//! Where density comes from. Summation (seed eq. 4) measures the particles' packing directly, but at a
//! free surface the kernel is truncated and the surface layer reads 20-40 % low: its pressure then
//! neither holds the surface up nor resists a surface particle that sinks into the hollow between the
//! particles below (a 3D column loses its top layer that way). The continuity equation integrates
//! dρ/dt from the velocity divergence, so a surface particle keeps its density until it is actually
//! compressed and pushes back when it is (Monaghan 1994; the usual choice for free-surface WCSPH).
enum class DensityUpdate {
  Summation,   //!< ρ summed every evaluation (DensitySummation chooses eq. 4 or eq. 3)
  Continuity,  //!< dρ_i/dt = ρ_i Σ_j V_j (u_i − u_j)·∇W_ij + walls + δ-SPH diffusion, integrated
};

//! Everything the stages share, by reference.
struct FluidState {
  const Kernel& kernel;
  const Domain& domain;
  const MaterialTable& materials;
  const std::vector<Real>& restDensity;  //!< per phase: ρ0 × lattice kernel sum
  FluidParticles& fluid;
  const NeighbourList& fluidNeighbours;   //!< fluid–fluid, without self
  std::span<WallNeighbourhood> walls;
  Vec3 gravity;
  Real eta2;                              //!< η² of the viscous term, (0.1 h)²
  //! Lattice normalisation of the pressure-gradient and viscous operators (see latticeOperatorScales).
  Real pressureScale = 1, viscousScale = 1;
  //! Pairwise-force strengths and cutoff (seed eq. 7); disabled when its cutoff is 0.
  const PairwiseForceTable& pairwise;
  DensitySummation densitySummation = DensitySummation::PerPhaseReference;
  DensityUpdate densityUpdate = DensityUpdate::Summation;
  //! δ of the density diffusion of Molteni & Colagrossi (2009) with the hydrostatic correction of
  //! Fourtakas et al. (2019); continuity only.
  Real densityDiffusion = 0.1;
  //! Per-particle scratch that a pass fills and reads within itself (the density pass's weights, the
  //! force pass's volumes). The solver lends one that lives across steps, so that a step allocates
  //! nothing once its arrays have their size: transient arrays of that size made glibc raise its mmap
  //! threshold and keep them on a fragmenting heap (+38 B per particle in the 100-step dam break).
  //! Null: the pass allocates its own.
  std::vector<Real>* workspace = nullptr;
  //! The force pass (its fluid–fluid pairs) and the density summation sum four pairs at a time where
  //! the processor has AVX2 and FMA (src/fluid_rows_avx2.cpp); false keeps the scalar loops, the
  //! reference the tests compare them with.
  bool vectorisedRows = true;
  //! Pairwise acceleration a_f^pf of each fluid particle (owned and halo; zero far from walls), which
  //! extrapolateWallValues counts as a body force when set. Null: only gravity and the wall's motion.
  const std::vector<Vec3>* pairAcceleration = nullptr;
  //! Per particle, the fluid part of its pairwise force, Σ_j s_ij cos(…) r_ij / r over its fluid
  //! neighbours [N], where `fluidPairForceKnown` is 1: the near-wall pass computed it at this state,
  //! and the force pass takes it rather than summing the same pairs again. Null: every row sums its own.
  const std::vector<Vec3>* fluidPairForce = nullptr;
  const std::vector<unsigned char>* fluidPairForceKnown = nullptr;
  //! No-slip walls (Adami's ghost velocity 2 u_w − ũ) or free-slip ones, whose ghost velocity keeps
  //! only the no-penetration part, 2 u_w·n − ũ·n along the normal and ũ along the wall.
  bool wallNoSlip = true;
};

//! Stages compute the owned particles (the first ownedCount()); the solver copies the results to the
//! halo copies between stages, as an MPI halo exchange will.
//!
//! 1. Density by summation with a per-phase reference density (seed eq. 4), walls included:
//!    ρ_i = ρref_i [ Σ_j (m_j / ρref_j) W_ij + Σ_w V_w W_iw ]  (j over fluid, self included).
void sumDensity(FluidState& s);

//! 1'. With DensityUpdate::Continuity instead of summation: the rate of the owned particles, into
//!     fluid.densityRate,
//!     dρ_i/dt = ρ_i [Σ_j V_j (u_i − u_j)·∇_i W_ij + Σ_w V_w (u_i − u_w)·∇_i W_iw] / κ_div
//!             + δ h c0 Σ_j∈phase(i) 2 V_j [(ρ_i − ρ_j) − (ρ_i^H − ρ_j^H)] (x_ij·∇_i W_ij) / (r² + η²),
//!     ρ_i^H − ρ_j^H = ρref g·x_ij / c0² (the hydrostatic part, which diffusion must not flatten);
//!     κ_div = pressureScale × S makes the divergence of a linear field exact on the rest lattice.
//!     u_w is the wall particle's own velocity: the wall is impermeable, not no-slip, for mass.
void computeDensityRate(FluidState& s);

//! 2. Tait pressure of every fluid particle (seed eq. 8).
void computePressure(FluidState& s);

//! Kernel completeness (Shepard sum) below which a particle of a vacuum-bordering phase belongs to
//! the free-surface layer. 0.95 leaves the bulk (1 to round-off) and takes the two outer layers.
inline constexpr Real kFreeSurfaceCompleteness = 0.95;

//! 2b. Kernel completeness (Shepard sum Σ_j V_j W_ij, walls included) of the owned particles of
//!     phases whose free-surface pressure is extrapolated (below); 1 for all other particles.
//!     Returns whether any phase has such a surface layer (else nothing was summed) and the list
//!     entries summed.
//!     `densityJustSummed`: the densities come from sumDensity (eq. 4) at these positions; particles
//!     that a lower bound from their density proves interior then skip the sum and keep the bound
//!     (≥ the threshold), so completeness is exact below the threshold and a lower bound above it.
struct CompletenessPass {
  bool surfaceLayer = false;
  long long pairVisits = 0;
};
CompletenessPass computeKernelCompleteness(FluidState& s, std::vector<Real>& completeness, bool densityJustSummed = false);

//! 2c. Free surface: for phases that border vacuum and carry no pairwise cohesion, the surface layer
//!     (completeness below kFreeSurfaceCompleteness) takes the pressure extrapolated from interior
//!     neighbours with the hydrostatic correction, clipped at zero (src/free_surface.cpp). With
//!     surface tension the clipped Tait pressure is kept. `completeness` must be current for the
//!     halo copies too; `scratch` is workspace. Returns the neighbour-list entries visited.
long long extrapolateFreeSurfacePressure(FluidState& s, const std::vector<Real>& completeness, std::vector<Real>& scratch);

//! 3. Wall pressure and no-slip velocity extrapolated from the fluid (Adami, Hu & Adams 2012):
//!    p_w = [Σ_f p_f W_wf + (g − a_w) · Σ_f ρ_f r_wf W_wf] / Σ_f W_wf,   u_w* = 2u_w − Σ_f u_f W_wf / Σ_f W_wf.
//!    With FluidState::pairAcceleration, (g − a_w) becomes (g − a_w + a_f^pf) per fluid particle: the
//!    fluid's momentum balance at rest, ∇p = ρ (g + a^pf − a_w), extrapolated into the wall, with the
//!    pairwise force as the body force it is next to a wall.
//!    The pressure is clipped at zero when every phase borders vacuum (free-surface scenes), unless
//!    the pairwise force is in the extrapolation (its tension is then part of the continued field). Each
//!    phase sees the wall particle with the density its own EOS gives at p_w (Adami eq. 28).
void extrapolateWallValues(FluidState& s);

//! 3'. Pairwise acceleration (seed eq. 7, fluid and wall neighbours) of the owned fluid particles that
//!     have a wall neighbour, into `out` (sized to the particles, halo included); zero for the rest.
//!     With `fluidPairForce` and `known`, also each such particle's fluid part as a force, flagged 1 in
//!     `known` (0 for the rest), for FluidState::fluidPairForce.
void pairAccelerationsNearWalls(const FluidState& s, std::vector<Vec3>& out, std::vector<Vec3>* fluidPairForce = nullptr,
                                std::vector<unsigned char>* known = nullptr);

//! 4. Accelerations of the owned fluid particles (pressure, viscosity, pairwise force, gravity) and
//!    the equal and opposite force on each wall particle. Returns the list entries it evaluated: all
//!    of them, less the far parts of the rows whose phase has no pairwise force with any fluid phase
//!    (a gas under the default strengths, docs/ARCHITECTURE.md), which it skips.
long long computeAccelerations(FluidState& s);

//! Whether computeAccelerations can take its vectorised rows here (FluidState::vectorisedRows).
bool vectorisedRowsAvailable();

}  // namespace sph
