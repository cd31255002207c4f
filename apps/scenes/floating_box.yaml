# A wooden box (density 500 kg/m3, 80 x 80 x 60 mm) set down on the water of a tank (240 x 240 mm,
# water 120 mm deep): it sinks, bobs and settles at its Archimedes draft, 30 mm (the 2D
# version is tests/validation/floating_box_test.cpp). No surface tension at this scale.
name: floating_box
fluids:
  - name: water
    preset: water_20C
    surface_tension: 0
    artificial_viscosity: 0.05
bodies:
  - shape: box
    fluid: water
    lower: [0.0, 0.0, 0.0]
    upper: [0.24, 0.24, 0.12]
walls:
  - name: tank
    box: {lower: [0.0, 0.0, 0.0], upper: [0.24, 0.24, 0.24]}
    fluid_side: inside
  - name: box
    box: {lower: [0.08, 0.08, 0.12], upper: [0.16, 0.16, 0.18]}
    motion: {type: free, density: 500}
resolution:
  dx: 0.01
gravity: [0.0, 0.0, -9.81]
end_time: 1.5
output:
  directory: out/floating_box
  interval: 0.05
