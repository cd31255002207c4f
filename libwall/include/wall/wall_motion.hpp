#pragma once
//! Prescribed rigid motion of a wall: x(t) = c + d(t) + R(t) (x0 − c), with x0 the particle's place at
//! t = 0 and c a fixed reference point. The fluid sees each wall particle's velocity and acceleration
//! from it (u = ḋ + ω × r, a = d̈ + α × r + ω × (ω × r), r = x − c − d), which the Adami wall pressure
//! and the no-slip condition need.
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "sph/types.hpp"

namespace wall {

using sph::Real;
using sph::Vec3;

struct RigidKinematics {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  //!< R(t)
  Vec3 displacement = Vec3::Zero();                        //!< d(t)
  Vec3 velocity = Vec3::Zero();                            //!< ḋ
  Vec3 acceleration = Vec3::Zero();                        //!< d̈
  Vec3 angularVelocity = Vec3::Zero();                     //!< ω
  Vec3 angularAcceleration = Vec3::Zero();                 //!< α = ω̇
};

class WallMotion {
 public:
  explicit WallMotion(const Vec3& centre = Vec3::Zero()) : centre_(centre) {}
  virtual ~WallMotion() = default;
  virtual RigidKinematics at(Real time) const = 0;
  const Vec3& centre() const { return centre_; }

 private:
  Vec3 centre_;
};

//! A motion that is no rigid transform (a deformable wall, wall/deformable_body_system.hpp): it
//! places each particle itself, from the particles' places and normals at t = 0.
class WallDeformation {
 public:
  virtual ~WallDeformation() = default;
  struct Placement {
    std::span<Vec3> position, velocity, acceleration, normal;
  };
  virtual void place(Real time, std::span<const Vec3> referenceNormal, const Placement& out) const = 0;
  //! Where points of the solid at t = 0 (a part's mesh vertices, for output) are now.
  virtual std::vector<Vec3> deformedPoints(std::span<const Vec3> reference) const = 0;
};

//! d = v t.
class ConstantVelocity : public WallMotion {
 public:
  explicit ConstantVelocity(const Vec3& velocity) : velocity_(velocity) {}
  RigidKinematics at(Real t) const override;

 private:
  Vec3 velocity_;
};

//! d = A sin(2π f t): a shaker table, a vibrating tube.
class HarmonicTranslation : public WallMotion {
 public:
  HarmonicTranslation(const Vec3& amplitude, Real frequency) : amplitude_(amplitude), frequency_(frequency) {}
  RigidKinematics at(Real t) const override;

 private:
  Vec3 amplitude_;
  Real frequency_;
};

//! Rotation about the axis through `centre` at constant angular velocity ω (rad/s, right-handed).
class SteadyRotation : public WallMotion {
 public:
  SteadyRotation(const Vec3& centre, const Vec3& axis, Real angularSpeed)
      : WallMotion(centre), axis_(axis.normalized()), angularSpeed_(angularSpeed) {}
  RigidKinematics at(Real t) const override;

 private:
  Vec3 axis_;
  Real angularSpeed_;
};

}  // namespace wall
