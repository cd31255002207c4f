#pragma once
//! The coupling interface between the fluid (libsph) and walls (libwall, or a test's own wall).
//!
//! The fluid sees a wall only as a set of wall particles — position, velocity, acceleration, volume,
//! outward normal and surface id — and hands back the force the fluid exerts on each of them. It
//! never learns how the wall moves; the wall never learns which fluid model runs.
//!
//! Order inside one time step t -> t + dt (docs/ARCHITECTURE.md, "One time step"):
//!   1. advanceToHalfStep(t, dt): the wall takes its state at t + dt/2;
//!   2. the fluid reads wallParticles() and evaluates its forces there;
//!   3. completeStep(t, dt, forces): the wall receives the force on each wall particle at t + dt/2
//!      and takes its state at t + dt.
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/types.hpp"

namespace sph {

//! Read-only view of a wall's particles; valid until the wall next moves.
struct WallParticlesView {
  std::span<const Vec3> position;      //!< [m]
  //! [m/s]; empty for a wall at rest (every particle zero), which then stores none: a fixed tank
  //! or tube bundle is most of a scene's particles.
  std::span<const Vec3> velocity;
  std::span<const Vec3> acceleration;  //!< [m/s²], enters the wall-pressure extrapolation; empty at rest
  std::span<const Vec3> normal;        //!< unit, pointing out of the solid into the fluid
  std::span<const Real> volume;        //!< [m³] (m² in 2D)
  std::span<const int> surface;        //!< surface id (one wettability per surface)
  //! [m] how deep each particle lies below the wall's surface along its normal, so that the surface
  //! point it stands for is position + depth × normal; empty if the wall does not know (then the fluid
  //! cannot tell when a particle has crossed the surface, and does not check).
  std::span<const Real> depth = {};

  std::size_t size() const { return position.size(); }
  Vec3 velocityOf(std::size_t k) const { return velocity.empty() ? Vec3::Zero() : velocity[k]; }
  Vec3 accelerationOf(std::size_t k) const { return acceleration.empty() ? Vec3::Zero() : acceleration[k]; }
};

//! What a wall must carry across a restart beyond what its scene rebuilds (a free body's motion,
//! its contact springs): named arrays of numbers, stored in the checkpoint file as they are. Integers
//! below 2^53 (indices, counts) are exact in them.
struct WallState {
  std::map<std::string, std::vector<Real>> arrays;
  bool empty() const { return arrays.empty(); }
  //! The array `name`, which must hold `size` numbers; else std::invalid_argument naming `owner`
  //! ("free bodies") and what is missing or how long it is.
  const std::vector<Real>& array(const std::string& name, std::size_t size, const std::string& owner) const {
    const auto found = arrays.find(name);
    if (found == arrays.end()) throw std::invalid_argument(owner + ": the restart has no array '" + name + "'");
    if (found->second.size() != size)
      throw std::invalid_argument(owner + ": array '" + name + "' holds " + std::to_string(found->second.size()) +
                                  " numbers, the scene's need " + std::to_string(size));
    return found->second;
  }
};

class WallCoupling {
 public:
  virtual ~WallCoupling() = default;

  virtual WallParticlesView wallParticles() const = 0;
  //! True if the particles moved since the last call of this function (the fluid then rebins them).
  virtual bool consumeMovedFlag() = 0;

  //! Step 1 above; a fixed wall does nothing.
  virtual void advanceToHalfStep(Real time, Real dt) = 0;
  //! Step 3 above. `force` has one entry per wall particle: the force [N] the fluid exerts on it
  //! (pressure, viscous, artificial viscosity and the pairwise force), equal and opposite to the reaction the fluid received.
  virtual void completeStep(Real time, Real dt, std::span<const Vec3> force) = 0;
  //! Forces from an evaluation that is not part of a step (the start-up evaluation at t0).
  virtual void receiveForces(std::span<const Vec3> force) = 0;

  //! Empty for a wall the scene rebuilds exactly: fixed, or moved as a function of time.
  virtual WallState saveState() const { return {}; }
  //! Takes a state saveState() returned, in a run built from the same scene; throws
  //! std::invalid_argument naming what does not fit.
  virtual void restoreState(const WallState& state) {
    if (!state.empty()) throw std::invalid_argument("this wall keeps no state, but the restart holds some");
  }
};

}  // namespace sph
