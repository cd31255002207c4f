#pragma once
//! Basic numeric types shared by every part of pfsph.
#include <Eigen/Core>
#include <cstdint>

namespace sph {

using Real = double;
//! Positions, velocities and forces are 3-vectors; 2D runs keep z = 0.
using Vec3 = Eigen::Matrix<Real, 3, 1>;
//! Index of a particle inside one particle set.
using Index = std::int32_t;
//! A particle's identity, stable under reordering (and, later, across MPI ranks).
using GlobalId = std::int64_t;

}  // namespace sph
