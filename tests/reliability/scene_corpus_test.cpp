// Bad scene files: each is refused with a SceneError naming the file, the line where
// there is one, the key and the fault, before any work starts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "corpus.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"

using corpus::errorOf;
using corpus::expectMentions;
using pfsph_scene::SceneError;

namespace {

// The message of loading and building the corpus scene `name`.
std::string sceneError(const std::string& name) {
  return errorOf<SceneError>([&] { pfsph_scene::buildScene(pfsph_scene::loadScene(corpus::file(name))); });
}
// "FILE:LINE: " as the messages start.
std::string at(const std::string& name, int line) { return corpus::file(name).string() + ":" + std::to_string(line) + ": "; }
// The corpus scene `name` is refused at `line` with `rest` (key and fault) after "FILE:LINE: ".
void expectRefusedAt(const std::string& name, int line, const std::string& rest) { expectMentions(sceneError(name), {at(name, line) + rest}); }

TEST(SceneCorpus, StlNameTooLongForTheFileSystem) {
  // The file system's "name too long" is a missing file to the reader, not an escaping exception.
  expectMentions(sceneError("scene_stl_name_too_long.yaml"), {at("scene_stl_name_too_long.yaml", 12) + "walls[0].stl: file 'xxxx", "not found"});
}

TEST(SceneCorpus, WrongTypeNumber) {
  expectMentions(sceneError("scene_wrong_type.yaml"), {at("scene_wrong_type.yaml", 8) + "bodies[0].diameter: must be a number, got 'large'"});
}

TEST(SceneCorpus, WrongTypeVector) {
  expectMentions(sceneError("scene_wrong_type_vector.yaml"),
                 {at("scene_wrong_type_vector.yaml", 9) + "bodies[0].centre: must be a list of three numbers"});
}

TEST(SceneCorpus, UnknownKey) {
  expectMentions(sceneError("scene_unknown_key.yaml"), {at("scene_unknown_key.yaml", 8) + "bodies[0].diamter: unknown key"});
}

TEST(SceneCorpus, MissingStlFile) {
  expectMentions(sceneError("scene_missing_stl.yaml"), {at("scene_missing_stl.yaml", 12) + "walls[0].stl: file 'no_such_part.stl' not found"});
}

TEST(SceneCorpus, BrokenStlFileIsNamedThroughTheScene) {
  expectMentions(sceneError("scene_broken_stl.yaml"),
                 {at("scene_broken_stl.yaml", 11) + "walls[0].stl: STL file '", "stl_binary_truncated.stl'", "truncated"});
}

TEST(SceneCorpus, MissingSurfaceReference) {
  expectMentions(sceneError("scene_missing_surface.yaml"),
                 {at("scene_missing_surface.yaml", 11) + "walls[0].surfaces.painted: the part has no surface of that name (it has: coated, bare_metal)"});
}

TEST(SceneCorpus, MissingFluidReference) {
  expectMentions(sceneError("scene_missing_fluid.yaml"), {at("scene_missing_fluid.yaml", 7) + "bodies[0].fluid: no fluid named 'oil'"});
}

TEST(SceneCorpus, NegativeViscosity) {
  expectMentions(sceneError("scene_negative_viscosity.yaml"),
                 {at("scene_negative_viscosity.yaml", 5) + "fluids[0].viscosity: must not be negative, got -1.0e-3"});
}

TEST(SceneCorpus, ContactAngleOf200Degrees) {
  expectMentions(sceneError("scene_contact_angle_200.yaml"),
                 {at("scene_contact_angle_200.yaml", 14) + "walls[0].surfaces.coated.contact_angle: a contact angle lies between 0 and 180 degrees, got 200"});
}

TEST(SceneCorpus, ZeroDx) {
  expectMentions(sceneError("scene_zero_dx.yaml"), {at("scene_zero_dx.yaml", 17) + "resolution.dx: must be greater than zero, got 0"});
}

TEST(SceneCorpus, DxFarTooSmallIsRefusedBeforeAllocating) {
  corpus::resetLargestAllocation();
  expectMentions(sceneError("scene_tiny_dx.yaml"),
                 {at("scene_tiny_dx.yaml", 6) + "bodies[0]: at dx = 1e-12 m the bodies span about 1e+27 lattice points, more than the 2147483647"});
  EXPECT_LT(corpus::largestAllocation(), std::size_t(1) << 20);
}

TEST(SceneCorpus, BodyFarFromTheOrigin) {
  expectMentions(sceneError("scene_far_from_origin.yaml"), {at("scene_far_from_origin.yaml", 6) + "bodies[0]: lies more than 1e+12 dx from the origin"});
}

TEST(SceneCorpus, SnapshotFlood) {
  expectMentions(sceneError("scene_snapshot_flood.yaml"), {at("scene_snapshot_flood.yaml", 22) + "output.interval: end time / interval = 1e+09 snapshots"});
}

TEST(SceneCorpus, WallFarTooLargeForDx) {
  // A 1 cm floor at dx = 0.1 um: about 2e11 wall particles, refused before any is placed (the wall
  // generator's own search limit behind it: MeshWall.PartFarLargerThanTheSpacingIsRefusedBeforeItsSearch).
  expectMentions(sceneError("scene_wall_too_fine.yaml"),
                 {at("scene_wall_too_fine.yaml", 14) + "resolution: about 524 fluid and 1.8e+11 wall particles need at least"});
  EXPECT_LT(corpus::largestAllocation(), std::size_t(1) << 20);
}

TEST(SceneCorpus, YamlSyntaxError) {
  expectMentions(sceneError("scene_yaml_syntax_error.yaml"), {at("scene_yaml_syntax_error.yaml", 10), "YAML syntax error"});
}

TEST(SceneCorpus, UndefinedAlias) {
  expectMentions(sceneError("scene_undefined_alias.yaml"), {at("scene_undefined_alias.yaml", 8), "YAML syntax error", "anchor"});
}

TEST(SceneCorpus, ListAsKey) {
  expectMentions(sceneError("scene_list_as_key.yaml"), {at("scene_list_as_key.yaml", 9) + "bodies[0]: a key must be a plain name, not a list or a mapping"});
}

TEST(SceneCorpus, EmptyFile) {
  expectMentions(sceneError("scene_empty.yaml"), {corpus::file("scene_empty.yaml").string() + ": the file is empty"});
}

TEST(SceneCorpus, RepeatedKeyIsNamedWithBothLines) {
  expectMentions(sceneError("scene_repeated_key.yaml"), {at("scene_repeated_key.yaml", 20) + "end_time: repeated key (first given at line 19)"});
  expectMentions(sceneError("scene_repeated_key_nested.yaml"),
                 {at("scene_repeated_key_nested.yaml", 9) + "bodies[0].diameter: repeated key (first given at line 8)"});
  expectMentions(sceneError("scene_repeated_surface.yaml"),
                 {at("scene_repeated_surface.yaml", 16) + "walls[0].surfaces.coated: repeated key (first given at line 14)"});
}

TEST(SceneCorpus, NameThatIsNotOnePortableFileNameIsRefused) {
  for (const char* file : {"scene_name_with_slash.yaml", "scene_name_dot_dot.yaml", "scene_name_empty.yaml", "scene_name_hidden.yaml",
                           "scene_name_markup.yaml"})
    expectMentions(sceneError(file), {at(file, 1) + "name: must be one file name of letters, digits, '_', '-' and '.'"});
  // Bytes that are not UTF-8: refused, whether by the YAML reader or by the name's check.
  expectMentions(sceneError("scene_name_not_utf8.yaml"), {at("scene_name_not_utf8.yaml", 1)});
}

TEST(SceneCorpus, BodyOutsideTheDomainIsRefusedRatherThanRemovedAtTheFirstStep) {
  expectMentions(sceneError("scene_body_outside_domain.yaml"),
                 {at("scene_body_outside_domain.yaml", 6) + "bodies[0]: 552 of its 552 particles lie outside the domain", "widen 'domain'"});
}

TEST(SceneCorpus, BodyBehindTheSymmetryPlaneIsNamedAsSuch) {
  expectMentions(sceneError("scene_body_behind_symmetry_plane.yaml"),
                 {at("scene_body_behind_symmetry_plane.yaml", 6) + "bodies[0]: lies entirely behind the symmetry planes"});
}

TEST(SceneCorpus, OverlappingBodiesAreRefusedNamingBoth) {
  expectMentions(sceneError("scene_overlapping_bodies.yaml"),
                 {at("scene_overlapping_bodies.yaml", 10) + "bodies[1]: overlaps bodies[0] (line 6) in 316 of its 552 lattice points"});
}

TEST(SceneCorpus, PartOutsideTheDomainNamesItsSpanAndTheLikelyUnits) {
  expectMentions(sceneError("scene_part_in_millimetres.yaml"),
                 {at("scene_part_in_millimetres.yaml", 11) + "walls[0]: the part has no particle inside the domain: it spans [90, 110]",
                  "(an STL in millimetres needs 'scale: 1.0e-3')"});
}

TEST(SceneCorpus, AliasesThatExpandBeyondAnyScene) {
  expectMentions(sceneError("scene_alias_bomb.yaml"), {"the file expands to more than a million values (aliases of aliases?)"});
}

TEST(SceneCorpus, DirectoryIsNotASceneFile) {
  expectMentions(sceneError(""), {"not a regular file"});
}

// Impossible or non-finite physical values: each names its key and what it must be.

TEST(SceneCorpus, ZeroDensity) { expectRefusedAt("scene_zero_density.yaml", 5, "fluids[0].density: must be greater than zero, got 0"); }

TEST(SceneCorpus, NanDensity) { expectRefusedAt("scene_nan_density.yaml", 5, "fluids[0].density: must be a finite number"); }

TEST(SceneCorpus, InfiniteViscosity) { expectRefusedAt("scene_inf_viscosity.yaml", 5, "fluids[0].viscosity: must be a finite number"); }

TEST(SceneCorpus, NegativeSurfaceTension) {
  expectRefusedAt("scene_negative_surface_tension.yaml", 5, "fluids[0].surface_tension: must not be negative, got -0.07");
}

TEST(SceneCorpus, NegativeSoundSpeed) {
  expectRefusedAt("scene_negative_sound_speed.yaml", 5, "fluids[0].sound_speed: must be greater than zero, got -10");
}

TEST(SceneCorpus, NegativeDiameter) {
  expectRefusedAt("scene_negative_diameter.yaml", 8, "bodies[0].diameter: must be greater than zero, got -1.0e-3");
}

TEST(SceneCorpus, NanDx) { expectRefusedAt("scene_nan_dx.yaml", 17, "resolution.dx: must be a finite number"); }

TEST(SceneCorpus, ZeroEndTime) { expectRefusedAt("scene_zero_end_time.yaml", 19, "end_time: must be greater than zero, got 0"); }

TEST(SceneCorpus, NegativeOutputInterval) {
  expectRefusedAt("scene_negative_interval.yaml", 22, "output.interval: must be greater than zero, got -1.0e-4");
}

TEST(SceneCorpus, NanGravityComponentIsNamedByIndex) {
  expectRefusedAt("scene_nan_gravity.yaml", 18, "gravity[2]: must be a finite number");
}

TEST(SceneCorpus, NegativeContactAngle) {
  expectRefusedAt("scene_contact_angle_negative.yaml", 14,
                  "walls[0].surfaces.coated.contact_angle: a contact angle lies between 0 and 180 degrees, got -10");
}

TEST(SceneCorpus, NanContactAngle) {
  expectRefusedAt("scene_contact_angle_nan.yaml", 14, "walls[0].surfaces.coated.contact_angle: must be a finite number");
}

TEST(SceneCorpus, ZeroScale) { expectRefusedAt("scene_zero_scale.yaml", 13, "walls[0].scale: must be greater than zero, got 0"); }

TEST(SceneCorpus, NegativeScaleIsNotAMirror) {
  expectRefusedAt("scene_negative_scale.yaml", 13, "walls[0].scale: must be greater than zero, got -1.0e-3");
}

TEST(SceneCorpus, FilmOfZeroThickness) {
  expectRefusedAt("scene_film_zero_thickness.yaml", 10, "bodies[1].thickness: must be greater than zero, got 0");
}

TEST(SceneCorpus, GasHeavierThanTheLiquid) {
  expectRefusedAt("scene_gas_heavier_than_liquid.yaml", 5, "gas: the gas must be lighter than the liquid (2000");
}

TEST(SceneCorpus, RestitutionAboveOne) {
  expectRefusedAt("scene_restitution_above_one.yaml", 19, "contact.restitution: must lie in (0, 1]");
}

// Values of the wrong type, and numbers written as YAML does not read them.

TEST(SceneCorpus, EndTimeAsList) { expectRefusedAt("scene_end_time_list.yaml", 19, "end_time: must be a number"); }

TEST(SceneCorpus, EndTimeWithUnit) { expectRefusedAt("scene_end_time_with_unit.yaml", 19, "end_time: must be a number, got '1 ms'"); }

TEST(SceneCorpus, DecimalComma) { expectRefusedAt("scene_decimal_comma.yaml", 8, "bodies[0].diameter: must be a number, got '1,0e-3'"); }

TEST(SceneCorpus, DxAsBoolean) { expectRefusedAt("scene_dx_bool.yaml", 17, "resolution.dx: must be a number, got 'true'"); }

TEST(SceneCorpus, NameAsList) { expectRefusedAt("scene_name_list.yaml", 1, "name: must be a text value"); }

TEST(SceneCorpus, FluidsAsMappingRatherThanList) {
  expectRefusedAt("scene_fluids_mapping.yaml", 3, "fluids: must be a non-empty list");
}

TEST(SceneCorpus, WallsAsScalar) { expectRefusedAt("scene_walls_scalar.yaml", 10, "walls: must be a list"); }

TEST(SceneCorpus, OutputAsScalar) { expectRefusedAt("scene_output_scalar.yaml", 20, "output: must be a mapping of keys to values"); }

TEST(SceneCorpus, GravityWithTwoComponents) {
  expectRefusedAt("scene_gravity_two_components.yaml", 18, "gravity: must be a list of three numbers [x, y, z]");
}

TEST(SceneCorpus, SurfacesAsList) {
  expectRefusedAt("scene_surfaces_list.yaml", 14, "walls[0].surfaces: must be a mapping of keys to values");
}

TEST(SceneCorpus, StlAsList) { expectRefusedAt("scene_stl_list.yaml", 12, "walls[0].stl: must be a text value"); }

TEST(SceneCorpus, EmptyBodies) { expectRefusedAt("scene_no_bodies.yaml", 6, "bodies: must be a non-empty list of fluid bodies"); }

// Unknown keys in every section, listing the keys the section takes.

TEST(SceneCorpus, UnknownKeyInFluid) {
  expectRefusedAt("scene_unknown_key_fluid.yaml", 5,
                  "fluids[0].visocity: unknown key (expected one of: name, preset, density, viscosity, surface_tension, sound_speed, "
                  "artificial_viscosity)");
}

TEST(SceneCorpus, UnknownKeyInWall) {
  expectRefusedAt("scene_unknown_key_wall.yaml", 13, "walls[0].contact_angel: unknown key (expected one of: name, stl, box,");
}

TEST(SceneCorpus, UnknownKeyInSurface) {
  expectRefusedAt("scene_unknown_key_surface.yaml", 14, "walls[0].surfaces.coated.angle: unknown key (expected one of: contact_angle)");
}

TEST(SceneCorpus, UnknownKeyInResolution) {
  expectRefusedAt("scene_unknown_key_resolution.yaml", 18, "resolution.cfl: unknown key (expected one of: dx, particles_per_radius,");
}

TEST(SceneCorpus, UnknownKeyInOutput) {
  expectRefusedAt("scene_unknown_key_output.yaml", 21, "output.dir: unknown key (expected one of: directory, interval, series_interval)");
}

TEST(SceneCorpus, KeyInTheWrongCase) {
  expectRefusedAt("scene_key_wrong_case.yaml", 19, "End_Time: unknown key (expected one of: name, fluids,");
}

// Names that refer to nothing, and a name given twice.

TEST(SceneCorpus, FilmOnAMissingWall) { expectRefusedAt("scene_missing_film_wall.yaml", 10, "bodies[1].wall: no wall named 'tube' in 'walls'"); }

TEST(SceneCorpus, UnknownPreset) {
  expectRefusedAt("scene_unknown_preset.yaml", 4, "fluids[0].preset: unknown preset 'mercury' (known: water_20C, water_25C,");
}

TEST(SceneCorpus, UnknownShape) {
  expectRefusedAt("scene_unknown_shape.yaml", 6, "bodies[0].shape: unknown shape 'cylinder' (expected sphere, box or film)");
}

TEST(SceneCorpus, UnknownMotion) {
  expectRefusedAt("scene_unknown_motion.yaml", 13, "walls[0].motion.type: unknown motion 'oscillate' (expected constant_velocity,");
}

TEST(SceneCorpus, UnknownSurfaceTensionModel) {
  expectRefusedAt("scene_unknown_surface_tension_model.yaml", 19,
                  "models.surface_tension: unknown surface-tension model 'pairwise_cosin' (known: pairwise_cosine,");
}

TEST(SceneCorpus, UnknownFluidSide) {
  expectRefusedAt("scene_unknown_fluid_side.yaml", 13, "walls[0].fluid_side: must be 'outside' (an obstacle) or 'inside' (a vessel)");
}

TEST(SceneCorpus, TwoWallsOfOneName) {
  expectRefusedAt("scene_repeated_wall_name.yaml", 16, "walls[1].name: a wall of that name exists already");
}

TEST(SceneCorpus, StlThatIsADirectory) {
  expectRefusedAt("scene_stl_is_directory.yaml", 11,
                  "walls[0].stl: STL file '" + (corpus::file("") / "../../../meshes").string() + "': not a regular file");
}

// YAML that is not a mapping of keys.

TEST(SceneCorpus, TabIndentation) {
  expectRefusedAt("scene_tab_indentation.yaml", 8, "YAML syntax error: illegal tab when looking for indentation");
}

TEST(SceneCorpus, ScalarAtTheTopLevel) {
  expectMentions(sceneError("scene_scalar_top_level.yaml"),
                 {corpus::file("scene_scalar_top_level.yaml").string() + ": a scene file is a mapping of keys"});
}

TEST(SceneCorpus, ListAtTheTopLevel) {
  expectMentions(sceneError("scene_list_top_level.yaml"), {corpus::file("scene_list_top_level.yaml").string() + ": a scene file is a mapping of keys"});
}

TEST(SceneCorpus, MissingEndTimeIsNamedAtTheTopMapping) {
  expectRefusedAt("scene_missing_end_time.yaml", 1, "end_time: is required");
}

// Resolution and size refusals.

TEST(SceneCorpus, BothDxAndParticlesPerRadius) {
  expectRefusedAt("scene_dx_and_particles_per_radius.yaml", 17, "resolution: give exactly one of 'dx' or 'particles_per_radius'");
}

TEST(SceneCorpus, NeitherDxNorParticlesPerRadius) {
  expectRefusedAt("scene_neither_dx_nor_particles_per_radius.yaml", 17, "resolution: give exactly one of 'dx' or 'particles_per_radius'");
}

TEST(SceneCorpus, TimeStepFactorAboveFour) {
  expectRefusedAt("scene_time_step_factor_5.yaml", 18, "resolution.time_step_factor: must be at most 4");
}

TEST(SceneCorpus, BodyTooSmallForTheResolution) {
  expectRefusedAt("scene_body_too_small.yaml", 10, "bodies[1]: holds no particle at dx = 0.000100 m (too small for the resolution)");
}

TEST(SceneCorpus, BoxBodyUpperBelowLower) {
  expectRefusedAt("scene_box_upper_below_lower.yaml", 10, "bodies[1].upper: must exceed 'lower' on every axis");
}

TEST(SceneCorpus, DomainInverted) { expectRefusedAt("scene_domain_inverted.yaml", 22, "domain.upper: must exceed 'lower' on every axis"); }

TEST(SceneCorpus, SeriesFlood) {
  expectRefusedAt("scene_series_flood.yaml", 23, "output.series_interval: end time / series interval = 1e+12 rows, more than 1e+06");
}

TEST(SceneCorpus, FractionalWallLayers) {
  expectRefusedAt("scene_wall_layers_fraction.yaml", 13, "walls[0].layers: must be a whole number from 1 to 16, got 2.5");
}

TEST(SceneCorpus, RotationAboutTheZeroVector) {
  expectRefusedAt("scene_rotate_zero_axis.yaml", 13, "walls[0].rotate.axis: must not be the zero vector");
}

}  // namespace

// Numbers and documents that YAML reads otherwise than a user means.

TEST(SceneCorpus, SecondYamlDocumentIsRefusedWhereItStarts) {
  expectRefusedAt("scene_two_documents.yaml", 24, "a second YAML document starts here (after '---' or '...'); a scene file holds one");
}

TEST(SceneCorpus, DocumentEndMarkerInTheMiddleIsASecondDocument) {
  expectRefusedAt("scene_document_end_marker.yaml", 17, "a second YAML document starts here");
}

TEST(SceneCorpus, NestingTooDeepIsNamedAsSuch) {
  expectMentions(sceneError("scene_nested_too_deep.yaml"), {"nested", "deep, more than a scene file can hold"});
}

TEST(SceneCorpus, NumberBeyondTheRangeOfADouble) {
  expectRefusedAt("scene_number_overflow.yaml", 8,
                  "bodies[0].diameter: lies beyond the range of a double-precision number (about 1.8e308), got 1.0e+400");
}

TEST(SceneCorpus, NumberThatUnderflowsToZero) {
  expectRefusedAt("scene_number_underflow.yaml", 17,
                  "resolution.dx: is too small for a double-precision number (it underflows below 2.2e-308), got 1.0e-400");
}

TEST(SceneCorpus, KeyWithoutAValue) {
  expectMentions(sceneError("scene_empty_value.yaml"), {"bodies[0].diameter: has no value (a number is needed)"});
}

TEST(SceneCorpus, NulByteIsNotText) { expectRefusedAt("scene_nul_byte.yaml", 19, "a NUL byte: this is not a text file"); }

TEST(SceneCorpus, OpenSheetWhoseNormalsPointAwayFromTheDrop) {
  expectMentions(sceneError("scene_open_sheet_facing_away.yaml"),
                 {at("scene_open_sheet_facing_away.yaml", 6) + "bodies[0]: ",
                  "particles lie behind the open sheet 'plate', within its thickness, where its wall particles go",
                  "flip the triangles' orientation in the STL"});
  // The same sheet wound the other way faces the drop and builds.
  const auto dir = std::filesystem::temp_directory_path() / "pfsph_open_sheet_facing_up";
  std::filesystem::create_directories(dir);
  std::ifstream down(corpus::file("stl_open_sheet_facing_down.stl"));
  std::stringstream sheet;
  sheet << down.rdbuf();
  // Each facet's second and third vertices swapped: the winding, hence the normal, reversed.
  std::istringstream lines(sheet.str());
  std::ostringstream flipped;
  std::vector<std::string> vertices;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("vertex") != std::string::npos) {
      vertices.push_back(line);
      if (vertices.size() == 3) flipped << vertices[0] << "\n" << vertices[2] << "\n" << vertices[1] << "\n", vertices.clear();
    } else {
      flipped << line << "\n";
    }
  }
  std::ofstream(dir / "stl_open_sheet_facing_down.stl") << flipped.str();
  std::ifstream scene(corpus::file("scene_open_sheet_facing_away.yaml"));
  std::stringstream text;
  text << scene.rdbuf();
  EXPECT_NO_THROW(pfsph_scene::buildScene(pfsph_scene::loadSceneText(text.str(), dir / "scene.yaml")));
}

TEST(SceneCorpus, SceneBeyondAnyMachinesMemoryIsRefusedBeforeAParticleIsPlaced) {
  expectMentions(sceneError("scene_beyond_memory.yaml"),
                 {at("scene_beyond_memory.yaml", 17) + "resolution: about 1.91e+08 fluid and 1.47e+09 wall particles need at least 633 GB",
                  "GB of memory and swap free: a coarser dx"});
  EXPECT_LT(corpus::largestAllocation(), std::size_t(1) << 20);
}

TEST(SceneCorpus, AnchorWithoutANameAfterAComma) {
  // A text on which yaml-cpp's document loop never advances: read once and refused, never a hang.
  expectMentions(sceneError("fuzz_scene_parse_stuck_anchor.yaml"), {corpus::file("fuzz_scene_parse_stuck_anchor.yaml").string() + ":"});
}
