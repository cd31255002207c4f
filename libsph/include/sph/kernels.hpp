#pragma once
//! Smoothing kernels W(r, h) and their gradients, in 2D and 3D.
//!
//! Convention used everywhere in pfsph: h is the smoothing length, q = r/h, and both kernels here
//! have compact support of radius 2h. The default is Wendland C2 with h = 1.4 dx (support 2.8 dx; SolverSettings::smoothingLengthRatio).
//!
//! References:
//!  - Wendland, Adv. Comput. Math. 4 (1995) 389; normalisation as in Dehnen & Aly, MNRAS 425 (2012) 1068.
//!  - Monaghan & Lattanzio, Astron. Astrophys. 149 (1985) 135 (cubic B-spline).
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sph/types.hpp"

namespace sph {

enum class KernelType { WendlandC2, CubicSpline };

//! A kernel evaluator for one type, dimension and smoothing length. Cheap to copy; the force loops
//! take it by value so that the compiler can inline W and dW/dr.
class Kernel {
 public:
  Kernel(KernelType type, int dimension, Real smoothingLength);

  KernelType type() const { return type_; }
  int dimension() const { return dim_; }
  Real smoothingLength() const { return h_; }
  //! Radius beyond which W = 0 (2h for both kernels here).
  Real supportRadius() const { return 2 * h_; }
  //! The constant factor of W (σ_d / h^d), for code that evaluates W outside this class.
  Real normalisationFactor() const { return norm_; }

  Real value(Real r) const {
    const Real q = r * invH_;
    if (q >= 2) return 0;
    if (type_ == KernelType::WendlandC2) {
      const Real t = 1 - Real(0.5) * q;
      const Real t2 = t * t;
      return norm_ * t2 * t2 * (2 * q + 1);
    }
    if (q < 1) return norm_ * (1 - Real(1.5) * q * q + Real(0.75) * q * q * q);
    const Real t = 2 - q;
    return norm_ * Real(0.25) * t * t * t;
  }

  //! dW/dr at distance r.
  Real derivative(Real r) const {
    const Real q = r * invH_;
    if (q >= 2) return 0;
    if (type_ == KernelType::WendlandC2) {
      // d/dq [(1-q/2)^4 (2q+1)] = -5 q (1-q/2)^3
      const Real t = 1 - Real(0.5) * q;
      return norm_ * invH_ * (-5 * q * t * t * t);
    }
    if (q < 1) return norm_ * invH_ * (-3 * q + Real(2.25) * q * q);
    const Real t = 2 - q;
    return norm_ * invH_ * (Real(-0.75) * t * t);
  }

  //! dW/dr divided by r; finite at r = 0 for Wendland C2 (the cubic spline's is too). Multiplying
  //! it by r_ij = x_i - x_j gives the gradient with respect to x_i without a division by r.
  Real derivativeOverR(Real r) const {
    const Real q = r * invH_;
    if (q >= 2) return 0;
    if (type_ == KernelType::WendlandC2) {
      const Real t = 1 - Real(0.5) * q;
      return norm_ * invH_ * invH_ * (-5 * t * t * t);
    }
    if (q < 1) return norm_ * invH_ * invH_ * (-3 + Real(2.25) * q);
    const Real t = 2 - q;
    return r > 0 ? norm_ * invH_ * (Real(-0.75) * t * t) / r : 0;
  }

  //! Gradient of W with respect to x_i, for r_ij = x_i - x_j.
  Vec3 gradient(const Vec3& rij) const { return derivativeOverR(rij.norm()) * rij; }

 private:
  KernelType type_;
  int dim_;
  Real h_, invH_, norm_;
};

//! Σ_j W(|x_i − x_j|) dx^d over an infinite cubic (square in 2D) lattice of spacing dx, x_i on the
//! lattice. It is not exactly 1 at small supports (1.00454 for Wendland C2 at h = 1.4 dx in 3D, 1.0095 at 1.3 dx), so
//! the summation density of a particle at rest on the lattice is ρ0 times this sum.
Real latticeKernelSum(const Kernel& kernel, Real dx);

//! Values of the discrete pressure-gradient and Morris viscous operators on the rest lattice, relative
//! to the exact ∇p/ρ0 and ν∇²u (with the rest density ρ0 S in V_j = m/ρ_j and 1/ρ_i):
//!   pressure = −(1/d) Σ_j dx^d r_j W'(r_j) / S²,   viscous = −(1/d) Σ_j dx^d r_j³ W'(r_j)/(r_j² + η²) / S².
//! Like the kernel sum S for the density, they differ from 1 by a few per cent at small supports
//! (pressure 0.9825, viscous 0.9729 for Wendland C2 at h = 1.4 dx in 3D); the momentum equation divides
//! by them so that both operators are exact on the rest lattice.
struct LatticeOperatorScales {
  Real pressure = 1;
  Real viscous = 1;
};
LatticeOperatorScales latticeOperatorScales(const Kernel& kernel, Real dx, Real eta);

KernelType kernelTypeFromName(const std::string& name);
std::string kernelName(KernelType type);

}  // namespace sph
