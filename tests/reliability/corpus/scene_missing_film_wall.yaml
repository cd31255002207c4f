name: drop
fluids:
  - name: water
    preset: water_20C
bodies:
  - shape: sphere
    fluid: water
    diameter: 1.0e-3
    centre: [0.0, 0.0, 0.6e-3]
  - {shape: film, fluid: water, wall: tube, thickness: 0.2e-3}
walls:
  - name: plate
    stl: ../../../meshes/plate_two_surfaces.stl
    surfaces:
      coated: {contact_angle: 120}
      bare_metal: {contact_angle: 60}
resolution:
  particles_per_radius: 5
gravity: [0.0, 0.0, 0.0]
end_time: 1.0e-3
output:
  directory: out/drop
  interval: 1.0e-4
