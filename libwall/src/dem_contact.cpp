#include "wall/dem_contact.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wall {

Real ContactLaw::dampingRatio() const {
  const Real l = std::log(restitution);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

void ContactLaw::validate() const {
  if (!(normalStiffness > 0)) throw std::invalid_argument("contact: stiffness must be positive");
  if (!(restitution > 0 && restitution <= 1)) throw std::invalid_argument("contact: restitution must lie in (0, 1]");
  if (!(friction >= 0)) throw std::invalid_argument("contact: friction must not be negative");
  if (!(tangentialStiffnessRatio > 0)) throw std::invalid_argument("contact: tangential stiffness ratio must be positive");
  if (!(radius > 0)) throw std::invalid_argument("contact: radius must be positive");
}

bool PlaneSurface::probe(const Vec3& x, Real range, Real& distance, Vec3& normal) const {
  distance = (x - point_).dot(normal_);
  normal = normal_;
  return distance <= range;
}

bool MeshSurface::probe(const Vec3& x, Real range, Real& distance, Vec3& normal) const {
  const auto n = mesh_.nearest(x);
  if (n.distance > range) return false;
  const Vec3 d = x - n.point;
  // Which side: the face normal's, robust at edges and vertices where d is not along it.
  const bool free = (d.dot(n.normal) >= 0) != vessel_;
  distance = free ? n.distance : -n.distance;
  const Vec3 faceNormal = vessel_ ? Vec3(-n.normal) : n.normal;
  normal = n.distance > 1e-12 * (1 + x.norm()) ? Vec3((free ? 1 : -1) * d / n.distance) : faceNormal;
  return true;
}

Vec3 contactForce(const ContactLaw& law, Real overlap, const Vec3& normal, const Vec3& relativeVelocity, Real mass,
                  int touching, Real h, Vec3& spring) {
  const Real kn = law.normalStiffness, kt = law.tangentialStiffnessRatio * kn;
  const Real share = mass / std::max(touching, 1);
  const Real zeta = law.dampingRatio();
  const Real gn = 2 * zeta * std::sqrt(share * kn), gt = 2 * zeta * std::sqrt(share * kt);
  const Real vn = relativeVelocity.dot(normal);
  const Real fn = kn * overlap - gn * vn;
  const Vec3 vt = relativeVelocity - vn * normal;
  // The spring stays in the tangent plane as the contact turns.
  spring -= spring.dot(normal) * normal;
  spring += h * vt;
  Vec3 ft = -kt * spring - gt * vt;
  const Real cap = law.friction * std::max(fn, Real(0));
  const Real ftNorm = ft.norm();
  if (ftNorm > cap) {
    ft *= ftNorm > 0 ? cap / ftNorm : 0;
    spring = -(ft + gt * vt) / kt;  // sliding: the spring holds the Coulomb force
  }
  return fn * normal + ft;
}

}  // namespace wall
