#include "wall/mass_properties.hpp"

#include <stdexcept>
#include <string>

namespace wall {

Eigen::Matrix3d MassProperties::inertiaAbout(const Vec3& point) const {
  const Vec3 d = point - centre;
  return inertia + mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

MassProperties massPropertiesOf(const WallMesh& mesh, Real density) {
  if (!(density > 0)) throw std::invalid_argument("mass properties of '" + mesh.name() + "': density must be positive");
  if (!mesh.isClosed())
    throw MeshError("mass properties of '" + mesh.name() + "': the mesh is open, so it bounds no solid");
  const TriangleSoup soup = mesh.toSoup();
  // Each outward triangle (a, b, c) with the origin spans a tetrahedron of signed volume det/6. Its
  // integrals: ∫ x dV = V (a + b + c)/4 and ∫ x xᵀ dV = V/20 (Σ v vᵀ + s sᵀ), s = a + b + c.
  Real volume = 0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : soup.triangles) {
    const Vec3 &a = soup.vertices[t[0]], &b = soup.vertices[t[1]], &c = soup.vertices[t[2]];
    const Real v = a.dot(b.cross(c)) / 6;
    const Vec3 s = a + b + c;
    volume += v;
    first += v * s / 4;
    second += v / 20 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(volume > 0))
    throw MeshError("mass properties of '" + mesh.name() + "': the enclosed volume is not positive (" +
                    std::to_string(volume) + " m³)");
  MassProperties p;
  p.mass = density * volume;
  p.centre = first / volume;
  // Second moment about the centre, then I = tr(C) 1 − C.
  const Eigen::Matrix3d central = density * (second - volume * p.centre * p.centre.transpose());
  p.inertia = central.trace() * Eigen::Matrix3d::Identity() - central;
  return p;
}

MassProperties boxMassProperties(const Vec3& lower, const Vec3& upper, Real density) {
  const Vec3 size = upper - lower;
  if (!(size.minCoeff() > 0) || !(density > 0))
    throw std::invalid_argument("box mass properties: the box needs positive sides and a positive density");
  MassProperties p;
  p.mass = density * size.prod();
  p.centre = 0.5 * (lower + upper);
  const Vec3 sq = size.cwiseProduct(size);
  p.inertia.diagonal() = p.mass / 12 * Vec3(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y());
  return p;
}

MassProperties rectangleMassProperties(const Vec3& lower, const Vec3& upper, Real density) {
  const Vec3 size = upper - lower;
  if (!(size.x() > 0 && size.y() > 0) || !(density > 0))
    throw std::invalid_argument("rectangle mass properties: the rectangle needs positive sides and a positive density");
  MassProperties p;
  p.mass = density * size.x() * size.y();
  p.centre = 0.5 * (lower + upper);
  p.centre.z() = 0;
  const Real a2 = size.x() * size.x(), b2 = size.y() * size.y();
  // Only I_zz acts in 2D; the other two are set equal so the tensor stays invertible and isotropic.
  p.inertia.diagonal().setConstant(p.mass / 12 * (a2 + b2));
  return p;
}

}  // namespace wall
