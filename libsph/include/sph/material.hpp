#pragma once
//! Fluid phases and the Tait equation of state (seed eq. 8).
#include <string>
#include <vector>

#include "sph/types.hpp"

namespace sph {

//! Physical properties of one fluid phase. Every fluid particle carries the index of its phase.
struct Material {
  std::string name = "water";
  Real referenceDensity = 1000;   //!< ρ0 [kg/m³]
  Real dynamicViscosity = 1e-3;   //!< μ [Pa s]
  Real soundSpeed = 20;           //!< c0 [m/s], numerical: ≥ 10 × the largest expected speed
  Real taitExponent = 7;          //!< γ
  Real backgroundPressure = 0;    //!< added to the Tait pressure [Pa] (multiphase scenes may need it)
  Real artificialViscosity = 0;   //!< Monaghan's α (0 = off); see sph/pair_terms.hpp
  //! The liquid borders vacuum (no gas particles model the air): its free surface is treated as in
  //! docs/ARCHITECTURE.md, "Free surface" (pressure extrapolated into the surface layer and clipped
  //! at zero). Summation density is truncated at a free surface and would otherwise give a large
  //! spurious tension there. False when the kernel is filled on all sides (gas phase, closed box).
  bool bordersVacuum = true;

  Real kinematicViscosity() const { return dynamicViscosity / referenceDensity; }
  //! Tait stiffness B = c0² ρ0 / γ.
  Real taitStiffness() const { return soundSpeed * soundSpeed * referenceDensity / taitExponent; }
};

//! Phases of a run, indexed by the particle's phase number.
class MaterialTable {
 public:
  MaterialTable() = default;
  explicit MaterialTable(std::vector<Material> phases);
  int add(const Material& m);
  const Material& operator[](int phase) const { return phases_[static_cast<std::size_t>(phase)]; }
  int size() const { return static_cast<int>(phases_.size()); }
  Real maxSoundSpeed() const;
  Real maxKinematicViscosity() const;

 private:
  std::vector<Material> phases_;
};

//! Throws std::invalid_argument naming the phase and the field when a value is impossible.
void validate(const Material& m);

//! Tait pressure p = B[(ρ/ρrest)^γ − 1] + p_b, clipped at zero for a phase that borders vacuum. ρrest is the summation
//! density of the phase at rest on the particle lattice (ρ0 × the lattice kernel sum), so a
//! particle at rest on the lattice has zero gauge pressure.
Real taitPressure(const Material& m, Real density, Real restDensity);

//! The sound speed that gives a gas the liquid's Tait stiffness B = ρ0 c0² / γ:
//!   c_g = c_l √(ρ_l γ_g / (ρ_g γ_l)).
//! Both phases then carry the interface pressure with the same relative compression, which keeps a
//! water/air interface (ratio 1000) stable. The cost: the gas sound speed (√1000 ≈ 32 × c_l at equal γ)
//! sets the acoustic time step.
Real equalStiffnessSoundSpeed(const Material& liquid, Real gasDensity, Real gasExponent);

//! Inverse of the unclipped Tait equation: the density at which the phase has pressure p.
Real taitDensity(const Material& m, Real pressure, Real restDensity);

}  // namespace sph
