name: fine
fluids:
  - name: water
    density: 1000
bodies:
  - shape: sphere
    fluid: water
    diameter: 1.0e-6
    centre: [0.0, 0.0, 1.0e-6]
walls:
  - name: floor
    box: {lower: [-5.0e-3, -5.0e-3, -1.0e-2], upper: [5.0e-3, 5.0e-3, 0.0]}
resolution:
  dx: 1.0e-7
end_time: 1.0e-3
output:
  directory: out/fine
  interval: 1.0e-4
