#pragma once
//! Wall particles filling simple shapes: a slab with one normal, and a tank (the shell around a box).
//! Particles sit on the fluid's lattice (spacing dx, centres at half-integer multiples from the
//! fluid's box faces), so the first fluid layer is dx/2 from the wall surface.
#include "wall/particle_wall.hpp"

namespace wall {

//! Fills the box [lower, upper] with wall particles of normal `normal` (into the fluid). Each particle's
//! depth is its distance, along the normal, to the box's far side in that direction (exact for a normal
//! along an axis: the face the fluid touches).
void addSlab(ParticleWall& wall, const Vec3& lower, const Vec3& upper, const Vec3& normal, Real dx, int dimension,
             int surface);

//! Walls around the fluid region [lower, upper]: `layers` particle layers on every side, except the
//! top (+z in 3D, +y in 2D) when `openTop`. Each particle's normal points to the nearest point of
//! the fluid region (diagonal at edges and corners).
void addTank(ParticleWall& wall, const Vec3& lower, const Vec3& upper, int layers, Real dx, int dimension,
             bool openTop, int surface);

}  // namespace wall
