# Fig. 7.2 of Zhang 2012, the dynamic monitoring task: 8 robots in a 10 x 8 m arena with two
# pillars and a crate; two targets (AprilTags 216-223) wait outside, then enter through gaps in
# the west and east walls (target1 at 6 s, target2 at 9 s) and come slowly towards the middle.
# r1 and r2: a 360 degree rig of five 72 degree cameras (400x300, 5 Hz) above the body; r4: GPS
# and one 60 degree camera; the others one 60 degree camera. Every robot has a 180 degree laser.
# config/scenarios/fig7_2_monitoring.yaml; docs/results/monitoring.md.
# A variant not tuned on: the world of fig7_2_monitoring.yaml with the GPS moved from r4 to r6
# (r6 starts at the west side, near where target1 enters); everything else is the same.
name: fig7_2_monitoring_r6_localises
tag_map: ../../tags/default.yaml
seed: 5
physics: {step: 0.005, gravity: 9.81}
floor: {size: [16, 10]}
walls:
  - {name: wall_s, from: [-5.0, -4.0], to: [5.0, -4.0]}
  - {name: wall_n, from: [-5.0, 4.0], to: [5.0, 4.0]}
  - {name: wall_w1, from: [-5.0, -4.0], to: [-5.0, 0.4]}
  - {name: wall_w2, from: [-5.0, 2.6], to: [-5.0, 4.0]}
  - {name: wall_e1, from: [5.0, -4.0], to: [5.0, -2.6]}
  - {name: wall_e2, from: [5.0, -0.4], to: [5.0, 4.0]}
obstacles:
  - {name: pillar1, shape: cylinder, radius: 0.25, height: 0.8, pose: {x: -2.5, y: 2.6}}
  - {name: pillar2, shape: cylinder, radius: 0.25, height: 0.8, pose: {x: 2.8, y: 2.4}}
  - {name: crate1, size: [0.5, 0.5, 0.8], pose: {x: 0.0, y: -2.8, yaw_deg: 0}}
markers:
  - name: target1
    kind: target
    size: [0.32, 0.32, 0.6]
    pose: {x: -6.5, y: 1.5, yaw_deg: 0}
    tags: {front: 216, back: 217, left: 218, right: 219}
    path:
      start_s: 6.0
      waypoints:
        - {x: -3.8, y: 1.5, speed: 0.3}
        - {x: -1.8, y: -0.6, speed: 0.12}
  - name: target2
    kind: target
    size: [0.32, 0.32, 0.6]
    pose: {x: 6.5, y: -1.5, yaw_deg: 180}
    tags: {front: 220, back: 221, left: 222, right: 223}
    path:
      start_s: 9.0
      waypoints:
        - {x: 3.8, y: -1.5, speed: 0.3}
        - {x: 1.9, y: 0.8, speed: 0.12}
robots:
  - id: r1
    pose: {x: -1.5, y: 0.8, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: -144}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: -72}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: 0}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: 72}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: 144}, noise: 2.0, fiducial_range: 5.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
  - id: r2
    pose: {x: 1.5, y: -0.8, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      cameras:
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: -144}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: -72}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: 0}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: 72}, noise: 2.0, fiducial_range: 5.0}
        - {width: 400, height: 300, hfov_deg: 72, rate: 5, mount: {x: 0.0, z: 0.45, yaw_deg: 144}, noise: 2.0, fiducial_range: 5.0}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
  - id: r3
    pose: {x: -1.2, y: -1.6, yaw_deg: 60}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 3.5, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
  - id: r4
    pose: {x: 0.0, y: 0.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 3.5, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
  - id: r5
    pose: {x: 1.3, y: 1.7, yaw_deg: -120}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.7, 0.3, 0.7]
    tags: {front: 16, back: 17, left: 18, right: 19}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 3.5, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
  - id: r6
    pose: {x: -3.0, y: 0.2, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.3, 0.7, 0.7]
    tags: {front: 20, back: 21, left: 22, right: 23}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 3.5, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
  - id: r7
    pose: {x: 3.0, y: -0.3, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.5, 0.2]
    tags: {front: 24, back: 25, left: 26, right: 27}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 3.5, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
  - id: r8
    pose: {x: 0.2, y: 2.6, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.5, 0.5, 0.5]
    tags: {front: 28, back: 29, left: 30, right: 31}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 3.5, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
