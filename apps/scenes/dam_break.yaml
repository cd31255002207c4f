# A water column (0.2 × 0.15 × 0.3 m) collapsing in an open tank (0.6 × 0.15 × 0.4 m): the vessel is a
# box primitive the water fills. No surface tension at this scale: continuity density, artificial
# viscosity 0.05 (water's own viscosity is far below this grid).
name: dam_break
fluids:
  - name: water
    preset: water_20C
    surface_tension: 0
    artificial_viscosity: 0.05
bodies:
  - shape: box
    fluid: water
    lower: [0.0, 0.0, 0.0]
    upper: [0.2, 0.15, 0.3]
walls:
  - name: tank
    box: {lower: [0.0, 0.0, 0.0], upper: [0.6, 0.15, 0.45]}
    fluid_side: inside
resolution:
  dx: 0.01
gravity: [0.0, 0.0, -9.81]
end_time: 0.4
output:
  directory: out/dam_break_scene
  interval: 0.05
