#pragma once
//! From physical inputs to a consistent solver configuration: one home for the modelling rules a
//! scene file, the benchmark and a library user all need. Given the liquid (and a gas), σ, the
//! contact angles, the resolution and the speeds the scene can produce, it chooses
//! - the numerical sound speed: 10 × the fastest of those speeds, the capillary speed √(2σ/(ρR)) and
//!   the speed of the pair force's bulk cohesion √(p_cohesion/ρ) (density error near 1 %);
//! - the gas's sound speed for the liquid's Tait stiffness (γ = 1.4), stable at density ratio 1000;
//! - the density update: summation with a gas or with a pair force (seed eq. 4), continuity for a
//!   free surface without cohesion (docs/ARCHITECTURE.md, "Density");
//! - the surface-tension model's strengths and calibration (the seed's eqs. 10–11);
//! and returns the warnings a user should read as data (what they concern, and why).
#include <optional>
#include <string>
#include <vector>

#include "sph/material.hpp"
#include "sph/solver.hpp"
#include "sph/surface_tension.hpp"

namespace sph {

struct LiquidInputs {
  std::string name = "water";
  Real density = 998.2;           //!< kg/m³
  Real viscosity = 1.002e-3;      //!< Pa s
  Real surfaceTension = 0;        //!< N/m; 0: no surface-tension model
  Real artificialViscosity = 0;   //!< Monaghan's α
  std::optional<Real> soundSpeed; //!< m/s; chosen by the rule above when absent
};

struct GasInputs {
  std::string name = "air";
  Real density = 1.204;
  Real viscosity = 1.81e-5;
};

//! A speed the scene can produce, with what it is (it names the sound speed's reason).
struct CharacteristicSpeed {
  Real speed = 0;
  std::string what;
};

struct ModelInputs {
  int dimension = 3;
  Real spacing = 0;                 //!< dx [m]
  Real smoothingLengthRatio = 1.4;  //!< h/dx
  Real pairwiseCutoffRatio = 4;     //!< H_pf/dx (pair-force models)
  std::string surfaceTensionModel = std::string(kDefaultSurfaceTensionModel);
  LiquidInputs liquid;
  std::optional<GasInputs> gas;
  std::vector<Real> contactAngles;  //!< radians, one per wall surface id
  std::vector<CharacteristicSpeed> speeds;
  Real dropletRadius = 0;           //!< of the scene's droplet, for the capillary speed (0: none)
  Vec3 gravity = Vec3::Zero();
  Real timeStepFactor = 1;          //!< multiplies every time-step safety coefficient
  bool wallNoSlip = true;
  std::optional<DensityUpdate> density;  //!< overrides the rule above (benchmarks of both)
};

//! A warning about the set-up: `about` names the input it concerns ("sound_speed",
//! "surface_tension"), `message` says what and why.
struct ModelWarning {
  std::string about, message;
};

struct ModelSetup {
  SolverSettings settings;
  std::vector<Material> materials;  //!< the liquid (phase 0), then the gas if any
  Real cohesionPressure = 0;        //!< the pair force's bulk pressure [Pa]
  Real fastestSpeed = 0;            //!< the fastest of the speeds considered for the sound speed [m/s]
  std::string soundSpeedReason;     //!< "given", or "10 x <what>"
  std::vector<ModelWarning> warnings;
};

//! Throws std::invalid_argument for inputs the chosen model cannot take (the message names why).
ModelSetup setUpModel(const ModelInputs& in);

}  // namespace sph
