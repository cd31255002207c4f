#pragma once
// A drop run as a quarter (3D, two mirror planes through its vertical axis) or a half (2D, one),
// seen whole again for the shape measurement: its interface particles mirrored into the other
// quadrants, and its volume counted over them. Used by the sessile-drop validation and
// the drops on a part with two wettabilities.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "sph/droplet_shape.hpp"
#include "sph/particles.hpp"

namespace mirrored_drop {

using sph::Index;
using sph::Real;
using sph::Vec3;

//! Interface points of the whole drop whose vertical axis passes through `axis` (x, y in 3D; x in
//! 2D; `up` is the last axis). `member` picks the drop's particles; those less than `skipHeight`
//! above the wall (up = 0) are left out, as the contact-line region is diffuse over H_pf.
inline std::vector<Vec3> interfacePoints(const sph::FluidParticles& f, const std::vector<Index>& interface,
                                         const Vec3& axis, int dimension, Real skipHeight,
                                         const std::function<bool(Index)>& member) {
  const int up = dimension - 1;
  std::vector<Vec3> points;
  for (const Index i : interface) {
    if (!member(i)) continue;
    const Vec3 x = f.position[i];
    if (x[up] <= skipHeight) continue;
    const Vec3 d = x - axis;
    for (const Real sx : {-1.0, 1.0})
      for (const Real sy : {-1.0, 1.0}) {
        if (dimension == 2 && sy < 0) continue;
        Vec3 p = x;
        p[0] = axis[0] + sx * d[0];
        if (dimension == 3) p[1] = axis[1] + sy * d[1];
        points.push_back(p);
      }
  }
  return points;
}

//! One look at a drop's shape.
struct CapSample {
  sph::SphereFit sphere;
  Real fittedAngle = 0;      //!< [rad] sphere fit, wall plane up = 0
  Real fittedBaseRadius = 0; //!< [m] where the fitted sphere cuts the wall plane
  //! [m] where the equimolar sphere cuts the wall plane: concentric with the fit, its cap above the
  //! wall holds the drop's volume (Gibbs' dividing surface). The fit runs through the centres of the
  //! outermost particles, about dx/2 inside the liquid's surface, which would shorten the base by
  //! that over sin θ.
  Real equimolarBaseRadius = 0;
  //! [rad] where the equimolar sphere meets the wall plane, cos θ_e = −z_c / R_e. The fit runs
  //! inside the surface, and with the same centre a smaller sphere meets the plane farther from 90°
  //! (by about offset · |cot θ| / R rad, 6° at 150° and R0/dx = 16); θ_e is the angle that goes with
  //! the equimolar base, a = R_e sin θ_e.
  Real equimolarAngle = 0;
  Real surfaceOffset = 0;    //!< [m] equimolar radius − fitted radius
  Real footprintRadius = 0;  //!< [m] from the first fluid layer's area (up < dx)
  Real volumeAngle = 0;      //!< [rad] from the volume and the footprint radius (flat caps)
  Real volume = 0;           //!< [m³] (area in 2D) of the whole drop at the rest density
};

//! Volume (3D) or area (2D) above the wall plane of the sphere (circle) of `radius` centred at
//! `centreHeight` above it.
inline Real capVolume(Real centreHeight, Real radius, int dimension) {
  const Real h = std::clamp(radius + centreHeight, Real(0), 2 * radius);  // height of the part above the wall
  if (dimension == 3) return std::numbers::pi * h * h * (3 * radius - h) / 3;
  const Real a = std::acos(std::clamp(-centreHeight / radius, Real(-1), Real(1)));  // half-angle at the centre
  return radius * radius * (a - std::sin(a) * std::cos(a));
}

//! The radius of the sphere centred at `centreHeight` whose cap above the wall holds `volume`
//! (bisection from the fitted radius `guess`).
inline Real equimolarRadius(Real centreHeight, Real volume, int dimension, Real guess) {
  Real lo = std::max(Real(0), -centreHeight), hi = 2 * guess + std::abs(centreHeight);
  for (int k = 0; k < 100; ++k) {
    const Real mid = 0.5 * (lo + hi);
    (capVolume(centreHeight, mid, dimension) < volume ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

//! Samples the drop's shape: `interface` from sph::interfaceParticles, `restDensity` of the liquid.
inline CapSample sampleCap(const sph::FluidParticles& f, const std::vector<Index>& interface, const Vec3& axis,
                           int dimension, Real dx, Real skipHeight, Real restDensity,
                           const std::function<bool(Index)>& member) {
  const int up = dimension - 1;
  const Real copies = dimension == 3 ? 4 : 2;  // the quarter (half) and its mirror images
  CapSample c;
  int firstLayer = 0;
  for (Index i = 0; i < f.ownedCount(); ++i) {
    if (!member(i)) continue;
    c.volume += copies * f.mass[i] / restDensity;
    if (f.position[i][up] < dx) ++firstLayer;
  }
  const auto points = interfacePoints(f, interface, axis, dimension, skipHeight, member);
  if (points.size() > static_cast<std::size_t>(dimension) * 4) {
    c.sphere = sph::fitSphere(points, dimension);
    c.fittedAngle = sph::capContactAngle(c.sphere, 0, up);
    const Real centreHeight = c.sphere.centre[up];
    c.fittedBaseRadius = std::sqrt(std::max(Real(0), c.sphere.radius * c.sphere.radius - centreHeight * centreHeight));
    const Real equimolar = equimolarRadius(c.sphere.centre[up], c.volume, dimension, c.sphere.radius);
    c.surfaceOffset = equimolar - c.sphere.radius;
    c.equimolarBaseRadius = std::sqrt(std::max(Real(0), equimolar * equimolar - centreHeight * centreHeight));
    c.equimolarAngle = std::acos(std::clamp(-centreHeight / equimolar, Real(-1), Real(1)));
  } else {
    // A cap no higher than skipHeight leaves nothing to fit (a flat 30° cap at low resolution); only
    // the volume and footprint figures stand.
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    c.fittedAngle = c.fittedBaseRadius = c.equimolarBaseRadius = c.equimolarAngle = c.surfaceOffset = nan;
  }
  // π a² = 4 N₁ dx² for the quarter's first layer (3D); 2 a = 2 N₁ dx for the half (2D).
  c.footprintRadius = dimension == 3 ? std::sqrt(4 * firstLayer * dx * dx / std::numbers::pi) : firstLayer * dx;
  c.volumeAngle = firstLayer > 0 ? sph::capContactAngleFromVolume(c.volume, c.footprintRadius, dimension) : std::numbers::pi;
  return c;
}

}  // namespace mirrored_drop
