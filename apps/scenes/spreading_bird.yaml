# Spreading on a partially wetting surface (seed §4.2, after Bird, Mandre & Stone 2008): a water
# droplet of radius 0.82 mm placed on a hydrophilic plate (30°) with no impact velocity, gravity on.
# The contact radius r(t) against t/τ, τ = sqrt(rho R^3 / sigma) = 0.087 ms, is in the run's
# time series (plate/box: contact radius, spreading ratio). A quarter by symmetry.
# The fit of r ~ t^alpha needs R/dx >= 20; this example runs at 10.
name: spreading_bird
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: sphere, fluid: water, diameter: 1.64e-3, centre: [0.0, 0.0, 0.87e-3]}
walls:
  - {name: plate, box: {lower: [-0.5e-3, -0.5e-3, -0.6e-3], upper: [3.0e-3, 3.0e-3, 0.0]}, contact_angle: 30}
symmetry:
  - {axis: x, at: 0.0, fluid_side: "+"}
  - {axis: y, at: 0.0, fluid_side: "+"}
resolution:
  particles_per_radius: 10
gravity: [0.0, 0.0, -9.81]
end_time: 2.0e-3
output:
  directory: out/spreading_bird
  interval: 1.0e-4
domain:
  lower: [0.0, 0.0, -0.6e-3]
  upper: [3.0e-3, 3.0e-3, 2.0e-3]
