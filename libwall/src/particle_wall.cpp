#include "wall/particle_wall.hpp"

#include <stdexcept>

namespace wall {

void ParticleWall::add(const Vec3& position, const Vec3& normal, Real volume, int surface, std::optional<Real> depth) {
  if (!(volume > 0)) throw std::invalid_argument("wall '" + name_ + "': particle volume must be positive");
  if (depth && !(*depth >= 0)) throw std::invalid_argument("wall '" + name_ + "': particle depth must be zero or more");
  const Real length = normal.norm();
  if (!(length > 0)) throw std::invalid_argument("wall '" + name_ + "': particle normal must be non-zero");
  position_.push_back(position);
  // A fixed wall keeps no reference placement, velocity or acceleration: its particles never move.
  if (motion_) {
    referencePosition_.push_back(position);
    referenceNormal_.push_back(normal / length);
    velocity_.push_back(Vec3::Zero());
    acceleration_.push_back(Vec3::Zero());
  }
  normal_.push_back(normal / length);
  force_.push_back(Vec3::Zero());
  volume_.push_back(volume);
  surface_.push_back(surface);
  everyDepthKnown_ = everyDepthKnown_ && depth.has_value();
  depth_.push_back(depth.value_or(0));
  moved_ = true;
}

Vec3 ParticleWall::totalFluidForce(int surface) const {
  Vec3 total = Vec3::Zero();
  for (std::size_t k = 0; k < force_.size(); ++k)
    if (surface < 0 || surface_[k] == surface) total += force_[k];
  return total;
}

sph::WallParticlesView ParticleWall::wallParticles() const {
  return {position_, velocity_, acceleration_, normal_, volume_, surface_, depths()};
}

bool ParticleWall::consumeMovedFlag() {
  const bool moved = moved_;
  moved_ = false;
  return moved;
}

void ParticleWall::keepReference() {
  // The placement at t = 0 that a motion moves from: the particles as added, copied once, and
  // their velocity and acceleration (96 B per particle that a fixed wall, most of a tank or a tube
  // bundle, does not pay; sph::WallParticlesView reads empty kinematics as rest).
  if (referencePosition_.size() < position_.size()) {
    referencePosition_ = position_;
    referenceNormal_ = normal_;
    velocity_.assign(position_.size(), Vec3::Zero());
    acceleration_.assign(position_.size(), Vec3::Zero());
  }
}

void ParticleWall::setMotion(std::shared_ptr<const WallMotion> motion, Real now) {
  if (motion) keepReference();
  motion_ = std::move(motion);
  deformation_.reset();
  moveTo(now);
}

void ParticleWall::setDeformation(std::shared_ptr<const WallDeformation> deformation, Real now) {
  if (deformation) keepReference();
  deformation_ = std::move(deformation);
  motion_.reset();
  moveTo(now);
}

void ParticleWall::moveTo(Real time) {
  if (deformation_) {
    deformation_->place(time, referenceNormal_, {position_, velocity_, acceleration_, normal_});
    if (wrap_)
      for (Vec3& x : position_) x = wrap_->wrap(x);
    moved_ = true;
    return;
  }
  if (!motion_) return;
  const RigidKinematics k = motion_->at(time);
  const Vec3 c = motion_->centre();
  for (std::size_t p = 0; p < position_.size(); ++p) {
    const Vec3 r = k.rotation * (referencePosition_[p] - c);
    position_[p] = c + k.displacement + r;
    normal_[p] = k.rotation * referenceNormal_[p];
    velocity_[p] = k.velocity + k.angularVelocity.cross(r);
    acceleration_[p] = k.acceleration + k.angularAcceleration.cross(r) + k.angularVelocity.cross(k.angularVelocity.cross(r));
    if (wrap_) position_[p] = wrap_->wrap(position_[p]);
  }
  moved_ = true;
}

void ParticleWall::advanceToHalfStep(Real time, Real dt) { moveTo(time + 0.5 * dt); }

void ParticleWall::completeStep(Real time, Real dt, std::span<const Vec3> force) {
  receiveForces(force);
  moveTo(time + dt);
}

Real ParticleWall::meanNormalStress(int surface, Real area) const {
  if (!(area > 0)) throw std::invalid_argument("wall '" + name_ + "': surface area must be positive");
  Real sum = 0;
  for (std::size_t k = 0; k < force_.size(); ++k)
    if (surface_[k] == surface) sum -= force_[k].dot(normal_[k]);
  return sum / area;
}

void ParticleWall::receiveForces(std::span<const Vec3> force) {
  if (force.size() != force_.size()) throw std::logic_error("wall '" + name_ + "': force array has the wrong size");
  std::copy(force.begin(), force.end(), force_.begin());
}

}  // namespace wall
