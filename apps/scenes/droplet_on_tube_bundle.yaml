# A 2 mm water droplet falling at 0.5 m/s into the 4 mm gap between two steam-generator tubes onto the
# tube sheet (meshes/sg_tube_bundle.stl: tube sheet top at z = 0, tubes of outer diameter 8 mm at
# x = -12, 0, 12 mm). Two wettabilities: the tube sheet 45°, the tubes 90°.
name: droplet_on_tube_bundle
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: sphere, fluid: water, diameter: 2.0e-3, centre: [-6.0e-3, 0.0, 1.5e-3], velocity: [0.0, 0.0, -0.5]}
walls:
  - name: bundle
    stl: ../../meshes/sg_tube_bundle.stl
    surfaces:
      tubesheet: {contact_angle: 45}
      tubes: {contact_angle: 90}
symmetry:
  - {axis: y, at: 0.0, fluid_side: "+"}
resolution:
  particles_per_radius: 8
gravity: [0.0, 0.0, -9.81]
end_time: 6.0e-3
output:
  directory: out/droplet_on_tube_bundle
  interval: 3.0e-4
domain:
  lower: [-9.5e-3, 0.0, -1.0e-3]
  upper: [-2.5e-3, 4.0e-3, 4.0e-3]
