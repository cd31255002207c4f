#!/usr/bin/python3
"""Generate the reactor-part STL meshes in meshes/ (closed, outward-oriented, watertight).

Why these parts exist: the pfsph examples and tests drop water droplets onto
solid walls read from STL (libwall). These files give them simple, reproducible
reactor-like geometry with known dimensions and known enclosed volumes, so a
test can check the wall sampling, normals and wettability surfaces against
exact numbers.

Units are metres. Every triangle is counter-clockwise seen from outside
(right-hand rule gives the outward normal), and the facet normal written in the
file is the unit normal of the triangle as stored (coordinates first rounded to
float32 for binary STL, or to the printed precision for ASCII STL).

Parts (all dimensions in mm; the files are in metres):

flat_plate.stl (binary, 1 solid)
    Box plate 20 x 20 x 2: x, y in [-10, 10], z in [-2, 0] (top face at z = 0).
    The basic droplet-impact / sessile-drop target.

pipe_straight.stl (binary, 1 solid)
    Straight pipe wall as a closed annular solid: inner diameter 10, wall 1
    (outer diameter 12), length 20 along x from x = 0 to x = 20, axis on
    y = z = 0. 48 segments around. The end rings are faces of the solid.
    Target for drops on the outside of a pipe or film flow inside it.

pipe_elbow_90.stl (binary, 1 solid)
    90 degree elbow of the same cross-section (inner diameter 10, wall 1).
    Bend radius 15 at the pipe axis, bending about an axis parallel to z
    through the bend centre (0, 15, 0). The axis starts at (0, 0, 0) heading
    +x (start end ring in the plane x = 0) and ends at (15, 15, 0) heading +y
    (end ring in the plane y = 15). 48 segments around x 24 along the bend.
    Extent x in [0, 21], y in [-6, 15], z in [-6, 6]; symmetric about z = 0.
    Target for drops in or on a bend, where the wall curves two ways.

sg_tube_bundle.stl (ASCII, 2 solids forming one closed surface)
    Steam-generator tube-bundle section: a tube sheet with three tubes fused
    to it, one closed solid. Plate 36 x 12 x 4, x in [-18, 18], y in [-6, 6],
    z in [-4, 0] (top face at z = 0); three vertical tubes, outer diameter 8,
    32 segments, axes at x = -12, 0, +12, y = 0, rising from z = 0 to 20 and
    closed by a flat cap. `tubesheet` = all faces of the plate (top face minus
    the tube footprints, the four sides, the bottom); `tubes` = the tube walls
    and top caps. Neither solid is closed on its own; they share the 32-gon
    rings at z = 0, so their union is watertight, has no T-junction and no
    coincident faces (it does not self-intersect).

sphere_4mm.stl (binary, 1 solid)
    A sphere of diameter 4 centred at the origin, 32 segments around z x 16
    in latitude (a UV sphere, vertices on the nominal radius): a free body
    dropped onto a plate or into a pool. Its volume is checked against the
    sphere's within 3 % (the polygonal solid is 1.6 % smaller).

soft_plate.stl (ASCII, 3 solids forming one closed box)
    Plate 60 x 60 x 6: x, y in [0, 60], z in [-6, 0] (top face at z = 0), a
    deformable floor clamped on its rim: `wetted` = top face, `rim` = the four
    edge faces, `underside` = bottom face.

flexible_strip.stl (ASCII, 2 solids forming one closed box)
    Strip 30 x 10 x 2: x in [0, 30], y in [-5, 5], z in [-2, 0], a thin
    flexible cantilever clamped at its root: `root` = the x = 0 end face,
    `strip` = every other face.

plate_two_surfaces.stl (ASCII, 2 solids)
    The 20 x 20 x 2 plate of flat_plate.stl with two wettabilities:
    `coated` = the half of the top face with x < 0 (hydrophobic coating),
    `bare_metal` = every other face. The top, bottom and +-y side faces are
    split at x = 0 with shared vertices, so the union of the two solids is
    one closed, watertight surface without T-junctions (neither solid is
    closed on its own).

Regenerate with:  /usr/bin/python3 scripts/make_meshes.py [--out DIR] [--no-check]
The self-check (default on) reads every written file back and checks that each
closed surface is watertight and consistently oriented (every directed edge is
matched by exactly one opposite edge), that no triangle is degenerate (area at
least 1e-12 of the bounding-box diagonal squared), that the written normals are
the unit normals, that no two triangles of a file intersect (no coplanar
overlap, no contact other than shared vertices and edges), and that the
divergence-theorem volume is positive and within 1 % (1e-6 for the exact
sg_tube_bundle) of the analytic volume of the polygonal solid.
"""
import argparse
import math
import os
import struct

MM = 1e-3  # metres per millimetre


# ----------------------------------------------------------------------------
# Small vector helpers
# ----------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def snap(x):
    """Clean round-off such as cos(pi/2) = 6e-17 to an exact zero."""
    return 0.0 if abs(x) < 1e-15 else x


def point(x, y, z):
    return (snap(x), snap(y), snap(z))


# ----------------------------------------------------------------------------
# Indexed mesh: every vertex is computed once, so shared edges are bit-identical
# ----------------------------------------------------------------------------

class Mesh:
    def __init__(self, name):
        self.name = name
        self.vertices = []
        self.triangles = []

    def vertex(self, p):
        self.vertices.append(p)
        return len(self.vertices) - 1

    def tri(self, a, b, c):
        self.triangles.append((a, b, c))

    def quad(self, a, b, c, d, outward=None):
        """Adds the quad a-b-c-d as two triangles; if `outward` is given the
        winding is chosen so that the normal points along it (planar quads)."""
        if outward is not None:
            v = self.vertices
            n = cross(sub(v[b], v[a]), sub(v[c], v[a]))
            if dot(n, outward) < 0:
                a, b, c, d = a, d, c, b
        self.tri(a, b, c)
        self.tri(a, c, d)

    def soup(self):
        v = self.vertices
        return [(v[a], v[b], v[c]) for a, b, c in self.triangles]


def box(name, lo, hi):
    """Axis-aligned box [lo, hi] (12 triangles)."""
    m = Mesh(name)
    idx = {}
    for i in range(2):
        for j in range(2):
            for k in range(2):
                idx[i, j, k] = m.vertex(point(hi[0] if i else lo[0], hi[1] if j else lo[1],
                                              hi[2] if k else lo[2]))
    for axis in range(3):
        for side in range(2):
            corners = []
            for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
                key = [0, 0, 0]
                key[axis] = side
                key[(axis + 1) % 3] = s
                key[(axis + 2) % 3] = t
                corners.append(idx[tuple(key)])
            outward = [0.0, 0.0, 0.0]
            outward[axis] = 1.0 if side else -1.0
            m.quad(*corners, outward=outward)
    return m


def annular_sweep(name, frames, r_in, r_out, n_around):
    """Closed pipe wall swept along `frames`, a list of (origin, u, v) with
    (u, v, u x v) right-handed and u x v the sweep direction. The ring point
    at angle phi is origin + r (cos phi u + sin phi v)."""
    m = Mesh(name)
    rings = []  # rings[j][0 or 1][k]: inner / outer vertex k at station j
    for origin, u, v in frames:
        ring = ([], [])
        for k in range(n_around):
            phi = 2.0 * math.pi * k / n_around
            c, s = math.cos(phi), math.sin(phi)
            for side, r in enumerate((r_in, r_out)):
                ring[side].append(m.vertex(point(*(origin[i] + r * (c * u[i] + s * v[i]) for i in range(3)))))
        rings.append(ring)
    n = n_around
    for j in range(len(frames) - 1):
        for k in range(n):
            k1 = (k + 1) % n
            o0, o1 = rings[j][1], rings[j + 1][1]
            a, b, c, d = o0[k], o1[k], o1[k1], o0[k1]
            m.tri(a, d, c)  # outer wall: normal away from the axis
            m.tri(a, c, b)
            i0, i1 = rings[j][0], rings[j + 1][0]
            a, b, c, d = i0[k], i1[k], i1[k1], i0[k1]
            m.tri(a, b, c)  # inner wall: normal towards the axis
            m.tri(a, c, d)
    for j, sign in ((0, -1), (len(frames) - 1, +1)):
        inner, outer = rings[j]
        for k in range(n):
            k1 = (k + 1) % n
            a, b, c, d = inner[k], outer[k], outer[k1], inner[k1]
            if sign > 0:  # end ring, normal along the sweep direction
                m.tri(a, b, c)
                m.tri(a, c, d)
            else:  # start ring, normal against it
                m.tri(a, c, b)
                m.tri(a, d, c)
    return m


def polygon_area(n, r):
    """Area of the regular n-gon inscribed in a circle of radius r."""
    return 0.5 * n * math.sin(2.0 * math.pi / n) * r * r


# ----------------------------------------------------------------------------
# The parts
# ----------------------------------------------------------------------------

PIPE_RI, PIPE_RO, PIPE_N = 5.0 * MM, 6.0 * MM, 48
ELBOW_R, ELBOW_N_ALONG = 15.0 * MM, 24
TUBE_R, TUBE_N, TUBE_H, TUBE_X = 4.0 * MM, 32, 20.0 * MM, (-12.0 * MM, 0.0, 12.0 * MM)
SHEET_PITCH, SHEET_T = 12.0 * MM, 4.0 * MM  # tube pitch = plate width; plate thickness


def flat_plate():
    m = box("flat_plate", (-10 * MM, -10 * MM, -2 * MM), (10 * MM, 10 * MM, 0.0))
    return [m], (20 * MM) * (20 * MM) * (2 * MM)


def pipe_straight():
    length = 20.0 * MM
    frames = [((x, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)) for x in (0.0, length)]
    m = annular_sweep("pipe_straight", frames, PIPE_RI, PIPE_RO, PIPE_N)
    area = polygon_area(PIPE_N, PIPE_RO) - polygon_area(PIPE_N, PIPE_RI)
    return [m], area * length


def pipe_elbow_90():
    frames = []
    for j in range(ELBOW_N_ALONG + 1):
        t = 0.5 * math.pi * j / ELBOW_N_ALONG
        # axis point: bend centre (0, R, 0) + R (sin t, -cos t, 0); heading (cos t, sin t, 0)
        origin = (ELBOW_R * math.sin(t), ELBOW_R - ELBOW_R * math.cos(t), 0.0)
        u = (-math.sin(t), math.cos(t), 0.0)  # towards the bend centre
        frames.append((origin, u, (0.0, 0.0, 1.0)))  # u x z = heading
    m = annular_sweep("pipe_elbow_90", frames, PIPE_RI, PIPE_RO, PIPE_N)
    area = polygon_area(PIPE_N, PIPE_RO) - polygon_area(PIPE_N, PIPE_RI)
    return [m], area * 0.5 * math.pi * ELBOW_R  # Pappus: centroid on the axis


def sg_tube_bundle():
    """One closed solid (tube sheet with three fused tubes) written as two
    surfaces that share their boundary vertices: `tubesheet` (plate top
    without the tube footprints, the four sides, the bottom) and `tubes`
    (tube walls and top caps). No face lies on another and there is no
    T-junction, so the union is watertight and does not self-intersect.

    The plate top z = 0 is three 12 x 12 mm squares centred on the tube axes.
    Each square boundary carries 32 points, the radial projections of the 32
    tube-polygon vertices (8 intervals per edge, the corners at 45 degrees),
    and the ring between square boundary and polygon is a strip of 32 convex
    quads. The same boundary points, at z = -4 mm, are the rim of the bottom
    squares (fan from the centre) and the bottom edges of the side strips."""
    h = 0.5 * SHEET_PITCH  # half-width of one square (6 mm)
    n = TUBE_N
    q = n // 8  # intervals per half edge (4)
    # offsets along a square edge, index -q..q: h tan(j pi / n), exact at the corners
    t = {0: 0.0, q: h, -q: -h}
    for j in range(1, q):
        t[j] = h * math.tan(math.pi * j / (n / 2))
        t[-j] = -t[j]
    # square edges x = -18, -6, 6, 18 mm, each computed once
    edges = [snap(cx - h) for cx in TUBE_X] + [snap(TUBE_X[-1] + h)]
    xs = [edges[0]]  # the 3 * 2q + 1 = 25 x values of the plate top/bottom rim
    for s, cx in enumerate(TUBE_X):
        assert abs(edges[s + 1] - (cx + h)) < 1e-12, "tube pitch must equal the square width"
        xs += [snap(cx + t[j]) for j in range(-q + 1, q)] + [edges[s + 1]]
    ys = [t[j] for j in range(-q, q + 1)]
    zs = (-SHEET_T, 0.0)  # level 0: bottom, level 1: top
    assert len(xs) == 3 * 2 * q + 1

    sheet, tubes = Mesh("tubesheet"), Mesh("tubes")
    tubes.vertices = sheet.vertices  # one vertex table: shared edges are identical
    ids = {}

    def v(key, p):
        if key not in ids:
            ids[key] = sheet.vertex(point(*p))
        return ids[key]

    def rim(ix, iy, level):
        return v(("rim", ix, iy, level), (xs[ix], ys[iy], zs[level]))

    def square_point(s, k, level):
        """Boundary point of square s matched with polygon vertex k (CCW)."""
        k %= n
        if k <= q or k >= n - q:
            a, b = q, (k if k <= q else k - n)  # +x edge
        elif k <= 3 * q:
            a, b = 2 * q - k, q  # +y edge
        elif k <= 5 * q:
            a, b = -q, 4 * q - k  # -x edge
        else:
            a, b = k - 6 * q, -q  # -y edge
        return rim(2 * q * s + q + a, q + b, level)

    for s, cx in enumerate(TUBE_X):
        bot, top = [], []
        for k in range(n):
            phi = 2.0 * math.pi * k / n
            x, y = cx + TUBE_R * math.cos(phi), TUBE_R * math.sin(phi)
            bot.append(v(("tube", s, k, 0), (x, y, 0.0)))
            top.append(v(("tube", s, k, 1), (x, y, TUBE_H)))
        cap = v(("cap", s), (cx, 0.0, TUBE_H))
        centre = v(("bottom", s), (cx, 0.0, -SHEET_T))
        for k in range(n):
            k1 = (k + 1) % n
            # plate top ring: polygon k -> square k -> square k+1 -> polygon k+1 is CCW from +z
            sheet.quad(bot[k], square_point(s, k, 1), square_point(s, k1, 1), bot[k1],
                       outward=(0.0, 0.0, 1.0))
            sheet.tri(centre, square_point(s, k1, 0), square_point(s, k, 0))  # bottom, -z
            tubes.tri(bot[k], bot[k1], top[k1])  # wall: normal away from the axis
            tubes.tri(bot[k], top[k1], top[k])
            tubes.tri(cap, top[k], top[k1])  # top cap, +z
    nx, ny = len(xs) - 1, len(ys) - 1
    for ix in range(nx):  # -y and +y sides
        sheet.quad(rim(ix, 0, 1), rim(ix + 1, 0, 1), rim(ix + 1, 0, 0), rim(ix, 0, 0),
                   outward=(0.0, -1.0, 0.0))
        sheet.quad(rim(ix, ny, 1), rim(ix + 1, ny, 1), rim(ix + 1, ny, 0), rim(ix, ny, 0),
                   outward=(0.0, 1.0, 0.0))
    for iy in range(ny):  # -x and +x sides
        sheet.quad(rim(0, iy, 1), rim(0, iy + 1, 1), rim(0, iy + 1, 0), rim(0, iy, 0),
                   outward=(-1.0, 0.0, 0.0))
        sheet.quad(rim(nx, iy, 1), rim(nx, iy + 1, 1), rim(nx, iy + 1, 0), rim(nx, iy, 0),
                   outward=(1.0, 0.0, 0.0))
    v_sheet = (3 * SHEET_PITCH) * SHEET_PITCH * SHEET_T
    v_tubes = len(TUBE_X) * polygon_area(TUBE_N, TUBE_R) * TUBE_H
    return [sheet, tubes], v_sheet + v_tubes


def plate_two_surfaces():
    """Two open surfaces sharing one vertex grid x in {-10, 0, 10} mm,
    y in {-10, 10} mm, z in {-2, 0} mm; their union is the closed plate."""
    coated, bare = Mesh("coated"), Mesh("bare_metal")
    xs, ys, zs = (-10 * MM, 0.0, 10 * MM), (-10 * MM, 10 * MM), (-2 * MM, 0.0)
    grid = {(i, j, k): point(xs[i], ys[j], zs[k]) for i in range(3) for j in range(2) for k in range(2)}

    def face(mesh, keys, outward):
        ids = [mesh.vertex(grid[key]) for key in keys]
        mesh.quad(*ids, outward=outward)

    for i in range(2):  # the two halves x in [-10, 0] (i = 0) and [0, 10] (i = 1)
        face(coated if i == 0 else bare, [(i, 0, 1), (i + 1, 0, 1), (i + 1, 1, 1), (i, 1, 1)], (0, 0, 1))
        face(bare, [(i, 0, 0), (i + 1, 0, 0), (i + 1, 1, 0), (i, 1, 0)], (0, 0, -1))
        face(bare, [(i, 0, 0), (i + 1, 0, 0), (i + 1, 0, 1), (i, 0, 1)], (0, -1, 0))
        face(bare, [(i, 1, 0), (i + 1, 1, 0), (i + 1, 1, 1), (i, 1, 1)], (0, 1, 0))
    face(bare, [(0, 0, 0), (0, 1, 0), (0, 1, 1), (0, 0, 1)], (-1, 0, 0))
    face(bare, [(2, 0, 0), (2, 1, 0), (2, 1, 1), (2, 0, 1)], (1, 0, 0))
    return [coated, bare], (20 * MM) * (20 * MM) * (2 * MM)


def named_box(lo, hi, names, order):
    """Axis-aligned box [lo, hi] whose six faces go to the solids named by
    names[(axis, side)] (side 0 at lo, 1 at hi); the solids come out in `order`.
    Faces share their corner points exactly, so the union is the closed box."""
    meshes = {name: Mesh(name) for name in order}
    for axis in range(3):
        for side in range(2):
            m = meshes[names[axis, side]]
            corners = []
            for s_, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
                key = [0, 0, 0]
                key[axis], key[(axis + 1) % 3], key[(axis + 2) % 3] = side, s_, t
                corners.append(m.vertex(point(*(hi[a] if key[a] else lo[a] for a in range(3)))))
            outward = [0.0, 0.0, 0.0]
            outward[axis] = 1.0 if side else -1.0
            m.quad(*corners, outward=outward)
    return [meshes[name] for name in order]


def soft_plate():
    """A plate to be clamped on its rim: `wetted` = top face, `rim` = the four
    edge faces, `underside` = bottom face."""
    lo, hi = (0.0, 0.0, -6 * MM), (60 * MM, 60 * MM, 0.0)
    names = {(2, 1): "wetted", (2, 0): "underside"}
    for axis in (0, 1):
        for side in (0, 1):
            names[axis, side] = "rim"
    return named_box(lo, hi, names, ["wetted", "rim", "underside"]), 60 * MM * 60 * MM * 6 * MM


def flexible_strip():
    """A thin strip to be clamped at its root: `root` = the x = 0 end face,
    `strip` = every other face."""
    lo, hi = (0.0, -5 * MM, -2 * MM), (30 * MM, 5 * MM, 0.0)
    names = {(a, s_): "strip" for a in range(3) for s_ in range(2)}
    names[0, 0] = "root"
    return named_box(lo, hi, names, ["root", "strip"]), 30 * MM * 10 * MM * 2 * MM


# (file, builder, format, header text, how to check: "each" solid closed or their "union",
#  relative volume tolerance against the analytic value)
def sphere_4mm():
    r, n_around, n_lat = 2.0 * MM, 32, 16
    m = Mesh("sphere_4mm")
    top = m.vertex(point(0.0, 0.0, r))
    rings = []
    for i in range(1, n_lat):
        theta = math.pi * i / n_lat
        rings.append([m.vertex(point(r * math.sin(theta) * math.cos(2 * math.pi * j / n_around),
                                     r * math.sin(theta) * math.sin(2 * math.pi * j / n_around),
                                     r * math.cos(theta))) for j in range(n_around)])
    bottom = m.vertex(point(0.0, 0.0, -r))
    for j in range(n_around):
        k = (j + 1) % n_around
        m.tri(top, rings[0][j], rings[0][k])  # counter-clockwise seen from outside
        for a, b in zip(rings, rings[1:]):
            m.tri(a[j], b[j], b[k])
            m.tri(a[j], b[k], a[k])
        m.tri(bottom, rings[-1][k], rings[-1][j])
    return [m], 4.0 / 3.0 * math.pi * r ** 3


PARTS = [
    ("flat_plate.stl", flat_plate, "binary", "pfsph flat plate 20x20x2 mm, top z=0, units m", "each", 0.01),
    ("pipe_straight.stl", pipe_straight, "binary",
     "pfsph straight pipe ID10 wall1 L20 mm along x, 48 seg, units m", "each", 0.01),
    ("pipe_elbow_90.stl", pipe_elbow_90, "binary",
     "pfsph 90deg elbow ID10 wall1 mm bend R15 mm, 48x24 seg, units m", "each", 0.01),
    ("sg_tube_bundle.stl", sg_tube_bundle, "ascii", None, "union", 1e-6),
    ("plate_two_surfaces.stl", plate_two_surfaces, "ascii", None, "union", 0.01),
    ("sphere_4mm.stl", sphere_4mm, "binary", "pfsph sphere D4 mm at the origin, 32x16 seg, units m", "each", 0.03),
    ("soft_plate.stl", soft_plate, "ascii", None, "union", 1e-9),
    ("flexible_strip.stl", flexible_strip, "ascii", None, "union", 1e-9),
]


# ----------------------------------------------------------------------------
# STL writers and readers
# ----------------------------------------------------------------------------

def to_f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def to_ascii(x):
    return float("%.9e" % x)


def unit_normal(a, b, c):
    n = cross(sub(b, a), sub(c, a))
    length = norm(n)
    return (n[0] / length, n[1] / length, n[2] / length)


def quantised(triangles, q):
    return [tuple(tuple(q(x) for x in p) for p in t) for t in triangles]


def write_binary(path, mesh, header):
    tris = quantised(mesh.soup(), to_f32)
    text = header.encode("ascii")[:80]
    assert not text.startswith(b"solid"), "a binary header must not start with 'solid'"
    with open(path, "wb") as f:
        f.write(text.ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            f.write(struct.pack("<12fH", *unit_normal(a, b, c), *a, *b, *c, 0))


def write_ascii(path, meshes):
    with open(path, "w") as f:
        for mesh in meshes:
            f.write("solid %s\n" % mesh.name)
            for t in quantised(mesh.soup(), to_ascii):
                f.write("  facet normal %.9e %.9e %.9e\n    outer loop\n" % unit_normal(*t))
                for p in t:
                    f.write("      vertex %.9e %.9e %.9e\n" % p)
                f.write("    endloop\n  endfacet\n")
            f.write("endsolid %s\n" % mesh.name)


def read_binary(path):
    """Returns [(name, [(normal, a, b, c), ...])] with one solid."""
    with open(path, "rb") as f:
        data = f.read()
    (count,) = struct.unpack_from("<I", data, 80)
    assert len(data) == 84 + 50 * count, "%s: size does not match the triangle count" % path
    facets = []
    for i in range(count):
        v = struct.unpack_from("<12fH", data, 84 + 50 * i)
        facets.append((v[0:3], v[3:6], v[6:9], v[9:12]))
    return [(os.path.basename(path), facets)]


def read_ascii(path):
    solids, name, facets, normal, loop = [], None, None, None, []
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "solid":
                name, facets = words[1], []
            elif words[0] == "facet":
                normal, loop = tuple(float(w) for w in words[2:5]), []
            elif words[0] == "vertex":
                loop.append(tuple(float(w) for w in words[1:4]))
            elif words[0] == "endfacet":
                assert len(loop) == 3, "%s: facet without three vertices" % path
                facets.append((normal,) + tuple(loop))
            elif words[0] == "endsolid":
                solids.append((name, facets))
    return solids


# ----------------------------------------------------------------------------
# Self-check
# ----------------------------------------------------------------------------

def check_closed(label, facets):
    """Watertight and consistently oriented: every directed edge appears once
    and its reverse appears once. Also no degenerate triangle and normals that
    are the unit normals of the stored triangles. Returns the volume."""
    edges = {}
    volume = 0.0
    for normal, a, b, c in facets:
        assert a != b and b != c and c != a, "%s: triangle with repeated vertices" % label
        n = cross(sub(b, a), sub(c, a))
        longest = max(norm(sub(b, a)), norm(sub(c, b)), norm(sub(a, c)))
        assert norm(n) > 1e-6 * longest * longest, "%s: degenerate triangle %r" % (label, (a, b, c))
        u = unit_normal(a, b, c)
        assert norm(sub(u, normal)) < 1e-6, "%s: written normal %r is not %r" % (label, normal, u)
        for e in ((a, b), (b, c), (c, a)):
            assert e not in edges, "%s: directed edge %r used twice (bad orientation)" % (label, e)
            edges[e] = True
        volume += dot(a, cross(b, c)) / 6.0
    for a, b in edges:
        assert (b, a) in edges, "%s: edge %r has no opposite (hole or T-junction)" % (label, (a, b))
    return volume


def report(label, count, volume, analytic, tol=0.01, indent=""):
    err = (volume - analytic) / analytic
    print("%s%-24s %5d triangles  V = %.6e m^3  analytic %.6e m^3  rel.err %+.2e"
          % (indent, label, count, volume, analytic, err))
    assert volume > 0, "%s: negative volume (inward normals)" % label
    assert abs(err) < tol, "%s: volume off by more than %g (relative)" % (label, tol)


def _project(p, drop):
    """2D coordinates of p with the axis `drop` removed, keeping orientation."""
    return (p[(drop + 1) % 3], p[(drop + 2) % 3])


def _coplanar_overlap(ta, tb, drop, eps, strict):
    """Separating-axis test of two coplanar triangles in the projection that
    drops axis `drop`. Returns True if their interiors overlap, or with
    `strict` if they touch at all (a gap below eps counts as contact)."""
    pa = [_project(p, drop) for p in ta]
    pb = [_project(p, drop) for p in tb]
    for poly in (pa, pb):
        for i in range(3):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % 3]
            ax = (y0 - y1, x1 - x0)  # edge normal
            length = math.hypot(*ax)
            da = [ax[0] * x + ax[1] * y for x, y in pa]
            db = [ax[0] * x + ax[1] * y for x, y in pb]
            gap = max(min(db) - max(da), min(da) - max(db)) / length
            if gap > (eps if strict else -eps):
                return False
    return True


def _segment_hits(p, q, tri, n, eps):
    """Does segment pq touch the closed triangle tri (unit normal n)? Contact
    closer than eps counts."""
    a = tri[0]
    dp, dq = dot(n, sub(p, a)), dot(n, sub(q, a))
    if (dp > eps and dq > eps) or (dp < -eps and dq < -eps):
        return False
    drop = max(range(3), key=lambda i: abs(n[i]))
    if abs(dp) <= eps and abs(dq) <= eps:  # segment in the plane: 2D test
        return _segment_in_plane_hits(p, q, tri, drop, eps)
    s = dp / (dp - dq)
    x = tuple(p[i] + s * (q[i] - p[i]) for i in range(3))
    for i in range(3):
        b, c = tri[i], tri[(i + 1) % 3]
        e = sub(c, b)
        if dot(n, cross(e, sub(x, b))) < -eps * norm(e):
            return False
    return True


def _segment_in_plane_hits(p, q, tri, drop, eps):
    """2D: does segment pq touch the closed triangle tri (both in one plane)?"""
    pp, qq = _project(p, drop), _project(q, drop)
    pt = [_project(v, drop) for v in tri]
    seg_dir = (qq[0] - pp[0], qq[1] - pp[1])
    axes = [(-seg_dir[1], seg_dir[0])]
    for i in range(3):
        (x0, y0), (x1, y1) = pt[i], pt[(i + 1) % 3]
        axes.append((y0 - y1, x1 - x0))
    for ax in axes:
        length = math.hypot(*ax)
        ds = [ax[0] * x + ax[1] * y for x, y in (pp, qq)]
        dt = [ax[0] * x + ax[1] * y for x, y in pt]
        if max(min(dt) - max(ds), min(ds) - max(dt)) / length > eps:
            return False
    return True


def check_triangles(label, facets):
    """Per-triangle and pairwise sanity of one mesh (all solids of a file):
    - no degenerate triangle: area >= 1e-12 x (bounding-box diagonal)^2;
    - every written normal has unit length;
    - no two triangles intersect improperly: coplanar triangles (facing the
      same or opposite ways, adjacent or not) must not overlap in their
      interiors, triangles sharing no vertex must not touch at all, and
      triangles sharing one vertex must meet only in it.
    This is what CGAL's does_self_intersect rejects (contact closer than
    1e-9 of the bounding-box diagonal counts as contact here)."""
    pts = [p for f in facets for p in f[1:]]
    lo = [min(p[i] for p in pts) for i in range(3)]
    hi = [max(p[i] for p in pts) for i in range(3)]
    diag = norm(sub(hi, lo))
    eps = 1e-9 * diag  # coordinates are stored to float32 (binary) or 10 digits (ASCII)
    tris, normals, boxes = [], [], []
    for normal, a, b, c in facets:
        area = 0.5 * norm(cross(sub(b, a), sub(c, a)))
        assert area >= 1e-12 * diag * diag, "%s: degenerate triangle %r (area %g)" % (label, (a, b, c), area)
        assert abs(norm(normal) - 1.0) < 1e-6, "%s: written normal %r is not a unit vector" % (label, normal)
        tris.append((a, b, c))
        normals.append(unit_normal(a, b, c))
        boxes.append(([min(p[i] for p in (a, b, c)) - eps for i in range(3)],
                      [max(p[i] for p in (a, b, c)) + eps for i in range(3)]))
    # broad phase: uniform grid with cells about the median triangle size
    sizes = sorted(max(h[i] - l[i] for i in range(3)) for l, h in boxes)
    cell = max(sizes[len(sizes) // 2], diag / 200.0)
    grid = {}
    for t, (l, h) in enumerate(boxes):
        r = [range(int(math.floor((l[i] - lo[i]) / cell)), int(math.floor((h[i] - lo[i]) / cell)) + 1)
             for i in range(3)]
        for i in r[0]:
            for j in r[1]:
                for k in r[2]:
                    grid.setdefault((i, j, k), []).append(t)
    seen = set()
    pairs = 0
    for members in grid.values():
        for ia in range(len(members)):
            for ib in range(ia + 1, len(members)):
                s, t = members[ia], members[ib]
                if (s, t) in seen:
                    continue
                seen.add((s, t))
                (la, ha), (lb, hb) = boxes[s], boxes[t]
                if any(la[i] > hb[i] or lb[i] > ha[i] for i in range(3)):
                    continue
                pairs += 1
                ta, tb, na, nb = tris[s], tris[t], normals[s], normals[t]
                shared = len(set(ta) & set(tb))
                coplanar = (abs(dot(na, nb)) > 1.0 - 1e-9
                            and all(abs(dot(na, sub(p, ta[0]))) <= eps for p in tb))
                if coplanar:
                    drop = max(range(3), key=lambda i: abs(na[i]))
                    assert not _coplanar_overlap(ta, tb, drop, eps, strict=(shared == 0)), \
                        "%s: coplanar triangles overlap or touch: %r and %r" % (label, ta, tb)
                elif shared < 2:  # two non-coplanar triangles sharing an edge meet only in it
                    # With no common vertex, no edge may touch the other triangle; with one
                    # common vertex v, the triangles meet only in v iff neither edge opposite
                    # v touches the other triangle.
                    ea = [(ta[i], ta[(i + 1) % 3]) for i in range(3)]
                    eb = [(tb[i], tb[(i + 1) % 3]) for i in range(3)]
                    if shared:
                        ea = [e for e in ea if e[0] not in tb and e[1] not in tb]
                        eb = [e for e in eb if e[0] not in ta and e[1] not in ta]
                    hit = any(_segment_hits(p, q, tb, nb, eps) for p, q in ea) or \
                        any(_segment_hits(p, q, ta, na, eps) for p, q in eb)
                    assert not hit, "%s: triangles intersect: %r and %r" % (label, ta, tb)
    return pairs


def check_file(path, fmt, mode, analytic, tol):
    solids = read_binary(path) if fmt == "binary" else read_ascii(path)
    name = os.path.basename(path)
    total = sum(len(f) for _, f in solids)
    check_triangles(name, [t for _, f in solids for t in f])
    if mode == "union":
        volume = check_closed(name, [t for _, f in solids for t in f])
        report(name, total, volume, analytic, tol)
        for solid, facets in solids:
            print("    solid %-18s %5d triangles (open part of the union)" % (solid, len(facets)))
        return
    if len(solids) == 1:
        report(name, total, check_closed(name, solids[0][1]), analytic, tol)
        return
    volumes = [check_closed("%s[%s]" % (name, s), f) for s, f in solids]
    report(name, total, sum(volumes), sum(analytic), tol)
    for (solid, facets), v, va in zip(solids, volumes, analytic):
        report("solid " + solid, len(facets), v, va, tol, indent="    ")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.join(os.path.dirname(here), "meshes"),
                        help="output directory (default: the repository's meshes/)")
    parser.add_argument("--no-check", action="store_true", help="skip the read-back self-check")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for filename, build, fmt, header, mode, tol in PARTS:
        solids, analytic = build()
        path = os.path.join(args.out, filename)
        if fmt == "binary":
            write_binary(path, solids[0], header)
        else:
            write_ascii(path, solids)
        if not args.no_check:
            check_file(path, fmt, mode, analytic, tol)
        else:
            print("%-24s %5d triangles" % (filename, sum(len(m.triangles) for m in solids)))
    if not args.no_check:
        print("self-check passed")


if __name__ == "__main__":
    main()
