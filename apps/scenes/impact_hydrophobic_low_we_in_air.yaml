# The low-We impact of impact_hydrophobic_low_we.yaml with the air modelled (the validation asks whether the
# air changes the result): a 2 mm water droplet at 0.8 m/s (We = 17.6) onto a 120° plate, in air at
# 20 °C that fills the domain; the domain's faces hold the air in. A quarter by symmetry. The air gets
# water's Tait stiffness, so its sound speed sets a time step about 13 x shorter than without air.
name: impact_hydrophobic_low_we_in_air
fluids:
  - name: water
    preset: water_20C
gas:
  preset: air_20C
bodies:
  - {shape: sphere, fluid: water, diameter: 2.0e-3, centre: [0.0, 0.0, 1.15e-3], velocity: [0.0, 0.0, -0.8]}
walls:
  - {name: plate, box: {lower: [-0.5e-3, -0.5e-3, -0.6e-3], upper: [4.0e-3, 4.0e-3, 0.0]}, contact_angle: 120}
symmetry:
  - {axis: x, at: 0.0, fluid_side: "+"}
  - {axis: y, at: 0.0, fluid_side: "+"}
resolution:
  particles_per_radius: 8
gravity: [0.0, 0.0, -9.81]
end_time: 8.0e-3
output:
  directory: out/impact_hydrophobic_low_we_in_air
  interval: 2.5e-4
domain:
  lower: [0.0, 0.0, -0.6e-3]
  upper: [3.0e-3, 3.0e-3, 2.5e-3]
