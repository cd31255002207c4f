# A 2 mm water droplet falling at 1 m/s onto the outside of a 90° pipe elbow (meshes/pipe_elbow_90.stl:
# outer diameter 12 mm, bend radius 15 mm about the z direction around (0, 15, 0) mm), at the middle
# of the bend, where the axis is at (10.61, 4.39, 0) mm and the top of the pipe at z = 6 mm.
# Hydrophilic bare metal (60°).
name: droplet_on_elbow
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: sphere, fluid: water, diameter: 2.0e-3, centre: [10.61e-3, 4.39e-3, 7.3e-3], velocity: [0.0, 0.0, -1.0]}
walls:
  - name: elbow
    stl: ../../meshes/pipe_elbow_90.stl
    contact_angle: 60
resolution:
  particles_per_radius: 8
gravity: [0.0, 0.0, -9.81]
end_time: 4.0e-3
output:
  directory: out/droplet_on_elbow
  interval: 2.0e-4
domain:                                 # only the elbow's top near the impact gets wall particles
  lower: [6.0e-3, 0.0, 2.0e-3]
  upper: [15.2e-3, 8.8e-3, 10.0e-3]
