# Fig. 7.5 of Zhang 2012: push box1 to where box2 stands; box2 must first be pushed away.
# r1, r2 ('R': bumper), r3, r4 ('L': GPS), r5 ('G': bumper and GPS); all have camera and laser.
name: box_pushing
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [16, 12]}
walls:
  - {name: wall_s, from: [-7.5, -5.5], to: [7.5, -5.5]}
  - {name: wall_n, from: [-7.5, 5.5], to: [7.5, 5.5]}
  - {name: wall_w, from: [-7.5, -5.5], to: [-7.5, 5.5]}
  - {name: wall_e, from: [7.5, -5.5], to: [7.5, 5.5]}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: 5.5, y: -3.5},
     tags: {front: 200, back: 201, left: 202, right: 203}}
boxes:
  - {name: box1, size: [0.8, 0.8, 0.4], mass: 6, friction: 0.4,
     pose: {x: -1.0, y: 1.0, yaw_deg: 0}, tags: {front: 100, back: 101, left: 102, right: 103}}
  - {name: box2, size: [0.5, 0.5, 0.4], mass: 4, friction: 0.4,
     pose: {x: 3.0, y: 1.0, yaw_deg: 0}, tags: {front: 104, back: 105, left: 106, right: 107}}
robots:
  - id: r1
    pose: {x: -5.0, y: -3.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 0, back: 1, left: 2, right: 3}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r2
    pose: {x: -5.0, y: -1.5, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r3
    pose: {x: -3.5, y: -3.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
  - id: r4
    pose: {x: 4.0, y: 3.5, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
  - id: r5
    pose: {x: 5.0, y: 2.0, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.7, 0.4, 0.1]
    tags: {front: 16, back: 17, left: 18, right: 19}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      gps: {noise: 0.1, rate: 5}
      bumper: {rate: 10}
