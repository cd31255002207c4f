// The force pass's fluid–fluid row sums, four pairs per AVX2 instruction (fluid_rows_simd.hpp). The
// arithmetic is that of momentum_equation.cpp's scalar loop, pair for pair; lanes beyond the support
// or past the end of the row are masked to an exact zero. Built with -mavx2 -mfma (libsph's
// CMakeLists.txt) and entered only after fluidRowsAvailable() said yes.
#include "fluid_rows_simd.hpp"

#if defined(__x86_64__) && defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

namespace sph::simd {

namespace {

using V = __m256d;

inline V splat(double x) { return _mm256_set1_pd(x); }

// Field `c` of the triples of particles j[0..3] (or one value per particle with stride 1).
inline V load4(const double* base, const std::int32_t* j, int stride, int c) {
  return _mm256_set_pd(base[stride * j[3] + c], base[stride * j[2] + c], base[stride * j[1] + c], base[stride * j[0] + c]);
}
inline V lookup4(const double* table, const int* phase, const std::int32_t* j) {
  return _mm256_set_pd(table[phase[j[3]]], table[phase[j[2]]], table[phase[j[1]]], table[phase[j[0]]]);
}

inline double sum4(V v) {
  const __m128d pair = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(pair, _mm_unpackhi_pd(pair, pair)));
}

// Minimum image on an axis of length L (L = 0: open, the masks select nothing to add).
inline V minimumImage(V d, double length) {
  const V L = splat(length), half = splat(0.5 * length);
  d = _mm256_sub_pd(d, _mm256_and_pd(_mm256_cmp_pd(d, half, _CMP_GT_OQ), L));
  return _mm256_add_pd(d, _mm256_and_pd(_mm256_cmp_pd(d, _mm256_sub_pd(_mm256_setzero_pd(), half), _CMP_LT_OQ), L));
}

// dW/dr / r of sph::Kernel::derivativeOverR, 0 at q ≥ 2.
template <class Arrays>
inline V derivativeOverR(const Arrays& a, V r) {
  const V q = _mm256_mul_pd(r, splat(a.inverseH));
  const V inside = _mm256_cmp_pd(q, splat(2), _CMP_LT_OQ);
  const double scale2 = a.kernelNorm * a.inverseH * a.inverseH;
  V value;
  if (a.wendland) {
    const V t = _mm256_fnmadd_pd(splat(0.5), q, splat(1));  // 1 − q/2
    value = _mm256_mul_pd(splat(-5 * scale2), _mm256_mul_pd(t, _mm256_mul_pd(t, t)));
  } else {
    const V inner = _mm256_mul_pd(splat(scale2), _mm256_fmadd_pd(splat(2.25), q, splat(-3)));
    const V t = _mm256_sub_pd(splat(2), q);
    const V positive = _mm256_cmp_pd(r, _mm256_setzero_pd(), _CMP_GT_OQ);
    const V safeR = _mm256_blendv_pd(splat(1), r, positive);
    const V outer = _mm256_and_pd(positive, _mm256_div_pd(_mm256_mul_pd(splat(-0.75 * a.kernelNorm * a.inverseH), _mm256_mul_pd(t, t)), safeR));
    value = _mm256_blendv_pd(outer, inner, _mm256_cmp_pd(q, splat(1), _CMP_LT_OQ));
  }
  return _mm256_and_pd(inside, value);
}

// Group `start` of a row: its four neighbours (the last group repeats the row's first neighbour in
// its unused lanes), which lanes are in the row, and x_i − x_j per lane.
struct PairGroup {
  std::int32_t j[4];
  V valid, dx, dy, dz;
};
template <bool Periodic>
inline PairGroup loadGroup(const double* position, const double* periodicLength, V xi, V yi, V zi,
                           const std::int32_t* neighbours, std::int32_t count, std::int32_t start) {
  PairGroup g;
  for (int l = 0; l < 4; ++l) g.j[l] = neighbours[start + l < count ? start + l : 0];
  g.valid = _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_set1_epi64x(count - start), _mm256_set_epi64x(3, 2, 1, 0)));
  g.dx = _mm256_sub_pd(xi, load4(position, g.j, 3, 0));
  g.dy = _mm256_sub_pd(yi, load4(position, g.j, 3, 1));
  g.dz = _mm256_sub_pd(zi, load4(position, g.j, 3, 2));
  if constexpr (Periodic) {
    g.dx = minimumImage(g.dx, periodicLength[0]);
    g.dy = minimumImage(g.dy, periodicLength[1]);
    g.dz = minimumImage(g.dz, periodicLength[2]);
  }
  return g;
}

// W(r) of sph::Kernel::value, 0 at q ≥ 2.
template <class Arrays>
inline V kernelValue(const Arrays& a, V r) {
  const V q = _mm256_mul_pd(r, splat(a.inverseH));
  const V inside = _mm256_cmp_pd(q, splat(2), _CMP_LT_OQ);
  V value;
  if (a.wendland) {
    const V t = _mm256_fnmadd_pd(splat(0.5), q, splat(1));  // 1 − q/2
    const V t2 = _mm256_mul_pd(t, t);
    value = _mm256_mul_pd(_mm256_mul_pd(splat(a.kernelNorm), _mm256_mul_pd(t2, t2)), _mm256_fmadd_pd(splat(2), q, splat(1)));
  } else {
    const V q2 = _mm256_mul_pd(q, q);
    // 1 − 1.5 q² + 0.75 q³ below q = 1, 0.25 (2 − q)³ above
    const V inner = _mm256_mul_pd(splat(a.kernelNorm), _mm256_fmadd_pd(_mm256_mul_pd(q2, q), splat(0.75), _mm256_fnmadd_pd(splat(1.5), q2, splat(1))));
    const V t = _mm256_sub_pd(splat(2), q);
    const V outer = _mm256_mul_pd(splat(0.25 * a.kernelNorm), _mm256_mul_pd(t, _mm256_mul_pd(t, t)));
    value = _mm256_blendv_pd(outer, inner, _mm256_cmp_pd(q, splat(1), _CMP_LT_OQ));
  }
  return _mm256_and_pd(inside, value);
}

// The pair law's lane type (sph/pair_force_law.hpp): four doubles, with the operations its generic
// code calls, found there by argument-dependent lookup.
struct Mask {
  V bits;
};
struct Lanes {
  V v;
  Lanes(V x) : v(x) {}  // NOLINT(google-explicit-constructor): the raw register is the value
  explicit Lanes(double x) : v(_mm256_set1_pd(x)) {}
};
inline Lanes operator-(Lanes a, Lanes b) { return _mm256_sub_pd(a.v, b.v); }
inline Lanes operator*(Lanes a, Lanes b) { return _mm256_mul_pd(a.v, b.v); }
inline Lanes operator/(Lanes a, Lanes b) { return _mm256_div_pd(a.v, b.v); }
inline Lanes mulAdd(Lanes a, Lanes b, Lanes c) { return _mm256_fmadd_pd(a.v, b.v, c.v); }
inline Lanes negMulAdd(Lanes a, Lanes b, Lanes c) { return _mm256_fnmadd_pd(a.v, b.v, c.v); }
inline Lanes floorOf(Lanes a) { return _mm256_floor_pd(a.v); }
inline Mask lessThan(Lanes a, Lanes b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask greaterThan(Lanes a, Lanes b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline Mask equalTo(Lanes a, Lanes b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
inline Mask maskAnd(Mask a, Mask b) { return {_mm256_and_pd(a.bits, b.bits)}; }
inline Mask maskOr(Mask a, Mask b) { return {_mm256_or_pd(a.bits, b.bits)}; }
inline Lanes select(Mask m, Lanes ifTrue, Lanes ifFalse) { return _mm256_blendv_pd(ifFalse.v, ifTrue.v, m.bits); }

// s f(r) / r of the pair law for the group's lanes in the row (exact zeros elsewhere).
inline V pairForceOverDistance(const PairForceLaw& law, const PairGroup& g, V strength, V r) {
  return _mm256_and_pd(g.valid, law.forceOverDistance(Lanes(strength), Lanes(r)).v);
}

// Adds s_ab f(r) r_ij / r of the group's pairs within the cutoff to (sx, sy, sz).
inline void addPairwise(const FluidRowArrays& a, const FluidRowQuery& q, const PairGroup& g, V r, V& sx, V& sy, V& sz) {
  const V c = pairForceOverDistance(a.pairLaw, g, lookup4(q.strength, a.phase, g.j), r);
  sx = _mm256_fmadd_pd(c, g.dx, sx);
  sy = _mm256_fmadd_pd(c, g.dy, sy);
  sz = _mm256_fmadd_pd(c, g.dz, sz);
}

}  // namespace

bool fluidRowsAvailable() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }

template <bool Pairwise, bool Periodic, bool Artificial>
FluidRowSums sumFluidRow(const FluidRowArrays& a, const FluidRowQuery& q, const std::int32_t* neighbours, std::int32_t count) {
  const V xi = splat(q.position[0]), yi = splat(q.position[1]), zi = splat(q.position[2]);
  const V uxi = splat(q.velocity[0]), uyi = splat(q.velocity[1]), uzi = splat(q.velocity[2]);
  const V pi = splat(q.pressure), rhoi = splat(q.density), eta2 = splat(a.eta2);
  const V zero = _mm256_setzero_pd();
  V px = zero, py = zero, pz = zero, vx = zero, vy = zero, vz = zero;
  V ax = zero, ay = zero, az = zero, sx = zero, sy = zero, sz = zero;
  for (std::int32_t start = 0; start < count; start += 4) {
    const PairGroup g = loadGroup<Periodic>(a.position, a.periodicLength, xi, yi, zi, neighbours, count, start);
    const std::int32_t* j = g.j;
    const V valid = g.valid, dx = g.dx, dy = g.dy, dz = g.dz;
    const V r2 = _mm256_fmadd_pd(dx, dx, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dz, dz)));
    const V r = _mm256_sqrt_pd(r2);
    if constexpr (Pairwise) addPairwise(a, q, g, r, sx, sy, sz);
    const V dW = _mm256_and_pd(valid, derivativeOverR(a, r));
    const V Vj = load4(a.volume, j, 1, 0);
    const V uxij = _mm256_sub_pd(uxi, load4(a.velocity, j, 3, 0));
    const V uyij = _mm256_sub_pd(uyi, load4(a.velocity, j, 3, 1));
    const V uzij = _mm256_sub_pd(uzi, load4(a.velocity, j, 3, 2));
    const V inverseSoftR2 = _mm256_div_pd(splat(1), _mm256_add_pd(r2, eta2));
    const V pc = _mm256_mul_pd(_mm256_mul_pd(Vj, _mm256_add_pd(pi, load4(a.pressure, j, 1, 0))), dW);
    px = _mm256_fmadd_pd(pc, dx, px);
    py = _mm256_fmadd_pd(pc, dy, py);
    pz = _mm256_fmadd_pd(pc, dz, pz);
    const V vc = _mm256_mul_pd(_mm256_mul_pd(Vj, lookup4(q.harmonicViscosity, a.phase, j)),
                               _mm256_mul_pd(_mm256_mul_pd(dW, r2), inverseSoftR2));
    vx = _mm256_fmadd_pd(vc, uxij, vx);
    vy = _mm256_fmadd_pd(vc, uyij, vy);
    vz = _mm256_fmadd_pd(vc, uzij, vz);
    if constexpr (Artificial) {
      // Monaghan's Π for approaching pairs only (a receding pair adds an exact zero); a_i −= m_j Π ∇W.
      const V approach = _mm256_min_pd(_mm256_fmadd_pd(uxij, dx, _mm256_fmadd_pd(uyij, dy, _mm256_mul_pd(uzij, dz))), zero);
      const V Pi = _mm256_div_pd(_mm256_mul_pd(_mm256_mul_pd(splat(-2), lookup4(q.alphaSoundH, a.phase, j)),
                                               _mm256_mul_pd(approach, inverseSoftR2)),
                                 _mm256_add_pd(rhoi, load4(a.density, j, 1, 0)));
      const V ac = _mm256_mul_pd(_mm256_mul_pd(load4(a.mass, j, 1, 0), Pi), dW);
      ax = _mm256_fnmadd_pd(ac, dx, ax);
      ay = _mm256_fnmadd_pd(ac, dy, ay);
      az = _mm256_fnmadd_pd(ac, dz, az);
    }
  }
  return {{sum4(px), sum4(py), sum4(pz)}, {sum4(vx), sum4(vy), sum4(vz)}, {sum4(ax), sum4(ay), sum4(az)},
          {sum4(sx), sum4(sy), sum4(sz)}};
}

template <bool Periodic>
PairwiseRowSum sumPairwiseRow(const FluidRowArrays& a, const FluidRowQuery& q, const std::int32_t* neighbours, std::int32_t count) {
  const V xi = splat(q.position[0]), yi = splat(q.position[1]), zi = splat(q.position[2]);
  V sx = _mm256_setzero_pd(), sy = sx, sz = sx;
  for (std::int32_t start = 0; start < count; start += 4) {
    const PairGroup g = loadGroup<Periodic>(a.position, a.periodicLength, xi, yi, zi, neighbours, count, start);
    const V r = _mm256_sqrt_pd(_mm256_fmadd_pd(g.dx, g.dx, _mm256_fmadd_pd(g.dy, g.dy, _mm256_mul_pd(g.dz, g.dz))));
    addPairwise(a, q, g, r, sx, sy, sz);
  }
  return {{sum4(sx), sum4(sy), sum4(sz)}};
}

template <bool Periodic>
void wallPairAccelerations(const WallRowArrays& a, const WallRowQuery& q, const std::int32_t* neighbours,
                           std::int32_t count, double* out) {
  const V xi = splat(q.position[0]), yi = splat(q.position[1]), zi = splat(q.position[2]);
  const V ux = splat(q.velocity[0]), uy = splat(q.velocity[1]), uz = splat(q.velocity[2]);
  const V zero = _mm256_setzero_pd();
  for (std::int32_t start = 0; start < count; start += 4) {
    const PairGroup g = loadGroup<Periodic>(a.position, a.periodicLength, xi, yi, zi, neighbours, count, start);
    const V r2 = _mm256_fmadd_pd(g.dx, g.dx, _mm256_fmadd_pd(g.dy, g.dy, _mm256_mul_pd(g.dz, g.dz)));
    const V r = _mm256_sqrt_pd(r2);
    V ax = zero, ay = zero, az = zero;
    if (q.strength) {
      const V strength = _mm256_set_pd(q.strength[a.surface[g.j[3]]], q.strength[a.surface[g.j[2]]],
                                       q.strength[a.surface[g.j[1]]], q.strength[a.surface[g.j[0]]]);
      // (s f(r) / r) / m_i, in the scalar expression's order.
      const V c = _mm256_mul_pd(pairForceOverDistance(a.pairLaw, g, strength, r), splat(q.inverseMass));
      ax = _mm256_mul_pd(c, g.dx);
      ay = _mm256_mul_pd(c, g.dy);
      az = _mm256_mul_pd(c, g.dz);
    }
    const V dW = _mm256_and_pd(g.valid, derivativeOverR(a, r));
    // The boundary values phase(i) sees: entry k * phases + phase of each lane's wall particle k.
    std::int32_t seen[4];
    for (int l = 0; l < 4; ++l) seen[l] = g.j[l] * a.phases + q.phase;
    const V Vk = _mm256_set_pd(a.seenVolume[seen[3]], a.seenVolume[seen[2]], a.seenVolume[seen[1]], a.seenVolume[seen[0]]);
    const V pk = _mm256_set_pd(a.seenPressure[seen[3]], a.seenPressure[seen[2]], a.seenPressure[seen[1]], a.seenPressure[seen[0]]);
    const V uxk = _mm256_sub_pd(ux, load4(a.seenVelocity, seen, 3, 0));
    const V uyk = _mm256_sub_pd(uy, load4(a.seenVelocity, seen, 3, 1));
    const V uzk = _mm256_sub_pd(uz, load4(a.seenVelocity, seen, 3, 2));
    const V inverseSoftR2 = _mm256_div_pd(splat(1), _mm256_add_pd(r2, splat(a.eta2)));
    // −V_k (p_i + p_k) / (ρ_i S_p) ∇W + V_k 2 μ_i (dW/dr / r) r² / (r² + η²) / (ρ_i S_v) u_ik
    const V pressureTerm = _mm256_mul_pd(_mm256_mul_pd(splat(-q.pressureFactor), Vk), _mm256_add_pd(splat(q.pressure), pk));
    const V gradScale = _mm256_mul_pd(pressureTerm, dW);
    V viscous = _mm256_mul_pd(_mm256_mul_pd(splat(q.viscousFactor), Vk), _mm256_mul_pd(dW, _mm256_mul_pd(r2, inverseSoftR2)));
    V grad = gradScale;
    if (q.alphaSoundH > 0) {
      // Monaghan's Π for approaching pairs, ρ̄ = (ρ_i + ρ_w)/2, ρ_w = ρref V_w / V_k: a −= m_w Π ∇W.
      const V approach = _mm256_min_pd(_mm256_fmadd_pd(uxk, g.dx, _mm256_fmadd_pd(uyk, g.dy, _mm256_mul_pd(uzk, g.dz))), zero);
      const V wallMass = _mm256_mul_pd(splat(q.referenceDensity), load4(a.volume, g.j, 1, 0));
      const V safeVk = _mm256_blendv_pd(splat(1), Vk, g.valid);
      const V wallDensity = _mm256_div_pd(wallMass, safeVk);
      const V Pi = _mm256_div_pd(_mm256_mul_pd(splat(-q.alphaSoundH), _mm256_mul_pd(approach, inverseSoftR2)),
                                 _mm256_mul_pd(splat(0.5), _mm256_add_pd(splat(q.density), wallDensity)));
      grad = _mm256_sub_pd(grad, _mm256_and_pd(g.valid, _mm256_mul_pd(_mm256_mul_pd(wallMass, Pi), dW)));
    }
    ax = _mm256_fmadd_pd(grad, g.dx, _mm256_fmadd_pd(viscous, uxk, ax));
    ay = _mm256_fmadd_pd(grad, g.dy, _mm256_fmadd_pd(viscous, uyk, ay));
    az = _mm256_fmadd_pd(grad, g.dz, _mm256_fmadd_pd(viscous, uzk, az));
    alignas(32) double bx[4], by[4], bz[4];
    _mm256_store_pd(bx, ax);
    _mm256_store_pd(by, ay);
    _mm256_store_pd(bz, az);
    for (int l = 0; l < 4 && start + l < count; ++l) {
      out[3 * (start + l)] = bx[l];
      out[3 * (start + l) + 1] = by[l];
      out[3 * (start + l) + 2] = bz[l];
    }
  }
}

template <bool Periodic>
double sumKernelWeighted(const KernelSumArrays& a, const double* x, const std::int32_t* neighbours, std::int32_t count) {
  const V xi = splat(x[0]), yi = splat(x[1]), zi = splat(x[2]);
  V sum = _mm256_setzero_pd();
  for (std::int32_t start = 0; start < count; start += 4) {
    const PairGroup g = loadGroup<Periodic>(a.position, a.periodicLength, xi, yi, zi, neighbours, count, start);
    const V r = _mm256_sqrt_pd(_mm256_fmadd_pd(g.dx, g.dx, _mm256_fmadd_pd(g.dy, g.dy, _mm256_mul_pd(g.dz, g.dz))));
    sum = _mm256_fmadd_pd(_mm256_and_pd(g.valid, kernelValue(a, r)), load4(a.weight, g.j, 1, 0), sum);
  }
  return sum4(sum);
}

}  // namespace sph::simd

#else  // not built for AVX2: the scalar loop runs everywhere

namespace sph::simd {
bool fluidRowsAvailable() { return false; }
template <bool Pairwise, bool Periodic, bool Artificial>
FluidRowSums sumFluidRow(const FluidRowArrays&, const FluidRowQuery&, const std::int32_t*, std::int32_t) {
  return {};
}
template <bool Periodic>
PairwiseRowSum sumPairwiseRow(const FluidRowArrays&, const FluidRowQuery&, const std::int32_t*, std::int32_t) {
  return {};
}
template <bool Periodic>
double sumKernelWeighted(const KernelSumArrays&, const double*, const std::int32_t*, std::int32_t) {
  return 0;
}
template <bool Periodic>
void wallPairAccelerations(const WallRowArrays&, const WallRowQuery&, const std::int32_t*, std::int32_t, double*) {}
}  // namespace sph::simd

#endif

namespace sph::simd {
#define PFSPH_FLUID_ROW(P, Q, A) \
  template FluidRowSums sumFluidRow<P, Q, A>(const FluidRowArrays&, const FluidRowQuery&, const std::int32_t*, std::int32_t);
PFSPH_FLUID_ROW(false, false, false)
PFSPH_FLUID_ROW(false, false, true)
PFSPH_FLUID_ROW(false, true, false)
PFSPH_FLUID_ROW(false, true, true)
PFSPH_FLUID_ROW(true, false, false)
PFSPH_FLUID_ROW(true, false, true)
PFSPH_FLUID_ROW(true, true, false)
PFSPH_FLUID_ROW(true, true, true)
#undef PFSPH_FLUID_ROW
template PairwiseRowSum sumPairwiseRow<false>(const FluidRowArrays&, const FluidRowQuery&, const std::int32_t*, std::int32_t);
template PairwiseRowSum sumPairwiseRow<true>(const FluidRowArrays&, const FluidRowQuery&, const std::int32_t*, std::int32_t);
template void wallPairAccelerations<false>(const WallRowArrays&, const WallRowQuery&, const std::int32_t*, std::int32_t, double*);
template void wallPairAccelerations<true>(const WallRowArrays&, const WallRowQuery&, const std::int32_t*, std::int32_t, double*);
template double sumKernelWeighted<false>(const KernelSumArrays&, const double*, const std::int32_t*, std::int32_t);
template double sumKernelWeighted<true>(const KernelSumArrays&, const double*, const std::int32_t*, std::int32_t);
}  // namespace sph::simd
