#pragma once
//! What the fluid keeps about one wall during a force evaluation: the wall's particles, their
//! neighbour lists with the fluid, the fluid-side boundary values and the force on each particle.
#include <utility>
#include <vector>

#include "sph/neighbour_list.hpp"
#include "sph/wall_coupling.hpp"

namespace sph {

struct WallNeighbourhood {
  WallCoupling* wall = nullptr;
  WallParticlesView view;
  bool listsBuilt = false;       //!< a wall without particles reports no move, yet needs its (empty) lists once
  NeighbourList fluidToWall;      //!< for each fluid particle, its wall neighbours
  //! For each wall particle, its fluid neighbours within support + skin, in ascending order: the
  //! transpose of fluidToWall's near parts (NeighbourList::transposeNear), read by the wall values.
  NeighbourList wallToFluid;
  //! The boundary values as fluid phase `ph` sees wall particle k, each at [k * phases + ph], each
  //! extrapolated from that phase's particles only. One value from all phases would push a gas
  //! particle beside a wet wall with the liquid's pressure, which over the gas's density is an
  //! acceleration ρ_l/ρ_g times the liquid's (the fast gas first seen in a water/air impact came from
  //! elsewhere, the domain faces off the lattice, so this effect is not separately measured);
  //! Rezavand, Zhang & Hu (J. Comput. Phys. 402, 2020) likewise take a wall's pressure from the fluid
  //! particle's own side.
  std::vector<Real> pressureForPhase;  //!< wall pressure (Adami, Hu & Adams 2012, eq. 27)
  std::vector<Vec3> velocityForPhase;  //!< ghost velocity: no-slip 2 u_w − ũ_w (Adami et al. eq. 23) or free slip
  //! m_w/ρ_w: m_w = ρref V_w and ρ_w from that phase's EOS at its wall pressure (Adami et al. 2012,
  //! eq. 28). At rest it equals the fluid's own m/ρ, so a uniform pressure exerts no net force next
  //! to a wall.
  std::vector<Real> volumeForPhase;
  std::vector<Vec3> force;       //!< force of the fluid on each wall particle [N]
  //! Scratch of the force pass (momentum_equation.cpp): the acceleration of the fluid particle of each
  //! entry of fluidToWall an owned row evaluates (a gas row stops at its near part) due to its wall
  //! particle, evaluated once, and the same values grouped by wall particle (value, fluid particle), so that the reaction on a wall particle sums the
  //! very numbers the fluid got and fluid and wall balance by construction.
  std::vector<Vec3> pairAcceleration;
  std::vector<Index> evaluatedOffsets;  //!< where fluid row i's values start in pairAcceleration
  std::vector<Index> pairsByWallOffsets;
  std::vector<std::pair<Index, Index>> pairsByWall;

  //! Frees the force pass's scratch (it is rebuilt at the next evaluation).
  void releaseScratch() {
    std::vector<Vec3>().swap(pairAcceleration);
    std::vector<Index>().swap(evaluatedOffsets);
    std::vector<Index>().swap(pairsByWallOffsets);
    std::vector<std::pair<Index, Index>>().swap(pairsByWall);
  }

  //! Each wall particle's pressure as fluid phase `phase` sees it; 0 before the first evaluation.
  //! Outputs show the liquid's (phase 0): the load on the wall.
  std::vector<Real> pressureSeenBy(int phase) const {
    const std::size_t n = view.size();
    std::vector<Real> p(n, 0);
    const std::size_t phases = n > 0 ? pressureForPhase.size() / n : 0;
    if (static_cast<std::size_t>(phase) < phases)
      for (std::size_t k = 0; k < n; ++k) p[k] = pressureForPhase[k * phases + static_cast<std::size_t>(phase)];
    return p;
  }
};

}  // namespace sph
