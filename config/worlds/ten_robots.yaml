# Speed benchmark: ten robots, each with a 320x240 camera at 10 Hz and a 180-beam laser at 10 Hz.
name: ten_robots
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [16, 16]}
walls:
  - {name: wall_s, from: [-7.5, -7.5], to: [7.5, -7.5]}
  - {name: wall_n, from: [-7.5, 7.5], to: [7.5, 7.5]}
  - {name: wall_w, from: [-7.5, -7.5], to: [-7.5, 7.5]}
  - {name: wall_e, from: [7.5, -7.5], to: [7.5, 7.5]}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: -6.0, y: 6.0},
     tags: {front: 200, back: 201, left: 202, right: 203}}
  - {name: target1, kind: target, size: [0.32, 0.32, 0.6], pose: {x: 6.0, y: -6.0},
     tags: {front: 216, back: 217, left: 218, right: 219}}
boxes:
  - {name: box1, size: [0.5, 0.5, 0.4], mass: 4, friction: 0.4,
     pose: {x: 0.0, y: 0.0, yaw_deg: 0}, tags: {front: 100, back: 101, left: 102, right: 103}}
  - {name: box2, size: [0.5, 0.5, 0.4], mass: 4, friction: 0.4,
     pose: {x: 3.0, y: 0.0, yaw_deg: 0}, tags: {front: 104, back: 105, left: 106, right: 107}}
robots:
  - id: r1
    pose: {x: -5.0, y: -2.0, yaw_deg: 90}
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
    pose: {x: -2.5, y: -2.0, yaw_deg: 90}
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
    pose: {x: 0.0, y: -2.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r4
    pose: {x: 2.5, y: -2.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r5
    pose: {x: 5.0, y: -2.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.7, 0.4, 0.1]
    tags: {front: 16, back: 17, left: 18, right: 19}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r6
    pose: {x: -5.0, y: 2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.5, 0.2, 0.6]
    tags: {front: 20, back: 21, left: 22, right: 23}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r7
    pose: {x: -2.5, y: 2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.1, 0.6, 0.6]
    tags: {front: 24, back: 25, left: 26, right: 27}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r8
    pose: {x: 0.0, y: 2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.6, 0.6, 0.2]
    tags: {front: 28, back: 29, left: 30, right: 31}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r9
    pose: {x: 2.5, y: 2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.4, 0.6]
    tags: {front: 32, back: 33, left: 34, right: 35}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r10
    pose: {x: 5.0, y: 2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.4, 0.4, 0.4]
    tags: {front: 36, back: 37, left: 38, right: 39}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
