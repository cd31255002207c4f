#include "wall/face_loads.hpp"

#include <limits>
#include <stdexcept>

namespace wall {

FaceLoads::FaceLoads(const WallMesh& mesh, const ParticleWall& wall, Real spacing) : faces_(mesh.toSoup()) {
  faceNormal_.resize(faces_.size());
  faceArea_.resize(faces_.size());
  for (std::size_t t = 0; t < faces_.size(); ++t) {
    const auto& tri = faces_.triangles[t];
    const Vec3 cross = (faces_.vertices[tri[1]] - faces_.vertices[tri[0]]).cross(faces_.vertices[tri[2]] - faces_.vertices[tri[0]]);
    faceArea_[t] = 0.5 * cross.norm();
    faceNormal_[t] = cross.normalized();
  }
  const auto x = wall.positions();
  faceOf_.resize(x.size());
  firstLayer_.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const auto near = mesh.nearest(x[k]);
    faceOf_[k] = near.face;
    firstLayer_[k] = near.distance < spacing;
  }
}

std::vector<Vec3> FaceLoads::verticesAt(const ParticleWall& wall, Real time) const {
  if (wall.deformation()) return wall.deformation()->deformedPoints(faces_.vertices);  // at the solid's current state
  if (!wall.motion()) return faces_.vertices;
  const RigidKinematics k = wall.motion()->at(time);
  const Vec3 c = wall.motion()->centre();
  std::vector<Vec3> out;
  out.reserve(faces_.vertices.size());
  for (const Vec3& v : faces_.vertices) out.push_back(c + k.displacement + k.rotation * (v - c));
  return out;
}

std::vector<double> FaceLoads::meanPressure(std::span<const Real> particlePressure) const {
  if (particlePressure.size() != faceOf_.size())
    throw std::invalid_argument("face loads: one pressure per wall particle is needed");
  std::vector<double> sum(faces_.size(), 0.0), count(faces_.size(), 0.0);
  for (std::size_t k = 0; k < faceOf_.size(); ++k)
    if (firstLayer_[k]) {
      sum[faceOf_[k]] += particlePressure[k];
      count[faceOf_[k]] += 1;
    }
  for (std::size_t t = 0; t < sum.size(); ++t) sum[t] = count[t] > 0 ? sum[t] / count[t] : std::numeric_limits<double>::quiet_NaN();
  return sum;
}

std::vector<double> FaceLoads::normalStress(const ParticleWall& wall, Real time) const {
  const auto force = wall.fluidForce();
  const Eigen::Matrix3d rotation = wall.motion() ? wall.motion()->at(time).rotation : Eigen::Matrix3d::Identity();
  std::vector<double> load(faces_.size(), 0.0);
  std::vector<char> has(faces_.size(), 0);
  // The forces are in the world frame; the face normal turns with the wall.
  for (std::size_t k = 0; k < faceOf_.size() && k < force.size(); ++k) {
    load[faceOf_[k]] -= force[k].dot(rotation * faceNormal_[faceOf_[k]]);
    has[faceOf_[k]] = 1;
  }
  for (std::size_t t = 0; t < load.size(); ++t)
    load[t] = has[t] && faceArea_[t] > 0 ? load[t] / faceArea_[t] : std::numeric_limits<double>::quiet_NaN();
  return load;
}

}  // namespace wall
