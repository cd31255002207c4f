#pragma once
//! The second-order predictor–corrector of the seed, in the form of Monaghan (1989):
//!
//!   predict   x* = x⁰ + Δt/2 u⁰,        u* = u⁰ + Δt/2 a(previous)
//!   evaluate  a½ = a(x*, u*, t + Δt/2)     (density summed, forces computed at the half step)
//!   correct   u½ = u⁰ + Δt/2 a½,        x½ = x⁰ + Δt/2 u½
//!   update    u¹ = 2u½ − u⁰ = u⁰ + Δt a½,  x¹ = 2x½ − x⁰ = x⁰ + Δt u½
//!
//! One force evaluation per step; a½ is kept as the predictor's acceleration of the next step, so
//! a restart must store it. Second order in Δt (tests/sph/integrator_test.cpp measures it).
#include <span>
#include <vector>

#include "sph/types.hpp"

namespace sph {

class PredictorCorrector {
 public:
  //! Advances x and u by dt. `a` holds the acceleration from the previous evaluation on entry;
  //! `evaluate(tHalf)` must refresh `a` from the predicted state in x and u, and must not move the
  //! arrays behind the spans (the solver, whose halo may grow during an evaluation, calls
  //! predict and correct with fresh spans instead).
  template <class Evaluate>
  void step(std::span<Vec3> x, std::span<Vec3> u, std::span<const Vec3> a, Real t, Real dt, Evaluate&& evaluate) {
    predict(x, u, a, dt);
    evaluate(t + Real(0.5) * dt);
    correct(x, u, a, dt);
  }
  //! The predictor half: keeps x⁰, u⁰ and moves x, u to the half step with the previous a.
  void predict(std::span<Vec3> x, std::span<Vec3> u, std::span<const Vec3> a, Real dt);
  //! The corrector with a = a½ evaluated at the half step; x, u must be the same particles as in predict.
  void correct(std::span<Vec3> x, std::span<Vec3> u, std::span<const Vec3> a, Real dt);

 private:
  std::vector<Vec3> x0_, u0_;
};

inline void PredictorCorrector::predict(std::span<Vec3> x, std::span<Vec3> u, std::span<const Vec3> a, Real dt) {
  const std::size_t n = x.size();
  x0_.resize(n);  // copied inside the parallel loop: a serial copy would not scale with the threads
  u0_.resize(n);
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    x0_[i] = x[i];
    u0_[i] = u[i];
    x[i] = x0_[i] + half * u0_[i];
    u[i] = u0_[i] + half * a[i];
  }
}

inline void PredictorCorrector::correct(std::span<Vec3> x, std::span<Vec3> u, std::span<const Vec3> a, Real dt) {
  const std::size_t n = x.size();
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 uHalf = u0_[i] + half * a[i];
    x[i] = x0_[i] + dt * uHalf;
    u[i] = u0_[i] + dt * a[i];
  }
}

}  // namespace sph
