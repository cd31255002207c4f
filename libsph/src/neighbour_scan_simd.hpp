#pragma once
// The distance tests of a neighbour-list build (neighbour_list.cpp), four candidates at a time on
// processors with AVX2 (neighbour_scan_avx2.cpp, compiled with -mavx2 and without -mfma, so that the
// squared distance is rounded exactly as the scalar loop rounds it and the lists do not change).
// Plain C++ interface, as fluid_rows_simd.hpp and for the same reason: no Eigen or libsph inline
// function is compiled in the AVX2 translation unit.
#include <cstdint>

namespace sph::simd {

//! A grid's points in cell order: one coordinate array per axis and the points' indices.
struct RunScanArrays {
  const double* x;
  const double* y;
  const double* z;
  const std::int32_t* order;
  double radius2;  //!< the list radius, squared
  double near2;    //!< the near part's radius, squared (radius2 when the rows are not split)
  //! The box length of each periodic axis, 0 on an open one; with any periodic axis the distance is
  //! taken with sph::Domain::displacement's minimum image, computed as it computes it.
  double periodicLength[3];
  bool periodic;
};

//! True when this processor runs AVX2 (and the library was built for x86-64).
bool neighbourScanAvailable();

//! Adds to `all` the candidates of the whole blocks of four from k0 on (below k1) within the radius
//! of q, and to `near` those also within the near radius, leaving out the point `self` (−1 for none).
//! Returns where the blocks end: the caller's scalar loop takes the candidates from there to k1.
std::int32_t countRun(const RunScanArrays& a, const double* q, std::int32_t self, std::int32_t k0, std::int32_t k1,
                      std::int32_t& all, std::int32_t& near);

//! Writes the hits of the same blocks, those within the near radius at out[nearAt ...] and the others
//! at out[farAt ...], each in run order, and advances both; `self` is left out. Returns where the
//! blocks end, as countRun.
std::int32_t fillRun(const RunScanArrays& a, const double* q, std::int32_t self, std::int32_t k0, std::int32_t k1,
                     std::int32_t* out, std::int32_t& nearAt, std::int32_t& farAt);

}  // namespace sph::simd
