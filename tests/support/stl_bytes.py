"""STL writers shared by the scripts that generate test inputs (tests/reliability/make_corpus.py,
tests/fuzz/make_seeds.py)."""
import struct

# A unit tetrahedron, outward faces.
TETRA = [((0, 0, 0), (0, 1, 0), (1, 0, 0)), ((0, 0, 0), (1, 0, 0), (0, 0, 1)),
         ((0, 0, 0), (0, 0, 1), (0, 1, 0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))]


def binary(triangles, count=None, header=b"pfsph reliability corpus"):
    """Binary STL bytes; `count` overrides the triangle count written in the header (a lie)."""
    out = header.ljust(80, b"\0")[:80] + struct.pack("<I", len(triangles) if count is None else count)
    for t in triangles:
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0"
    return out


def ascii_solid(name, triangles):
    """One ASCII solid, indented as CAD tools write it."""
    lines = [f"solid {name}"]
    for t in triangles:
        lines += ["  facet normal 0 0 0", "    outer loop"] + [f"      vertex {v[0]} {v[1]} {v[2]}" for v in t]
        lines += ["    endloop", "  endfacet"]
    return "\n".join(lines + [f"endsolid {name}"]) + "\n"
