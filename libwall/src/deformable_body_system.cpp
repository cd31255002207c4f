#include "wall/deformable_body_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace wall {

using Mat3 = Eigen::Matrix3d;

struct DeformableBodySystem::Body {
  explicit Body(ElasticBody s) : solid(std::move(s)) {}
  ElasticBody solid;
  ParticleWall* wall = nullptr;
  std::vector<Embedding> embedding;  // per wall particle
  std::vector<Mat3> cornerInverse;   // per element: [X1 − X0, X2 − X0, X3 − X0]⁻¹
  std::vector<Eigen::AlignedBox3d> boxes;  // per element, at t = 0

  // The element that holds X (the least negative barycentric coordinate wins, so a point outside
  // the solid takes its nearest element) and the weights there. The whole mesh is searched: a
  // particle is embedded once, and a bounding-box pre-check finds the element of an inside point
  // without computing the others.
  Embedding embed(const Vec3& X) const {
    const TetMesh& mesh = solid.mesh();
    Real best = -std::numeric_limits<Real>::infinity();
    std::array<Real, 4> bestL{};
    int bestElement = -1;
    for (int pass = 0; pass < 2 && !(best >= -1e-9); ++pass)  // first the elements whose box holds X
      for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
        if (pass == 0 && boxes[e].exteriorDistance(X) > 0) continue;
        const Vec3 l = cornerInverse[e] * (X - mesh.nodes[static_cast<std::size_t>(mesh.elements[e][0])]);
        const std::array<Real, 4> L{1 - l.sum(), l.x(), l.y(), l.z()};
        const Real worst = *std::min_element(L.begin(), L.end());
        if (worst > best) {
          best = worst;
          bestL = L;
          bestElement = static_cast<int>(e);
        }
        if (pass == 0 && worst >= -1e-9) break;
      }
    Embedding m;
    m.element = bestElement;
    if (mesh.quadratic && best >= -1e-9) {
      m.nodes = 10;
      for (std::size_t a = 0; a < 4; ++a) m.weight[a] = bestL[a] * (2 * bestL[a] - 1);
      for (std::size_t k = 0; k < kTetEdges.size(); ++k)
        m.weight[4 + k] = 4 * bestL[static_cast<std::size_t>(kTetEdges[k][0])] * bestL[static_cast<std::size_t>(kTetEdges[k][1])];
    } else {
      m.nodes = 4;
      for (std::size_t a = 0; a < 4; ++a) m.weight[a] = bestL[a];
    }
    return m;
  }
  // Σ N_a (x_a + τ u_a) at an embedding.
  Vec3 placeOf(const Embedding& m, Real tau) const {
    const auto x = solid.positions(), v = solid.velocities();
    const auto& e = solid.mesh().elements[static_cast<std::size_t>(m.element)];
    Vec3 out = Vec3::Zero();
    for (int k = 0; k < m.nodes; ++k) {
      const auto n = static_cast<std::size_t>(e[static_cast<std::size_t>(k)]);
      out += m.weight[static_cast<std::size_t>(k)] * (x[n] + tau * v[n]);
    }
    return out;
  }
};

namespace {

// The element's corner deformation gradient F = [x1 − x0, x2 − x0, x3 − x0] D⁻¹, turned into its
// rotation (polar factor), a proper rotation even for an inverted element.
Mat3 cornerRotation(const std::array<int, 10>& e, std::span<const Vec3> x, const Mat3& inverse) {
  Mat3 D;
  for (int c = 0; c < 3; ++c) D.col(c) = x[static_cast<std::size_t>(e[static_cast<std::size_t>(c + 1)])] - x[static_cast<std::size_t>(e[0])];
  Eigen::JacobiSVD<Mat3> svd(D * inverse, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) *= -1;
  return U * svd.matrixV().transpose();
}

}  // namespace

class DeformableBodySystem::Deformation : public WallDeformation {
 public:
  Deformation(const DeformableBodySystem& system, const Body& body) : system_(system), body_(body) {}
  void place(Real time, std::span<const Vec3> referenceNormal, const Placement& out) const override {
    const ElasticBody& s = body_.solid;
    const auto x = s.positions(), v = s.velocities(), a = s.accelerations();  // x: for the rotations
    const auto& elements = s.mesh().elements;
    const Real tau = time - system_.now_;  // the fluid's predictor x + τ u from the solid's state
    std::vector<Mat3> rotation(elements.size());
    std::vector<char> known(elements.size(), 0);
    for (std::size_t p = 0; p < body_.embedding.size(); ++p) {
      const Embedding& m = body_.embedding[p];
      const auto& e = elements[static_cast<std::size_t>(m.element)];
      Vec3 vp = Vec3::Zero();
      for (int k = 0; k < m.nodes; ++k) {
        const auto n = static_cast<std::size_t>(e[static_cast<std::size_t>(k)]);
        vp += m.weight[static_cast<std::size_t>(k)] * (v[n] + tau * a[n]);
      }
      const Vec3 xp = body_.placeOf(m, tau);
      const auto el = static_cast<std::size_t>(m.element);
      if (!known[el]) {
        rotation[el] = cornerRotation(e, x, body_.cornerInverse[el]);
        known[el] = 1;
      }
      out.position[p] = xp;
      out.velocity[p] = vp;
      out.acceleration[p] = Vec3::Zero();  // not ap: see the header, "added mass"
      out.normal[p] = rotation[el] * referenceNormal[p];
    }
  }

  std::vector<Vec3> deformedPoints(std::span<const Vec3> reference) const override {
    std::vector<Vec3> out;
    out.reserve(reference.size());
    for (const Vec3& X : reference) out.push_back(body_.placeOf(body_.embed(X), 0));
    return out;
  }

 private:
  const DeformableBodySystem& system_;
  const Body& body_;
};

DeformableBodySystem::DeformableBodySystem(const Vec3& gravity) : gravity_(gravity) {}
DeformableBodySystem::~DeformableBodySystem() = default;
ElasticBody& DeformableBodySystem::body(std::size_t b) { return bodies_[b]->solid; }
const ElasticBody& DeformableBodySystem::body(std::size_t b) const { return bodies_[b]->solid; }
const ParticleWall& DeformableBodySystem::wall(std::size_t b) const { return *bodies_[b]->wall; }

std::size_t DeformableBodySystem::addBody(ElasticBody solid, ParticleWall& wall) {
  if (wall.size() == 0) throw std::invalid_argument("deformable body '" + wall.name() + "': its wall has no particles");
  auto body = std::make_unique<Body>(std::move(solid));
  body->wall = &wall;
  body->solid.setGravity(gravity_);
  const TetMesh& mesh = body->solid.mesh();
  body->cornerInverse.resize(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    Mat3 D;
    for (int c = 0; c < 3; ++c)
      D.col(c) = mesh.nodes[static_cast<std::size_t>(mesh.elements[e][static_cast<std::size_t>(c + 1)])] -
                 mesh.nodes[static_cast<std::size_t>(mesh.elements[e][0])];
    body->cornerInverse[e] = D.inverse();
  }
  const auto positions = wall.referencePositions().empty() ? wall.positions() : wall.referencePositions();
  body->boxes.resize(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (int c = 0; c < 4; ++c) body->boxes[e].extend(mesh.nodes[static_cast<std::size_t>(mesh.elements[e][static_cast<std::size_t>(c)])]);
  body->embedding.reserve(positions.size());
  for (const Vec3& X : positions) body->embedding.push_back(body->embed(X));
  bodies_.push_back(std::move(body));
  Body& added = *bodies_.back();
  wall.setDeformation(std::make_shared<Deformation>(*this, added), now_);
  return bodies_.size() - 1;
}

void DeformableBodySystem::placeWalls() {
  for (auto& b : bodies_) b->wall->moveTo(now_);
}

void DeformableBodySystem::completeStep(Real time, Real dt, std::span<const Vec3> /*none: the walls have theirs*/) {
  lastSubsteps_ = 0;
  for (auto& b : bodies_) {
    ElasticBody& s = b->solid;
    s.clearLoads();
    const auto force = b->wall->fluidForce();
    const auto& elements = s.mesh().elements;
    for (std::size_t p = 0; p < b->embedding.size(); ++p) {
      const Embedding& m = b->embedding[p];
      const auto& e = elements[static_cast<std::size_t>(m.element)];
      for (int k = 0; k < m.nodes; ++k)
        s.addLoad(static_cast<std::size_t>(e[static_cast<std::size_t>(k)]), m.weight[static_cast<std::size_t>(k)] * force[p]);
    }
    lastSubsteps_ = std::max(lastSubsteps_, s.advance(dt));
  }
  now_ = time + dt;
  placeWalls();
}

sph::WallState DeformableBodySystem::saveState() const {
  sph::WallState state;
  state.arrays["time"] = {now_};
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const ElasticBody& s = bodies_[b]->solid;
    const auto put = [&](const std::string& name, std::span<const Vec3> values) {
      auto& out = state.arrays[name + "_" + std::to_string(b)];
      for (const Vec3& v : values) out.insert(out.end(), v.data(), v.data() + 3);
    };
    put("position", s.positions());
    put("velocity", s.velocities());
    put("acceleration", s.accelerations());
  }
  return state;
}

void DeformableBodySystem::restoreState(const sph::WallState& state) {
  if (state.empty() && !bodies_.empty())
    throw std::invalid_argument("the restart holds no state of the " + std::to_string(bodies_.size()) + " deformable bodies");
  const auto array = [&](const std::string& name, std::size_t size) -> const std::vector<Real>& {
    return state.array(name, size, "deformable bodies");
  };
  const Real time = array("time", 1)[0];
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    ElasticBody& s = bodies_[b]->solid;
    const std::size_t n = s.nodeCount();
    const auto& x = array("position_" + std::to_string(b), 3 * n);
    const auto& v = array("velocity_" + std::to_string(b), 3 * n);
    const auto& a = array("acceleration_" + std::to_string(b), 3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      s.setPosition(i, Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]));
      s.setVelocity(i, Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]));
      s.setAcceleration(i, Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]));
    }
  }
  now_ = time;
  placeWalls();
}

}  // namespace wall
