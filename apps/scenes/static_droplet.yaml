# The seed paper's static droplet (Fig. 2): a 1 mm-radius water droplet, no walls, no gravity; its
# interior pressure should approach the Laplace jump 2 sigma / R = 146 Pa. An octant by symmetry.
name: static_droplet
fluids:
  - name: water
    preset: water_20C
    sound_speed: 15
bodies:
  - shape: sphere
    fluid: water
    diameter: 2.0e-3
    centre: [0.0, 0.0, 0.0]
symmetry:
  - {axis: x, at: 0.0, fluid_side: "+"}
  - {axis: y, at: 0.0, fluid_side: "+"}
  - {axis: z, at: 0.0, fluid_side: "+"}
resolution:
  particles_per_radius: 10
gravity: [0.0, 0.0, 0.0]
end_time: 24.0e-3
output:
  directory: out/static_droplet
  interval: 2.0e-3
