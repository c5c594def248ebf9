# Test world (e2e_fig7_15_turned): Fig. 7.15's one-bumper case turned a quarter turn and moved,
# a geometry the controller was not tuned on: the long box at (0.3, -1.7) with its long side along
# x, to be pushed 4 m along +y; r1 (bumper) on its left end, r2 (no bumper) on its right.
name: fig7_15_turned
tag_map: ../../../config/tags/default.yaml
seed: 15
physics: {step: 0.005, gravity: 9.81}
floor: {size: [6, 10]}
walls:
  - {name: wall_s, from: [-2.5, -4.5], to: [2.5, -4.5]}
  - {name: wall_n, from: [-2.5, 4.5], to: [2.5, 4.5]}
  - {name: wall_w, from: [-2.5, -4.5], to: [-2.5, 4.5]}
  - {name: wall_e, from: [2.5, -4.5], to: [2.5, 4.5]}
boxes:
  - {name: box1, size: [0.4, 1.2, 0.3], mass: 6, friction: 0.4,
     pose: {x: 0.3, y: -1.7, yaw_deg: 90}, tags: {front: 100, back: 101, left: 102, right: 103}}
robots:
  - id: r1
    pose: {x: -0.05, y: -3.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.05, rate: 5}
      bumper: {rate: 10}
  - id: r2
    pose: {x: 0.65, y: -3.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.42}, noise: 2.0,
               fiducial_range: 6.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.05, rate: 5}
      
