#pragma once
//! The simulation box and its periodic axes: displacements use the minimum image on periodic axes.
#include <array>

#include "sph/types.hpp"

namespace sph {

struct Domain {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Ones();
  //! Periodic axes wrap positions into [lower, upper); the others are open (walls or nothing).
  std::array<bool, 3> periodic{false, false, false};

  bool anyPeriodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  Vec3 length() const { return upper - lower; }

  //! a − b, with the minimum image taken on periodic axes. Antisymmetric to the last bit:
  //! displacement(a, b) == −displacement(b, a), which exact momentum conservation relies on.
  Vec3 displacement(const Vec3& a, const Vec3& b) const {
    Vec3 d = a - b;
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const Real L = upper[k] - lower[k];
      if (d[k] > Real(0.5) * L) d[k] -= L;
      else if (d[k] < Real(-0.5) * L) d[k] += L;
    }
    return d;
  }

  //! Maps a position into [lower, upper) on periodic axes; leaves open axes alone.
  Vec3 wrap(Vec3 x) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const Real L = upper[k] - lower[k];
      while (x[k] >= upper[k]) x[k] -= L;
      while (x[k] < lower[k]) x[k] += L;
    }
    return x;
  }
};

}  // namespace sph
