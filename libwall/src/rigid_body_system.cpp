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
std::vector<bool> outerLayer(std::span<const Vec3> x, std::span<const Vec3> normals, Real dx) {
  const auto cellOf = [dx](const Vec3& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p.x() / dx)),
                                    static_cast<long long>(std::floor(p.y() / dx)),
                                    static_cast<long long>(std::floor(p.z() / dx))};
  };
  struct Hash {
    std::size_t operator()(const std::array<long long, 3>& c) const {
      return std::size_t(c[0] * 73856093LL) ^ std::size_t(c[1] * 19349663LL) ^ std::size_t(c[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, Hash> cells;
  for (std::size_t k = 0; k < x.size(); ++k) cells[cellOf(x[k])].push_back(k);
  std::vector<bool> outer(x.size(), true);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vec3 probe = x[k] + dx * normals[k];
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

// A body's wall follows the body: the WallMotion reads its current state, whatever the time asked.
class BodyMotion : public WallMotion {
 public:
  BodyMotion(const RigidBodySystem& system, std::size_t body)
      : WallMotion(system.body(body).mass().centre), system_(system), body_(body) {}
  RigidKinematics at(Real /*time*/) const override { return system_.kinematics(body_); }

 private:
  const RigidBodySystem& system_;
  std::size_t body_;
};
}  // namespace

RigidBodySystem::RigidBodySystem(const ContactLaw& contact, const Vec3& gravity) : contact_(contact), gravity_(gravity) {
  contact_.validate();
}

std::size_t RigidBodySystem::addBody(const MassProperties& mass, ParticleWall& wall, const Joint& joint) {
  if (wall.size() == 0) throw std::invalid_argument("rigid body '" + wall.name() + "': it has no wall particles");
  if (wall.motion()) throw std::invalid_argument("rigid body '" + wall.name() + "': the wall already has a motion");
  if (contactParticles_.size() + wall.size() > 0x7fffffffu)
    throw std::invalid_argument("rigid body '" + wall.name() + "': too many wall particles");
  Body b{RigidBody(mass, joint), &wall};
  const int index = static_cast<int>(bodies_.size());
  const auto outer = outerLayer(wall.positions(), wall.normals(), 2 * contact_.radius);
  const Vec3 centre = b.body.rotationCentre();
  for (std::size_t k = 0; k < wall.size(); ++k) {
    if (!outer[k]) continue;
    const Vec3 x = wall.positions()[k];
    contactParticles_.push_back({index, static_cast<std::uint32_t>(k), x});
    b.reach = std::max(b.reach, (x - centre).norm() + contact_.radius);
  }
  // The mass a contact at the body's reach feels (translation and the turn it makes), for the
  // sub-step only: m_c = 1 / (1/m + reach² / I_min), or I_min / reach² on a joint.
  const Eigen::Matrix3d inertia = joint.kind == Joint::Kind::Free ? mass.inertia : mass.inertiaAbout(joint.point);
  const Real inertiaMin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues().minCoeff();
  b.contactMass = 1 / ((joint.kind == Joint::Kind::Free ? 1 / mass.mass : 0) + b.reach * b.reach / inertiaMin);
  bodies_.push_back(std::move(b));
  wall.setMotion(std::make_shared<BodyMotion>(*this, bodies_.size() - 1), now_);
  return bodies_.size() - 1;
}

void RigidBodySystem::addSurface(std::shared_ptr<const ContactSurface> surface) {
  if (!surface) throw std::invalid_argument("rigid bodies: a contact surface must not be null");
  surfaces_.push_back(std::move(surface));
}

std::size_t RigidBodySystem::contactParticleCount(std::size_t b) const {
  return static_cast<std::size_t>(std::count_if(contactParticles_.begin(), contactParticles_.end(),
                                                [&](const ContactParticle& c) { return c.body == static_cast<int>(b); }));
}

RigidKinematics RigidBodySystem::kinematics(std::size_t index) const {
  const Body& b = bodies_[index];
  const RigidBody& body = b.body;
  RigidKinematics k;
  k.rotation = body.rotation();
  k.displacement = body.state().centre - body.mass().centre;
  k.velocity = body.centreVelocity();
  k.acceleration = body.accelerationAt(body.state().centre, load(b), loadTorque(b));
  k.angularVelocity = body.angularVelocity();
  k.angularAcceleration = body.angularAcceleration(loadTorque(b));
  return k;
}

void RigidBodySystem::placeWalls() {
  for (Body& b : bodies_) b.wall->moveTo(now_);
}

void RigidBodySystem::takeFluidForces() {
  for (Body& b : bodies_) {
    const Vec3 o = b.body.rotationCentre();
    b.fluidForce.setZero();
    b.fluidTorque.setZero();
    const auto x = b.wall->positions();
    const auto f = b.wall->fluidForce();
    for (std::size_t k = 0; k < x.size(); ++k) {
      b.fluidForce += f[k];
      b.fluidTorque += (x[k] - o).cross(f[k]);
    }
  }
}

void RigidBodySystem::receiveForces(std::span<const Vec3> /*none: the walls have theirs*/) {
  takeFluidForces();
  placeWalls();  // the wall accelerations now include the fluid's load
}

void RigidBodySystem::advanceToHalfStep(Real time, Real dt) {
  stepStart_.clear();
  now_ = time + 0.5 * dt;
  for (Body& b : bodies_) {
    stepStart_.push_back(b.body.state());
    // The fluid's predictor: x* = x + Δt/2 v, v* = v + Δt/2 a(t).
    const Vec3 f = load(b), tau = loadTorque(b);
    b.body.drift(0.5 * dt);
    b.body.kick(0.5 * dt, f, tau);
  }
  placeWalls();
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
  std::vector<Vec3> place(contactParticles_.size());
  for (std::size_t i = 0; i < place.size(); ++i)
    place[i] = bodies_[contactParticles_[i].body].body.placeOf(contactParticles_[i].reference);
  TangentialSprings kept;
  const auto keep = [&](ContactKey key) {
    const auto spring = springs_.find(key);
    if (spring != springs_.end()) kept.insert(*spring);
  };
  for (std::uint32_t i = 0; i < place.size(); ++i) {
    const int bi = contactParticles_[i].body;
    for (std::uint32_t s = 0; s < surfaces_.size(); ++s) {
      Real distance;
      Vec3 n;
      if (!surfaces_[s]->probe(place[i], r + travel[bi], distance, n) || distance > r + travel[bi]) continue;
      candidates_.push_back({i, s, true, groupOf(bi, -1 - static_cast<int>(s), bodies_[bi].body.mass().mass)});
      keep(surfaceContactKey(i, s));
    }
  }
  // Body pairs by their bounding spheres, then particle pairs.
  for (std::size_t a = 0; a < bodies_.size(); ++a)
    for (std::size_t c = a + 1; c < bodies_.size(); ++c) {
      const Real reach = travel[a] + travel[c] + 2 * r;
      const Vec3 oa = bodies_[a].body.rotationCentre(), oc = bodies_[c].body.rotationCentre();
      if ((oa - oc).norm() > bodies_[a].reach + bodies_[c].reach + reach) continue;
      const Real ma = bodies_[a].body.mass().mass, mc = bodies_[c].body.mass().mass;
      for (std::uint32_t i = 0; i < place.size(); ++i) {
        if (contactParticles_[i].body != static_cast<int>(a) || (place[i] - oc).norm() > bodies_[c].reach + reach) continue;
        for (std::uint32_t j = 0; j < place.size(); ++j) {
          if (contactParticles_[j].body != static_cast<int>(c) || (place[i] - place[j]).norm() > reach) continue;
          candidates_.push_back({i, j, false, groupOf(static_cast<int>(a), static_cast<int>(c), ma * mc / (ma + mc))});
          keep(particleContactKey(i, j));
        }
      }
    }
  springs_ = std::move(kept);  // a contact that cannot touch this step has opened
}

int RigidBodySystem::substepsFor(Real dt) const {
  Real h = dt;
  for (const Candidate& c : candidates_) {
    Real m = bodies_[contactParticles_[c.i].body].contactMass;
    if (!c.withSurface) {
      const Real other = bodies_[contactParticles_[c.j].body].contactMass;
      m = m * other / (m + other);
    }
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
    Vec3 normal, xi;
  };
  std::vector<Touch> touch(candidates_.size());
  std::vector<int> touching(groupSize_.size(), 0);
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const Candidate& k = candidates_[c];
    const ContactParticle& pi = contactParticles_[k.i];
    touch[c].xi = bodies_[pi.body].body.placeOf(pi.reference);
    if (k.withSurface) {
      Real distance;
      Vec3 n = Vec3::UnitZ();
      touch[c].overlap = surfaces_[k.j]->probe(touch[c].xi, 2 * r, distance, n) ? r - distance : -1;
      touch[c].normal = n;
    } else {
      const ContactParticle& pj = contactParticles_[k.j];
      const Vec3 d = touch[c].xi - bodies_[pj.body].body.placeOf(pj.reference);
      const Real dist = d.norm();
      touch[c].overlap = 2 * r - dist;
      touch[c].normal = dist > 0 ? Vec3(d / dist) : Vec3::UnitZ();
    }
    if (touch[c].overlap > 0) ++touching[k.group];
  }
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const Candidate& k = candidates_[c];
    const ContactKey key = k.withSurface ? surfaceContactKey(k.i, k.j) : particleContactKey(k.i, k.j);
    if (!(touch[c].overlap > 0)) {
      springs_.erase(key);
      continue;
    }
    Body& bi = bodies_[contactParticles_[k.i].body];
    Body* bj = k.withSurface ? nullptr : &bodies_[contactParticles_[k.j].body];
    const Vec3 n = touch[c].normal;
    const Vec3 point = touch[c].xi - (r - 0.5 * touch[c].overlap) * n;
    Vec3 relative = bi.body.velocityAt(point);
    if (bj) relative -= bj->body.velocityAt(point);
    // A new contact starts with a relaxed spring (Eigen leaves a default-constructed vector unset).
    Vec3& spring = springs_.try_emplace(key, Vec3::Zero()).first->second;
    const Vec3 f = wall::contactForce(contact_, touch[c].overlap, n, relative, groupMass_[k.group], touching[k.group], h, spring);
    bi.contactForce += f;
    bi.contactTorque += (point - bi.body.rotationCentre()).cross(f);
    if (bj) {
      bj->contactForce -= f;
      bj->contactTorque -= (point - bj->body.rotationCentre()).cross(f);
    }
  }
}

void RigidBodySystem::completeStep(Real time, Real dt, std::span<const Vec3> /*none: the walls have theirs*/) {
  takeFluidForces();
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (b < stepStart_.size()) bodies_[b].body.setState(stepStart_[b]);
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
  now_ = time + dt;
  placeWalls();
}

void RigidBodySystem::advance(Real time, Real dt) {
  advanceToHalfStep(time, dt);
  completeStep(time, dt, {});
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
  placeWalls();
}

}  // namespace wall
