# Small world for the sim_ode rostest: r1 drives free, r2 pushes box1, r3's laser stops at 3 s.
name: rostest_small
tag_map: ../tags/default.yaml
seed: 7
physics: {step: 0.005, gravity: 9.81}
floor: {size: [10, 10]}
walls:
  - {name: wall_s, from: [-4, -4], to: [4, -4]}
  - {name: wall_n, from: [-4, 4], to: [4, 4]}
  - {name: wall_w, from: [-4, -4], to: [-4, 4]}
  - {name: wall_e, from: [4, -4], to: [4, 4]}
markers:
  - {name: goal, kind: goal, size: [0.32, 0.32, 0.6], pose: {x: 2.5, y: 2.5},
     tags: {front: 200, back: 201, left: 202, right: 203}}
boxes:
  - {name: box1, size: [0.5, 0.5, 0.4], mass: 3, friction: 0.4,
     pose: {x: -1.2, y: 2.0, yaw_deg: 0}, tags: {front: 100, back: 101, left: 102, right: 103}}
robots:
  # drives forward in the test
  - id: r1
    pose: {x: -2.0, y: 0.0, yaw_deg: 0}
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
  # drives into box1
  - id: r2
    pose: {x: -2.0, y: 2.0, yaw_deg: 0}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.2, 0.6, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
  # its laser fails at t = 3 s
  - id: r3
    pose: {x: 2.0, y: -2.0, yaw_deg: 90}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.9, 0.8, 0.1]
    tags: {front: 8, back: 9, left: 10, right: 11}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
faults:
  - {time: 3.0, robot: r3, sensor: laser, mode: stop}
