# Fig. 7.13 of Zhang 2012: three robots navigate to the same goal; only the front robot r1 (blue)
# localises (GPS). r2 (green) and r3 (yellow) start behind it side by side, 1.0 m apart, as in
# fig7_11_a.yaml, each seeing r1 (triangle). Between x = -0.5 and 1.5 the corridor narrows to a
# 1.4 m gap between two boxes, from y = -0.65 to y = 0.75: the box on r3's side (bottom, -y) is
# nearer to the robots' paths than the one on r2's side, so r2 goes through first and r3 has to
# fall in behind it. Expected (dissertation): r3's measure of F_R(r1, local) deteriorates (r2 and
# the obstacles near its line of sight), it breaks the coalition with r1 and sets up one with r2
# (line formation), and the robots reach the goal.
# The followers' cameras are 640x480 pinholes with a 120 degree field of view (robot config
# follower_wide_713.yaml; the dissertation's fiducial sensor covers 180 degrees), the same 5.3
# pixels per degree as the 320x240 / 60 degree camera of r1.
name: fig7_13_corridor
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [16, 6]}
walls:
  - {name: wall_s, from: [-7.5, -2.5], to: [7.5, -2.5]}
  - {name: wall_n, from: [-7.5, 2.5], to: [7.5, 2.5]}
  - {name: wall_w, from: [-7.5, -2.5], to: [-7.5, 2.5]}
  - {name: wall_e, from: [7.5, -2.5], to: [7.5, 2.5]}
obstacles:
  - {name: narrow_n, shape: box, size: [2.0, 1.55, 0.5], pose: {x: 0.5, y: 1.525}}
  - {name: narrow_s, shape: box, size: [2.0, 1.65, 0.5], pose: {x: 0.5, y: -1.475}}
robots:
  - id: r1
    pose: {x: -4.00, y: 0.00, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r2
    pose: {x: -6.00, y: 0.50, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 640, height: 480, hfov_deg: 120, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 120}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r3
    pose: {x: -6.50, y: -0.50, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 640, height: 480, hfov_deg: 120, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 120}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
