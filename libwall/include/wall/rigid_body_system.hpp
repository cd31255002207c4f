#pragma once
//! Free rigid bodies as walls (issue #8): the libwall side of sph::WallCoupling for walls that move
//! under the fluid's forces, gravity and DEM contacts. The fluid sees their particles like any other
//! wall particles (position, velocity, acceleration, normal, volume, surface); it never learns that
//! they are free.
//!
//! Order inside one fluid step t → t + Δt (the coupling's, docs/ARCHITECTURE.md):
//!  1. advanceToHalfStep: each body is predicted to t + Δt/2 as the fluid is, x* = x + Δt/2 v,
//!     v* = v + Δt/2 a(t) with the load of the last step; its particles move there.
//!  2. The fluid evaluates and hands back the force on every particle.
//!  3. completeStep: the fluid's force and torque on each body, taken at t + Δt/2, are held constant
//!     over the step; from the state at t the bodies advance in n velocity-Verlet sub-steps with
//!     gravity and the contacts evaluated at every sub-step. n follows the contact time
//!     π √(m / (N k_n)) / 40 of the stiffest group of touching candidates (N of them), so a stiff
//!     contact never sets the fluid's Δt. The fluid's impulse on a body is exactly Δt F, the
//!     opposite of the fluid's: fluid + bodies keep their momentum to round-off without gravity.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sph/wall_coupling.hpp"
#include "wall/dem_contact.hpp"
#include "wall/particle_wall.hpp"
#include "wall/rigid_body.hpp"

namespace wall {

class RigidBodySystem : public sph::WallCoupling {
 public:
  RigidBodySystem(const ContactLaw& contact, const Vec3& gravity);

  //! Adds a body made of `shape`'s particles as placed at t = 0; returns its index. A particle takes
  //! part in contacts if it is on the outer layer: no particle of the body within dx/2 of x + dx n.
  std::size_t addBody(const std::string& name, const MassProperties& mass, const ParticleWall& shape,
                      const Joint& joint = {});
  //! A fixed surface the bodies can touch (not owned beyond the shared pointer).
  void addSurface(std::shared_ptr<const ContactSurface> surface);

  std::size_t bodyCount() const { return bodies_.size(); }
  const RigidBody& body(std::size_t b) const { return bodies_[b].body; }
  RigidBody& body(std::size_t b) { return bodies_[b].body; }
  const std::string& bodyName(std::size_t b) const { return bodies_[b].name; }
  //! The fluid's force and torque (about the body's rotation centre) from the latest evaluation.
  Vec3 fluidForce(std::size_t b) const { return bodies_[b].fluidForce; }
  Vec3 fluidTorque(std::size_t b) const { return bodies_[b].fluidTorque; }
  //! The contact force and torque at the end of the latest sub-step.
  Vec3 contactForce(std::size_t b) const { return bodies_[b].contactForce; }
  std::size_t contactParticleCount(std::size_t b) const;
  //! Sub-steps the latest completeStep took, and the particle contacts closed at its end.
  int lastSubsteps() const { return lastSubsteps_; }
  std::size_t openContacts() const { return springs_.size(); }

  //! Moves the bodies without fluid from t to t + dt (DEM-only runs and tests).
  void advance(Real time, Real dt);

  //! What a restart needs beyond the scene: body states, the last loads and the contact springs.
  struct Snapshot {
    std::vector<RigidBodyState> bodies;
    std::vector<Vec3> fluidForce, fluidTorque, contactForce, contactTorque;
    TangentialSprings springs;
  };
  Snapshot snapshot() const;
  //! Throws std::invalid_argument if the snapshot holds another number of bodies.
  void restore(const Snapshot& s);

  // sph::WallCoupling
  sph::WallParticlesView wallParticles() const override;
  bool consumeMovedFlag() override;
  void advanceToHalfStep(Real time, Real dt) override;
  void completeStep(Real time, Real dt, std::span<const Vec3> force) override;
  void receiveForces(std::span<const Vec3> force) override;

 private:
  struct Body {
    std::string name;
    RigidBody body;
    std::size_t first = 0, count = 0;       //!< its particles in the arrays below
    Real reach = 0;                         //!< farthest contact particle from the rotation centre at t = 0
    Real contactMass = 0;                   //!< effective mass at the farthest contact point, for the sub-step
    Vec3 fluidForce = Vec3::Zero(), fluidTorque = Vec3::Zero();
    Vec3 contactForce = Vec3::Zero(), contactTorque = Vec3::Zero();
  };
  //! A pair that may touch during this step: particle i with particle j (another body's) or with a surface.
  struct Candidate {
    std::uint32_t i, j;
    int otherBody;   //!< −1 for a surface, j then indexes surfaces_
    int group;       //!< (body, other) pairs share one group: its size is N for the damping
  };

  Vec3 load(const Body& b) const { return b.fluidForce + b.contactForce + b.body.weight(gravity_); }
  Vec3 loadTorque(const Body& b) const { return b.fluidTorque + b.contactTorque + b.body.weightTorque(gravity_); }
  void placeParticles();
  void takeFluidForces(std::span<const Vec3> force);
  void findCandidates(Real dt);
  int substepsFor(Real dt) const;
  void computeContacts(Real h);

  ContactLaw contact_;
  Vec3 gravity_;
  std::vector<Body> bodies_;
  std::vector<std::shared_ptr<const ContactSurface>> surfaces_;
  std::vector<int> owner_;
  std::vector<std::uint32_t> contactParticles_;
  std::vector<Vec3> reference_, referenceNormal_, position_, normal_, velocity_, acceleration_, force_;
  std::vector<Real> volume_;
  std::vector<int> surface_;
  std::vector<RigidBodyState> stepStart_;
  std::vector<Candidate> candidates_;
  std::vector<int> groupSize_;
  std::vector<Real> groupMass_;
  TangentialSprings springs_;
  int lastSubsteps_ = 0;
  bool moved_ = true;
};

}  // namespace wall
