# A soft rubber plate (meshes/soft_plate.stl, 60 x 60 x 6 mm, E = 0.5 MPa), clamped on its rim, is
# the floor of a water column 60 mm deep. It sags and settles at 1.19 mm at its centre (measured
# running this scene, t = 0.3 s, 18 min on one core). Kirchhoff's thin-plate w = 0.00126 q a^4 / D
# gives 0.99 mm here, but this plate is thick (a/t = 10) and its shear deformation, which thin-plate
# theory leaves out, adds to that; the thin-plate check is tests/validation/soft_plate_test.cpp
# (a/t = 20: 0.934 of Kirchhoff). The damping (about 2 x the dry plate's first angular
# frequency) lets it settle.
name: soft_plate_under_water
fluids:
  - name: water
    preset: water_20C
    surface_tension: 0
    artificial_viscosity: 0.05
bodies:
  - {shape: box, fluid: water, lower: [0.0, 0.0, 0.0], upper: [0.06, 0.06, 0.06]}
walls:
  - name: tank
    box: {lower: [0.0, 0.0, -0.006], upper: [0.06, 0.06, 0.08]}
    fluid_side: inside
  - name: plate
    stl: ../../meshes/soft_plate.stl
    motion: {type: deformable, density: 1100, young_modulus: 0.5e6, poisson_ratio: 0.4, damping: 400, clamp: [rim]}
resolution:
  dx: 2.0e-3
gravity: [0.0, 0.0, -9.81]
end_time: 0.3
output:
  directory: out/soft_plate_under_water
  interval: 0.01
