# Table 7.4 / Fig. 7.1(a) of Zhang 2012 (Sec. 7.1.1): three followers without localisation (r1 'R',
# r2 'G', r3 'Y') and six GPS leaders (r4..r9 = robots 1..6) in three clusters, every fiducial
# sensor 180 degrees facing forward with a 4 m range (a rig of three 60 degree 320x240 cameras at
# yaw -60, 0, +60; robot configs *_rig180.yaml). Who sees whom (iq_table7_4 prints it):
#  - R cluster: R sees r4 ahead (1.3 m); r5 behind R sees R (1.75 m, 24 degrees off its axis).
#  - G cluster: G sees r6 ahead (1.3 m); r7 is 4.2 m from G's sensor (just out of range, "close to
#    an executable state") and faces away.
#  - Y cluster: Y sees r8 ahead (1.3 m) and r9 (2.0 m, 45 degrees to its right); both face away.
# No goal markers: the goals are given a priori (F_G(goal)). Used by config/scenarios/table7_4.yaml.
name: table7_4
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [20, 14]}
walls:
  - {name: wall_s, from: [-9.5, -6.5], to: [9.5, -6.5]}
  - {name: wall_n, from: [-9.5, 6.5], to: [9.5, 6.5]}
  - {name: wall_w, from: [-9.5, -6.5], to: [-9.5, 6.5]}
  - {name: wall_e, from: [9.5, -6.5], to: [9.5, 6.5]}
markers: []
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
    pose: {x: -7.8, y: -3.7, yaw_deg: 0}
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
    pose: {x: 0.0, y: 2.0, yaw_deg: -90}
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
    pose: {x: 2.0, y: -0.4, yaw_deg: -90}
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
    pose: {x: 4.4, y: -1.6, yaw_deg: 180}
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
