#pragma once
//! Particles on a lattice: centres of the cubes (squares in 2D) of side dx that tile a box.
#include <vector>

#include "sph/types.hpp"

namespace sph {

//! Lattice points lower + (i + ½) dx inside [lower, upper] (per axis; z ignored in 2D, where z = 0).
//! A box whose sides are whole multiples of dx gets exactly side/dx points per axis.
std::vector<Vec3> latticePoints(const Vec3& lower, const Vec3& upper, Real dx, int dimension);

//! Particle mass ρ0 dx^d on a lattice of spacing dx.
Real latticeParticleMass(Real referenceDensity, Real dx, int dimension);

}  // namespace sph
