#pragma once
//! Pairwise-force SPH (PF-SPH) constants: the cosine pair force of seed eq. (7),
//!   F_ij = s_ab cos(3π r / (2 H)) r̂_ij   for r ≤ H  (H: the pairwise-force cutoff, the seed's k h),
//! and the relations between the strengths s and the macroscopic surface tension and contact angle.
//!
//! References: Tartakovsky & Panchenko, J. Comput. Phys. 305 (2016) 1119 (the model and eq. 10);
//! ../shared/refs/physics.md §1.3–1.4 (λ in closed form; eq. 11 of the seed is garbled as printed,
//! the contact-angle relation here is the one that follows from eq. 10 and Young's law).
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "sph/types.hpp"

namespace sph {

//! Magnitude of the pair force per unit strength at distance r (positive = repulsive):
//! cos(3π r / (2H)) for r ≤ H, else 0.
//!
//! Why not std::cos: the pair loop calls it for every pair within H (about 250 per particle at
//! H = 4 dx), and the libm call took 25-30 % of a PF-SPH run (docs/performance.md). Here the angle
//! θ ∈ [0, 3π/2] is reduced by the nearest multiple k π/2 (π/2 in two parts, so t = θ − k π/2 is exact
//! to ~1e-20) to |t| ≤ π/4, where the Taylor polynomials of cos t (degree 16) and sin t (degree 17)
//! are within 3e-18 of the series; cos θ is then ±cos t or ±sin t. The result agrees with std::cos
//! to a few 1e-16 everywhere on [0, H], zeros included (tests/sph/pairwise_force_test.cpp).
inline Real pairwiseForceShape(Real r, Real cutoff) {
  if (!(r <= cutoff)) return 0;
  const Real theta = Real(1.5) * std::numbers::pi * r / cutoff;
  const int k = static_cast<int>(theta * (2 / std::numbers::pi) + Real(0.5));  // nearest quadrant, 0..3
  constexpr Real halfPiHigh = 1.57079632673412561417e+00;  // π/2 = halfPiHigh + halfPiLow (fdlibm's split)
  constexpr Real halfPiLow = 6.07710050650619224932e-11;
  const Real t = (theta - k * halfPiHigh) - k * halfPiLow;
  const Real t2 = t * t;
  // cos t = Σ (−1)^n t^2n/(2n)!, sin t = t Σ (−1)^n t^2n/(2n+1)!, n = 0..8, in Horner form.
  const Real cosT =
      1 + t2 * (-1.0 / 2 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 * (1.0 / 40320 + t2 * (-1.0 / 3628800 +
      t2 * (1.0 / 479001600 + t2 * (-1.0 / 87178291200 + t2 * (1.0 / 20922789888000))))))));
  const Real sinT =
      t * (1 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 * (1.0 / 362880 + t2 * (-1.0 / 39916800 +
      t2 * (1.0 / 6227020800 + t2 * (-1.0 / 1307674368000 + t2 * (1.0 / 355687428096000)))))))));
  // cos(t + k π/2) for k = 0, 1, 2, 3: cos t, −sin t, −cos t, sin t.
  const Real magnitude = (k & 1) ? sinT : cosT;
  return (k == 1 || k == 2) ? -magnitude : magnitude;
}

//! λ of σ_ab = λ (n_a² s_aa + n_b² s_bb − 2 n_a n_b s_ab) (seed eq. 10), the continuum value for a
//! flat interface with pair correlation 1:
//!   3D: λ = −(π/8) ∫₀ᴴ r⁴ cos(3πr/2H) dr = H⁵ (1/12 − 4/(9π²) + 32/(81π⁴)) ≈ 0.0423574 H⁵,
//!   2D: λ = −(1/3) ∫₀ᴴ r³ cos(3πr/2H) dr = (8/(81π⁴)) H⁴ (9π³/4 − 6π − 4) ≈ 0.0475678 H⁴.
Real pairwiseForceLambda(int dimension, Real cutoff);

//! Strengths for a liquid (number density n_l) with a free surface (no gas particles) on a solid
//! (number density n_s): σ = λ n_l² s_ll and cos θ0 = 2 n_s s_ls / (n_l s_ll) − 1.
struct LiquidSolidStrengths {
  Real liquidLiquid;  //!< s_ll [N]
  Real liquidSolid;   //!< s_ls [N]
};
LiquidSolidStrengths freeSurfaceStrengths(Real surfaceTension, Real contactAngleRadians, Real liquidNumberDensity,
                                          Real solidNumberDensity, Real lambda);

//! The strengths s of every pair of interacting classes: fluid phase × fluid phase (symmetric) and
//! fluid phase × wall surface id. A cutoff of 0 switches the pairwise forces off (the default), so a
//! scene without surface tension pays nothing for them.
class PairwiseForceTable {
 public:
  PairwiseForceTable() = default;
  //! All strengths zero; `surfaces` is one more than the largest wall surface id in the scene.
  PairwiseForceTable(Real cutoff, int phases, int surfaces);

  Real cutoff() const { return cutoff_; }
  bool enabled() const { return cutoff_ > 0; }
  int phases() const { return phases_; }
  int surfaces() const { return surfaces_; }

  //! s between fluid phases a and b [N]; sets both (a, b) and (b, a).
  void setFluidFluid(int a, int b, Real s);
  //! s between fluid phase a and wall surface `surface` [N].
  void setFluidWall(int a, int surface, Real s);

  //! The largest surface tension the table represents [N/m]: sets the capillary time-step limit.
  //! wettingTable sets it; a hand-built table should set it too.
  Real surfaceTension() const { return surfaceTension_; }
  void setSurfaceTension(Real sigma) { surfaceTension_ = sigma; }

  Real fluidFluid(int a, int b) const { return fluidFluid_[static_cast<std::size_t>(a * phases_ + b)]; }
  //! Surfaces beyond the table (a wall added without a wettability) feel no pairwise force.
  Real fluidWall(int a, int surface) const {
    return surface < surfaces_ ? fluidWall_[static_cast<std::size_t>(a * surfaces_ + surface)] : Real(0);
  }
  //! Whether fluid phase a has a non-zero strength with some fluid phase; without one (a gas under the
  //! default table) its pair sums add exact zeros, which the passes skip.
  bool actsBetweenFluids(int a) const;
  //! Whether fluid phase a has a non-zero strength with some fluid phase or wall surface.
  bool acts(int a) const;
  //! The fluid–wall strengths of one wall as rows for the four-pair loops, which index a row by the
  //! wall particle's surface id: row a (of `phases` rows) holds s(a, id) for id = 0 .. ids − 1, ids
  //! one more than the largest of the wall's `surfaces` (1 without any); all zero when the table is
  //! off. Returns ids; the rows go to `rows` (phases × ids, row-major).
  int wallStrengthRows(int phases, std::span<const int> surfaces, std::vector<Real>& rows) const;

 private:
  void checkPhase(int a) const;
  Real cutoff_ = 0, surfaceTension_ = 0;
  int phases_ = 0, surfaces_ = 0;
  std::vector<Real> fluidFluid_, fluidWall_;
};

//! The physical description a user gives: one liquid with its surface tension against the gas (or
//! vacuum) and a static contact angle per wall surface. Other phases are gases.
struct WettingInputs {
  int dimension = 3;
  Real cutoff = 0;                 //!< H_pf [m]
  int phases = 1;                  //!< fluid phases in the run
  int liquidPhase = 0;
  Real surfaceTension = 0;         //!< σ of the liquid [N/m]
  Real liquidNumberDensity = 0;    //!< n_l [m^-d]: 1/dx^d on the particle lattice
  //! Static contact angle [rad] per wall surface id; index = surface id.
  std::vector<Real> contactAngles;
  std::vector<Real> wallNumberDensity;  //!< n_s [m^-d] per surface: 1 / wall-particle volume
  Real lambda = 0;                 //!< λ to use: the continuum value × the lattice calibration
};

//! Builds the table by the project convention (docs/ARCHITECTURE.md, "Surface tension"): gases carry
//! no pairwise force (s_gg = s_lg = s_gs = 0), so in a free-surface scene and in air alike
//!   s_ll = σ / (λ n_l²)   and   s_ls = s_ll n_l (1 + cos θ0) / (2 n_s).
//! Throws std::invalid_argument naming the input that is impossible.
PairwiseForceTable wettingTable(const WettingInputs& in);

}  // namespace sph
