#include "wall/wall_motion.hpp"

#include <cmath>
#include <numbers>

namespace wall {

RigidKinematics ConstantVelocity::at(Real t) const {
  RigidKinematics k;
  k.displacement = velocity_ * t;
  k.velocity = velocity_;
  return k;
}

RigidKinematics HarmonicTranslation::at(Real t) const {
  const Real w = 2 * std::numbers::pi * frequency_;
  RigidKinematics k;
  k.displacement = amplitude_ * std::sin(w * t);
  k.velocity = amplitude_ * (w * std::cos(w * t));
  k.acceleration = amplitude_ * (-w * w * std::sin(w * t));
  return k;
}

RigidKinematics SteadyRotation::at(Real t) const {
  RigidKinematics k;
  k.rotation = Eigen::AngleAxisd(angularSpeed_ * t, axis_).toRotationMatrix();
  k.angularVelocity = angularSpeed_ * axis_;
  return k;
}

}  // namespace wall
