#pragma once
//! What the fluid keeps about one wall during a force evaluation: the wall's particles, their
//! neighbour lists with the fluid, the fluid-side boundary values and the force on each particle.
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/neighbor_list.hpp"
#include "sph/wall_coupling.hpp"

namespace sph {

struct WallNeighbourhood {
  WallCoupling* wall = nullptr;
  WallParticlesView view;
  CellGrid grid;                 //!< bins the wall particles (rebuilt only when they move)
  bool gridBuilt = false;        //!< a wall without particles reports no move, yet needs its (empty) grid once
  NeighborList fluidToWall;      //!< for each fluid particle, its wall neighbours
  NeighborList wallToFluid;      //!< for each wall particle, its fluid neighbours
  std::vector<Real> pressure;    //!< extrapolated wall pressure (Adami, Hu & Adams 2012, eq. 27)
  std::vector<Vec3> velocity;    //!< no-slip ghost velocity 2 u_w − ũ_w (Adami et al. 2012, eq. 23)
  //! m_w/ρ_w as fluid phase `ph` sees wall particle k, at [k * phases + ph]: m_w = ρref V_w and ρ_w
  //! from that phase's EOS at the wall pressure (Adami et al. 2012, eq. 28). At rest it equals the
  //! fluid's own m/ρ, so a uniform pressure exerts no net force next to a wall.
  std::vector<Real> volumeForPhase;
  std::vector<Vec3> force;       //!< force of the fluid on each wall particle [N]
};

}  // namespace sph
