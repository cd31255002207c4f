# A water droplet placed across the boundary between a hydrophobic coating (x < 0, 120°) and bare
# metal (x > 0, 60°) on meshes/plate_two_surfaces.stl (20 × 20 × 2 mm plate, top face at z = 0).
# Gravity off: it settles under surface tension alone; the bare-metal side spreads further.
name: droplet_on_two_surfaces
fluids:
  - name: water
    preset: water_20C
bodies:
  - shape: sphere
    fluid: water
    diameter: 2.0e-3
    centre: [0.0, 0.0, 1.2e-3]
walls:
  - name: plate
    stl: ../../meshes/plate_two_surfaces.stl
    surfaces:
      coated: {contact_angle: 120}
      bare_metal: {contact_angle: 60}
resolution:
  particles_per_radius: 8
gravity: [0.0, 0.0, 0.0]
end_time: 20.0e-3
output:
  directory: out/droplet_on_two_surfaces
  interval: 1.0e-3
domain:
  lower: [-4.0e-3, -4.0e-3, -1.0e-3]
  upper: [4.0e-3, 4.0e-3, 3.5e-3]
