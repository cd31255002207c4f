#pragma once
//! A wall made of particles: the libwall side of sph::WallCoupling.
//!
//! This is the one wall-particle store of libwall. Boxes and planes fill it now (wall/primitives.hpp);
//! STL parts and prescribed or free motion build on it in later issues. The wall keeps the last force
//! the fluid put on each of its particles, for diagnostics (total load per surface).
#include <span>
#include <string>
#include <vector>

#include "sph/wall_coupling.hpp"

namespace wall {

using sph::Real;
using sph::Vec3;

class ParticleWall : public sph::WallCoupling {
 public:
  explicit ParticleWall(std::string name = "wall") : name_(std::move(name)) {}

  //! Adds one fixed wall particle; `normal` (normalised here) points from the solid into the fluid.
  void add(const Vec3& position, const Vec3& normal, Real volume, int surface);

  const std::string& name() const { return name_; }
  std::size_t size() const { return position_.size(); }
  std::span<const Vec3> positions() const { return position_; }
  std::span<const Vec3> normals() const { return normal_; }
  std::span<const int> surfaces() const { return surface_; }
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
  std::string name_;
  std::vector<Vec3> position_, velocity_, acceleration_, normal_, force_;
  std::vector<Real> volume_;
  std::vector<int> surface_;
  bool moved_ = true;
};

}  // namespace wall
