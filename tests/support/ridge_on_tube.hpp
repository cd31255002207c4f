#pragma once
// A liquid ridge on the outside of a horizontal tube, gravity off: its cross-section is a
// circular arc (constant curvature: Laplace with no body force) that meets the tube's circle at the
// contact angle θ, and it holds the liquid's cross-section area A. The construction, in the section
// plane with the tube's centre at the origin and the ridge on top, symmetric about x = 0:
// - the right contact point P = Rt (sin φ, cos φ), φ its angle from the top;
// - the tube's outward normal there n_t = (sin φ, cos φ); the arc's outward normal n_a makes the
//   angle θ with it, turned away from the liquid: n_a = (sin(φ + θ), cos(φ + θ)) (on a flat wall,
//   φ → 0, the cap's (sin θ, cos θ));
// - the arc's centre lies on x = 0: C = P − ρ n_a with ρ = Rt sin φ / sin(φ + θ), at height
//   d = Rt cos φ − ρ cos(φ + θ);
// - the liquid is the arc's disc less the tube's; its area grows with φ, so φ follows from A by
//   bisection on (0, π − θ).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sph/types.hpp"

namespace ridge_on_tube {

using sph::Real;
using sph::Vec3;

struct Ridge {
  Real contactHalfAngle = 0;  //!< φ [rad]
  Real arcRadius = 0;         //!< ρ [m]
  Real centreHeight = 0;      //!< d [m], above the tube's axis
};

//! Area [m²] between the arc over the top (from P to its mirror image) and the tube.
inline Real ridgeArea(const Ridge& r, Real Rt) {
  const Real phi = r.contactHalfAngle, rho = r.arcRadius, d = r.centreHeight;
  const Real Px = Rt * std::sin(phi), Pz = Rt * std::cos(phi);
  const Real start = std::atan2(Pz - d, Px);  // P seen from the arc's centre, in (−π/2, π/2)
  // Shoelace over the closed boundary: the arc counter-clockwise from P over the top to P', then the
  // tube clockwise from P' back to P.
  const int n = 4000;
  Real twiceArea = 0, xPrev = Px, zPrev = Pz;
  auto visit = [&](Real x, Real z) {
    twiceArea += xPrev * z - x * zPrev;
    xPrev = x, zPrev = z;
  };
  for (int k = 1; k <= n; ++k) {
    const Real b = start + (std::numbers::pi - 2 * start) * k / n;
    visit(rho * std::cos(b), d + rho * std::sin(b));
  }
  for (int k = 1; k <= n; ++k) {
    const Real a = std::numbers::pi / 2 + phi - 2 * phi * k / n;
    visit(Rt * std::cos(a), Rt * std::sin(a));
  }
  return twiceArea / 2;
}

inline Ridge ridgeFromContact(Real Rt, Real theta, Real phi) {
  Ridge r;
  r.contactHalfAngle = phi;
  r.arcRadius = Rt * std::sin(phi) / std::sin(phi + theta);
  r.centreHeight = Rt * std::cos(phi) - r.arcRadius * std::cos(phi + theta);
  return r;
}

//! The equilibrium ridge of cross-section `area` on a tube of radius Rt at contact angle θ [rad].
inline Ridge equilibriumRidge(Real Rt, Real theta, Real area) {
  Real lo = 0, hi = std::numbers::pi - theta;
  for (int k = 0; k < 200; ++k) {
    const Real mid = 0.5 * (lo + hi);
    (ridgeArea(ridgeFromContact(Rt, theta, mid), Rt) < area ? lo : hi) = mid;
  }
  return ridgeFromContact(Rt, theta, 0.5 * (lo + hi));
}

struct Meeting {
  Real contactAngle = std::numeric_limits<Real>::quiet_NaN();      //!< θ [rad]
  Real contactHalfAngle = std::numeric_limits<Real>::quiet_NaN();  //!< φ of the right contact point [rad]
};

//! Where the circle of `centre` (x, z in its first two components) and `radius` meets the tube's
//! circle (radius Rt about the origin) on the right (x > its centre's side), and the angle between
//! them there: cos θ = n_arc·n_tube. NaN when the circles do not meet.
inline Meeting contactAngleWithTube(const Vec3& centre, Real radius, Real Rt) {
  const Real cx = centre[0], cz = centre[1], D = std::hypot(cx, cz);
  const Real along = (Rt * Rt - radius * radius + D * D) / (2 * D);  // from the tube's centre towards C
  const Real across2 = Rt * Rt - along * along;
  Meeting m;
  if (!(D > 0) || across2 < 0) return m;
  const Real ux = cx / D, uz = cz / D, across = std::sqrt(across2);
  // Of the two intersections, the one on the right of the line from the tube's centre to C.
  const Real Px = along * ux + across * uz, Pz = along * uz - across * ux;
  const Real cosTheta = (Px * (Px - cx) + Pz * (Pz - cz)) / (Rt * radius);
  m.contactAngle = std::acos(std::clamp(cosTheta, Real(-1), Real(1)));
  m.contactHalfAngle = std::atan2(Px, Pz);
  return m;
}

}  // namespace ridge_on_tube
