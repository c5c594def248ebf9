# Fig. 7.11 of Zhang 2012: three robots navigate to the same goal (3, 0); only the front robot r1
# (blue) localises (GPS). The two robots without localisation, r2 (green) and r3 (yellow), start
# behind it (to the left, -x). r1 starts 0.9 m to the right (-y) of the followers' way to the goal,
# so that an obstacle can lie on r3's line of sight to r1 without lying on r3's way (in the
# earlier layout with r1 at (-2, 0) it did both, and going round it the obstacle came within the
# risk radius of r3's line of sight to r2 too). r3 at (-4.8, -0.4) facing +x sees r1 (2.6 m, 11
# degrees right) and r2 (1.6 m, 30 degrees left); r2 at (-3.4, 0.4), turned 15 degrees right,
# sees r1 (1.9 m, 28 degrees right of its axis).
# Control for scenario 2 (fig7_11_b.yaml): the same start, without the obstacle. r3 can choose
# between r1 and r2; expected: both r2 and r3 set up a coalition with r1 (the cheaper one).
# The followers' cameras are 640x480 pinholes with a 120 degree field of view (robot config
# follower_wide_713.yaml), the same 5.3 pixels per degree as r1's 320x240 / 60 degree camera.
name: fig7_11_b_control
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [16, 6]}
walls:
  - {name: wall_s, from: [-7.5, -2.5], to: [7.5, -2.5]}
  - {name: wall_n, from: [-7.5, 2.5], to: [7.5, 2.5]}
  - {name: wall_w, from: [-7.5, -2.5], to: [-7.5, 2.5]}
  - {name: wall_e, from: [7.5, -2.5], to: [7.5, 2.5]}
robots:
  - id: r1
    pose: {x: -2.00, y: -0.90, yaw_deg: 0}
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
    pose: {x: -3.40, y: 0.40, yaw_deg: -15}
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
    pose: {x: -4.80, y: -0.40, yaw_deg: 0}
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
