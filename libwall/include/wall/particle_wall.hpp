#pragma once
//! A wall made of particles: the libwall side of sph::WallCoupling.
//!
//! This is the one wall-particle store of libwall: boxes and planes (wall/primitives.hpp) and STL parts
//! (wall/mesh_wall.hpp) fill it; it is fixed, follows a prescribed motion, or is a free body's
//! (wall/rigid_body_system.hpp drives it through a WallMotion that reads the body). The wall keeps the last force
//! the fluid put on each of its particles, for diagnostics (total load per surface).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sph/domain.hpp"
#include "sph/wall_coupling.hpp"
#include "wall/wall_motion.hpp"

namespace wall {

using sph::Real;
using sph::Vec3;

class ParticleWall : public sph::WallCoupling {
 public:
  explicit ParticleWall(std::string name = "wall") : name_(std::move(name)) {}

  //! Adds one wall particle at its place at t = 0; `normal` (normalised here) points from the solid
  //! into the fluid, and `depth` ≥ 0 is its distance below the surface along it. A wall with any
  //! particle added without a depth reports none (sph::WallParticlesView::depth).
  void add(const Vec3& position, const Vec3& normal, Real volume, int surface, std::optional<Real> depth = std::nullopt);
  //! Forgets the depths, which turns the no-penetration guard (sph/wall_crossing.hpp) off for this
  //! wall: for studies of what the wall's forces alone hold.
  void forgetDepths() { everyDepthKnown_ = false; }

  //! Makes the wall follow a prescribed motion (fixed when none is set); its particles take their
  //! place, velocity and acceleration from it at the half and the full step. Placed at t = `now`.
  void setMotion(std::shared_ptr<const WallMotion> motion, Real now = 0);
  //! Makes the wall deform: each particle placed by `deformation` (a deformable body's surface);
  //! replaces a motion. Placed at t = `now`.
  void setDeformation(std::shared_ptr<const WallDeformation> deformation, Real now = 0);
  //! Wraps the particles into the domain's periodic axes after each move (a belt or a plate that
  //! slides in its own plane through a periodic box).
  void wrapInto(const sph::Domain& domain) { wrap_ = domain; }
  //! Places the wall at time t (the coupling calls this; tests and restarts may too).
  void moveTo(Real time);
  //! Velocity of each particle; empty for a fixed wall (at rest).
  std::span<const Vec3> velocities() const { return velocity_; }
  //! The prescribed motion, or nullptr for a fixed or deforming wall.
  const WallMotion* motion() const { return motion_.get(); }
  bool deforms() const { return deformation_ != nullptr; }
  const WallDeformation* deformation() const { return deformation_.get(); }
  //! The particles' places at t = 0 (a moving wall's reference; empty for a fixed wall).
  std::span<const Vec3> referencePositions() const { return referencePosition_; }
  //! Sum of −F·n over the particles of `surface`, divided by its wetted area: the mean normal stress
  //! the fluid puts on that surface [Pa] (area from the part's mesh, e.g. WallMesh::area).
  Real meanNormalStress(int surface, Real area) const;

  const std::string& name() const { return name_; }
  std::size_t size() const { return position_.size(); }
  std::span<const Vec3> positions() const { return position_; }
  std::span<const Vec3> normals() const { return normal_; }
  std::span<const int> surfaces() const { return surface_; }
  //! Each particle's depth below the surface; empty unless every particle was added with one.
  std::span<const Real> depths() const { return everyDepthKnown_ ? std::span<const Real>(depth_) : std::span<const Real>(); }
  //! Force of the fluid on each particle from the latest evaluation [N].
  std::span<const Vec3> fluidForce() const { return force_; }
  //! Sum of fluidForce() over the particles of `surface` (all surfaces if surface < 0).
  Vec3 totalFluidForce(int surface = -1) const;

  // sph::WallCoupling
  sph::WallParticlesView wallParticles() const override;
  bool consumeMovedFlag() override;
  void advanceToHalfStep(Real time, Real dt) override;
  void completeStep(Real time, Real dt, std::span<const Vec3> force) override;
  void receiveForces(std::span<const Vec3> force) override;

 private:
  void keepReference();

  std::string name_;
  std::vector<Vec3> position_, normal_, force_;
  // At t = 0, and the kinematics: all empty until a motion is set.
  std::vector<Vec3> referencePosition_, referenceNormal_, velocity_, acceleration_;
  std::shared_ptr<const WallMotion> motion_;
  std::shared_ptr<const WallDeformation> deformation_;
  std::optional<sph::Domain> wrap_;
  std::vector<Real> volume_, depth_;
  std::vector<int> surface_;
  bool everyDepthKnown_ = true;
  bool moved_ = true;
};

}  // namespace wall
