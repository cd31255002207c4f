# A 2 mm water droplet falling at 1 m/s onto the outside of a horizontal tube (meshes/pipe_straight.stl:
# outer diameter 12 mm, axis along x at y = z = 0), hydrophilic bare metal (60°).
name: impact_on_tube
fluids:
  - name: water
    preset: water_20C
bodies:
  - shape: sphere
    fluid: water
    diameter: 2.0e-3
    centre: [10.0e-3, 0.0, 7.3e-3]     # 0.3 mm above the tube's crown (z = 6 mm)
    velocity: [0.0, 0.0, -1.0]
walls:
  - name: tube
    stl: ../../meshes/pipe_straight.stl
    contact_angle: 60
resolution:
  particles_per_radius: 8
gravity: [0.0, 0.0, -9.81]
end_time: 4.0e-3
output:
  directory: out/impact_on_tube
  interval: 2.0e-4
domain:                                 # only the tube's top near the impact gets wall particles
  lower: [5.0e-3, -5.0e-3, 2.0e-3]
  upper: [15.0e-3, 5.0e-3, 10.0e-3]
