#pragma once
// The fluid–fluid sums of one row of the force pass, four pairs at a time on processors with AVX2 and
// FMA (fluid_rows_avx2.cpp, compiled with -mavx2 -mfma). momentum_equation.cpp calls it when the
// processor has both and keeps its own scalar loop, the reference, otherwise.
//
// The interface is plain C++ on purpose: the AVX2 translation unit includes no Eigen or libsph header
// but the pair law's (sph/pair_force_law.hpp, templates it instantiates for its own lane type only),
// so no inline function is compiled there with AVX2 instructions and then picked by the linker for
// the scalar code too (which would break the program on a processor without AVX2).
#include <cstdint>

#include "sph/pair_force_law.hpp"

namespace sph::simd {

//! What every row reads: the particle arrays (positions and velocities as x, y, z triples, the
//! layout of sph::Vec3), the kernel, and the pair constants of momentum_equation.cpp.
struct FluidRowArrays {
  const double* position;  //!< 3 per particle
  const double* velocity;  //!< 3 per particle
  const double* pressure;
  const double* density;
  const double* mass;
  const double* volume;  //!< V_j = m_j / ρ_j
  const int* phase;
  bool wendland;              //!< Wendland C2, else the cubic B-spline
  double inverseH, kernelNorm;  //!< 1/h and the kernel's normalisation (sph::Kernel)
  double eta2;                 //!< η² of 1/(r² + η²)
  PairForceLaw pairLaw;        //!< the pair force of seed eq. (7): profile and cutoff H_pf
  double periodicLength[3];    //!< box length on a periodic axis, 0 on an open one
};

//! Particle i of the row and its rows of the per-phase tables (indexed by the neighbour's phase).
struct FluidRowQuery {
  const double* position;  //!< x_i (3)
  const double* velocity;  //!< u_i (3)
  double pressure, density;
  const double* harmonicViscosity;  //!< 4 μ_a μ_b / (μ_a + μ_b), a = phase of i
  const double* alphaSoundH;        //!< α c̄ h
  const double* strength;           //!< s of seed eq. (7)
};

//! The four sums of momentum_equation.cpp's row loop, as x, y, z triples: Σ V_j (p_i + p_j) ∇W,
//! Σ V_j μ̃ (dW/dr / r) r² /(r² + η²) u_ij, −Σ m_j Π_ij ∇W, Σ s f(r) r_ij / r.
struct FluidRowSums {
  double pressure[3], viscous[3], artificial[3], pairwise[3];
};

//! The pairwise-force sum Σ s f(r) r_ij / r alone, as an x, y, z triple.
struct PairwiseRowSum {
  double force[3];
};

//! True when this processor runs AVX2 and FMA (and the library was built for x86-64).
bool fluidRowsAvailable();

//! The row of i over its neighbours `j[0 .. count)`. One function per combination of the switches
//! that momentum_equation.cpp instantiates its own loop for.
template <bool Pairwise, bool Periodic, bool Artificial>
FluidRowSums sumFluidRow(const FluidRowArrays& arrays, const FluidRowQuery& query, const std::int32_t* j, std::int32_t count);

//! The pairwise force alone over neighbours `j[0 .. count)`: the far part of a row (NeighbourList::near),
//! beyond the kernel's support, where the pressure and viscous terms are exact zeros.
template <bool Periodic>
PairwiseRowSum sumPairwiseRow(const FluidRowArrays& arrays, const FluidRowQuery& query, const std::int32_t* j, std::int32_t count);

//! What the fluid–wall pairs of a fluid row read: the wall's particles and the boundary values each
//! fluid phase sees, at [k * phases + phase] (sph::WallNeighbourhood).
struct WallRowArrays {
  const double* position;      //!< 3 per wall particle
  const int* surface;          //!< surface id per wall particle
  const double* volume;        //!< V_w of each wall particle
  const double* seenVolume;    //!< m_w / ρ_w per (particle, phase)
  const double* seenPressure;  //!< p_w per (particle, phase)
  const double* seenVelocity;  //!< ghost velocity per (particle, phase), 3 each
  int phases;
  bool wendland;
  double inverseH, kernelNorm, eta2;
  PairForceLaw pairLaw;
  double periodicLength[3];
};

//! Fluid particle i of the row and the factors of momentum_equation.cpp's wallPairAcceleration.
struct WallRowQuery {
  const double* position;  //!< x_i (3)
  const double* velocity;  //!< u_i (3)
  double pressure, density;
  int phase;
  const double* strength;          //!< s(phase, surface) per surface id (null: no pairwise force)
  double inverseMass;              //!< 1 / m_i
  double pressureFactor;           //!< 1 / (ρ_i × pressure scale)
  double viscousFactor;            //!< 2 μ_i / (ρ_i × viscous scale)
  double alphaSoundH;              //!< α c0 h of the fluid's material (0: no artificial viscosity)
  double referenceDensity;         //!< ρref of the fluid's material (the wall particle's mass ρref V_w)
};

//! a_ik of fluid particle i due to each wall neighbour k = j[0 .. count), as x, y, z triples in `out`
//! (3 × count): the pressure, viscous, artificial-viscosity and pairwise terms of wallPairAcceleration.
template <bool Periodic>
void wallPairAccelerations(const WallRowArrays& arrays, const WallRowQuery& query, const std::int32_t* j,
                           std::int32_t count, double* out);

//! What a kernel-weighted sum over a row reads: the points (x, y, z triples), one weight per point,
//! the kernel and the box.
struct KernelSumArrays {
  const double* position;  //!< 3 per point
  const double* weight;
  bool wendland;
  double inverseH, kernelNorm;
  double periodicLength[3];
};

//! Σ_k W(|x_i − x_k|) w_k over the points k = j[0 .. count) (density summation, completeness).
template <bool Periodic>
double sumKernelWeighted(const KernelSumArrays& arrays, const double* xi, const std::int32_t* j, std::int32_t count);

}  // namespace sph::simd
