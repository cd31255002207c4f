#pragma once
//! The simulation box and its periodic axes: displacements use the minimum image on periodic axes.
#include <array>
#include <vector>

#include "sph/types.hpp"

namespace sph {

//! A mirror-symmetry plane x[axis] = position (a boundary type): the fluid lives on the side
//! `fluidSide` (+1: x[axis] > position) and sees mirror images of itself across the plane, so a
//! symmetric case runs as a half (one plane), a quarter (two) or an octant (three). Walls that cross
//! the plane must be built on both sides of it, at least one interaction radius beyond.
struct SymmetryPlane {
  int axis = 0;
  Real position = 0;
  int fluidSide = +1;

  //! Signed distance from the plane, positive on the fluid side.
  Real distance(const Vec3& x) const { return fluidSide * (x[axis] - position); }
  Vec3 reflect(Vec3 x) const {
    x[axis] = 2 * position - x[axis];
    return x;
  }
  Vec3 reflectVector(Vec3 v) const {
    v[axis] = -v[axis];
    return v;
  }
};

struct Domain {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Ones();
  //! Periodic axes wrap positions into [lower, upper); the others are open (walls or nothing).
  std::array<bool, 3> periodic{false, false, false};
  std::vector<SymmetryPlane> symmetryPlanes;
  //! Fluid particles that leave [lower, upper] on a non-periodic axis (a splash) are removed and
  //! counted (Solver::removedParticles) when this is set; otherwise the box only bounds output.
  bool removeOutside = false;

  bool inside(const Vec3& x, int dimension) const {
    for (int k = 0; k < dimension; ++k)
      if (!periodic[k] && (x[k] < lower[k] || x[k] > upper[k])) return false;
    return true;
  }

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
