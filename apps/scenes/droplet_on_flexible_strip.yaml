# A water droplet (4 mm, 1.5 m/s) hits the free end of a thin flexible strip (meshes/flexible_strip.stl,
# 30 x 10 x 2 mm, a soft plastic of E = 20 MPa) clamped at its root: the strip dips under the impact
# and swings back while the drop spreads on it.
name: droplet_on_flexible_strip
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: sphere, fluid: water, centre: [0.024, 0.0, 0.0025], diameter: 4.0e-3, velocity: [0.0, 0.0, -1.5]}
walls:
  - name: strip
    stl: ../../meshes/flexible_strip.stl
    contact_angle: 70
    motion: {type: deformable, density: 1200, young_modulus: 20.0e6, poisson_ratio: 0.4, clamp: [root]}
resolution:
  dx: 0.4e-3
gravity: [0.0, 0.0, -9.81]
end_time: 10.0e-3
output:
  directory: out/droplet_on_flexible_strip
  interval: 0.5e-3
