name: seed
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
    motion: {type: rotation, centre: [0, 0, 0], axis: [0, 0, 1], angular_speed: 3}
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
