# Variant (not tuned on): The localiser r1 2.2 m ahead of r2 and a little to the side, r2 turned 10 degrees towards it.
name: front_far
tag_map: ../../../tags/default.yaml
seed: 69
physics: {step: 0.005, gravity: 9.81}
floor: {size: [14, 8]}
walls:
  - {name: wall_s, from: [-6.5, -3.5], to: [6.5, -3.5]}
  - {name: wall_n, from: [-6.5, 3.5], to: [6.5, 3.5]}
  - {name: wall_w, from: [-6.5, -3.5], to: [-6.5, 3.5]}
  - {name: wall_e, from: [6.5, -3.5], to: [6.5, 3.5]}
robots:
  - id: r1
    pose: {x: -1.5, y: 0.5, yaw_deg: 0}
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
    pose: {x: -3.7, y: 0.0, yaw_deg: 10}
    size: [0.44, 0.38, 0.35]
    mass: 12
    color: [0.8, 0.2, 0.2]
    tags: {front: 4, back: 5, left: 6, right: 7}
    drive: {max_linear: 0.6, max_angular: 2.0, max_force: 120}
    sensors:
      camera: {width: 320, height: 240, hfov_deg: 60, rate: 10, mount: {x: 0.2, z: 0.3}, noise: 2.0,
               fiducial_range: 4.0, fiducial_fov_deg: 60}
      laser: {fov_deg: 180, beams: 180, range: 8.0, rate: 10, noise: 0.005, mount: {x: 0.15, z: 0.12}}
      bumper: {rate: 10}
