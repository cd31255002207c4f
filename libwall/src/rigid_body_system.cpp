#include "wall/rigid_body_system.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <unordered_map>
#include <utility>

namespace wall {

namespace {
// Outer-layer test on a hash of the body's particles: is any particle within dx/2 of x + dx n?
std::vector<bool> outerLayer(const ParticleWall& shape, Real dx) {
  const auto cellOf = [dx](const Vec3& x) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(x.x() / dx)),
                                    static_cast<long long>(std::floor(x.y() / dx)),
                                    static_cast<long long>(std::floor(x.z() / dx))};
  };
  struct Hash {
    std::size_t operator()(const std::array<long long, 3>& c) const {
      return std::size_t(c[0] * 73856093LL) ^ std::size_t(c[1] * 19349663LL) ^ std::size_t(c[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, Hash> cells;
  const auto x = shape.positions();
  for (std::size_t k = 0; k < x.size(); ++k) cells[cellOf(x[k])].push_back(k);
  std::vector<bool> outer(x.size(), true);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vec3 probe = x[k] + dx * shape.normals()[k];
    const auto c = cellOf(probe);
    for (long long i = -1; i <= 1 && outer[k]; ++i)
      for (long long j = -1; j <= 1 && outer[k]; ++j)
        for (long long l = -1; l <= 1 && outer[k]; ++l) {
          const auto it = cells.find({c[0] + i, c[1] + j, c[2] + l});
          if (it == cells.end()) continue;
          for (const std::size_t m : it->second)
            if (m != k && (x[m] - probe).squaredNorm() < 0.25 * dx * dx) outer[k] = false;
        }
  }
  return outer;
}
}  // namespace

RigidBodySystem::RigidBodySystem(const ContactLaw& contact, const Vec3& gravity) : contact_(contact), gravity_(gravity) {
  contact_.validate();
}

std::size_t RigidBodySystem::addBody(const std::string& name, const MassProperties& mass, const ParticleWall& shape,
                                     const Joint& joint) {
  if (shape.size() == 0) throw std::invalid_argument("rigid body '" + name + "': it has no wall particles");
  if (reference_.size() + shape.size() > 0x7fffffffu)
    throw std::invalid_argument("rigid body '" + name + "': too many wall particles");
  Body b{name, RigidBody(mass, joint)};
  b.first = reference_.size();
  b.count = shape.size();
  const Real dx = 2 * contact_.radius;
  const auto outer = outerLayer(shape, dx);
  const Vec3 centre = b.body.rotationCentre();
  for (std::size_t k = 0; k < shape.size(); ++k) {
    const Vec3 x = shape.positions()[k];
    reference_.push_back(x);
    referenceNormal_.push_back(shape.normals()[k]);
    position_.push_back(x);
    normal_.push_back(shape.normals()[k]);
    velocity_.push_back(Vec3::Zero());
    acceleration_.push_back(Vec3::Zero());
    force_.push_back(Vec3::Zero());
    volume_.push_back(shape.wallParticles().volume[k]);
    surface_.push_back(shape.surfaces()[k]);
    owner_.push_back(static_cast<int>(bodies_.size()));
    if (outer[k]) {
      contactParticles_.push_back(static_cast<std::uint32_t>(b.first + k));
      b.reach = std::max(b.reach, (x - centre).norm() + contact_.radius);
    }
  }
  // The mass a contact at the body's reach feels (translation and the turn it makes), for the
  // sub-step only: m_c = 1 / (1/m + reach² / I_min), or I_min / reach² on a joint.
  const Eigen::Matrix3d inertia = joint.kind == Joint::Kind::Free ? mass.inertia : mass.inertiaAbout(joint.point);
  const Real inertiaMin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues().minCoeff();
  const Real turning = b.reach * b.reach / inertiaMin;
  b.contactMass = 1 / ((joint.kind == Joint::Kind::Free ? 1 / mass.mass : 0) + turning);
  bodies_.push_back(std::move(b));
  moved_ = true;
  return bodies_.size() - 1;
}

void RigidBodySystem::addSurface(std::shared_ptr<const ContactSurface> surface) {
  if (!surface) throw std::invalid_argument("rigid bodies: a contact surface must not be null");
  surfaces_.push_back(std::move(surface));
}

std::size_t RigidBodySystem::contactParticleCount(std::size_t b) const {
  return static_cast<std::size_t>(std::count_if(contactParticles_.begin(), contactParticles_.end(),
                                                [&](std::uint32_t k) { return owner_[k] == static_cast<int>(b); }));
}

sph::WallParticlesView RigidBodySystem::wallParticles() const {
  return {position_, velocity_, acceleration_, normal_, volume_, surface_};
}

bool RigidBodySystem::consumeMovedFlag() {
  const bool moved = moved_;
  moved_ = false;
  return moved;
}

void RigidBodySystem::placeParticles() {
  for (const Body& b : bodies_) {
    const Eigen::Matrix3d r = b.body.rotation();
    const Vec3 f = load(b), tau = loadTorque(b);
    for (std::size_t k = b.first; k < b.first + b.count; ++k) {
      position_[k] = b.body.placeOf(reference_[k]);
      normal_[k] = r * referenceNormal_[k];
      velocity_[k] = b.body.velocityAt(position_[k]);
      acceleration_[k] = b.body.accelerationAt(position_[k], f, tau);
    }
  }
  moved_ = true;
}

void RigidBodySystem::takeFluidForces(std::span<const Vec3> force) {
  if (force.size() != force_.size()) throw std::logic_error("rigid bodies: force array has the wrong size");
  std::copy(force.begin(), force.end(), force_.begin());
  for (Body& b : bodies_) {
    const Vec3 o = b.body.rotationCentre();
    b.fluidForce.setZero();
    b.fluidTorque.setZero();
    for (std::size_t k = b.first; k < b.first + b.count; ++k) {
      b.fluidForce += force[k];
      b.fluidTorque += (position_[k] - o).cross(force[k]);
    }
  }
}

void RigidBodySystem::receiveForces(std::span<const Vec3> force) {
  takeFluidForces(force);
  placeParticles();  // the wall accelerations now include the fluid's load
}

void RigidBodySystem::advanceToHalfStep(Real /*time*/, Real dt) {
  stepStart_.clear();
  for (Body& b : bodies_) {
    stepStart_.push_back(b.body.state());
    // The fluid's predictor: x* = x + Δt/2 v, v* = v + Δt/2 a(t).
    const Vec3 f = load(b), tau = loadTorque(b);
    b.body.drift(0.5 * dt);
    b.body.kick(0.5 * dt, f, tau);
  }
  placeParticles();
}

void RigidBodySystem::findCandidates(Real dt) {
  candidates_.clear();
  groupSize_.clear();
  groupMass_.clear();
  std::map<std::pair<int, int>, int> groups;
  const auto groupOf = [&](int body, int other, Real mass) {
    const auto [it, inserted] = groups.try_emplace({body, other}, static_cast<int>(groupSize_.size()));
    if (inserted) {
      groupSize_.push_back(0);
      groupMass_.push_back(mass);
    }
    ++groupSize_[it->second];
    return it->second;
  };
  const Real r = contact_.radius;
  // How far a contact particle can travel in the step, with room to spare.
  std::vector<Real> travel(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBody& body = bodies_[b].body;
    const Real speed = body.centreVelocity().norm() + body.angularVelocity().norm() * bodies_[b].reach;
    const Real accel = load(bodies_[b]).norm() / body.mass().mass;
    travel[b] = 2 * speed * dt + accel * dt * dt + 0.5 * r;
  }
  TangentialSprings kept;
  for (const std::uint32_t i : contactParticles_) {
    const int bi = owner_[i];
    for (std::size_t s = 0; s < surfaces_.size(); ++s) {
      Real distance;
      Vec3 n;
      if (!surfaces_[s]->probe(position_[i], r + travel[bi], distance, n) || distance > r + travel[bi]) continue;
      candidates_.push_back({i, static_cast<std::uint32_t>(s), -1,
                             groupOf(bi, -1 - static_cast<int>(s), bodies_[bi].body.mass().mass)});
      const auto spring = springs_.find(surfaceContactKey(i, static_cast<std::uint32_t>(s)));
      if (spring != springs_.end()) kept.insert(*spring);
    }
  }
  // Body pairs by their bounding spheres, then particle pairs.
  for (std::size_t a = 0; a < bodies_.size(); ++a)
    for (std::size_t c = a + 1; c < bodies_.size(); ++c) {
      const Real reach = travel[a] + travel[c] + 2 * r;
      const Vec3 oa = bodies_[a].body.rotationCentre(), oc = bodies_[c].body.rotationCentre();
      if ((oa - oc).norm() > bodies_[a].reach + bodies_[c].reach + reach) continue;
      const Real ma = bodies_[a].body.mass().mass, mc = bodies_[c].body.mass().mass;
      for (const std::uint32_t i : contactParticles_) {
        if (owner_[i] != static_cast<int>(a) || (position_[i] - oc).norm() > bodies_[c].reach + reach) continue;
        for (const std::uint32_t j : contactParticles_) {
          if (owner_[j] != static_cast<int>(c) || (position_[i] - position_[j]).norm() > reach) continue;
          candidates_.push_back({i, j, static_cast<int>(c), groupOf(static_cast<int>(a), static_cast<int>(c), ma * mc / (ma + mc))});
          const auto spring = springs_.find(particleContactKey(i, j));
          if (spring != springs_.end()) kept.insert(*spring);
        }
      }
    }
  springs_ = std::move(kept);  // a contact that cannot touch this step has opened
}

int RigidBodySystem::substepsFor(Real dt) const {
  Real h = dt;
  for (const Candidate& c : candidates_) {
    Real m = bodies_[owner_[c.i]].contactMass;
    if (c.otherBody >= 0) m = m * bodies_[c.otherBody].contactMass / (m + bodies_[c.otherBody].contactMass);
    const Real contactTime = std::numbers::pi * std::sqrt(m / (groupSize_[c.group] * contact_.normalStiffness));
    h = std::min(h, contactTime / 40);
  }
  const Real n = std::ceil(dt / h);
  if (n > 1e6)
    throw std::invalid_argument("rigid bodies: the contact stiffness needs " + std::to_string(n) +
                                " sub-steps per fluid step; lower it");
  return static_cast<int>(n);
}

void RigidBodySystem::computeContacts(Real h) {
  for (Body& b : bodies_) {
    b.contactForce.setZero();
    b.contactTorque.setZero();
  }
  if (candidates_.empty()) return;
  const Real r = contact_.radius;
  struct Touch {
    Real overlap;
    Vec3 normal, xi, xj;
  };
  std::vector<Touch> touch(candidates_.size());
  std::vector<int> touching(groupSize_.size(), 0);
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const Candidate& k = candidates_[c];
    const RigidBody& bi = bodies_[owner_[k.i]].body;
    touch[c].xi = bi.placeOf(reference_[k.i]);
    if (k.otherBody < 0) {
      Real distance;
      Vec3 n;
      touch[c].overlap = surfaces_[k.j]->probe(touch[c].xi, 2 * r, distance, n) ? r - distance : -1;
      touch[c].normal = n;
    } else {
      touch[c].xj = bodies_[k.otherBody].body.placeOf(reference_[k.j]);
      const Vec3 d = touch[c].xi - touch[c].xj;
      const Real dist = d.norm();
      touch[c].overlap = 2 * r - dist;
      touch[c].normal = dist > 0 ? Vec3(d / dist) : Vec3::UnitZ();
    }
    if (touch[c].overlap > 0) ++touching[k.group];
  }
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const Candidate& k = candidates_[c];
    const ContactKey key = k.otherBody < 0 ? surfaceContactKey(k.i, k.j) : particleContactKey(k.i, k.j);
    if (!(touch[c].overlap > 0)) {
      springs_.erase(key);
      continue;
    }
    Body& bi = bodies_[owner_[k.i]];
    const Vec3 n = touch[c].normal;
    const Vec3 point = touch[c].xi - (r - 0.5 * touch[c].overlap) * n;
    Vec3 relative = bi.body.velocityAt(point);
    if (k.otherBody >= 0) relative -= bodies_[k.otherBody].body.velocityAt(point);
    // A new contact starts with a relaxed spring (Eigen leaves a default-constructed vector unset).
    Vec3& spring = springs_.try_emplace(key, Vec3::Zero()).first->second;
    const Vec3 f = wall::contactForce(contact_, touch[c].overlap, n, relative, groupMass_[k.group], touching[k.group], h, spring);
    bi.contactForce += f;
    bi.contactTorque += (point - bi.body.rotationCentre()).cross(f);
    if (k.otherBody >= 0) {
      Body& bj = bodies_[k.otherBody];
      bj.contactForce -= f;
      bj.contactTorque -= (point - bj.body.rotationCentre()).cross(f);
    }
  }
}

void RigidBodySystem::completeStep(Real /*time*/, Real dt, std::span<const Vec3> force) {
  takeFluidForces(force);
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (b < stepStart_.size()) bodies_[b].body.setState(stepStart_[b]);
  placeParticles();
  findCandidates(dt);
  const int n = substepsFor(dt);
  const Real h = dt / n;
  for (int s = 0; s < n; ++s) {
    for (Body& b : bodies_) {
      b.body.kick(0.5 * h, load(b), loadTorque(b));
      b.body.drift(h);
    }
    computeContacts(h);
    for (Body& b : bodies_) b.body.kick(0.5 * h, load(b), loadTorque(b));
  }
  lastSubsteps_ = n;
  placeParticles();
}

void RigidBodySystem::advance(Real time, Real dt) {
  const std::vector<Vec3> none(force_.size(), Vec3::Zero());
  advanceToHalfStep(time, dt);
  completeStep(time, dt, none);
}

RigidBodySystem::Snapshot RigidBodySystem::snapshot() const {
  Snapshot s;
  for (const Body& b : bodies_) {
    s.bodies.push_back(b.body.state());
    s.fluidForce.push_back(b.fluidForce);
    s.fluidTorque.push_back(b.fluidTorque);
    s.contactForce.push_back(b.contactForce);
    s.contactTorque.push_back(b.contactTorque);
  }
  s.springs = springs_;
  return s;
}

void RigidBodySystem::restore(const Snapshot& s) {
  const std::size_t n = bodies_.size();
  if (s.bodies.size() != n || s.fluidForce.size() != n || s.fluidTorque.size() != n || s.contactForce.size() != n ||
      s.contactTorque.size() != n)
    throw std::invalid_argument("rigid bodies: the restart holds " + std::to_string(s.bodies.size()) +
                                " bodies, the scene " + std::to_string(n));
  for (std::size_t b = 0; b < n; ++b) {
    bodies_[b].body.setState(s.bodies[b]);
    bodies_[b].fluidForce = s.fluidForce[b];
    bodies_[b].fluidTorque = s.fluidTorque[b];
    bodies_[b].contactForce = s.contactForce[b];
    bodies_[b].contactTorque = s.contactTorque[b];
  }
  springs_ = s.springs;
  placeParticles();
}

}  // namespace wall
