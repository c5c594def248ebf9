# navigation_clusters.yaml with a 180 degree fiducial view on every robot: a rig of three
# 60 degree 320x240 cameras at yaw -60, 0 and +60 degrees (topics camera_0..camera_2), fiducial
# range 4 m (the robot configs *_rig180.yaml). Everything else as in navigation_clusters.yaml.
# Used by config/scenarios/fig7_1_rig180.yaml.
name: navigation_clusters_rig180
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [20, 14]}
walls:
  - {name: wall_s, from: [-9.5, -6.5], to: [9.5, -6.5]}
  - {name: wall_n, from: [-9.5, 6.5], to: [9.5, 6.5]}
  - {name: wall_w, from: [-9.5, -6.5], to: [-9.5, 6.5]}
  - {name: wall_e, from: [9.5, -6.5], to: [9.5, 6.5]}
markers:
  - {name: goal_r, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: 7.5, y: 4.5}, color: [0.8, 0.2, 0.2],
     tags: {front: 204, back: 205, left: 206, right: 207}}
  - {name: goal_g, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: -7.5, y: 4.5}, color: [0.2, 0.6, 0.2],
     tags: {front: 208, back: 209, left: 210, right: 211}}
  - {name: goal_y, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: 0.0, y: -5.0}, color: [0.9, 0.8, 0.1],
     tags: {front: 212, back: 213, left: 214, right: 215}}
robots:
  - id: r1
    pose: {x: -6.0, y: -3.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r2
    pose: {x: 0.0, y: 3.5, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r3
    pose: {x: 6.0, y: -3.0, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r4
    pose: {x: -4.5, y: -3.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r5
    pose: {x: -6.0, y: -1.2, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.7, 0.4, 0.1]
    tags: {front: 16, back: 17, left: 18, right: 19}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r6
    pose: {x: 0.0, y: 1.5, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.5, 0.2, 0.6]
    tags: {front: 20, back: 21, left: 22, right: 23}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r7
    pose: {x: 1.5, y: 3.5, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.1, 0.6, 0.6]
    tags: {front: 24, back: 25, left: 26, right: 27}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r8
    pose: {x: 4.5, y: -3.0, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.6, 0.6, 0.2]
    tags: {front: 28, back: 29, left: 30, right: 31}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
  - id: r9
    pose: {x: 6.0, y: -4.8, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.4, 0.6]
    tags: {front: 32, back: 33, left: 34, right: 35}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: -60}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 0}, noise: 2.0}
        - {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3, yaw_deg: 60}, noise: 2.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
