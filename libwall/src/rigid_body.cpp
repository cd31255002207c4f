#include "wall/rigid_body.hpp"

#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace wall {

namespace {
Eigen::Quaterniond turn(const Vec3& rotationVector) {
  const Real angle = rotationVector.norm();
  if (angle == 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotationVector / angle));
}
}  // namespace

RigidBody::RigidBody(const MassProperties& mass, const Joint& joint) : mass_(mass), joint_(joint) {
  if (!(mass.mass > 0)) throw std::invalid_argument("rigid body: mass must be positive");
  if (joint_.kind == Joint::Kind::Hinge) {
    if (!(joint_.axis.norm() > 0)) throw std::invalid_argument("rigid body: the hinge axis must be non-zero");
    joint_.axis.normalize();
  }
  bodyInertia_ = joint_.kind == Joint::Kind::Free ? mass.inertia : mass.inertiaAbout(joint_.point);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(bodyInertia_);
  if (!(eig.eigenvalues().minCoeff() > 0))
    throw std::invalid_argument("rigid body: the inertia tensor about its rotation centre is not positive definite");
  bodyInverseInertia_ = bodyInertia_.inverse();
  hingeInertia_ = joint_.axis.dot(bodyInertia_ * joint_.axis);
  state_.centre = mass.centre;
}

Eigen::Matrix3d RigidBody::worldInverseInertia(const Eigen::Quaterniond& q) const {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return r * bodyInverseInertia_ * r.transpose();
}

Vec3 RigidBody::angularVelocityFor(const Eigen::Quaterniond& q, const Vec3& angularMomentum) const {
  // About a fixed axis the inertia does not change as the body turns: ω = (a·L / a·J a) a.
  if (joint_.kind == Joint::Kind::Hinge) return joint_.axis.dot(angularMomentum) / hingeInertia_ * joint_.axis;
  return worldInverseInertia(q) * angularMomentum;
}

Vec3 RigidBody::angularVelocity() const { return angularVelocityFor(state_.orientation, state_.angularMomentum); }

Vec3 RigidBody::centreVelocity() const {
  if (joint_.kind == Joint::Kind::Free) return state_.velocity;
  return angularVelocity().cross(state_.centre - joint_.point);
}

void RigidBody::setVelocity(const Vec3& velocity, const Vec3& angularVelocity) {
  const Eigen::Matrix3d r = rotation();
  Vec3 w = angularVelocity;
  if (joint_.kind == Joint::Kind::Hinge) w = joint_.axis.dot(w) * joint_.axis;
  state_.angularMomentum = r * bodyInertia_ * r.transpose() * w;
  state_.velocity = joint_.kind == Joint::Kind::Free ? velocity : w.cross(state_.centre - joint_.point);
}

Vec3 RigidBody::angularAcceleration(const Vec3& torque) const {
  if (joint_.kind == Joint::Kind::Hinge) return joint_.axis.dot(torque) / hingeInertia_ * joint_.axis;
  // Euler's equations in world axes: I ω̇ = τ − ω × (I ω), L = I ω.
  return worldInverseInertia(state_.orientation) * (torque - angularVelocity().cross(state_.angularMomentum));
}

Vec3 RigidBody::accelerationAt(const Vec3& x, const Vec3& force, const Vec3& torque) const {
  const Vec3 w = angularVelocity();
  const Vec3 r = x - rotationCentre();
  const Vec3 origin = joint_.kind == Joint::Kind::Free ? Vec3(force / mass_.mass) : Vec3::Zero();
  return origin + angularAcceleration(torque).cross(r) + w.cross(w.cross(r));
}

void RigidBody::kick(Real h, const Vec3& force, const Vec3& torque) {
  if (joint_.kind == Joint::Kind::Free) state_.velocity += h / mass_.mass * force;
  state_.angularMomentum += h * torque;
  if (joint_.kind == Joint::Kind::Hinge) state_.angularMomentum = joint_.axis.dot(state_.angularMomentum) * joint_.axis;
}

void RigidBody::drift(Real h) {
  const Eigen::Quaterniond q0 = state_.orientation;
  // Implicit midpoint: ω at the orientation half-way through the turn it makes.
  Vec3 w = angularVelocityFor(q0, state_.angularMomentum);
  if (joint_.kind != Joint::Kind::Hinge)
    for (int sweep = 0; sweep < 3; ++sweep) w = angularVelocityFor((turn(0.5 * h * w) * q0).normalized(), state_.angularMomentum);
  state_.orientation = (turn(h * w) * q0).normalized();
  if (joint_.kind == Joint::Kind::Free) {
    state_.centre += h * state_.velocity;
  } else {
    state_.centre = joint_.point + rotation() * (mass_.centre - joint_.point);
    state_.velocity = centreVelocity();
  }
}

Real RigidBody::kineticEnergy() const {
  const Real rotational = 0.5 * angularVelocity().dot(state_.angularMomentum);
  if (joint_.kind != Joint::Kind::Free) return rotational;  // about a fixed point the whole motion is rotation
  return rotational + 0.5 * mass_.mass * state_.velocity.squaredNorm();
}

}  // namespace wall
