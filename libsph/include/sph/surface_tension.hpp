#pragma once
//! The surface-tension model of a run, one seam for every model. A model takes what a user gives, σ
//! and a static contact angle per wall surface, with the numerical set-up (dimension, kernel, h/dx,
//! cutoff, density model, what lies beyond the liquid), and builds what the solver runs: for a
//! pairwise-force model the strengths and pair law of every pair of classes, with the lattice
//! calibration it applied; for the continuum surface force its settings. Scenes choose a model by name from a SurfaceTensionRegistry; a new model
//! is one class and one registration (builtInSurfaceTensionModels).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sph/continuum_surface_force.hpp"
#include "sph/pairwise_calibration.hpp"
#include "sph/pairwise_force.hpp"

namespace sph {

//! The physical description and the numerical set-up a model is built for.
struct SurfaceTensionInputs {
  int dimension = 3;
  KernelType kernel = KernelType::WendlandC2;
  Real smoothingOverSpacing = 1.4;  //!< h/dx
  Real spacing = 0;                 //!< dx [m]
  Real cutoffOverSpacing = 4;       //!< H_pf/dx of a pairwise model
  DensityUpdate density = DensityUpdate::Summation;
  LiquidSurroundings surroundings = LiquidSurroundings::Vacuum;
  int phases = 1;                   //!< fluid phases in the run; the others are gases
  int liquidPhase = 0;
  Real surfaceTension = 0;          //!< σ of the liquid against its surroundings [N/m]
  std::vector<Real> contactAngles;  //!< static contact angle [rad] per wall surface id
  //! n_s per wall surface [m^-d]; empty: every surface has the liquid's lattice density 1/dx^d.
  std::vector<Real> wallNumberDensity;
};

//! What a model built: the pairwise strengths the force pass sums (all zero and disabled for a model
//! without pair forces) and the calibration behind them.
struct SurfaceTensionSetup {
  std::string model;
  PairwiseForceTable pairwise;
  LambdaCalibration calibration;
  //! The continuum surface force (disabled for a pairwise model).
  ContinuumSurfaceForceSettings surfaceForce;
};

class SurfaceTensionModel {
 public:
  virtual ~SurfaceTensionModel() = default;
  //! The scene name of the model.
  virtual std::string name() const = 0;
  //! One line for `pfsph info` and error messages.
  virtual std::string summary() const = 0;
  //! Throws std::invalid_argument naming an impossible input.
  virtual SurfaceTensionSetup build(const SurfaceTensionInputs& in) const = 0;
  //! The pressure [Pa] that the model's cohesion holds a liquid's interior at, beyond the Laplace
  //! jump: what the equation of state must carry, so the scale of the sound-speed rule. Needs only
  //! the dimension, spacing, cutoff ratio and σ of `in`; 0 for a model without bulk cohesion.
  virtual Real bulkPressure(const SurfaceTensionInputs& in) const = 0;
  //! The density model the model runs with at a free surface (summation for the pair forces, the
  //! seed's eq. 4; with a gas every model takes summation).
  virtual DensityUpdate freeSurfaceDensity() const { return DensityUpdate::Summation; }
};

//! Pairwise-force SPH (Tartakovsky & Panchenko 2016): s_ll from σ by seed eq. (10) with λ of the pair
//! law times its measured lattice factor (lambdaCalibration; 1 where none was measured), s_ls from the
//! contact angle (sph::wettingTable), gases without pair force.
class PairwiseSurfaceTension final : public SurfaceTensionModel {
 public:
  PairwiseSurfaceTension(std::string name, PairForceProfile profile, Real repulsiveCore = 1.0 / 3);
  std::string name() const override { return name_; }
  std::string summary() const override;
  SurfaceTensionSetup build(const SurfaceTensionInputs& in) const override;
  //! The continuum cohesion pressure of a liquid of tension σ under the law (pair correlation 1):
  //! −σ × PairForceLaw::virial / λ, 7.06 σ/H_pf for the cosine in 3D.
  Real bulkPressure(const SurfaceTensionInputs& in) const override;

 private:
  std::string name_;
  PairForceProfile profile_;
  Real repulsiveCore_;
};

//! The continuum surface force (sph/continuum_surface_force.hpp) for a liquid against vacuum or a
//! gas: no pair force, so no cohesive bulk pressure. It imposes no contact angle yet, so it refuses
//! set-ups with wall surfaces.
class ContinuumSurfaceTension final : public SurfaceTensionModel {
 public:
  std::string name() const override { return "csf"; }
  std::string summary() const override;
  SurfaceTensionSetup build(const SurfaceTensionInputs& in) const override;
  Real bulkPressure(const SurfaceTensionInputs&) const override { return 0; }
  //! With summation the surface layer's truncated density lets surface particles escape.
  DensityUpdate freeSurfaceDensity() const override { return DensityUpdate::Continuity; }
};

//! The models a run can choose from, by name. Owned by whoever builds scenes: no global state.
class SurfaceTensionRegistry {
 public:
  //! Throws std::invalid_argument on a name already registered.
  void add(std::unique_ptr<SurfaceTensionModel> model);
  //! Throws std::invalid_argument naming the known models when `name` is not one.
  const SurfaceTensionModel& model(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<SurfaceTensionModel>> models_;
};

//! The scene default: the seed's cosine pair force.
inline constexpr const char* kDefaultSurfaceTensionModel = "pairwise_cosine";

//! The built-in models:
//!   pairwise_cosine   the seed's cos(3πr/(2H)) (seed eq. 7), calibrated on flat slabs;
//!   pairwise_quartic  the quartic with its zero at H/3 and a flat end at H (Whebell et al. 2025);
//!   csf               the continuum surface force −σκn on colour-gradient normals (free surfaces only).
SurfaceTensionRegistry builtInSurfaceTensionModels();

}  // namespace sph
