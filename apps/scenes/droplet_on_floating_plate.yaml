# A 2 mm water droplet at 1.5 m/s onto a light plate (density 500 kg/m3, 8 x 8 x 1.2 mm) floating on
# a pool 4 mm deep in a 16 x 16 mm cup: the plate takes the impact, dips and rocks.
name: droplet_on_floating_plate
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: box, fluid: water, lower: [0.0, 0.0, 0.0], upper: [16.0e-3, 16.0e-3, 4.0e-3]}
  - {shape: sphere, fluid: water, diameter: 2.0e-3, centre: [9.0e-3, 8.0e-3, 6.6e-3], velocity: [0.0, 0.0, -1.5]}
walls:
  - name: cup
    box: {lower: [0.0, 0.0, 0.0], upper: [16.0e-3, 16.0e-3, 10.0e-3]}
    fluid_side: inside
    contact_angle: 60
  - name: plate
    box: {lower: [4.0e-3, 4.0e-3, 4.0e-3], upper: [12.0e-3, 12.0e-3, 5.2e-3]}
    contact_angle: 90
    motion: {type: free, density: 500}
resolution:
  dx: 0.4e-3
gravity: [0.0, 0.0, -9.81]
end_time: 8.0e-3
output:
  directory: out/droplet_on_floating_plate
  interval: 0.4e-3
