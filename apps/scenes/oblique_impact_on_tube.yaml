# An oblique impact: a 2 mm water droplet falling at 1.5 m/s onto a horizontal tube
# (meshes/pipe_straight.stl, outer diameter 12 mm, axis along x) 3 mm off the crown, where the wall
# is inclined 30° to the horizontal, so the droplet meets it at 30° from the normal and runs off
# sideways. Bare metal, 60°.
name: oblique_impact_on_tube
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: sphere, fluid: water, diameter: 2.0e-3, centre: [10.0e-3, 3.0e-3, 6.6e-3], velocity: [0.0, 0.0, -1.5]}
walls:
  - name: tube
    stl: ../../meshes/pipe_straight.stl
    contact_angle: 60
resolution:
  particles_per_radius: 8
gravity: [0.0, 0.0, -9.81]
end_time: 4.0e-3
output:
  directory: out/oblique_impact_on_tube
  interval: 2.0e-4
domain:
  lower: [5.0e-3, -3.0e-3, 0.0]
  upper: [15.0e-3, 9.0e-3, 10.0e-3]
