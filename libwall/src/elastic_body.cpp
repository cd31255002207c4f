#include "wall/elastic_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace wall {

namespace {

using Mat3 = Eigen::Matrix3d;

// d(shape function)/d(reference coordinates ξ, η, ζ) of each node at barycentric point L (L0 = 1 − ξ − η − ζ).
Eigen::Matrix<Real, 10, 3> shapeGradients(const std::array<Real, 4>& L, bool quadratic) {
  const std::array<Vec3, 4> dL{Vec3(-1, -1, -1), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  Eigen::Matrix<Real, 10, 3> g = Eigen::Matrix<Real, 10, 3>::Zero();
  for (int a = 0; a < 4; ++a) g.row(a) = (quadratic ? 4 * L[static_cast<std::size_t>(a)] - 1 : 1.0) * dL[static_cast<std::size_t>(a)].transpose();
  if (quadratic)
    for (std::size_t m = 0; m < kTetEdges.size(); ++m) {
      const auto i = static_cast<std::size_t>(kTetEdges[m][0]), j = static_cast<std::size_t>(kTetEdges[m][1]);
      g.row(static_cast<int>(4 + m)) = 4 * (L[j] * dL[i] + L[i] * dL[j]).transpose();
    }
  return g;
}

// R of the polar decomposition F = R S, a proper rotation even for an inverted element.
Mat3 rotationOf(const Mat3& F) {
  Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  const Mat3 V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0) U.col(2) *= -1;
  return U * V.transpose();
}

}  // namespace

ElasticBody::ElasticBody(TetMesh mesh, const ElasticMaterial& material) : mesh_(std::move(mesh)), material_(material) {
  const Real E = material.youngModulus, nu = material.poissonRatio;
  if (!(material.density > 0) || !(E > 0) || !(nu > -1 && nu < 0.5) || !(material.massDamping >= 0))
    throw std::invalid_argument("elastic body: density and Young's modulus must be positive, Poisson's ratio in (-1, 0.5) "
                                "and the damping not negative");
  if (mesh_.elements.empty()) throw std::invalid_argument("elastic body: the mesh has no elements");
  mu_ = E / (2 * (1 + nu));
  lambda_ = E * nu / ((1 + nu) * (1 - 2 * nu));
  const std::size_t n = mesh_.nodes.size();
  x_ = mesh_.nodes;
  v_.assign(n, Vec3::Zero());
  a_.assign(n, Vec3::Zero());
  force_.assign(n, Vec3::Zero());
  load_.assign(n, Vec3::Zero());
  mass_.assign(n, 0);
  clamped_.assign(n, 0);
  // One point at the centroid integrates the linear element exactly; the 4-point rule (degree 2) the
  // quadratic one (its strains are linear).
  std::vector<std::array<Real, 4>> rule;
  if (mesh_.quadratic) {
    const Real a = 0.5854101966249685, b = 0.1381966011250105;
    rule = {{a, b, b, b}, {b, a, b, b}, {b, b, a, b}, {b, b, b, a}};
  } else {
    rule = {{0.25, 0.25, 0.25, 0.25}};
  }
  const int nodesPer = mesh_.nodesPerElement();
  points_.resize(mesh_.elements.size());
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    const auto& element = mesh_.elements[e];
    Real elementVolume = 0;
    for (const auto& L : rule) {
      const auto dNdXi = shapeGradients(L, mesh_.quadratic);
      Mat3 J = Mat3::Zero();  // J_kl = Σ_a X_a,k dN_a/dξ_l
      for (int a = 0; a < nodesPer; ++a) J += mesh_.nodes[static_cast<std::size_t>(element[static_cast<std::size_t>(a)])] * dNdXi.row(a);
      const Real det = J.determinant();
      if (!(det > 0))
        throw std::invalid_argument("elastic body: element " + std::to_string(e) + " has zero or negative volume (" +
                                    std::to_string(det / 6) + " m^3): its corners are in the wrong order or coincide");
      QuadraturePoint q;
      q.gradient = dNdXi * J.inverse();
      q.weight = det / 6 / static_cast<Real>(rule.size());
      elementVolume += q.weight;
      points_[e].push_back(q);
    }
    const Real m = material.density * elementVolume;
    for (int a = 0; a < nodesPer; ++a)
      mass_[static_cast<std::size_t>(element[static_cast<std::size_t>(a)])] += mesh_.quadratic ? (a < 4 ? m / 36 : 4 * m / 27) : m / 4;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!(mass_[i] > 0)) throw std::invalid_argument("elastic body: node " + std::to_string(i) + " belongs to no element");
  stableStep_ = 0.8 * 2 / maxFrequency();
}

std::size_t ElasticBody::clamp(const std::function<bool(const Vec3&)>& where) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (where(mesh_.nodes[i])) {
      clamped_[i] = 1;
      v_[i].setZero();
      ++count;
    }
  return count;
}

void ElasticBody::clampNodes(std::span<const std::size_t> nodes) {
  for (const std::size_t i : nodes) {
    if (i >= x_.size()) throw std::out_of_range("elastic body: no node " + std::to_string(i) + " to clamp");
    clamped_[i] = 1;
    v_[i].setZero();
  }
}

std::size_t ElasticBody::clampedCount() const {
  return static_cast<std::size_t>(std::count(clamped_.begin(), clamped_.end(), char(1)));
}

void ElasticBody::clearLoads() {
  for (Vec3& f : load_) f.setZero();
}

Eigen::Matrix3d ElasticBody::deformationGradient(std::size_t element, const QuadraturePoint& q) const {
  const auto& e = mesh_.elements[element];
  Mat3 F = Mat3::Zero();  // F = Σ_a x_a ⊗ dN_a/dX
  for (int a = 0; a < mesh_.nodesPerElement(); ++a) F += x_[static_cast<std::size_t>(e[static_cast<std::size_t>(a)])] * q.gradient.row(a);
  return F;
}

void ElasticBody::computeInternalForces() {
  for (Vec3& f : force_) f.setZero();
  const int nodesPer = mesh_.nodesPerElement();
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    const auto& element = mesh_.elements[e];
    for (const QuadraturePoint& q : points_[e]) {
      const Mat3 F = deformationGradient(e, q);
      const Mat3 R = rotationOf(F);
      const Mat3 P = 2 * mu_ * (F - R) + lambda_ * ((R.transpose() * F).trace() - 3) * R;
      for (int a = 0; a < nodesPer; ++a)
        force_[static_cast<std::size_t>(element[static_cast<std::size_t>(a)])] -= q.weight * P * q.gradient.row(a).transpose();
    }
  }
  forcesCurrent_ = true;
}

std::span<const Vec3> ElasticBody::internalForces() {
  if (!forcesCurrent_) computeInternalForces();
  return force_;
}

void ElasticBody::step(Real h) {
  if (!forcesCurrent_) computeInternalForces();
  const Real alpha = material_.massDamping;
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (clamped_[i]) continue;
    const Vec3 a = (force_[i] + load_[i]) / mass_[i] + gravity_;
    v_[i] += 0.5 * h * (a - alpha * v_[i]);
    x_[i] += h * v_[i];
  }
  computeInternalForces();
  for (std::size_t i = 0; i < n; ++i) {
    if (clamped_[i]) continue;
    const Vec3 a = (force_[i] + load_[i]) / mass_[i] + gravity_;
    v_[i] = (v_[i] + 0.5 * h * a) / (1 + 0.5 * h * alpha);  // the damping implicit: stable for any α
    a_[i] = a - alpha * v_[i];
  }
}

int ElasticBody::advance(Real dt) {
  if (!(dt > 0)) return 0;
  const int steps = static_cast<int>(std::ceil(dt / stableStep_ * (1 - 1e-12)));
  for (int s = 0; s < steps; ++s) step(dt / steps);
  return steps;
}

Real ElasticBody::kineticEnergy() const {
  Real k = 0;
  for (std::size_t i = 0; i < v_.size(); ++i) k += 0.5 * mass_[i] * v_[i].squaredNorm();
  return k;
}

Real ElasticBody::gravityEnergy() const {
  Real u = 0;
  for (std::size_t i = 0; i < x_.size(); ++i) u -= mass_[i] * gravity_.dot(x_[i]);
  return u;
}

Real ElasticBody::strainEnergy() const {
  Real w = 0;
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    for (const QuadraturePoint& q : points_[e]) {
      const Mat3 F = deformationGradient(e, q);
      const Mat3 R = rotationOf(F);
      const Real stretch = (R.transpose() * F).trace() - 3;
      w += q.weight * (mu_ * (F - R).squaredNorm() + 0.5 * lambda_ * stretch * stretch);
    }
  }
  return w;
}

// Power iteration on M⁻¹K of linear elasticity (the corotated model's stiffness at rest), all nodes
// free: clamping can only lower ω_max. The Rayleigh quotient approaches ω_max² from below, which the
// safety factor of stableTimeStep covers.
Real ElasticBody::maxFrequency() const {
  const std::size_t n = x_.size();
  const int nodesPer = mesh_.nodesPerElement();
  std::vector<Vec3> u(n), ku(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = Vec3(std::sin(1.3 * i + 0.1), std::cos(2.1 * i), std::sin(0.7 * i + 1.7));
  Real omega2 = 0;
  for (int iteration = 0; iteration < 80; ++iteration) {
    for (Vec3& f : ku) f.setZero();
    for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
      const auto& element = mesh_.elements[e];
      for (const QuadraturePoint& q : points_[e]) {
        Mat3 H = Mat3::Zero();
        for (int a = 0; a < nodesPer; ++a) H += u[static_cast<std::size_t>(element[static_cast<std::size_t>(a)])] * q.gradient.row(a);
        const Mat3 sigma = mu_ * (H + H.transpose()) + lambda_ * H.trace() * Mat3::Identity();
        for (int a = 0; a < nodesPer; ++a)
          ku[static_cast<std::size_t>(element[static_cast<std::size_t>(a)])] += q.weight * sigma * q.gradient.row(a).transpose();
      }
    }
    Real uKu = 0, uMu = 0, norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      uKu += u[i].dot(ku[i]);
      uMu += mass_[i] * u[i].squaredNorm();
    }
    omega2 = uKu / uMu;
    for (std::size_t i = 0; i < n; ++i) {
      u[i] = ku[i] / mass_[i];
      norm = std::max(norm, u[i].cwiseAbs().maxCoeff());
    }
    for (Vec3& x : u) x /= norm;
  }
  return std::sqrt(omega2);
}

}  // namespace wall
