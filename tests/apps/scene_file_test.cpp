// Scene files: every error class names the file, the line and the key before any work
// starts, and a valid scene builds the solver and walls it describes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <functional>
#include <numbers>

#include "run_series.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"
#include "scene_limits.hpp"

using namespace pfsph_scene;
namespace fs = std::filesystem;

namespace {

const std::string kMeshes = PFSPH_MESH_DIR;

// A valid droplet-on-plate scene; tests replace one line to break it.
std::string validScene() {
  return "name: drop\n"                                                  // 1
         "fluids:\n"                                                     // 2
         "  - name: water\n"                                             // 3
         "    preset: water_20C\n"                                       // 4
         "bodies:\n"                                                     // 5
         "  - shape: sphere\n"                                           // 6
         "    fluid: water\n"                                            // 7
         "    diameter: 1.0e-3\n"                                        // 8
         "    centre: [0.0, 0.0, 0.6e-3]\n"                              // 9
         "walls:\n"                                                      // 10
         "  - name: plate\n"                                             // 11
         "    stl: " + kMeshes + "/plate_two_surfaces.stl\n"             // 12
         "    surfaces:\n"                                               // 13
         "      coated: {contact_angle: 120}\n"                          // 14
         "      bare_metal: {contact_angle: 60}\n"                       // 15
         "resolution:\n"                                                 // 16
         "  particles_per_radius: 5\n"                                   // 17
         "gravity: [0.0, 0.0, 0.0]\n"                                    // 18
         "end_time: 1.0e-3\n"                                            // 19
         "output:\n"                                                     // 20
         "  directory: out/drop\n"                                       // 21
         "  interval: 1.0e-4\n"                                          // 22
         "domain:\n"                                                     // 23
         "  lower: [-2.0e-3, -2.0e-3, -1.0e-3]\n"                        // 24
         "  upper: [2.0e-3, 2.0e-3, 2.0e-3]\n";                          // 25
}

std::string replaceLine(const std::string& text, int line, const std::string& with) {
  std::string out;
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n) out += (n == line ? with : l) + "\n";
  return out;
}

fs::path writeScene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "pfsph_scene_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// The message of the SceneError that loading and building `text` raises ("" if none).
std::string errorOf(const std::string& name, const std::string& text) {
  const fs::path file = writeScene(name, text);
  try {
    const auto scene = loadScene(file);
    buildScene(scene);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, RunEstimateCountsStepsSnapshotsAndTheirBytes) {
  RunLength run;
  run.endTime = 1e-3;
  run.snapshotInterval = 1e-4;
  const RunEstimate e = estimateRun(2e-4, run, 1e-6, 1000, 500);
  EXPECT_DOUBLE_EQ(e.steps, 800);
  EXPECT_DOUBLE_EQ(e.snapshots, 9);  // at 0.2, 0.3, ..., 1.0 ms
  EXPECT_DOUBLE_EQ(e.snapshotBytes, 9 * (1000 * kSnapshotBytesPerFluidParticle + 500 * kSnapshotBytesPerWallParticle));
  run.endTimeFrom = "--end-time";
  run.endTime = std::numeric_limits<double>::infinity();
  EXPECT_THROW(checkRunLength(run), SceneError);
}

TEST(SceneFile, WithoutANameTheFileNameMadePortableNamesTheOutputs) {
  const std::string text = replaceLine(validScene(), 1, "# no name");
  EXPECT_EQ(loadSceneText(text, "/tmp/drop on plate.yaml").name, "drop_on_plate");
  EXPECT_EQ(loadSceneText(text, "/tmp/.hidden.yaml").name, "s.hidden");
  EXPECT_EQ(loadSceneText(text, "/tmp/impact_01.yaml").name, "impact_01");
}

TEST(SceneFile, ValidSceneBuildsWithAContactAnglePerSurface) {
  const auto scene = loadScene(writeScene("valid.yaml", validScene()));
  EXPECT_NEAR(scene.dx, 0.5e-3 / 5, 1e-15);  // particles per radius of the sphere
  auto built = buildScene(scene);
  EXPECT_GT(built.solver->fluid().size(), 200);
  ASSERT_EQ(built.walls.size(), 1u);
  EXPECT_GT(built.walls[0]->size(), 1000u);
  EXPECT_EQ(built.surfaceNames, (std::vector<std::string>{"plate/coated", "plate/bare_metal"}));
  // cos θ = 2 n_s s_ls / (n_l s_ll) − 1 with n_s = n_l: each surface gets its own strength.
  const auto& table = built.solver->settings().pairwise;
  const Real sll = table.fluidFluid(0, 0);
  EXPECT_NEAR(2 * table.fluidWall(0, 0) / sll - 1, std::cos(120 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(2 * table.fluidWall(0, 1) / sll - 1, std::cos(60 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(built.solver->materials()[0].referenceDensity, 998.2, 1e-12);
}

// A resting drop finer than about 2.5 pairwise cutoffs per radius stops short of its contact angle
// (the packing's yield, docs/ARCHITECTURE.md): the builder says so and names the cutoff that frees it.
TEST(SceneFile, FineDropOnAWettableWallWarnsOfTheShortCutoff) {
  const auto warningsOf = [](const std::string& name, const std::string& resolution) {
    return buildScene(loadScene(writeScene(name, replaceLine(validScene(), 17, resolution)))).warnings;
  };
  const auto mentionsCutoff = [](const std::vector<std::string>& warnings) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [](const std::string& w) { return w.find("pairwise cutoffs (resolution.pairwise_cutoff_ratio") != std::string::npos; });
  };
  const auto fine = warningsOf("fine_drop.yaml", "  particles_per_radius: 12");
  EXPECT_TRUE(mentionsCutoff(fine));
  EXPECT_TRUE(std::any_of(fine.begin(), fine.end(),
                          [](const std::string& w) { return w.find("pairwise_cutoff_ratio = 6.0") != std::string::npos; }));
  EXPECT_FALSE(mentionsCutoff(warningsOf("fine_drop_wide.yaml", "  particles_per_radius: 12\n  pairwise_cutoff_ratio: 6")));
  EXPECT_FALSE(mentionsCutoff(warningsOf("coarse_drop.yaml", "  particles_per_radius: 10")));
}

// models.surface_tension picks the model by name: the quartic reaches the solver's pair law, an
// unknown name is refused with its line and the known names.
TEST(SceneFile, SurfaceTensionModelIsChosenByName) {
  const auto plain = buildScene(loadScene(writeScene("model_default.yaml", validScene())));
  EXPECT_EQ(plain.solver->settings().pairwise.law().profile(), sph::PairForceProfile::Cosine);
  const auto quartic = buildScene(loadScene(
      writeScene("model_quartic.yaml", replaceLine(validScene(), 18, "gravity: [0.0, 0.0, 0.0]\nmodels: {surface_tension: pairwise_quartic}"))));
  const auto& table = quartic.solver->settings().pairwise;
  EXPECT_EQ(table.law().profile(), sph::PairForceProfile::Quartic);
  EXPECT_NEAR(2 * table.fluidWall(0, 1) / table.fluidFluid(0, 0) - 1, std::cos(60 * std::numbers::pi / 180), 1e-12);
  EXPECT_TRUE(std::any_of(quartic.warnings.begin(), quartic.warnings.end(),
                          [](const std::string& w) { return w.find("pairwise_quartic") != std::string::npos; }));
  const std::string unknown =
      errorOf("model_bad.yaml", replaceLine(validScene(), 18, "gravity: [0.0, 0.0, 0.0]\nmodels: {surface_tension: vof}"));
  EXPECT_NE(unknown.find(":19:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("models.surface_tension"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("pairwise_cosine"), std::string::npos) << unknown;
  // The continuum surface force imposes no contact angle: a scene with walls is refused where the
  // model is named.
  std::string refused;
  try {
    buildScene(loadScene(writeScene("model_csf.yaml", replaceLine(validScene(), 18, "gravity: [0.0, 0.0, 0.0]\nmodels: {surface_tension: csf}"))));
  } catch (const std::exception& e) {
    refused = e.what();
  }
  EXPECT_NE(refused.find(":19:"), std::string::npos) << refused;
  EXPECT_NE(refused.find("contact angle"), std::string::npos) << refused;
}

TEST(SceneFile, SeriesIntervalIsOptionalPositiveAndBounded) {
  EXPECT_EQ(loadScene(writeScene("no_series.yaml", validScene())).seriesInterval, 0);  // at the snapshots
  const auto scene = loadScene(writeScene("series.yaml", replaceLine(validScene(), 22, "  interval: 1.0e-4\n  series_interval: 1.0e-5")));
  EXPECT_EQ(scene.seriesInterval, 1.0e-5);
  const std::string negative = errorOf("series_negative.yaml", replaceLine(validScene(), 22, "  interval: 1.0e-4\n  series_interval: -1"));
  EXPECT_NE(negative.find(":23:"), std::string::npos) << negative;
  EXPECT_NE(negative.find("output.series_interval"), std::string::npos) << negative;
  const std::string tiny = errorOf("series_tiny.yaml", replaceLine(validScene(), 22, "  interval: 1.0e-4\n  series_interval: 1.0e-12"));
  EXPECT_NE(tiny.find("output.series_interval"), std::string::npos) << tiny;
  EXPECT_NE(tiny.find("rows"), std::string::npos) << tiny;
}

// The knobs of the maps and variants: the time-step factor scales all four coefficients, a wall's
// layer count replaces the default, wall_slip picks the walls' condition; bad values name their line and key.
TEST(SceneFile, TimeStepFactorWallLayersAndSlipAreOptionalAndChecked) {
  const auto plain = buildScene(loadScene(writeScene("knobs_plain.yaml", validScene())));
  const auto scene = loadScene(writeScene(
      "knobs.yaml", replaceLine(replaceLine(validScene(), 17, "  particles_per_radius: 5\n  time_step_factor: 0.5"), 11,
                                "  - name: plate\n    layers: 2")));
  EXPECT_EQ(scene.timeStepFactor, 0.5);
  auto built = buildScene(scene);
  const auto& c = built.solver->settings().timeStep;
  const auto& d = plain.solver->settings().timeStep;
  EXPECT_DOUBLE_EQ(c.acoustic, 0.5 * d.acoustic);
  EXPECT_DOUBLE_EQ(c.viscous, 0.5 * d.viscous);
  EXPECT_DOUBLE_EQ(c.force, 0.5 * d.force);
  EXPECT_DOUBLE_EQ(c.capillary, 0.5 * d.capillary);
  // Two of the default four layers (σ > 0): about half the wall particles.
  EXPECT_NEAR(static_cast<double>(built.walls[0]->size()) / plain.walls[0]->size(), 0.5, 0.05);
  const std::string big = errorOf("factor_big.yaml", replaceLine(validScene(), 17, "  particles_per_radius: 5\n  time_step_factor: 5"));
  EXPECT_NE(big.find(":18:"), std::string::npos) << big;
  EXPECT_NE(big.find("resolution.time_step_factor"), std::string::npos) << big;
  EXPECT_TRUE(plain.solver->settings().wallNoSlip);
  const auto slip = buildScene(loadScene(writeScene("free_slip.yaml", replaceLine(validScene(), 18, "gravity: [0.0, 0.0, 0.0]\nwall_slip: free_slip"))));
  EXPECT_FALSE(slip.solver->settings().wallNoSlip);
  const std::string sticky = errorOf("slip_bad.yaml", replaceLine(validScene(), 18, "gravity: [0.0, 0.0, 0.0]\nwall_slip: sticky"));
  EXPECT_NE(sticky.find(":19:"), std::string::npos) << sticky;
  EXPECT_NE(sticky.find("wall_slip"), std::string::npos) << sticky;
  const std::string half = errorOf("layers_half.yaml", replaceLine(validScene(), 11, "  - name: plate\n    layers: 1.5"));
  EXPECT_NE(half.find(":12:"), std::string::npos) << half;
  EXPECT_NE(half.find("walls[0].layers"), std::string::npos) << half;
}

// A scene with `gas`: air fills the domain outside the droplet and the plate, with its own phase, the
// liquid's Tait stiffness, no pairwise force, mirror planes on the domain's faces, summation density.
TEST(SceneFile, GasFillsTheDomainOutsideLiquidAndWalls) {
  std::string text = validScene();
  text += "gas: {preset: air_20C}\n";
  const auto scene = loadScene(writeScene("air.yaml", replaceLine(text, 17, "  particles_per_radius: 3")));
  ASSERT_TRUE(scene.gas.has_value());
  EXPECT_NEAR(scene.gas->density, 1.204, 1e-12);
  auto built = buildScene(scene);
  const auto& solver = *built.solver;
  const auto& f = solver.fluid();
  std::size_t liquid = 0, gas = 0;
  for (sph::Index i = 0; i < f.ownedCount(); ++i) (f.phase[i] == 0 ? liquid : gas) += 1;
  EXPECT_EQ(gas, built.gasParticles);
  EXPECT_EQ(liquid, built.fluidParticlesPerBody[0]);
  // Volume check: liquid + gas + the plate's solid (z < 0 within the domain, lattice points within dx/2
  // of the surface are left empty) fill the domain's lattice.
  const Real dx = scene.dx;
  const Vec3 size = *scene.domainUpper - *scene.domainLower;
  const double lattice = std::round(size.x() / dx) * std::round(size.y() / dx) * std::round(size.z() / dx);
  const double belowPlate = std::round(size.x() / dx) * std::round(size.y() / dx) * std::round(1.0e-3 / dx);
  EXPECT_EQ(static_cast<double>(liquid + gas), lattice - belowPlate);
  const auto& water = solver.materials()[0];
  const auto& air = solver.materials()[1];
  EXPECT_FALSE(water.bordersVacuum);
  EXPECT_NEAR(air.referenceDensity, 1.204, 1e-12);
  EXPECT_NEAR(air.taitStiffness(), water.taitStiffness(), 1e-9 * water.taitStiffness());
  EXPECT_EQ(solver.settings().densityUpdate, sph::DensityUpdate::Summation);
  EXPECT_EQ(solver.settings().pairwise.fluidFluid(1, 1), 0);
  EXPECT_EQ(solver.settings().pairwise.fluidFluid(0, 1), 0);
  EXPECT_EQ(solver.settings().pairwise.fluidWall(1, 0), 0);
  EXPECT_EQ(solver.domain().symmetryPlanes.size(), 6u);  // the six faces hold the gas in
  // Gas particle mass ρ_g dx³.
  for (sph::Index i = 0; i < f.ownedCount(); ++i)
    if (f.phase[i] == 1) {
      EXPECT_NEAR(f.mass[i], 1.204 * dx * dx * dx, 1e-12 * f.mass[i]);
      break;
    }
  EXPECT_NE(errorOf("heavy_gas.yaml", validScene() + "gas: {density: 2000}\n").find("lighter than the liquid"), std::string::npos);
  EXPECT_NE(errorOf("gas_preset.yaml", validScene() + "gas: {preset: helium}\n").find("air_20C"), std::string::npos);
}

// shape: film, a liquid layer of given thickness on every face of a wall inside the film's box, on the
// fluid side: on the flat plate's top face it is the lattice layers up to the thickness; around a pipe
// wall, a shell in the bore and one outside. Lattice points closer than dx/2 to the wall are left out
// (wall particles sit there), so on a curved wall a shell spans dx/2 to the thickness.
TEST(SceneFile, FilmLiesOnItsWallUpToItsThickness) {
  auto sceneWith = [&](const std::string& wall, const std::string& film, const std::string& dx) {
    return "name: film\nfluids:\n  - {name: water, density: 1000}\nbodies:\n  - " + film + "\nwalls:\n  - " + wall +
           "\nresolution: {dx: " + dx + "}\nend_time: 1.0e-4\noutput: {directory: out, interval: 1.0e-4}\n";
  };
  const auto plate = loadScene(writeScene(
      "film_plate.yaml",
      sceneWith("{name: plate, stl: " + kMeshes + "/flat_plate.stl}",
                "{shape: film, fluid: water, wall: plate, thickness: 0.3e-3, lower: [0, 0, 0], upper: [1.0e-3, 1.0e-3, 1.0e-3]}", "1.0e-4")));
  EXPECT_EQ(buildScene(plate).fluidParticlesPerBody[0], 300u);  // 10 × 10 × 3 layers
  // The straight pipe (meshes/README.md): radii 5 and 6 mm about the x axis; a 0.5 mm film, cut to
  // 2 < x < 6 mm, at dx = 0.2 mm.
  const auto pipe = loadScene(writeScene(
      "film_pipe.yaml",
      sceneWith("{name: pipe, stl: " + kMeshes + "/pipe_straight.stl}",
                "{shape: film, fluid: water, wall: pipe, thickness: 0.5e-3, lower: [2.0e-3, -7.0e-3, -7.0e-3], upper: [6.0e-3, 7.0e-3, 7.0e-3]}",
                "2.0e-4")));
  const auto built = buildScene(pipe);
  const double dx = 2e-4, pi = std::numbers::pi;
  const double shells = pi * (4.9e-3 * 4.9e-3 - 4.5e-3 * 4.5e-3) * 4e-3 + pi * (6.5e-3 * 6.5e-3 - 6.1e-3 * 6.1e-3) * 4e-3;
  EXPECT_NEAR(built.fluidParticlesPerBody[0] * dx * dx * dx / shells, 1.0, 0.05);
  for (sph::Index i = 0; i < built.solver->fluid().ownedCount(); ++i) {
    const double r = std::hypot(built.solver->fluid().position[i].y(), built.solver->fluid().position[i].z());
    // The 48-facet polygon lies up to 0.01 mm inside the circles.
    ASSERT_TRUE((r > 4.5e-3 - 0.02e-3 && r < 5e-3) || (r > 6e-3 && r < 6.5e-3 + 0.02e-3)) << "film particle at r = " << r;
  }
  const auto e = errorOf("film_nowall.yaml", sceneWith("{name: plate, stl: " + kMeshes + "/flat_plate.stl}",
                                                       "{shape: film, fluid: water, wall: floor, thickness: 0.3e-3}", "1.0e-4"));
  EXPECT_NE(e.find("film_nowall.yaml:5: bodies[0].wall: no wall named 'floor'"), std::string::npos) << e;
}

TEST(SceneFile, YamlSyntaxErrorNamesTheLine) {
  const auto e = errorOf("syntax.yaml", replaceLine(validScene(), 9, "    centre: [0.0, 0.0, 0.6e-3"));
  EXPECT_NE(e.find("syntax.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(SceneFile, UnknownKeyIsNamedWithItsLine) {
  const auto e = errorOf("unknown.yaml", replaceLine(validScene(), 8, "    diamter: 1.0e-3"));
  EXPECT_NE(e.find("unknown.yaml:8: bodies[0].diamter: unknown key"), std::string::npos) << e;
}

TEST(SceneFile, WrongTypeIsNamed) {
  const auto e = errorOf("type.yaml", replaceLine(validScene(), 8, "    diameter: large"));
  EXPECT_NE(e.find("type.yaml:8: bodies[0].diameter: must be a number, got 'large'"), std::string::npos) << e;
  const auto v = errorOf("vector.yaml", replaceLine(validScene(), 9, "    centre: [0.0, 0.6e-3]"));
  EXPECT_NE(v.find("vector.yaml:9: bodies[0].centre: must be a list of three numbers"), std::string::npos) << v;
}

TEST(SceneFile, MissingFileIsNamed) {
  const auto e = errorOf("missing.yaml", replaceLine(validScene(), 12, "    stl: no_such_part.stl"));
  EXPECT_NE(e.find("missing.yaml:12: walls[0].stl: file 'no_such_part.stl' not found"), std::string::npos) << e;
  EXPECT_NE(errorOf("none.yaml", "").find("none.yaml: the file is empty"), std::string::npos);
  try {
    loadScene("/nonexistent/scene.yaml");
    ADD_FAILURE() << "no error for a missing scene file";
  } catch (const SceneError& missing) {
    EXPECT_NE(std::string(missing.what()).find("/nonexistent/scene.yaml: scene file not found"), std::string::npos)
        << missing.what();
  }
}

TEST(SceneFile, ImpossibleValuesAreRejected) {
  std::string negative = replaceLine(validScene(), 4, "    preset: water_20C\n    viscosity: -1.0e-3");
  EXPECT_NE(errorOf("viscosity.yaml", negative).find("viscosity.yaml:5: fluids[0].viscosity: must not be negative"),
            std::string::npos);
  const auto angle = errorOf("angle.yaml", replaceLine(validScene(), 14, "      coated: {contact_angle: 200}"));
  EXPECT_NE(angle.find("angle.yaml:14: walls[0].surfaces.coated.contact_angle: a contact angle lies between 0 and 180"),
            std::string::npos)
      << angle;
  const auto time = errorOf("time.yaml", replaceLine(validScene(), 19, "end_time: 0"));
  EXPECT_NE(time.find("time.yaml:19: end_time: must be greater than zero"), std::string::npos) << time;
}

TEST(SceneFile, DropletInsideAWallIsRejected) {
  const auto e = errorOf("inside.yaml", replaceLine(validScene(), 9, "    centre: [0.0, 0.0, -0.4e-3]"));
  EXPECT_NE(e.find("inside.yaml:6: bodies[0]:"), std::string::npos) << e;
  EXPECT_NE(e.find("lie inside wall 'plate'"), std::string::npos) << e;
}

TEST(SceneFile, MissingKeysAndReferencesAreNamed) {
  const auto e = errorOf("required.yaml", replaceLine(validScene(), 19, ""));
  EXPECT_NE(e.find("required.yaml:1: end_time: is required"), std::string::npos) << e;
  const auto fluid = errorOf("fluid.yaml", replaceLine(validScene(), 7, "    fluid: oil"));
  EXPECT_NE(fluid.find("fluid.yaml:7: bodies[0].fluid: no fluid named 'oil'"), std::string::npos) << fluid;
  const auto preset = errorOf("preset.yaml", replaceLine(validScene(), 4, "    preset: mercury"));
  EXPECT_NE(preset.find("preset.yaml:4: fluids[0].preset: unknown preset 'mercury'"), std::string::npos) << preset;
  const auto surface = errorOf("surface.yaml", replaceLine(validScene(), 14, "      painted: {contact_angle: 120}"));
  EXPECT_NE(surface.find("walls[0].surfaces.painted: the part has no surface of that name"), std::string::npos) << surface;
  // With surface tension every surface needs a contact angle.
  const auto noAngle = errorOf("no_angle.yaml", replaceLine(validScene(), 15, ""));
  EXPECT_NE(noAngle.find("no_angle.yaml:11: walls[0].contact_angle: surface 'bare_metal' needs a contact angle"),
            std::string::npos)
      << noAngle;
}

TEST(RunSeries, WettedAreaForceAndProvenance) {
  // A 1 × 1 mm film 0.3 mm thick resting on the flat plate (top face z = 0) at dx = 0.1 mm: its first
  // layer (z = dx/2) wets exactly 10 × 10 particles, 1 mm², contact radius √(1 mm²/π).
  const std::string text = "name: film\n"
                           "fluids:\n  - name: water\n    density: 1000\n    viscosity: 1.0e-3\n"
                           "bodies:\n  - shape: box\n    fluid: water\n    lower: [0, 0, 0]\n    upper: [1.0e-3, 1.0e-3, 0.3e-3]\n"
                           "walls:\n  - name: plate\n    stl: " + kMeshes + "/flat_plate.stl\n"
                           "resolution:\n  dx: 1.0e-4\n"
                           "end_time: 1.0e-4\n"
                           "output:\n  directory: out\n  interval: 1.0e-4\n"
                           "domain:\n  lower: [-1.0e-3, -1.0e-3, -1.0e-3]\n  upper: [2.0e-3, 2.0e-3, 1.0e-3]\n";
  const auto scene = loadScene(writeScene("film.yaml", text));
  auto built = buildScene(scene);
  const fs::path dir = fs::temp_directory_path() / "pfsph_series_test";
  RunSeries series(dir, scene, built, "pfsph run film.yaml");
  built.solver->evaluate();  // the forces of the start-up evaluation reach the wall
  built.solver->updateOutputFields();
  series.sample(0, 0);
  std::ifstream in(series.path());
  std::string provenance, sceneLine, command, header, row;
  std::getline(in, provenance);
  std::getline(in, sceneLine);
  std::getline(in, command);
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(provenance.rfind("# pfsph ", 0), 0u);
  EXPECT_NE(sceneLine.find("film.yaml (FNV-1a " + fileHash(scene.file) + ")"), std::string::npos) << sceneLine;
  // The hash is the published FNV-1a-64 (of "a": af63dc4c8601ec8c).
  std::ofstream(dir / "a.txt") << "a";
  EXPECT_EQ(fileHash(dir / "a.txt"), "af63dc4c8601ec8c");
  EXPECT_EQ(command, "# command pfsph run film.yaml");
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  const auto names = split(header), values = split(row);
  ASSERT_EQ(names.size(), values.size());
  auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return std::stod(values[static_cast<std::size_t>(it - names.begin())]);
  };
  EXPECT_EQ(column("fluid_particles"), 300);
  EXPECT_EQ(column("plate/flat_plate:particles_in_wall"), 0);
  EXPECT_EQ(column("surface_energy_change_J"), 0);  // the first row is the reference
  EXPECT_NEAR(column("plate/flat_plate:wetted_area_m2"), 1e-6, 1e-12);
  EXPECT_NEAR(column("plate/flat_plate:contact_radius_m"), std::sqrt(1e-6 / std::numbers::pi), 1e-12);
  // The film presses on the plate: the force on it points down (gravity is on by default).
  EXPECT_LT(column("plate/flat_plate:force_z_N"), 0);
}

}  // namespace


namespace {

// One row of the series of a film scene: the columns by name. `change` may alter the built scene
// just before the row is sampled.
std::map<std::string, double> firstSeriesRow(const std::string& name, const std::string& text,
                                             const std::function<void(BuiltScene&)>& change = {}) {
  const auto scene = loadScene(writeScene(name + ".yaml", text));
  auto built = buildScene(scene);
  RunSeries series(fs::temp_directory_path() / ("pfsph_series_" + name), scene, built, "pfsph run " + name);
  built.solver->evaluate();
  built.solver->updateOutputFields();
  if (change) change(built);
  series.sample(0, 0);
  std::ifstream in(series.path());
  std::string line, header, row;
  for (int k = 0; k < 3; ++k) std::getline(in, line);
  std::getline(in, header);
  std::getline(in, row);
  std::stringstream h(header), r(row);
  std::map<std::string, double> out;
  for (std::string n, v; std::getline(h, n, ',') && std::getline(r, v, ',');) out[n] = std::stod(v);
  return out;
}

std::string filmScene(const std::string& lower, const std::string& symmetry) {
  return "name: film\n"
         "fluids:\n  - name: water\n    density: 1000\n    viscosity: 1.0e-3\n"
         "bodies:\n  - shape: box\n    fluid: water\n    lower: " + lower + "\n    upper: [1.0e-3, 1.0e-3, 0.3e-3]\n"
         "walls:\n  - name: plate\n    stl: " + kMeshes + "/flat_plate.stl\n" + symmetry +
         "resolution:\n  dx: 1.0e-4\n"
         "end_time: 1.0e-4\n"
         "output:\n  directory: out\n  interval: 1.0e-4\n"
         "domain:\n  lower: [-2.0e-3, -2.0e-3, -1.0e-3]\n  upper: [2.0e-3, 2.0e-3, 1.0e-3]\n";
}

}  // namespace

// A quarter run stands for the whole scene: the series of a 2 × 2 mm film run as a quarter (mirror
// planes x = 0 and y = 0) reports the whole film's wetted area, contact radius and force, as the run
// of the whole film does.
TEST(RunSeries, QuarterRunReportsTheWholeMirroredScene) {
  const auto whole = firstSeriesRow("film_whole", filmScene("[-1.0e-3, -1.0e-3, 0]", ""));
  const auto quarter = firstSeriesRow(
      "film_quarter", filmScene("[0, 0, 0]", "symmetry:\n  - {axis: x, at: 0.0, fluid_side: \"+\"}\n"
                                             "  - {axis: y, at: 0.0, fluid_side: \"+\"}\n"));
  EXPECT_EQ(whole.at("fluid_particles"), 4 * quarter.at("fluid_particles"));
  EXPECT_NEAR(whole.at("plate/flat_plate:wetted_area_m2"), 4e-6, 1e-12);
  EXPECT_NEAR(quarter.at("plate/flat_plate:wetted_area_m2"), 4e-6, 1e-12);
  EXPECT_NEAR(quarter.at("plate/flat_plate:contact_radius_m"), std::sqrt(4e-6 / std::numbers::pi), 5e-12);  // 9 digits
  const double Fz = whole.at("plate/flat_plate:force_z_N");
  EXPECT_LT(Fz, 0);
  // Measured agreement 4e-7; what is checked is the image count (a factor 2 or 4 off otherwise).
  EXPECT_NEAR(quarter.at("plate/flat_plate:force_z_N"), Fz, 1e-6 * std::abs(Fz));
  EXPECT_EQ(quarter.at("plate/flat_plate:force_x_N"), 0);
  EXPECT_EQ(quarter.at("plate/flat_plate:force_y_N"), 0);
}

// Leakage is counted: a film particle moved through the plate's first layer (1.5 dx and 3 dx below its
// top face) counts as in the wall, once per mirror image of a quarter run; one in the first layer's
// hollows (0.3 dx below, where a wetting wall's contact line rests) and one above it do not.
TEST(RunSeries, ParticlesInsideAWallAreCountedAsLeaked) {
  const std::string text = filmScene("[0, 0, 0]", "symmetry:\n  - {axis: x, at: 0.0, fluid_side: \"+\"}\n"
                                                   "  - {axis: y, at: 0.0, fluid_side: \"+\"}\n");
  const auto values = firstSeriesRow("leak", text, [](BuiltScene& built) {
    auto& x = built.solver->fluid().position;
    x[0] = Vec3(0.45e-3, 0.45e-3, -1.5e-4);
    x[1] = Vec3(0.55e-3, 0.45e-3, -3.0e-4);
    x[2] = Vec3(0.65e-3, 0.45e-3, +0.3e-4);
    x[3] = Vec3(0.75e-3, 0.45e-3, -0.3e-4);
  });
  EXPECT_EQ(values.at("plate/flat_plate:particles_in_wall"), 4 * 2);
}

// The droplet's extent (the lateral diameter): a 1 mm drop at rest reads D across and D high
// (2 max r⊥ + dx and the axial span + dx, both within a lattice step of D), the same whole or as a
// quarter, and a film beside it does not count.
TEST(RunSeries, DropletLateralDiameterAndHeightAreTheWholeDropsAndLeaveFilmsOut) {
  auto drop = [](const std::string& symmetry) {
    return "name: drop\n"
           "fluids:\n  - name: water\n    density: 1000\n    viscosity: 1.0e-3\n"
           "bodies:\n  - {shape: sphere, fluid: water, diameter: 1.0e-3, centre: [0, 0, 1.0e-3]}\n"
           "  - {shape: box, fluid: water, lower: [-1.5e-3, -1.5e-3, 0], upper: [1.5e-3, 1.5e-3, 0.2e-3]}\n"
           "walls:\n  - name: plate\n    stl: " + kMeshes + "/flat_plate.stl\n" + symmetry +
           "resolution:\n  dx: 0.5e-4\n"
           "end_time: 1.0e-4\n"
           "output:\n  directory: out\n  interval: 1.0e-4\n"
           "domain:\n  lower: [-2.0e-3, -2.0e-3, -1.0e-3]\n  upper: [2.0e-3, 2.0e-3, 2.0e-3]\n";
  };
  const auto whole = firstSeriesRow("drop_whole", drop(""));
  const auto quarter = firstSeriesRow("drop_quarter", drop("symmetry:\n  - {axis: x, at: 0.0, fluid_side: \"+\"}\n"
                                                          "  - {axis: y, at: 0.0, fluid_side: \"+\"}\n"));
  for (const auto* row : {&whole, &quarter}) {
    EXPECT_NEAR(row->at("droplet:lateral_diameter_m"), 1.0e-3, 0.5e-4);
    EXPECT_NEAR(row->at("droplet:height_m"), 1.0e-3, 0.5e-4);
    EXPECT_EQ(row->at("droplet:detached_particles"), 0);
  }
  EXPECT_EQ(whole.at("droplet:lateral_diameter_m"), quarter.at("droplet:lateral_diameter_m"));
  EXPECT_EQ(whole.at("droplet:height_m"), quarter.at("droplet:height_m"));
}

// Free walls: `motion: {type: free, density}` makes the wall a rigid body with the mass of
// its closed part, moved by a RigidBodySystem coupled after every wall; its faults are named.
namespace {
std::string sceneWithFreeBox(const std::string& motion) {
  return replaceLine(validScene(), 15,
                     "      bare_metal: {contact_angle: 60}\n"
                     "  - name: lid\n"
                     "    box: {lower: [-0.5e-3, -0.5e-3, 1.3e-3], upper: [0.5e-3, 0.5e-3, 1.8e-3]}\n"
                     "    contact_angle: 90\n"
                     "    motion: " + motion);
}
}  // namespace

TEST(SceneFile, FreeWallBecomesARigidBodyWithTheMassOfItsPart) {
  const auto scene = loadScene(writeScene("free.yaml", sceneWithFreeBox("{type: free, density: 2000, velocity: [0, 0, -0.1]}")));
  auto built = buildScene(scene);
  ASSERT_TRUE(built.bodies);
  ASSERT_EQ(built.bodies->bodyCount(), 1u);
  EXPECT_NEAR(built.bodies->body(0).mass().mass / (2000 * 1e-3 * 1e-3 * 0.5e-3), 1.0, 1e-12);
  EXPECT_NEAR(built.bodies->body(0).centreVelocity().z(), -0.1, 1e-15);
  // Coupled after the walls it moves: the solver's wall k stays the scene's wall k.
  ASSERT_EQ(built.solver->walls().size(), built.walls.size() + 1);
  EXPECT_EQ(&built.bodies->wall(0), built.walls[1].get());
  EXPECT_FALSE(built.walls[0]->motion());
  // Its wall moves with it: one step later the lid has come down by about v Δt.
  const Real z0 = built.walls[1]->positions()[0].z();
  const Real dt = built.solver->step();
  EXPECT_NEAR(built.walls[1]->positions()[0].z() - z0, -0.1 * dt, 0.02 * 0.1 * dt);
  // The time series follows the body.
  const fs::path dir = fs::temp_directory_path() / "pfsph_scene_test" / "free_series";
  {
    RunSeries series(dir, scene, built, "test", "free");
    series.sample(dt, 1);
  }
  std::ifstream csv(dir / "free_series.csv");
  std::string header, row, line;
  while (std::getline(csv, line)) {
    if (line.rfind("time_s", 0) == 0)
      header = line;
    else if (!header.empty())
      row = line;
  }
  EXPECT_NE(header.find("body lid:centre_z_m"), std::string::npos) << header;
  EXPECT_NE(header.find("body lid:velocity_z_m_s"), std::string::npos) << header;
  EXPECT_FALSE(row.empty());
}

TEST(SceneFile, FreeWallFaultsAreNamed) {
  const auto density = errorOf("free_density.yaml", sceneWithFreeBox("{type: free}"));
  EXPECT_NE(density.find("free_density.yaml:19: walls[1].motion.density: is required"), std::string::npos) << density;
  const auto joint = errorOf("free_joint.yaml", sceneWithFreeBox("{type: free, density: 500, joint: {type: ball, point: [0, 0, 0]}}"));
  EXPECT_NE(joint.find("walls[1].motion.joint.type: unknown joint 'ball'"), std::string::npos) << joint;
  const auto axis = errorOf("free_axis.yaml", sceneWithFreeBox("{type: free, density: 500, joint: {type: hinge, point: [0, 0, 0]}}"));
  EXPECT_NE(axis.find("walls[1].motion.joint.axis: is required"), std::string::npos) << axis;
  const auto mirrored = errorOf("free_mirror.yaml", sceneWithFreeBox("{type: free, density: 500}") + "symmetry:\n  - {axis: x, at: 0.0, fluid_side: \"+\"}\n");
  EXPECT_NE(mirrored.find("walls[1].motion: a free body cannot run with symmetry planes"), std::string::npos) << mirrored;
}

TEST(SceneFile, DeformableWallBecomesAnElasticBodyWithTheMassOfItsPart) {
  const auto scene = loadScene(writeScene("deformable.yaml", sceneWithFreeBox("{type: deformable, density: 1200, young_modulus: 2.0e6}")));
  auto built = buildScene(scene);
  ASSERT_TRUE(built.solids);
  ASSERT_EQ(built.solids->bodyCount(), 1u);
  const auto& solid = built.solids->body(0);
  Real mass = 0;
  for (const Real m : solid.masses()) mass += m;
  // Mesh_3 keeps the box's edges and corners: the lumped masses add up to ρ V.
  EXPECT_NEAR(mass / (1200 * 1e-3 * 1e-3 * 0.5e-3), 1.0, 1e-9);
  EXPECT_TRUE(solid.mesh().quadratic);
  EXPECT_EQ(solid.clampedCount(), 0u);
  EXPECT_EQ(&built.solids->wall(0), built.walls[1].get());
  EXPECT_TRUE(built.walls[1]->deforms());
  ASSERT_EQ(built.solver->walls().size(), built.walls.size() + 1);
  // Unclamped, it falls with gravity: its wall particles follow the solid's nodes.
  const Real z0 = built.walls[1]->positions()[0].z();
  for (int n = 0; n < 5; ++n) built.solver->step();
  EXPECT_LT(built.walls[1]->positions()[0].z(), z0);
}

TEST(SceneFile, DeformableWallFaultsAreNamed) {
  const auto modulus = errorOf("deformable_modulus.yaml", sceneWithFreeBox("{type: deformable, density: 1000}"));
  EXPECT_NE(modulus.find("walls[1].motion.young_modulus: is required"), std::string::npos) << modulus;
  const auto poisson = errorOf("deformable_poisson.yaml", sceneWithFreeBox("{type: deformable, density: 1000, young_modulus: 1e6, poisson_ratio: 0.5}"));
  EXPECT_NE(poisson.find("walls[1].motion.poisson_ratio: must lie in (-1, 0.5)"), std::string::npos) << poisson;
  const auto clamp = errorOf("deformable_clamp.yaml", sceneWithFreeBox("{type: deformable, density: 1000, young_modulus: 1e6, clamp: [root]}"));
  EXPECT_NE(clamp.find("walls[1].motion.clamp: the part has no surface 'root' (it has: box)"), std::string::npos) << clamp;
  const auto mirrored = errorOf("deformable_mirror.yaml", sceneWithFreeBox("{type: deformable, density: 1000, young_modulus: 1e6}") +
                                                              "symmetry:\n  - {axis: x, at: 0.0, fluid_side: \"+\"}\n");
  EXPECT_NE(mirrored.find("walls[1].motion: a deformable body cannot run with symmetry planes"), std::string::npos) << mirrored;
}
