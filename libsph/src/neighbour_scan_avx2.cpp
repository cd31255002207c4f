// Neighbour-list distance tests four candidates at a time (neighbour_scan_simd.hpp). The squared
// distance is (dx² + dy²) + dz², multiplied and added separately (this file is built with -mavx2 and
// not -mfma, so no fused multiply-add can change a rounding): the same value, and so the same pairs in
// the same order, as the scalar scan of neighbour_list.cpp.
#include "neighbour_scan_simd.hpp"

#if defined(__x86_64__) && defined(__AVX2__)
#include <immintrin.h>

#include <algorithm>
#include <array>

namespace sph::simd {

namespace {

// Bits set in a 4-bit lane mask.
constexpr std::array<std::int32_t, 16> kBits{0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

// For each 4-bit mask, the byte shuffle that packs the selected 32-bit lanes to the front in order.
struct CompressTable {
  alignas(16) std::uint8_t shuffle[16][16];
  constexpr CompressTable() : shuffle{} {
    for (int mask = 0; mask < 16; ++mask) {
      int out = 0;
      for (int lane = 0; lane < 4; ++lane)
        if (mask & (1 << lane)) {
          for (int b = 0; b < 4; ++b) shuffle[mask][4 * out + b] = static_cast<std::uint8_t>(4 * lane + b);
          ++out;
        }
      for (int b = 4 * out; b < 16; ++b) shuffle[mask][b] = 0x80;  // zero: written past the hits, never read
    }
  }
};
constexpr CompressTable kCompress;

struct Block {
  int in, near;  // lane masks: within the radius (self left out), and of those within the near radius
};

// Domain::displacement on one axis of length L: d − L above L/2, d + L below −L/2 (both tested on d).
// With L = 0 (an open axis) both blends return d itself.
inline __m256d minimumImage(__m256d d, double L) {
  const __m256d length = _mm256_set1_pd(L), half = _mm256_set1_pd(0.5 * L), minusHalf = _mm256_set1_pd(-0.5 * L);
  const __m256d above = _mm256_cmp_pd(d, half, _CMP_GT_OQ), below = _mm256_cmp_pd(d, minusHalf, _CMP_LT_OQ);
  const __m256d down = _mm256_blendv_pd(d, _mm256_sub_pd(d, length), above);
  return _mm256_blendv_pd(down, _mm256_add_pd(d, length), below);
}

template <bool Periodic>
inline Block testFour(const RunScanArrays& a, __m256d qx, __m256d qy, __m256d qz, __m128i self, std::int32_t k) {
  __m256d dx = _mm256_sub_pd(qx, _mm256_loadu_pd(a.x + k));
  __m256d dy = _mm256_sub_pd(qy, _mm256_loadu_pd(a.y + k));
  __m256d dz = _mm256_sub_pd(qz, _mm256_loadu_pd(a.z + k));
  if constexpr (Periodic) {
    dx = minimumImage(dx, a.periodicLength[0]);
    dy = minimumImage(dy, a.periodicLength[1]);
    dz = minimumImage(dz, a.periodicLength[2]);
  }
  const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
  const int isSelf = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a.order + k)), self)));
  const int in = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_set1_pd(a.radius2), _CMP_LT_OQ)) & ~isSelf;
  const int near = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_set1_pd(a.near2), _CMP_LT_OQ)) & in;
  return {in, near};
}

template <bool Periodic>
std::int32_t countRunImpl(const RunScanArrays& a, const double* q, std::int32_t self, std::int32_t k0, std::int32_t k1,
                          std::int32_t& all, std::int32_t& near) {
  const __m256d qx = _mm256_set1_pd(q[0]), qy = _mm256_set1_pd(q[1]), qz = _mm256_set1_pd(q[2]);
  const __m128i selfLanes = _mm_set1_epi32(self);
  std::int32_t inCount = 0, nearCount = 0, k = k0;
  for (; k + 4 <= k1; k += 4) {
    const Block b = testFour<Periodic>(a, qx, qy, qz, selfLanes, k);
    inCount += kBits[static_cast<unsigned>(b.in)];
    nearCount += kBits[static_cast<unsigned>(b.near)];
  }
  all += inCount;
  near += nearCount;
  return k;
}

template <bool Periodic>
std::int32_t fillRunImpl(const RunScanArrays& a, const double* q, std::int32_t self, std::int32_t k0, std::int32_t k1,
                         std::int32_t* out, std::int32_t& nearAt, std::int32_t& farAt) {
  // Hits are packed into two small buffers (each block stores four lanes, of which the first
  // popcount are hits), then copied: a row's own end is never overrun.
  constexpr std::int32_t kChunk = 64;  // a multiple of four
  alignas(16) std::int32_t nearHits[kChunk + 4], farHits[kChunk + 4];
  const __m256d qx = _mm256_set1_pd(q[0]), qy = _mm256_set1_pd(q[1]), qz = _mm256_set1_pd(q[2]);
  const __m128i selfLanes = _mm_set1_epi32(self);
  const std::int32_t blocksEnd = k0 + (k1 - k0) / 4 * 4;
  for (std::int32_t start = k0; start < blocksEnd; start += kChunk) {
    const std::int32_t stop = std::min(blocksEnd, start + kChunk);
    std::int32_t n = 0, f = 0;
    for (std::int32_t k = start; k < stop; k += 4) {
      const Block b = testFour<Periodic>(a, qx, qy, qz, selfLanes, k);
      const int far = b.in & ~b.near;
      const __m128i j = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a.order + k));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(nearHits + n),
                       _mm_shuffle_epi8(j, _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.shuffle[b.near]))));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(farHits + f),
                       _mm_shuffle_epi8(j, _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.shuffle[far]))));
      n += kBits[static_cast<unsigned>(b.near)];
      f += kBits[static_cast<unsigned>(far)];
    }
    std::copy_n(nearHits, n, out + nearAt);
    std::copy_n(farHits, f, out + farAt);
    nearAt += n;
    farAt += f;
  }
  return blocksEnd;
}

}  // namespace

bool neighbourScanAvailable() { return __builtin_cpu_supports("avx2"); }

std::int32_t countRun(const RunScanArrays& a, const double* q, std::int32_t self, std::int32_t k0, std::int32_t k1,
                      std::int32_t& all, std::int32_t& near) {
  return a.periodic ? countRunImpl<true>(a, q, self, k0, k1, all, near) : countRunImpl<false>(a, q, self, k0, k1, all, near);
}

std::int32_t fillRun(const RunScanArrays& a, const double* q, std::int32_t self, std::int32_t k0, std::int32_t k1,
                     std::int32_t* out, std::int32_t& nearAt, std::int32_t& farAt) {
  return a.periodic ? fillRunImpl<true>(a, q, self, k0, k1, out, nearAt, farAt)
                    : fillRunImpl<false>(a, q, self, k0, k1, out, nearAt, farAt);
}

}  // namespace sph::simd

#else  // not built for AVX2: neighbour_list.cpp's scalar scan runs everywhere

namespace sph::simd {
bool neighbourScanAvailable() { return false; }
std::int32_t countRun(const RunScanArrays&, const double*, std::int32_t, std::int32_t k0, std::int32_t, std::int32_t&,
                      std::int32_t&) {
  return k0;
}
std::int32_t fillRun(const RunScanArrays&, const double*, std::int32_t, std::int32_t k0, std::int32_t, std::int32_t*,
                     std::int32_t&, std::int32_t&) {
  return k0;
}
}  // namespace sph::simd

#endif
