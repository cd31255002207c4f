#!/usr/bin/env python3
"""Writes the seed inputs of tests/fuzz/seeds/<harness>/: small valid inputs from which libFuzzer
mutates. The checkpoint seeds are frames around short payloads: that harness checks the frame, which
does not look inside the payload."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
from checkpoint_bytes import frame  # noqa: E402
from stl_bytes import TETRA, ascii_solid, binary as stl_binary  # noqa: E402

SEEDS = pathlib.Path(__file__).resolve().parent / "seeds"


def binary(triangles):
    return stl_binary(triangles, header=b"pfsph fuzz seed")


def box(lo, hi):
    c = lambda i: tuple(hi[k] if i >> k & 1 else lo[k] for k in range(3))
    quads = [(4, 5, 7, 6), (0, 2, 3, 1), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    return [t for q in quads for t in ((c(q[0]), c(q[1]), c(q[2])), (c(q[0]), c(q[2]), c(q[3])))]


def write(harness, name, data):
    folder = SEEDS / harness
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode())


SCENE = """name: seed
fluids:
  - name: water
    preset: water_20C
bodies:
  - shape: sphere
    fluid: water
    diameter: 1.0e-3
    centre: [0.0, 0.0, 0.6e-3]
    velocity: [0, 0, -1]
  - shape: box
    fluid: water
    lower: [-1.0e-3, -1.0e-3, 2.0e-3]
    upper: [1.0e-3, 1.0e-3, 3.0e-3]
walls:
  - name: plate
    box: {lower: [-2.0e-3, -2.0e-3, -1.0e-3], upper: [2.0e-3, 2.0e-3, 0.0]}
    contact_angle: 90
    rotate: {axis: [0, 0, 1], degrees: 10}
    motion: {type: harmonic, amplitude: [0, 0, 1.0e-4], frequency: 50}
symmetry:
  - {axis: x, at: 0.0, fluid_side: "+"}
resolution:
  particles_per_radius: 5
  smoothing_length_ratio: 1.4
gravity: [0.0, 0.0, -9.81]
end_time: 1.0e-3
output:
  directory: out/seed
  interval: 1.0e-4
domain:
  lower: [-3.0e-3, -3.0e-3, -2.0e-3]
  upper: [3.0e-3, 3.0e-3, 4.0e-3]
"""

if __name__ == "__main__":
    for harness in ("stl_parse", "wall_mesh"):
        write(harness, "tetra_ascii.stl", ascii_solid("tetra", TETRA))
        write(harness, "tetra_binary.stl", binary(TETRA))
        write(harness, "two_solids.stl", ascii_solid("top", box((0, 0, 0), (1, 1, 1))[:2]) + ascii_solid("rest", box((0, 0, 0), (1, 1, 1))[2:]))
    write("stl_parse", "box_binary.stl", binary(box((0, 0, 0), (1, 2, 3))))
    write("scene_parse", "droplet_on_box.yaml", SCENE)
    write("scene_parse", "minimal.yaml", "fluids: [{name: w, density: 1000}]\nbodies: [{shape: box, fluid: w, lower: [0, 0, 0], upper: [1, 1, 1]}]\n"
                                         "resolution: {dx: 0.1}\nend_time: 1\noutput: {directory: o, interval: 0.1}\n")
    write("scene_parse", "rotating_wall.yaml", SCENE.replace("type: harmonic, amplitude: [0, 0, 1.0e-4], frequency: 50",
                                                            "type: rotation, centre: [0, 0, 0], axis: [0, 0, 1], angular_speed: 3"))
    write("checkpoint_frame", "empty_payload.h5", frame(b""))
    write("checkpoint_frame", "short_payload.h5", frame(b"\x89HDF\r\n\x1a\n" + bytes(range(64))))
