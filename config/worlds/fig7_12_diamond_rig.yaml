# Fig. 7.12 with a fiducial rig: the diamond of fig7_12_diamond.yaml, where r2, r3 and r4 carry three
# 70 degree 320x240 cameras at yaw -60, 0 and +60 (190 degrees together, 10 degrees of overlap at each
# seam, the same 4.6 pixels per degree as the 140 degree 640x480 camera it replaces) instead of one
# camera. Robot config: config/robots/follower_rig190.yaml. Used by config/scenarios/fig7_12_rig.yaml.
name: fig7_12_diamond_rig
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [30, 10]}
walls:
  - {name: wall_s, from: [-14.5, -4.5], to: [14.5, -4.5]}
  - {name: wall_n, from: [-14.5, 4.5], to: [14.5, 4.5]}
  - {name: wall_w, from: [-14.5, -4.5], to: [-14.5, 4.5]}
  - {name: wall_e, from: [14.5, -4.5], to: [14.5, 4.5]}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: 9.0, y: 0.0},
     tags: {front: 200, back: 201, left: 202, right: 203}}
robots:
  - id: r1
    pose: {x: -9.0, y: 0.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r2
    pose: {x: -10.1, y: 0.65, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r3
    pose: {x: -10.1, y: -0.65, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r4
    pose: {x: -10.9, y: 0.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 70, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
