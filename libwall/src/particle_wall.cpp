#include "wall/particle_wall.hpp"

#include <stdexcept>

namespace wall {

void ParticleWall::add(const Vec3& position, const Vec3& normal, Real volume, int surface) {
  if (!(volume > 0)) throw std::invalid_argument("wall '" + name_ + "': particle volume must be positive");
  const Real length = normal.norm();
  if (!(length > 0)) throw std::invalid_argument("wall '" + name_ + "': particle normal must be non-zero");
  position_.push_back(position);
  velocity_.push_back(Vec3::Zero());
  acceleration_.push_back(Vec3::Zero());
  normal_.push_back(normal / length);
  force_.push_back(Vec3::Zero());
  volume_.push_back(volume);
  surface_.push_back(surface);
  moved_ = true;
}

Vec3 ParticleWall::totalFluidForce(int surface) const {
  Vec3 total = Vec3::Zero();
  for (std::size_t k = 0; k < force_.size(); ++k)
    if (surface < 0 || surface_[k] == surface) total += force_[k];
  return total;
}

sph::WallParticlesView ParticleWall::wallParticles() const {
  return {position_, velocity_, acceleration_, normal_, volume_, surface_};
}

bool ParticleWall::consumeMovedFlag() {
  const bool moved = moved_;
  moved_ = false;
  return moved;
}

void ParticleWall::advanceToHalfStep(Real, Real) {}

void ParticleWall::completeStep(Real, Real, std::span<const Vec3> force) { receiveForces(force); }

void ParticleWall::receiveForces(std::span<const Vec3> force) {
  if (force.size() != force_.size()) throw std::logic_error("wall '" + name_ + "': force array has the wrong size");
  std::copy(force.begin(), force.end(), force_.begin());
}

}  // namespace wall
