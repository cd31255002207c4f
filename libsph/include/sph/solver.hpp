#pragma once
//! The fluid solver: owns the fluid particles, finds neighbours, evaluates the WCSPH equations and
//! advances them with the predictor–corrector, together with any walls coupled to it.
#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/domain.hpp"
#include "sph/droplet_shape.hpp"
#include "sph/fluid_equations.hpp"
#include "sph/integrator.hpp"
#include "sph/kernels.hpp"
#include "sph/material.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/pairwise_force.hpp"
#include "sph/continuum_surface_force.hpp"
#include "sph/particle_shifting.hpp"
#include "sph/particles.hpp"
#include "sph/time_step.hpp"
#include "sph/pairwise_energy.hpp"
#include "sph/virial.hpp"
#include "sph/wall_coupling.hpp"
#include "sph/wall_neighbourhood.hpp"

namespace sph {

//! A documented settling phase that brings a scene to rest (hydrostatic start, static drops) before
//! the physical run is measured: gravity ramps smoothly from 0 over gravityRamp seconds,
//! g(t) = g (1 − cos(π t / T))/2, and velocities are damped, a −= u/τ, for t < dampUntil.
struct SettlingDamping {
  Real gravityRamp = 0;
  Real dampUntil = 0;
  Real timescale = 1;
};

//! A run that went unstable: a non-finite value or a kinetic-energy blow-up, found after a step.
//! The message names the step, the time, the particle (its id and position) and the cause.
class UnstableRunError : public std::runtime_error {
 public:
  UnstableRunError(const std::string& message, long long step, GlobalId particle)
      : std::runtime_error(message), step_(step), particle_(particle) {}
  long long step() const { return step_; }
  GlobalId particle() const { return particle_; }

 private:
  long long step_;
  GlobalId particle_;
};

struct SolverSettings {
  int dimension = 3;
  Real particleSpacing = 0.01;          //!< dx [m]: lattice spacing of fluid and wall particles
  KernelType kernel = KernelType::WendlandC2;
  //! h/dx; the support is 2h. 1.4 (support 2.8 dx) by measurement: with Wendland C2 it is the window
  //! where a cubic lattice under pressure is stable (docs/ARCHITECTURE.md, "Conventions").
  Real smoothingLengthRatio = 1.4;
  Vec3 gravity = Vec3(0, 0, -9.81);
  TimeStepCoefficients timeStep;
  Real maxTimeStep = std::numeric_limits<Real>::infinity();
  Real viscosityEtaRatio = 0.1;         //!< η/h in the viscous term
  int reorderInterval = 25;             //!< least steps between spatial reorderings (0 = never)
  Real neighbourSkinRatio = 0.15;       //!< Verlet skin as a fraction of the kernel support
  SettlingDamping damping;
  //! Surface tension and wetting by pairwise forces (seed eq. 7); off unless its cutoff is set.
  PairwiseForceTable pairwise;
  DensitySummation densitySummation = DensitySummation::PerPhaseReference;
  //! Summation (seed eq. 4) or the continuity equation; see sph/fluid_equations.hpp.
  DensityUpdate densityUpdate = DensityUpdate::Summation;
  Real densityDiffusion = 0.1;  //!< δ of the continuity equation's density diffusion
  //! Count the pairwise force on the fluid next to a wall as the body force it is in Adami's wall
  //! pressure (sph/fluid_equations.hpp, stage 3): p_w gains Σ_f ρ_f a_f^pf·r_wf W_wf / Σ_f W_wf.
  //! Without it the wall pushes a PF-SPH liquid with its full cohesive bulk pressure while pulling
  //! back only with s_ls, and drops sit too non-wetting (docs/ARCHITECTURE.md, "Contact angles").
  //! Only PF-SPH scenes with walls are affected; false keeps plain Adami for comparison.
  bool pairForceInWallPressure = true;
  //! No-slip walls (the default) or free-slip ones (no shear stress; the wall stays impermeable).
  bool wallNoSlip = true;
  //! A wall's face pushes back a fluid particle that has gone behind it (sph/wall_crossing.hpp,
  //! addWallFaceRepulsion); walls that know their particles' depths only.
  bool wallFaceRepulsion = true;
  //! Particle shifting after each step (sph/particle_shifting.hpp); off by default.
  ParticleShiftingSettings shifting;
  //! Surface tension as a continuum surface force (sph/continuum_surface_force.hpp), the alternative
  //! to the pair forces; off by default.
  ContinuumSurfaceForceSettings surfaceForce;
};

//! The stages of a force evaluation, for the cost accounting below (docs/performance.md).
enum class Stage { Neighbours, Density, Completeness, FreeSurface, WallValues, Forces, DensityRate, Count };
const char* stageName(Stage stage);

//! Where the time of the evaluations goes: per stage, wall-clock seconds, calls and the neighbour-list
//! entries it visited (pairs within the list radius, interaction range + skin; for Neighbours, the
//! entries built). Accumulated since construction or Solver::resetStageStatistics(); the clock reads
//! cost nothing next to a neighbour pass.
struct StageStatistics {
  double seconds = 0;
  long long calls = 0;
  long long pairVisits = 0;
};

//! Everything a restart needs to continue a run bit for bit (docs/ARCHITECTURE.md, "A restart must
//! store"): the owned fluid particles in their current order, the half-step acceleration and density
//! rate the next predictor uses, and the clock. Walls with a prescribed motion need nothing more: they
//! take their place from the time.
struct SolverCheckpoint {
  Real time = 0;
  long long steps = 0;
  long long lastReorderStep = -1;
  long long removed = 0;
  std::vector<Vec3> position, velocity, acceleration;
  std::vector<Real> density, densityRate, mass;
  std::vector<int> phase;
  std::vector<GlobalId> id;
  //! WallCoupling::saveState() of each wall in the order of addWall (empty entries included).
  std::vector<WallState> walls;
  //! Where each particle was when the neighbour lists in use were built (the lists' pair order
  //! follows from them); empty when the next evaluation rebuilds them anyway.
  std::vector<Vec3> positionsAtBuild;
  //! False when the stored accelerations are stale (particles just left the domain): the next step
  //! evaluates first, as the uninterrupted run does.
  bool evaluated = true;
  long long wallReflections = 0;  //!< Solver::wallReflections() so far
};

class Solver {
 public:
  Solver(const SolverSettings& settings, MaterialTable materials, Domain domain);

  FluidParticles& fluid() { return fluid_; }
  const FluidParticles& fluid() const { return fluid_; }
  const MaterialTable& materials() const { return materials_; }
  const SolverSettings& settings() const { return settings_; }
  const Domain& domain() const { return domain_; }
  const Kernel& kernel() const { return kernel_; }
  //! Summation density at rest on the lattice for each phase: ρ0 × latticeKernelSum.
  const std::vector<Real>& restDensity() const { return restDensity_; }
  //! Interface curvature κ of each particle at the latest evaluation with the continuum surface force
  //! (SolverSettings::surfaceForce; 0 where the normal is unresolved, empty without it).
  const std::vector<Real>& surfaceCurvature() const { return curvature_; }

  //! Couples a wall (not owned; must outlive the solver).
  void addWall(WallCoupling& wall);
  const std::vector<WallNeighbourhood>& walls() const { return walls_; }
  //! Fluid–fluid Verlet list of the latest build (pairs within the interaction radius + skin).
  const NeighbourList& fluidNeighbours() const { return fluidNeighbours_; }
  //! Memory held by all neighbour lists, fluid–fluid and fluid–wall both ways [bytes].
  std::size_t neighbourListBytes() const;
  //! What the first list build will hold, counted without building it: rows (owned particles and
  //! mirror images), entries of the fluid list, of the fluid-to-wall rows (each also carries a pair
  //! acceleration and a place in the by-wall grouping of the force pass) and of their near parts
  //! (transposed into the wall-to-fluid rows).
  struct ListSize {
    long long fluidRows = 0, mirrorRows = 0, fluidEntries = 0, fluidWallEntries = 0, fluidWallNearEntries = 0;
  };
  //! Counts ListSize for the particles and walls as they are now (call once the scene is set up).
  ListSize countListEntries();

  //! Evaluates density, pressure and accelerations at the current state without advancing. The
  //! first step calls it if it was not called: it provides the predictor's first acceleration.
  void evaluate();
  //! Recomputes density and pressure (fluid and wall) at the current positions for output, leaving
  //! the accelerations alone so that the trajectory does not depend on the output cadence.
  void updateOutputFields();
  //! The pair virial at the current state (refreshes density and pressure like updateOutputFields).
  PairVirial pairVirial();
  //! The pairwise forces' potential energy at the current state (sph/pairwise_energy.hpp).
  PairwiseEnergy pairwiseEnergy();
  //! Same-phase Shepard sum and gradient of each owned particle at the current state, for finding
  //! interfaces (sph/droplet_shape.hpp).
  PhaseInterfaceSums samePhaseInterfaceSums();
  //! One predictor–corrector step of length dt (the adaptive choice if dt <= 0). Returns dt used.
  //! Before it, particles outside the domain are removed when the domain says so (a splash); after
  //! it, the state is checked (checkStability). Throws UnstableRunError.
  Real step(Real dt = 0);
  //! Throws UnstableRunError if an owned particle has a non-finite position, velocity,
  //! acceleration, density or pressure, or a kinetic-energy blow-up: ½ m |u|² above ½ m c0² of its
  //! phase (Mach > 1, where the weakly compressible model no longer holds).
  void checkStability() const;
  //! Fluid particles removed so far because they left the domain.
  long long removedParticles() const { return removed_; }
  //! Fluid particles put back out of a wall they had crossed, summed over the run (sph/wall_crossing.hpp).
  long long wallReflections() const { return wallReflections_; }
  //! The adaptive time step for the current state.
  TimeStepChoice chooseTimeStep() const;

  Real time() const { return time_; }
  long long stepCount() const { return steps_; }
  //! How many times the neighbour lists were built (they are reused while particles move < skin/2).
  long long neighbourBuilds() const { return neighbourBuilds_; }
  //! Force evaluations so far (one per step, plus the first one and output refreshes).
  long long evaluations() const { return evaluations_; }
  const StageStatistics& stageStatistics(Stage stage) const { return stages_[static_cast<std::size_t>(stage)]; }
  void resetStageStatistics() {
    stages_ = {};
    evaluations_ = 0;
  }
  //! The state a restart needs; taking it changes nothing, so a run continues the same whether or
  //! not it was checkpointed at a step.
  SolverCheckpoint checkpoint() const;
  //! Replaces the fluid particles and the clock with a checkpoint's (walls must be added already and
  //! be the scene's own), and rebuilds the neighbour lists from the positions they were built at:
  //! the run then continues bit for bit as if it had never stopped. The next step uses the stored
  //! accelerations; no start-up evaluation.
  void restore(const SolverCheckpoint& state);

 private:
  void evaluateAt(Real time);
  //! Stages 1–5 of an evaluation (docs/ARCHITECTURE.md): neighbours, density, pressure, free surface,
  //! wall values. Shared by a force evaluation and the output refresh.
  FluidState prepareFields(Real time);
  FluidState makeState(Real time);
  Vec3 gravityAt(Real time) const;
  void updateNeighbourhoods();
  bool fluidMovedBeyondSkin() const;
  void rememberPositionsAtBuild();  //!< after a list build
  //! Whether positionsAtBuild_ describes the current lists (no particle added, removed or reordered).
  bool listsAreCurrent() const;
  Real neighbourSkin() const { return settings_.neighbourSkinRatio * kernel_.supportRadius(); }
  //! The longest interaction range: the kernel support or the pairwise-force cutoff.
  Real interactionRadius() const { return std::max(kernel_.supportRadius(), settings_.pairwise.cutoff()); }
  void reorder();
  //! Mirror images across the domain's symmetry planes, held as halo copies of the fluid store.
  void buildMirrorHalo(Real radius);
  void dropMirrorHalo();
  void refreshMirrorKinematics();
  void refreshHalo(std::vector<Real>& field) const;
  //! A vector field's halo entries from their sources, reflected across each plane of the image.
  void refreshMirrorVectors(std::vector<Vec3>& field) const;
  void keepOnFluidSide();
  //! sph::reflectOutOfWall for every wall; counts into wallReflections_.
  void keepOutOfWalls(Real dt);
  void pushWallFacesBack();  //!< SolverSettings::wallFaceRepulsion
  //! Moves the owned particles by computeParticleShifts at the end of a step.
  void shiftParticles();
  void predictDensity(Real dt);
  void correctDensity(Real dt);
  void removeEscapedParticles();
  //! Periodic axes: every position (halo copies included) back into the box.
  void wrapPositions();

  SolverSettings settings_;
  MaterialTable materials_;
  Domain domain_;
  Kernel kernel_;
  std::vector<Real> restDensity_;
  FluidParticles fluid_;
  NeighbourList fluidNeighbours_;
  std::vector<WallNeighbourhood> walls_;
  PredictorCorrector integrator_;
  std::vector<Real> completeness_, scratch_;
  std::vector<Real> workspace_;  //!< lent to the passes (FluidState::workspace)
  std::vector<Real> density0_;  //!< ρ at the start of a step (continuity)
  LatticeOperatorScales operatorScales_;
  Real time_ = 0;
  long long steps_ = 0;
  bool evaluated_ = false;
  //! Where the owned particles were at the last list build, exactly: the skin test measures travel
  //! from them, and a restart rebuilds from them the very lists the run had (SolverCheckpoint).
  std::vector<Vec3> positionsAtBuild_;
  std::size_t particlesAtBuild_ = 0;  //!< fluid_.size() at the last build (particles added or removed: rebuild)
  std::vector<Index> mirrorSource_;     //!< owned particle each halo entry is the image of
  std::vector<unsigned> mirrorPlanes_;  //!< bit p set: reflected across symmetry plane p
  std::vector<Vec3> pairAcceleration_;  //!< SolverSettings::pairForceInWallPressure's body force
  std::vector<Vec3> fluidPairForce_;    //!< its fluid part near walls, which the force pass reuses
  std::vector<unsigned char> fluidPairForceKnown_;
  std::vector<Vec3> colourNormal_;     //!< SolverSettings::surfaceForce's n, halo included
  std::vector<Real> curvature_;        //!< and its κ
  std::vector<Real> faceSoundSpeed_;   //!< c0 of each owned particle's phase, for the wall faces' repulsion
  std::vector<Vec3> faceReaction_;     //!< and its scratch
  std::vector<Index> facePushedBy_;
  std::vector<Vec3> shift_;            //!< SolverSettings::shifting's δr, per owned particle
  std::vector<Real> concentration_;    //!< and the concentration it follows, halo included
  long long lastReorderStep_ = -1;
  long long neighbourBuilds_ = 0;
  long long removed_ = 0;
  long long wallReflections_ = 0;
  long long evaluations_ = 0;
  std::array<StageStatistics, static_cast<std::size_t>(Stage::Count)> stages_{};
  //! Adds the seconds since `start` and `pairs` to a stage.
  void account(Stage stage, double start, long long pairs);
  //! List entries of the owned fluid particles, fluid–fluid and fluid→wall (a fluid-side pass), or of
  //! their near parts (a kernel pass; NeighbourList::near).
  long long fluidSidePairs(bool nearOnly) const;
  long long wallSidePairs(bool nearOnly) const;  //!< wall→fluid entries (a wall-side pass)
};

}  // namespace sph
