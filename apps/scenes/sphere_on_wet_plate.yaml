# A loose steel ball (meshes/sphere_4mm.stl, 4 mm, 7800 kg/m3) falling at 0.5 m/s onto a plate
# under a 0.5 mm water film: it splashes the film aside and bounces on the plate by DEM contact
# (restitution 0.6, friction 0.3).
name: sphere_on_wet_plate
fluids:
  - name: water
    preset: water_20C
bodies:
  - {shape: film, fluid: water, wall: plate, thickness: 0.5e-3, lower: [-5.0e-3, -5.0e-3, 0.0], upper: [5.0e-3, 5.0e-3, 1.0e-3]}
walls:
  - {name: plate, box: {lower: [-5.5e-3, -5.5e-3, -1.0e-3], upper: [5.5e-3, 5.5e-3, 0.0]}, contact_angle: 60}
  - name: ball
    stl: ../../meshes/sphere_4mm.stl
    translate: [0.0, 0.0, 2.8e-3]       # 0.3 mm above the film
    contact_angle: 90
    motion: {type: free, density: 7800, velocity: [0.0, 0.0, -0.5]}
contact: {restitution: 0.6, friction: 0.3}
resolution:
  dx: 0.25e-3
gravity: [0.0, 0.0, -9.81]
end_time: 10.0e-3
output:
  directory: out/sphere_on_wet_plate
  interval: 0.5e-3
