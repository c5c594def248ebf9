# Simulator density benchmark (issue 18): twenty robots, each with a 320x240 camera at 10 Hz and a
# 180-beam laser at 10 Hz, in a 20 x 20 m arena: ten_robots.yaml doubled. docs/benchmarks.md,
# "Simulator density"; scripts/sim_density.sh runs it with a subscriber on every image and scan.
name: twenty_robots
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [20, 20]}
walls:
  - {name: wall_s, from: [-9.5, -9.5], to: [9.5, -9.5]}
  - {name: wall_n, from: [-9.5, 9.5], to: [9.5, 9.5]}
  - {name: wall_w, from: [-9.5, -9.5], to: [-9.5, 9.5]}
  - {name: wall_e, from: [9.5, -9.5], to: [9.5, 9.5]}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: -8.0, y: 8.0},
     tags: {front: 200, back: 201, left: 202, right: 203}}
  - {name: target1, kind: target, size: [0.32, 0.32, 0.6], pose: {x: 8.0, y: -8.0},
     tags: {front: 216, back: 217, left: 218, right: 219}}
boxes:
  - {name: box1, size: [0.5, 0.5, 0.4], mass: 4, friction: 0.4,
     pose: {x: 0.0, y: 0.0, yaw_deg: 0}, tags: {front: 100, back: 101, left: 102, right: 103}}
  - {name: box2, size: [0.5, 0.5, 0.4], mass: 4, friction: 0.4,
     pose: {x: 3.0, y: 0.5, yaw_deg: 0}, tags: {front: 104, back: 105, left: 106, right: 107}}
robots:
  - id: r1
    pose: {x: -7.0, y: -6.0, yaw_deg: 90}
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
    pose: {x: -3.5, y: -5.2, yaw_deg: -90}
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
    pose: {x: 0.0, y: -6.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r4
    pose: {x: 3.5, y: -5.2, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.7, 0.1]
    tags: {front: 12, back: 13, left: 14, right: 15}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r5
    pose: {x: 7.0, y: -6.0, yaw_deg: 45}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.6, 0.2, 0.7]
    tags: {front: 16, back: 17, left: 18, right: 19}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r6
    pose: {x: -7.0, y: -2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.1, 0.7, 0.7]
    tags: {front: 20, back: 21, left: 22, right: 23}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r7
    pose: {x: -3.5, y: -1.2, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.5, 0.1]
    tags: {front: 24, back: 25, left: 26, right: 27}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r8
    pose: {x: 0.0, y: -2.0, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.5, 0.3, 0.1]
    tags: {front: 28, back: 29, left: 30, right: 31}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r9
    pose: {x: 3.5, y: -1.2, yaw_deg: 45}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.4, 0.6]
    tags: {front: 32, back: 33, left: 34, right: 35}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r10
    pose: {x: 7.0, y: -2.0, yaw_deg: 90}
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
  - id: r11
    pose: {x: -7.0, y: 2.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 40, back: 41, left: 42, right: 43}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r12
    pose: {x: -3.5, y: 2.8, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 44, back: 45, left: 46, right: 47}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r13
    pose: {x: 0.0, y: 2.0, yaw_deg: 45}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.3, 0.8]
    tags: {front: 48, back: 49, left: 50, right: 51}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r14
    pose: {x: 3.5, y: 2.8, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.7, 0.1]
    tags: {front: 52, back: 53, left: 54, right: 55}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r15
    pose: {x: 7.0, y: 2.0, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.6, 0.2, 0.7]
    tags: {front: 56, back: 57, left: 58, right: 59}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r16
    pose: {x: -7.0, y: 6.0, yaw_deg: 180}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.1, 0.7, 0.7]
    tags: {front: 60, back: 61, left: 62, right: 63}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r17
    pose: {x: -3.5, y: 6.8, yaw_deg: 45}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.5, 0.1]
    tags: {front: 64, back: 65, left: 66, right: 67}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r18
    pose: {x: 0.0, y: 6.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.5, 0.3, 0.1]
    tags: {front: 68, back: 69, left: 70, right: 71}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r19
    pose: {x: 3.5, y: 6.8, yaw_deg: -90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.4, 0.6]
    tags: {front: 72, back: 73, left: 74, right: 75}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  - id: r20
    pose: {x: 7.0, y: 6.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.4, 0.4, 0.4]
    tags: {front: 76, back: 77, left: 78, right: 79}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
