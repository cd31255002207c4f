#!/usr/bin/env python3
"""Writes the crafted bad inputs of tests/reliability/corpus/. Each file breaks one thing;
reliability_tests asserts the error it must give. Run from anywhere; the files are committed, so this
only needs running again to change them."""
import pathlib
import struct
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
from stl_bytes import TETRA, ascii_solid, binary  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent / "corpus"


def write(name, data):
    (HERE / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def stl_files():
    good = binary(TETRA)
    write("stl_binary_truncated.stl", good[:-20])
    write("stl_binary_trailing_garbage.stl", good + b"GARBAGE")
    write("stl_binary_count_lies.stl", binary(TETRA, count=3))
    write("stl_binary_count_2g.stl", binary(TETRA, count=0x80000000))
    write("stl_binary_solid_header_truncated.stl", binary(TETRA, header=b"solid exported by a CAD tool")[:-20])
    nan = [list(t) for t in TETRA]
    nan[1][0] = (float("nan"), 0, 0)
    write("stl_binary_nan_vertex.stl", binary(nan))
    write("stl_ascii_inf_vertex.stl", ascii_solid("part", TETRA).replace("vertex 0 0 1", "vertex 0 0 inf", 1))
    write("stl_ascii_empty_solid.stl", "solid nothing\nendsolid nothing\n")
    write("stl_ascii_empty_solid_among_others.stl", ascii_solid("part", TETRA) + "solid forgotten\nendsolid forgotten\n")
    write("stl_ascii_garbage.stl", ascii_solid("part", TETRA).replace("    endloop", "    G#@!\x01 endloop", 1))
    text = ascii_solid("part", TETRA)
    write("stl_ascii_truncated_mid_facet.stl", text[: text.index("vertex 1 0 0", 200)])
    # Three triangles on one edge: a fin, not a 2-manifold.
    fin = [((0, 0, 0), (1, 0, 0), (0.5, 1, 0)), ((1, 0, 0), (0, 0, 0), (0.5, -1, 0)), ((0, 0, 0), (1, 0, 0), (0.5, 0, 1))]
    write("stl_non_manifold.stl", ascii_solid("fin", fin))
    # Two closed tetrahedra that pierce each other.
    shifted = [tuple(tuple(c + 0.25 for c in v) for v in t) for t in TETRA]
    write("stl_self_intersecting.stl", ascii_solid("two", TETRA + shifted))
    # Only zero-area triangles: collinear or with a repeated vertex.
    write("stl_zero_area_only.stl", ascii_solid("flat", [((0, 0, 0), (1, 1, 1), (2, 2, 2)), ((0, 0, 0), (0, 0, 0), (1, 0, 0))]))
    # One broken statement each, as hand edits and odd exporters leave them.
    text = ascii_solid("part", TETRA)
    write("stl_ascii_four_vertices.stl", text.replace("      vertex 0 1 0\n", "      vertex 0 1 0\n      vertex 1 1 1\n", 1))
    write("stl_ascii_two_vertices.stl", text.replace("      vertex 0 1 0\n", "", 1))
    write("stl_ascii_missing_endfacet.stl", text.replace("  endfacet\n", "", 1))
    write("stl_ascii_missing_endsolid.stl", text.replace("endsolid part\n", ""))
    # Two files pasted together, the first without its 'endsolid'.
    write("stl_ascii_solid_inside_solid.stl", text.replace("endsolid part\n", "") + text)
    write("stl_ascii_vertex_two_numbers.stl", text.replace("vertex 0 0 1", "vertex 0 0", 1))
    write("stl_ascii_vertex_extra_number.stl", text.replace("vertex 0 0 1", "vertex 0 0 1 1", 1))
    write("stl_ascii_vertex_overflow.stl", text.replace("vertex 0 0 1", "vertex 0 0 1e400", 1))
    # A decimal comma, as a localised exporter writes it.
    write("stl_ascii_vertex_decimal_comma.stl", text.replace("vertex 0 0 1", "vertex 0 0 1,5", 1))
    write("stl_empty.stl", b"")
    # Text that is no ASCII STL: without its 'solid' line it would be read as a binary header.
    write("stl_ascii_without_solid_line.stl", "\n".join(ascii_solid("part", TETRA).splitlines()[1:-1]) + "\n")
    # Exports that are ASCII STL in all but the standard's form: read, not refused (the tests check
    # that they give the tetrahedron): upper-case keywords, and a UTF-8 byte-order mark first.
    write("stl_ascii_upper_case.stl", ascii_solid("part", TETRA).upper())
    write("stl_ascii_byte_order_mark.stl", b"\xef\xbb\xbf" + ascii_solid("part", TETRA).encode())
    write("stl_binary_shorter_than_header.stl", binary(TETRA)[:40])
    write("stl_binary_zero_triangles.stl", binary([]))


SCENE = """name: drop
fluids:
  - name: water
    preset: water_20C
bodies:
  - shape: sphere
    fluid: water
    diameter: 1.0e-3
    centre: [0.0, 0.0, 0.6e-3]
walls:
  - name: plate
    stl: ../../../meshes/plate_two_surfaces.stl
    surfaces:
      coated: {contact_angle: 120}
      bare_metal: {contact_angle: 60}
resolution:
  particles_per_radius: 5
gravity: [0.0, 0.0, 0.0]
end_time: 1.0e-3
output:
  directory: out/drop
  interval: 1.0e-4
"""


def scene(name, old, new):
    assert old in SCENE, old
    write(name, SCENE.replace(old, new, 1))


def scene_files():
    scene("scene_wrong_type.yaml", "diameter: 1.0e-3", "diameter: large")
    scene("scene_wrong_type_vector.yaml", "centre: [0.0, 0.0, 0.6e-3]", "centre: {x: 0}")
    scene("scene_unknown_key.yaml", "diameter: 1.0e-3", "diamter: 1.0e-3")
    scene("scene_missing_stl.yaml", "../../../meshes/plate_two_surfaces.stl", "no_such_part.stl")
    scene("scene_broken_stl.yaml", "../../../meshes/plate_two_surfaces.stl", "stl_binary_truncated.stl")
    scene("scene_missing_surface.yaml", "coated: {contact_angle: 120}", "painted: {contact_angle: 120}")
    scene("scene_missing_fluid.yaml", "    fluid: water", "    fluid: oil")
    scene("scene_negative_viscosity.yaml", "preset: water_20C", "preset: water_20C\n    viscosity: -1.0e-3")
    scene("scene_contact_angle_200.yaml", "coated: {contact_angle: 120}", "coated: {contact_angle: 200}")
    scene("scene_zero_dx.yaml", "particles_per_radius: 5", "dx: 0")
    scene("scene_tiny_dx.yaml", "particles_per_radius: 5", "dx: 1.0e-12")
    scene("scene_far_from_origin.yaml", "centre: [0.0, 0.0, 0.6e-3]", "centre: [1.0e+300, 0.0, 0.6e-3]")
    scene("scene_snapshot_flood.yaml", "interval: 1.0e-4", "interval: 1.0e-12")
    scene("scene_yaml_syntax_error.yaml", "centre: [0.0, 0.0, 0.6e-3]", "centre: [0.0, 0.0, 0.6e-3")
    scene("scene_undefined_alias.yaml", "diameter: 1.0e-3", "diameter: *nowhere")
    scene("scene_list_as_key.yaml", "    diameter: 1.0e-3", "    diameter: 1.0e-3\n    ? [a, b]\n    : 1")
    scene("scene_stl_name_too_long.yaml", "../../../meshes/plate_two_surfaces.stl", "x" * 5000 + ".stl")
    write("scene_wall_too_fine.yaml", """name: fine
fluids:
  - name: water
    density: 1000
bodies:
  - shape: sphere
    fluid: water
    diameter: 1.0e-6
    centre: [0.0, 0.0, 1.0e-6]
walls:
  - name: floor
    box: {lower: [-5.0e-3, -5.0e-3, -1.0e-2], upper: [5.0e-3, 5.0e-3, 0.0]}
resolution:
  dx: 1.0e-7
end_time: 1.0e-3
output:
  directory: out/fine
  interval: 1.0e-4
""")
    write("scene_empty.yaml", "# nothing but a comment\n")
    # A repeated key, where YAML readers keep the first value and drop the second without a word.
    scene("scene_repeated_key.yaml", "end_time: 1.0e-3", "end_time: 1.0e-3\nend_time: 5.0e-3")
    scene("scene_repeated_key_nested.yaml", "    diameter: 1.0e-3", "    diameter: 1.0e-3\n    diameter: 2.0e-3")
    scene("scene_repeated_surface.yaml", "      bare_metal: {contact_angle: 60}",
          "      bare_metal: {contact_angle: 60}\n      coated: {contact_angle: 30}")
    # Names that would put the output files outside output.directory, hide them, or break the XDMF.
    scene("scene_name_with_slash.yaml", "name: drop", "name: ../../elsewhere/drop")
    scene("scene_name_dot_dot.yaml", "name: drop", "name: ..")
    scene("scene_name_empty.yaml", "name: drop", "name: ''")
    scene("scene_name_hidden.yaml", "name: drop", "name: .drop")
    scene("scene_name_markup.yaml", "name: drop", "name: 'drop<&>\"'")
    # Bodies that the run would lose or double without a word.
    scene("scene_body_outside_domain.yaml", "centre: [0.0, 0.0, 0.6e-3]",
          "centre: [1.0e-2, 0.0, 0.6e-3]\ndomain:\n  lower: [-2.0e-3, -2.0e-3, -1.0e-3]\n  upper: [2.0e-3, 2.0e-3, 2.0e-3]")
    scene("scene_body_behind_symmetry_plane.yaml", "centre: [0.0, 0.0, 0.6e-3]",
          "centre: [-2.0e-3, 0.0, 0.6e-3]\nsymmetry:\n  - {axis: x, at: 0.0, fluid_side: '+'}")
    scene("scene_overlapping_bodies.yaml", "    centre: [0.0, 0.0, 0.6e-3]",
          "    centre: [0.0, 0.0, 0.6e-3]\n  - shape: sphere\n    fluid: water\n    diameter: 1.0e-3\n    centre: [0.3e-3, 0.0, 0.6e-3]")
    # A part drawn in millimetres and read as metres: a thousand times too large for the domain.
    domain = "domain:\n  lower: [-2.0e-3, -2.0e-3, -1.0e-3]\n  upper: [2.0e-3, 2.0e-3, 2.0e-3]\noutput:"
    write("scene_part_in_millimetres.yaml", SCENE.replace("    surfaces:", "    scale: 1000.0\n    translate: [100.0, 0.0, 0.0]\n    surfaces:", 1).replace("output:", domain, 1))
    # Aliases of aliases: a few hundred bytes that expand to 10^8 values.
    bomb = "a0: &a0 [" + ", ".join(["x"] * 10) + "]\n"
    for level in range(1, 8):
        bomb += f"a{level}: &a{level} [" + ", ".join([f"*a{level - 1}"] * 10) + "]\n"
    write("scene_alias_bomb.yaml", bomb + SCENE)
    write("scene_name_not_utf8.yaml", SCENE.encode().replace(b"name: drop", b"name: dr\xff\xfeop", 1))
    # Impossible or non-finite physical values (.nan and .inf are how YAML writers spell NaN and infinity).
    scene("scene_zero_density.yaml", "preset: water_20C", "preset: water_20C\n    density: 0")
    scene("scene_nan_density.yaml", "preset: water_20C", "preset: water_20C\n    density: .nan")
    scene("scene_inf_viscosity.yaml", "preset: water_20C", "preset: water_20C\n    viscosity: .inf")
    scene("scene_negative_surface_tension.yaml", "preset: water_20C", "preset: water_20C\n    surface_tension: -0.07")
    scene("scene_negative_sound_speed.yaml", "preset: water_20C", "preset: water_20C\n    sound_speed: -10")
    scene("scene_negative_diameter.yaml", "diameter: 1.0e-3", "diameter: -1.0e-3")
    scene("scene_nan_dx.yaml", "particles_per_radius: 5", "dx: .nan")
    scene("scene_zero_end_time.yaml", "end_time: 1.0e-3", "end_time: 0")
    scene("scene_negative_interval.yaml", "interval: 1.0e-4", "interval: -1.0e-4")
    scene("scene_nan_gravity.yaml", "gravity: [0.0, 0.0, 0.0]", "gravity: [0.0, 0.0, .nan]")
    scene("scene_contact_angle_negative.yaml", "coated: {contact_angle: 120}", "coated: {contact_angle: -10}")
    scene("scene_contact_angle_nan.yaml", "coated: {contact_angle: 120}", "coated: {contact_angle: .nan}")
    scene("scene_zero_scale.yaml", "    surfaces:", "    scale: 0\n    surfaces:")
    # A negative scale would mirror the part and turn its normals inwards.
    scene("scene_negative_scale.yaml", "    surfaces:", "    scale: -1.0e-3\n    surfaces:")
    scene("scene_film_zero_thickness.yaml", "    centre: [0.0, 0.0, 0.6e-3]",
          "    centre: [0.0, 0.0, 0.6e-3]\n  - {shape: film, fluid: water, wall: plate, thickness: 0}")
    scene("scene_gas_heavier_than_liquid.yaml", "bodies:", "gas: {density: 2000}\nbodies:")
    scene("scene_restitution_above_one.yaml", "gravity: [0.0, 0.0, 0.0]", "gravity: [0.0, 0.0, 0.0]\ncontact: {restitution: 2}")
    # Values of the wrong YAML type, and numbers as people write them but YAML does not read them.
    scene("scene_end_time_list.yaml", "end_time: 1.0e-3", "end_time: [1.0e-3]")
    scene("scene_end_time_with_unit.yaml", "end_time: 1.0e-3", "end_time: 1 ms")
    scene("scene_decimal_comma.yaml", "diameter: 1.0e-3", "diameter: 1,0e-3")
    scene("scene_dx_bool.yaml", "particles_per_radius: 5", "dx: true")
    scene("scene_name_list.yaml", "name: drop", "name: [drop]")
    scene("scene_fluids_mapping.yaml", "  - name: water\n    preset: water_20C", "  name: water\n  preset: water_20C")
    scene("scene_walls_scalar.yaml", SCENE[SCENE.index("walls:"):SCENE.index("resolution:")], "walls: plate\n")
    scene("scene_output_scalar.yaml", "output:\n  directory: out/drop\n  interval: 1.0e-4\n", "output: out/drop\n")
    scene("scene_gravity_two_components.yaml", "gravity: [0.0, 0.0, 0.0]", "gravity: [0.0, -9.81]")
    scene("scene_surfaces_list.yaml", "      coated: {contact_angle: 120}\n      bare_metal: {contact_angle: 60}",
          "      - coated\n      - bare_metal")
    scene("scene_stl_list.yaml", "stl: ../../../meshes/plate_two_surfaces.stl", "stl: [../../../meshes/plate_two_surfaces.stl]")
    scene("scene_no_bodies.yaml", "  - shape: sphere\n    fluid: water\n    diameter: 1.0e-3\n    centre: [0.0, 0.0, 0.6e-3]\n", "  []\n")
    # Unknown keys in each section, and a key in the wrong case (keys are case-sensitive).
    scene("scene_unknown_key_fluid.yaml", "preset: water_20C", "preset: water_20C\n    visocity: 1.0e-3")
    scene("scene_unknown_key_wall.yaml", "    surfaces:", "    contact_angel: 90\n    surfaces:")
    scene("scene_unknown_key_surface.yaml", "coated: {contact_angle: 120}", "coated: {angle: 120}")
    scene("scene_unknown_key_resolution.yaml", "particles_per_radius: 5", "particles_per_radius: 5\n  cfl: 0.2")
    scene("scene_unknown_key_output.yaml", "  directory: out/drop", "  dir: out/drop")
    scene("scene_key_wrong_case.yaml", "end_time: 1.0e-3", "End_Time: 1.0e-3")
    # Names that refer to nothing, and a wall name given twice.
    scene("scene_missing_film_wall.yaml", "    centre: [0.0, 0.0, 0.6e-3]",
          "    centre: [0.0, 0.0, 0.6e-3]\n  - {shape: film, fluid: water, wall: tube, thickness: 0.2e-3}")
    scene("scene_unknown_preset.yaml", "preset: water_20C", "preset: mercury")
    scene("scene_unknown_shape.yaml", "shape: sphere", "shape: cylinder")
    scene("scene_unknown_motion.yaml", "    surfaces:", "    motion: {type: oscillate}\n    surfaces:")
    scene("scene_unknown_surface_tension_model.yaml", "gravity: [0.0, 0.0, 0.0]",
          "gravity: [0.0, 0.0, 0.0]\nmodels: {surface_tension: pairwise_cosin}")
    scene("scene_unknown_fluid_side.yaml", "    surfaces:", "    fluid_side: in\n    surfaces:")
    scene("scene_repeated_wall_name.yaml", "resolution:",
          "  - name: plate\n    box: {lower: [-2.0e-3, -2.0e-3, -2.0e-3], upper: [2.0e-3, 2.0e-3, -1.0e-3]}\n    contact_angle: 90\nresolution:")
    scene("scene_stl_is_directory.yaml", "../../../meshes/plate_two_surfaces.stl", "../../../meshes")
    # YAML that is not a mapping of keys, or not YAML at all.
    write("scene_tab_indentation.yaml", SCENE.replace("    diameter: 1.0e-3", "\tdiameter: 1.0e-3", 1))
    write("scene_scalar_top_level.yaml", "just some text\n")
    write("scene_list_top_level.yaml", "- name: drop\n- end_time: 1.0e-3\n")
    scene("scene_missing_end_time.yaml", "end_time: 1.0e-3\n", "")
    # Resolution and size refusals.
    scene("scene_dx_and_particles_per_radius.yaml", "particles_per_radius: 5", "particles_per_radius: 5\n  dx: 1.0e-4")
    scene("scene_neither_dx_nor_particles_per_radius.yaml", "particles_per_radius: 5", "smoothing_length_ratio: 1.4")
    scene("scene_time_step_factor_5.yaml", "particles_per_radius: 5", "particles_per_radius: 5\n  time_step_factor: 5")
    write("scene_body_too_small.yaml", SCENE.replace("particles_per_radius: 5", "dx: 1.0e-4").replace(
        "    centre: [0.0, 0.0, 0.6e-3]", "    centre: [0.0, 0.0, 0.6e-3]\n  - {shape: sphere, fluid: water, diameter: 1.0e-5, centre: [1.0e-3, 0.0, 0.6e-3]}"))
    scene("scene_box_upper_below_lower.yaml", "    centre: [0.0, 0.0, 0.6e-3]",
          "    centre: [0.0, 0.0, 0.6e-3]\n  - {shape: box, fluid: water, lower: [1.0e-3, 0.0, 1.0e-3], upper: [2.0e-3, 1.0e-3, 0.5e-3]}")
    scene("scene_domain_inverted.yaml", "output:", "domain:\n  lower: [2.0e-3, -2.0e-3, -1.0e-3]\n  upper: [-2.0e-3, 2.0e-3, 2.0e-3]\noutput:")
    scene("scene_series_flood.yaml", "interval: 1.0e-4", "interval: 1.0e-4\n  series_interval: 1.0e-15")
    scene("scene_wall_layers_fraction.yaml", "    surfaces:", "    layers: 2.5\n    surfaces:")
    # Numbers and documents that yaml-cpp reads as something else, or not at all.
    write("scene_two_documents.yaml", SCENE + "---\n" + SCENE.replace("end_time: 1.0e-3", "end_time: 5.0e-3"))
    write("scene_document_end_marker.yaml", SCENE.replace("resolution:", "...\nresolution:", 1))
    scene("scene_nested_too_deep.yaml", "gravity: [0.0, 0.0, 0.0]", "gravity: " + "[" * 5000 + "]" * 5000)
    scene("scene_number_overflow.yaml", "diameter: 1.0e-3", "diameter: 1.0e+400")
    scene("scene_number_underflow.yaml", "particles_per_radius: 5", "dx: 1.0e-400")
    scene("scene_empty_value.yaml", "diameter: 1.0e-3", "diameter:")
    scene("scene_nul_byte.yaml", "end_time: 1.0e-3", "end_time: 1.0e-3\0")
    # An open sheet (a square at z = 0) whose triangles wind clockwise seen from the drop above: its
    # normals point down, so its wall particles would go up into the drop.
    a, b, c, d = (-2e-3, -2e-3, 0), (2e-3, -2e-3, 0), (2e-3, 2e-3, 0), (-2e-3, 2e-3, 0)
    write("stl_open_sheet_facing_down.stl", ascii_solid("sheet", [(a, c, b), (a, d, c)]))
    write("scene_open_sheet_facing_away.yaml", SCENE.replace("../../../meshes/plate_two_surfaces.stl", "stl_open_sheet_facing_down.stl").replace(
        "    surfaces:\n      coated: {contact_angle: 120}\n      bare_metal: {contact_angle: 60}", "    thickness: 3.0e-4\n    contact_angle: 90"))
    # About 1.5e9 particles: more than any machine's memory; refused before a particle is placed.
    scene("scene_beyond_memory.yaml", "particles_per_radius: 5", "dx: 1.4e-6")
    scene("scene_rotate_zero_axis.yaml", "    surfaces:", "    rotate: {axis: [0, 0, 0], degrees: 90}\n    surfaces:")


if __name__ == "__main__":
    HERE.mkdir(exist_ok=True)
    stl_files()
    scene_files()
