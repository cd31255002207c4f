# Low-We impact on a hydrophobic dry wall (seed §4.3, after Kim et al. 2012): a 2 mm water droplet
# at 0.8 m/s (We = rho v^2 D / sigma = 17.6) onto a 120° plate, no air (the validation says which cases
# need it). Spreading factor beta = D/D0 in the time series; the validation compares beta_max with the
# Pasandideh-Fard and Laan correlations. A quarter by symmetry.
name: impact_hydrophobic_low_we
fluids:
  - name: water
    preset: water_20C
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
  directory: out/impact_hydrophobic_low_we
  interval: 2.5e-4
domain:
  lower: [0.0, 0.0, -0.6e-3]
  upper: [4.0e-3, 4.0e-3, 4.0e-3]
