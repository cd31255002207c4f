# Restart test scene (tests/apps/check_restart.cmake): a steel block resting on the floor of a small
# tank, water falling onto it. At any checkpoint the block's contacts with the floor are open, so a
# restart has contact springs to carry.
name: block_in_tank
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: box, fluid: water, lower: [0.0, 0.0, 3.0e-3], upper: [8.0e-3, 8.0e-3, 5.0e-3]}
walls:
  - name: tank
    box: {lower: [0.0, 0.0, 0.0], upper: [8.0e-3, 8.0e-3, 8.0e-3]}
    fluid_side: inside
    contact_angle: 60
  - name: block
    box: {lower: [2.0e-3, 2.0e-3, 0.0], upper: [6.0e-3, 6.0e-3, 2.0e-3]}
    contact_angle: 90
    motion: {type: free, density: 7800}
contact: {restitution: 0.5, friction: 0.3}
resolution:
  dx: 0.5e-3
gravity: [0.0, 0.0, -9.81]
end_time: 2.0e-3
output:
  directory: out/block_in_tank
  interval: 1.0e-3
