#pragma once
//! Potential energy of the PF-SPH pair forces (seed eq. 7): the energy that the pairwise forces store
//! in interfaces, so a run's time series can show kinetic energy turning into surface energy and back.
//!
//! Each pair holds s U(r), the potential of its pair law (PairForceLaw::potential: F = −dU/dr,
//! U(H) = 0; for the cosine U = −(2H/3π)(1 + sin(3πr/2H))). A particle deep in a uniform phase holds a bulk share of it; the surface energy of a
//! configuration is what its pairs hold beyond that. The bulk share depends on the particles'
//! arrangement at the per-cent level, and a drop holds about R/H_pf times more bulk than surface
//! energy, so the absolute value is not a reliable σA; its change over a run is (the bulk share stays
//! put while the liquid keeps its density).
#include "sph/fluid_equations.hpp"

namespace sph {

struct PairwiseEnergy {
  Real fluidFluid = 0;  //!< Σ over fluid pairs of U, each pair once (owned particles; a pair with a
                        //!< halo image counts half, the owned particle's share) [J]
  Real fluidWall = 0;   //!< Σ over fluid–wall pairs of U [J]
  Real total() const { return fluidFluid + fluidWall; }
};

//! Over the latest neighbour lists; positions must be current (Solver::pairwiseEnergy refreshes).
PairwiseEnergy pairwiseEnergy(const FluidState& s);

}  // namespace sph
