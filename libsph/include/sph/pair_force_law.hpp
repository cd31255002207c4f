#pragma once
//! The pair law of Pairwise-Force SPH, written once: the force profile f(r) of
//!   F_ij = s_ab f(r_ij) r̂_ij   for r ≤ H   (H: the pairwise-force cutoff; seed eq. 7 for the cosine),
//! its potential, and the moments that give λ of seed eq. (10). Every place that evaluates the pair
//! force (the scalar and AVX2 force rows, the near-wall pass, the pair virial, the pair energy)
//! instantiates PairForceLaw::forceOverDistance, for `double` or for a SIMD lane type.
//!
//! Profiles:
//! - Cosine, cos(3π r / (2H)) (Tartakovsky & Panchenko 2016): repulsive below H/3, attractive beyond,
//!   with a kink at H (its slope there is 3π/(2H), so the force switches off abruptly);
//! - Quartic, p(q) = (1 − q)² (1 + 2q + c q²), q = r/H, c = −(1 + 2 q0)/q0² (the polynomial family of
//!   Whebell et al., JFM 2025, arXiv 2412.03810): p(0) = 1, p'(0) = 0, p(q0) = 0, and p = p' = 0 at
//!   H, so the force and its slope vanish at the cutoff. q0 = 1/3 puts its zero where the cosine's is.
//! - Attractive, −q (1 − q)³, the gradient of a Wendland C2 kernel of support H: cohesion without a
//!   repulsive core (the van der Waals attraction of Nugent & Posch, Phys. Rev. E 62, 2000), so the
//!   liquid's own pressure is its only short-range repulsion. Zero with its slope at r = 0 and, with
//!   two more derivatives, at H.
//!
//! The generic code below is written over a lane type L with arithmetic operators and the free
//! functions mulAdd, negMulAdd, floorOf, select, lessThan, greaterThan, equalTo, maskAnd and maskOr:
//! for `double` they are defined here (templates, so that nothing is emitted unless used), and the
//! AVX2 translation unit defines them for its four-lane type, found by argument-dependent lookup. That
//! unit instantiates the laws only for its lane type, so no scalar function is compiled there with
//! AVX2 instructions (src/fluid_rows_simd.hpp explains why that matters).
#include <array>
#include <concepts>
#include <stdexcept>

namespace sph {

// Scalar lane operations: a*b + c unfused, as the scalar code has always rounded.
template <std::floating_point T> inline T mulAdd(T a, T b, T c) { return a * b + c; }
template <std::floating_point T> inline T negMulAdd(T a, T b, T c) { return c - a * b; }
template <std::floating_point T> inline T floorOf(T a) {
  const T truncated = static_cast<T>(static_cast<long long>(a));
  return truncated > a ? truncated - 1 : truncated;
}
template <std::floating_point T> inline T select(bool mask, T ifTrue, T ifFalse) { return mask ? ifTrue : ifFalse; }
template <std::floating_point T> inline bool lessThan(T a, T b) { return a < b; }
template <std::floating_point T> inline bool greaterThan(T a, T b) { return a > b; }
template <std::floating_point T> inline bool equalTo(T a, T b) { return a == b; }
inline bool maskAnd(bool a, bool b) { return a && b; }
inline bool maskOr(bool a, bool b) { return a || b; }

enum class PairForceProfile {
  Cosine,   //!< cos(3π r/(2H)), seed eq. (7)
  Quartic,  //!< (1 − q)² (1 + 2q + c q²), zero at q0 (Whebell et al. 2025)
  Attractive,  //!< −q (1 − q)³, attraction only (Nugent & Posch 2000)
};

//! One pair law: a profile at a cutoff. Cheap to copy; the force loops take it by value.
class PairForceLaw {
 public:
  PairForceLaw() = default;
  //! `repulsiveCore` is q0 of the quartic (its force changes sign at q0 H), in (0, 1); the cosine's
  //! is 1/3 by its form and the argument must be 1/3 for it; the attractive profile ignores it.
  PairForceLaw(PairForceProfile profile, double cutoff, double repulsiveCore = 1.0 / 3)
      : profile_(profile), cutoff_(cutoff), inverseCutoff_(cutoff > 0 ? 1 / cutoff : 0), repulsiveCore_(repulsiveCore) {
    if (!(cutoff >= 0)) throw std::invalid_argument("pairwise-force cutoff must not be negative");
    if (!(repulsiveCore > 0 && repulsiveCore < 1))
      throw std::invalid_argument("the pair force's repulsive core must lie strictly between 0 and the cutoff");
    if (profile == PairForceProfile::Cosine && !(repulsiveCore > 0.3333333 && repulsiveCore < 0.3333334))
      throw std::invalid_argument("the cosine pair force changes sign at H/3 by its form");
    if (profile == PairForceProfile::Attractive) {
      // −q (1 − q)³ = −q + 3q² − 3q³ + q⁴
      polynomial_ = {0, -1, 3, -3, 1};
      return;
    }
    const double q0 = repulsiveCore;
    const double c = -(1 + 2 * q0) / (q0 * q0);
    // (1 − q)² (1 + 2q + c q²) = 1 + (c − 3) q² + (2 − 2c) q³ + c q⁴
    polynomial_ = {1, 0, c - 3, 2 - 2 * c, c};
  }

  PairForceProfile profile() const { return profile_; }
  double cutoff() const { return cutoff_; }
  double repulsiveCore() const { return repulsiveCore_; }

  //! f(r) per unit strength (positive = repulsive) for 0 ≤ r ≤ H; callers mask r > H.
  template <class L> L shape(L r) const {
    if (profile_ == PairForceProfile::Cosine) return cosineShape(r);
    const L q = r * L(inverseCutoff_);
    const auto& a = polynomial_;
    return mulAdd(mulAdd(mulAdd(mulAdd(L(a[4]), q, L(a[3])), q, L(a[2])), q, L(a[1])), q, L(a[0]));
  }

  //! s f(r)/r for 0 < r < H, exactly 0 elsewhere: the factor of r_ij in the pair force. The one
  //! expression every pair-force site evaluates.
  template <class L> L forceOverDistance(L strength, L r) const {
    const auto within = maskAnd(lessThan(r, L(cutoff_)), greaterThan(r, L(0)));
    const L safeR = select(within, r, L(1));
    return select(within, strength * shape(safeR) / safeR, L(0));
  }

  //! U(r) per unit strength [m] with F = −dU/dr and U(H) = 0; 0 beyond H.
  double potential(double r) const;

  //! λ of seed eq. (10) for a flat interface with pair correlation 1:
  //!   3D: −(π/8) ∫₀ᴴ r⁴ f(r) dr,   2D: −(1/3) ∫₀ᴴ r³ f(r) dr.
  double lambda(int dimension) const;

  //! The bulk pressure that the pairs' cohesion takes off a uniform liquid of pair correlation 1,
  //! per unit s n² (the virial: 3D (2π/3) ∫₀ᴴ r³ f dr, 2D (π/2) ∫₀ᴴ r² f dr; negative for a cohesive
  //! law). A drop's interior sits at −s n² × this (plus the Laplace pressure): the pressure its
  //! equation of state must hold (7.06 σ/H for the cosine in 3D).
  double virial(int dimension) const;

 private:
  // cos(3π r/(2H)) without libm (the pair loops call it for every pair within H, about 250 per
  // particle at H = 4 dx, and the libm call took a quarter of a run): θ ∈ [0, 3π/2] is reduced by
  // the nearest multiple k π/2 (π/2 in two parts, fdlibm's split, so t is exact to ~1e-20) to
  // |t| ≤ π/4, where Taylor polynomials of degree 16 (cos) and 17 (sin) are within 3e-18 of the
  // series; cos θ is then ±cos t or ±sin t. Within a few 1e-16 of std::cos on [0, H].
  template <class L> L cosineShape(L r) const {
    constexpr double pi = 3.14159265358979323846;
    constexpr double halfPiHigh = 1.57079632673412561417e+00, halfPiLow = 6.07710050650619224932e-11;
    const L theta = r * L(1.5 * pi * inverseCutoff_);
    const L k = floorOf(mulAdd(theta, L(2 / pi), L(0.5)));  // nearest quadrant, 0..3
    const L t = negMulAdd(k, L(halfPiLow), negMulAdd(k, L(halfPiHigh), theta));
    const L t2 = t * t;
    // cos t = Σ (−1)^n t^2n/(2n)!, sin t = t Σ (−1)^n t^2n/(2n+1)!, n = 0..8, in Horner form.
    constexpr double cosCoefficients[9] = {1, -1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800,
                                           1.0 / 479001600, -1.0 / 87178291200, 1.0 / 20922789888000};
    constexpr double sinCoefficients[9] = {1, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800,
                                           1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
    L cosT = L(cosCoefficients[8]), sinT = L(sinCoefficients[8]);
    for (int n = 7; n >= 0; --n) {
      cosT = mulAdd(cosT, t2, L(cosCoefficients[n]));
      sinT = mulAdd(sinT, t2, L(sinCoefficients[n]));
    }
    sinT = t * sinT;
    // cos(t + k π/2): k = 0, 1, 2, 3 → cos t, −sin t, −cos t, sin t.
    const auto odd = maskOr(equalTo(k, L(1)), equalTo(k, L(3)));
    const auto negative = maskOr(equalTo(k, L(1)), equalTo(k, L(2)));
    const L magnitude = select(odd, sinT, cosT);
    return select(negative, L(0) - magnitude, magnitude);
  }

  double moment(int m) const;  //!< ∫₀¹ q^m f(q) dq
  void checkMoments(int dimension) const;

  PairForceProfile profile_ = PairForceProfile::Cosine;
  double cutoff_ = 0, inverseCutoff_ = 0, repulsiveCore_ = 1.0 / 3;
  std::array<double, 5> polynomial_{};  //!< a_k of the polynomial profiles, p(q) = Σ a_k q^k
};

}  // namespace sph
